import { expect, test } from '@playwright/test';
import { spawnSync } from 'node:child_process';
import { taskFor } from '../../src/lesson/exercise';

// The printable exercise sheets, printed by Chromium to A4 PDF: one task per page, then the
// answer key, whose numbers are those of `phong-lab solve` for each task's scene.
const cli = (args: string[], input?: string) => spawnSync('npx', ['--no-install', 'phong-lab', ...args], { input, encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });

test('printed to A4, every task fills one page and the answer key equals phong-lab solve', async ({ page }) => {
  const ids = ['lecture', 1, 2, 3, 4, 5] as const;
  const sheet = cli(['sheet', '--seeds', 'lecture,1-5']);
  expect(sheet.status, sheet.stderr).toBe(0);
  await page.setContent(sheet.stdout);
  const pdf = await page.pdf({ preferCSSPageSize: true });
  const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
  // six task pages and the key, three tasks to a page
  expect(pages).toBe(ids.length + Math.ceil(ids.length / 3));
  // one task per page: each task is shorter than A4's printable height (297 mm minus 2 × 16 mm)
  // at the printable width (210 mm minus 2 × 15 mm), so no task runs onto a second page
  await page.emulateMedia({ media: 'print' });
  const mm = 96 / 25.4;
  await page.setViewportSize({ width: Math.floor(180 * mm), height: Math.floor(265 * mm) });
  const heights = await page.locator('section.task').evaluateAll((els) => els.map((e) => e.getBoundingClientRect().height));
  expect(heights).toHaveLength(ids.length);
  for (const h of heights) expect(h).toBeLessThan(265 * mm);
  const widths = await page.evaluate(() => document.documentElement.scrollWidth);
  expect(widths).toBeLessThanOrEqual(Math.floor(180 * mm));

  for (const id of ids) {
    const solved = cli(['solve', '-'], JSON.stringify(taskFor(id).scene));
    expect(solved.status, solved.stderr).toBe(0);
    const point = JSON.parse(solved.stdout).points[0];
    const key = page.locator(`.key-task[data-task="${id}"]`);
    const value = async (sel: string) => Number(await key.locator(sel).getAttribute('data-value'));
    for (let i = 0; i < point.lights.length; i++) {
      expect(Math.abs(await value(`tr[data-light="${i}"] [data-answer="diffuse"]`) - point.lights[i].diffuseFactor)).toBeLessThan(1e-12);
      expect(Math.abs(await value(`tr[data-light="${i}"] [data-answer="specular"]`) - point.lights[i].specularFactor)).toBeLessThan(1e-12);
      // the printed digits are the value to three places
      const text = await key.locator(`tr[data-light="${i}"] [data-answer="specular"]`).textContent();
      expect(text).toBe(point.lights[i].specularFactor.toFixed(3).replace('.', ','));
    }
    expect(Math.abs(await value('[data-answer="total"]') - point.I[0])).toBeLessThan(1e-12);
    const far = taskFor(id).kinds.indexOf('far');
    expect(Math.abs(await value('[data-answer="fatt"]') - point.lights[far].fatt)).toBeLessThan(1e-12);
    // the task page gives the data, not the answers
    await expect(page.locator(`section.task[data-task="${id}"] [data-value]`)).toHaveCount(0);
    await expect(page.locator(`section.task[data-task="${id}"] tr[data-light]`)).toHaveCount(point.lights.length);
  }
});

test('the English sheet prints as well, with English numbers and words', async ({ page }) => {
  const sheet = cli(['sheet', '--seeds', '7-8', '--lang', 'en']);
  expect(sheet.status, sheet.stderr).toBe(0);
  await page.setContent(sheet.stdout);
  const pdf = await page.pdf({ preferCSSPageSize: true });
  expect((pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length).toBe(3);
  const text = await page.locator('body').innerText();
  expect(text).toContain('Answers');
  expect(text).not.toMatch(/Lösungen|Licht|Rechenweg|Aufgabe/);
  expect(text).toMatch(/\b0\.\d{3}\b/);
});
