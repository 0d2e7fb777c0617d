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

/**
 * The browser tests' flags: the page itself (text, SVG, the compositor's layers) is rastered and
 * composited in software, as Chromium does on a machine whose GPU it cannot use; WebGL stays on
 * SwiftShader. Left on the GPU path, SwiftShader also draws every tile and every composited frame of
 * the page, on the GPU process's one thread that also runs the WebGL frames: a page load took 4.0 s
 * to settle instead of 2.5 s (medians of 8, interleaved, 2026-12-17). The canvases' pixels, which the
 * tests read back, are the same either way. One difference: composited in software, the main thread
 * waits for each WebGL frame to be finished (the longest task while a big file was read: about 160 ms
 * instead of 75), so the spec that measures the page's longest tasks (file-import.spec.ts) runs with
 * the GPU path's flags.
 */
export const testChromiumArgs = [...chromiumArgs, '--disable-gpu-rasterization', '--disable-gpu-compositing'];
