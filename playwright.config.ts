import { defineConfig } from '@playwright/test';
import { chromiumArgs, findChromium } from './tests/browser/find-chromium';

const port = Number(process.env.PHONG_LAB_TEST_PORT ?? 4417);

export default defineConfig({
  testDir: 'tests/browser',
  testMatch: '**/*.spec.ts',
  timeout: 60_000,
  fullyParallel: false,
  workers: 1,
  forbidOnly: !!process.env.CI,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 1280, height: 720 },
    launchOptions: { executablePath: findChromium(), args: chromiumArgs },
  },
  webServer: {
    // --bypass-lock: a developer may have `npm run dev` open at the same time
    command: `npx vite --port ${port} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
