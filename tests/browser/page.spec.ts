import { expect, test } from '@playwright/test';
import { linkFollows, panelsSettled, settle, watchConsole } from './helpers';

test('the page loads with the typeset equation, no console error and no foreign request', async ({ page, baseURL }) => {
  const errors: string[] = [];
  const foreign: string[] = [];
  const origin = new URL(baseURL!).origin;
  const consoleProblems = watchConsole(page);
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (!['data:', 'blob:'].includes(url.protocol) && url.origin !== origin) foreign.push(r.url());
  });

  await page.goto('/');
  await expect(page.locator('h1')).toHaveText('Phong Lab');
  const eq = page.locator('#equation .katex-display');
  await expect(eq).toBeVisible();
  // KaTeX's MathML copy holds the symbols; the HTML part is what is seen
  await expect(page.locator('#equation .katex-mathml')).toContainText('max');
  await expect(page.locator('#equation .katex-html')).toContainText('diffus');
  // the KaTeX fonts were bundled and actually loaded
  await page.evaluate(() => document.fonts.ready);
  const fontLoaded = await page.evaluate(() => document.fonts.check('20px KaTeX_Main'));
  expect(fontLoaded).toBe(true);

  const webgl2 = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return null;
    return { version: gl.getParameter(gl.VERSION) as string, floatTargets: !!gl.getExtension('EXT_color_buffer_float') };
  });
  expect(webgl2, 'WebGL2 context').not.toBeNull();
  expect(webgl2!.version).toContain('WebGL 2.0');

  expect(errors).toEqual([]);
  expect(foreign).toEqual([]);
  // KaTeX warns on the console about characters it does not know (it did, for an en dash, on every render)
  expect(consoleProblems).toEqual([]);
});

test('the language toggle switches to English and back, and is remembered', async ({ page }) => {
  await page.goto('/');
  await expect(page.locator('html')).toHaveAttribute('lang', 'de');
  await expect(page.locator('#eq-heading')).toHaveText('Die Beleuchtungsgleichung');
  const toggle = page.getByRole('button', { name: 'Switch to English' });
  await toggle.focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.locator('#eq-heading')).toHaveText('The lighting equation');
  await expect(page.locator('#equation .katex-html')).toContainText('diffuse');
  await page.reload();
  await expect(page.locator('#eq-heading')).toHaveText('The lighting equation');
  await page.getByRole('button', { name: 'Auf Deutsch umschalten' }).click();
  await expect(page.locator('#eq-heading')).toHaveText('Die Beleuchtungsgleichung');
});

test('a change is kept when the page is reloaded at once after it', async ({ page }) => {
  type Win = { phongLab: { store: { pending: boolean; state: { material: { n: number } } } } };
  await page.goto('/');
  await settle(page);
  await page.waitForTimeout(400);
  const n = () => page.evaluate(() => (window as unknown as Win).phongLab.store.state.material.n);
  const before = await n();
  await page.locator('[data-param="n"]').focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => !(window as unknown as Win).phongLab.store.pending);
  const changed = await n();
  expect(changed).not.toBe(before);
  // at once, with no wait for a delayed write
  await page.reload();
  await settle(page);
  expect(await n()).toBe(changed);
});

test('a drag writes the link once, when the pointer is released, and a reload right after keeps where it ended', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await page.evaluate(() => {
    const w = window as unknown as { linkWrites: number };
    w.linkWrites = 0;
    const replace = history.replaceState.bind(history);
    history.replaceState = (...args: Parameters<History['replaceState']>) => { w.linkWrites++; replace(...args); };
  });
  const writes = () => page.evaluate(() => (window as unknown as { linkWrites: number }).linkWrites);
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const at = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
    return app.view.project(app.store.state.lights[0].position);
  });
  expect(at, 'the light is on the canvas').not.toBeNull();
  const before = JSON.stringify(await page.evaluate(() => (window as unknown as { phongLab: { store: { state: { lights: { position: number[] }[] } } } }).phongLab.store.state.lights[0].position));
  await page.mouse.move(box.x + at![0], box.y + at![1]);
  await page.mouse.down();
  // two seconds of a drag, a step each frame: a write every 300 ms would be six or more
  const t0 = Date.now();
  for (let i = 1; Date.now() - t0 < 2000; i++) {
    await page.mouse.move(box.x + at![0] - (i % 40), box.y + at![1] + (i % 30));
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(null))));
  }
  const during = await writes();
  // the last move, then the release at once: the write comes with the release, not 300 ms later
  await page.mouse.move(box.x + at![0] - 45, box.y + at![1] + 35);
  await page.mouse.up();
  const released = await page.evaluate(() => ({
    writes: (window as unknown as { linkWrites: number }).linkWrites,
    position: JSON.stringify((window as unknown as { phongLab: { store: { state: { lights: { position: number[] }[] } } } }).phongLab.store.state.lights[0].position),
  }));
  expect(released.position, 'the light moved').not.toBe(before);
  expect(during, 'link writes during the drag (its first move included)').toBe(0);
  expect(released.writes, 'one write with the release').toBe(1);
  await linkFollows(page);
  await page.reload();
  await settle(page);
  const reloaded = JSON.stringify(await page.evaluate(() => (window as unknown as { phongLab: { store: { state: { lights: { position: number[] }[] } } } }).phongLab.store.state.lights[0].position));
  expect(reloaded, 'the reloaded page has the light where the drag ended').toBe(released.position);
});

