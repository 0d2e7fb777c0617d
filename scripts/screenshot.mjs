// Dev helper: screenshots of the running dev server. Usage: node scripts/screenshot.mjs URL OUT W H
import { chromium } from '@playwright/test';
const [url, out, w = '1280', h = '720'] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: process.env.PHONG_LAB_CHROMIUM ?? '/usr/bin/chromium', args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox'] });
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') console.log('console:', m.text()); });
page.on('pageerror', (e) => console.log('pageerror:', e.message));
await page.goto(url);
await page.waitForTimeout(1500);
await page.screenshot({ path: out, fullPage: process.env.FULL === '1' });
await browser.close();
