// Best effort: fetch Playwright's own Chromium. Never fails `npm install`:
// the browser tests also find a system Chromium (see playwright.config.ts).
import { spawnSync } from 'node:child_process';

if (process.env.CI || process.env.PHONG_LAB_SKIP_BROWSER_DOWNLOAD) process.exit(0);
try {
  const r = spawnSync('npx', ['--no-install', 'playwright', 'install', 'chromium'], {
    stdio: 'ignore',
    timeout: 120_000,
  });
  if (r.status !== 0) {
    console.log('phong-lab: Playwright could not download Chromium; browser tests will use a system Chromium (apt-get install chromium).');
  }
} catch {
  // ignore: a missing browser is reported by the test run with instructions
}
process.exit(0);
