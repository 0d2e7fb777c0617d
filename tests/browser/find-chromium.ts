/**
 * Finds a Chromium for the browser tests, in this order:
 * PHONG_LAB_CHROMIUM, Playwright's own download, /usr/bin/chromium,
 * /usr/bin/chromium-browser. Throws with instructions when there is none.
 */
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export function findChromium(): string {
  const fromEnv = process.env.PHONG_LAB_CHROMIUM;
  if (fromEnv) {
    if (existsSync(fromEnv)) return fromEnv;
    throw new Error(`PHONG_LAB_CHROMIUM is set to "${fromEnv}", but no file is there.`);
  }
  let own: string | undefined;
  try {
    own = chromium.executablePath();
  } catch {
    own = undefined;
  }
  for (const candidate of [own, '/usr/bin/chromium', '/usr/bin/chromium-browser']) {
    if (candidate && existsSync(candidate)) return candidate;
  }
  throw new Error(
    'No Chromium found for the browser tests. Get one with\n' +
      '  npx playwright install chromium\n' +
      'or, on Debian/Ubuntu,\n' +
      '  sudo apt-get install chromium\n' +
      'or point PHONG_LAB_CHROMIUM at a Chromium or Chrome executable.',
  );
}

/** WebGL2 through SwiftShader in headless Chromium, and no calls to the network. */
export const chromiumArgs = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-default-apps',
  '--disable-extensions',
];
