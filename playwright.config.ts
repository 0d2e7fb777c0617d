import { defineConfig } from '@playwright/test';
import { testChromiumArgs, findChromium } from './tests/browser/find-chromium';

const port = Number(process.env.PHONG_LAB_TEST_PORT ?? 4417);
/** the built site, as it is deployed (bundled, with its Content Security Policy) */
const site = `http://127.0.0.1:${port}/`;
/** the dev server, for the test harness: a page that imports the renderer's TypeScript directly */
const harness = `http://127.0.0.1:${port + 1}/`;
const harnessSpecs = ['**/end-to-end.spec.ts', '**/renderer-accuracy.spec.ts', '**/renderer-behaviour.spec.ts'];

export default defineConfig({
  testDir: 'tests/browser',
  testMatch: '**/*.spec.ts',
  timeout: 60_000,
  fullyParallel: false,
  workers: 1,
  forbidOnly: !!process.env.CI,
  reporter: [['list']],
  use: {
    viewport: { width: 1280, height: 720 },
    launchOptions: { executablePath: findChromium(), args: testChromiumArgs },
  },
  projects: [
    // the app as students get it; each test's context without the service worker (every fresh context
    // would precache the whole build): static-site.spec.ts tests the worker on a server of its own
    { name: 'site', testIgnore: harnessSpecs, use: { baseURL: site, serviceWorkers: 'block' } },
    { name: 'harness', testMatch: harnessSpecs, use: { baseURL: harness } },
  ],
  webServer: [
    {
      // built once per run, never reused: a site left over from an earlier build would test old code;
      // --bypass-lock: a developer may have `npm run preview` open at the same time
      command: `npx vite build --outDir .test-site --emptyOutDir --logLevel error && npx vite preview --outDir .test-site --port ${port} --strictPort --host 127.0.0.1 --bypass-lock`,
      url: site,
      reuseExistingServer: false,
      timeout: 180_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
    {
      // --bypass-lock: a developer may have `npm run dev` open at the same time
      command: `npx vite --port ${port + 1} --strictPort --host 127.0.0.1 --bypass-lock`,
      url: harness,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
  ],
});