test('every heading is shown once: no caption, legend or title repeats its panel\'s heading', async ({ page }) => {
  for (const lang of ['de', 'en']) {
    await page.goto('/');
    if (lang === 'en') await page.locator('#lang-toggle').click();
    await page.waitForFunction(() => (window as unknown as { phongLab?: { exercise: unknown } }).phongLab?.exercise);
    const repeats = await page.evaluate(() => {
      const seen = new Map<string, number>();
      for (const el of document.querySelectorAll<HTMLElement>('h1, h2, h3, h4, caption, legend, figcaption')) {
        if (!el.checkVisibility()) continue;
        const text = el.textContent!.trim().replace(/\s+/g, ' ');
        if (text) seen.set(text, (seen.get(text) ?? 0) + 1);
      }
      return [...seen].filter(([, n]) => n > 1).map(([text, n]) => `${n}× ${text}`);
    });
    expect(repeats, lang).toEqual([]);
  }
});

test('the equation is typeset once per load, again only when its TeX changes, and breaks where its column is narrow', async ({ page }) => {
  // every KaTeX render of the equation replaces its child: counted from the first one on
  await page.addInitScript(() => {
    const w = window as unknown as { equationRenders: number };
    w.equationRenders = 0;
    new MutationObserver((records) => {
      for (const r of records) for (const n of r.addedNodes) if (n instanceof HTMLElement && n.parentElement?.id === 'equation' && n.classList.contains('katex-display')) w.equationRenders++;
    }).observe(document, { childList: true, subtree: true });
  });
  const renders = () => page.evaluate(() => (window as unknown as { equationRenders: number }).equationRenders);
  /** the lines of the equation as typeset: the TeX in KaTeX's annotation, split at its line breaks */
  const lines = async () => (await page.locator('#equation annotation').textContent())!.split('\\\\').length;
  const columnWidth = () => page.locator('#equation').evaluate((e) => e.clientWidth);
  await page.goto('/');
  await panelsSettled(page);
  // at 1280×720 the equation's column is narrower than the two-line form (470 px): three lines, typeset once
  expect(await columnWidth()).toBeLessThan(470);
  expect(await lines()).toBe(3);
  expect(await renders()).toBe(1);
  // presenter mode asks for the equation on every step; its TeX is the same three lines: not typeset again
  await page.locator('body').press('p');
  await expect(page.locator('body')).toHaveClass(/presenter/);
  await page.locator('body').press('PageDown');
  await page.locator('body').press('p');
  await expect(page.locator('body')).not.toHaveClass(/presenter/);
  await panelsSettled(page);
  expect(await renders()).toBe(1);
  // another language is another TeX
  await page.locator('#lang-toggle').click();
  await expect(page.locator('#equation .katex-html')).toContainText('diffuse');
  expect(await renders()).toBe(2);
  // a wider column (this layout at 1100 px) takes the two-line form, once the layout has said so
  await page.setViewportSize({ width: 1100, height: 720 });
  await expect.poll(lines).toBe(2);
  expect(await columnWidth()).toBeGreaterThanOrEqual(470);
  expect(await renders()).toBe(3);
  // and a phone-sized window, three lines again (no listener of its own: the column's width changed)
  await page.setViewportSize({ width: 600, height: 720 });
  await expect.poll(lines).toBe(3);
  expect(await renders()).toBe(4);
});
