import { expect, test } from '@playwright/test';
import { spawnSync } from 'node:child_process';
import { lectureTask } from '../../src/lesson/exercise';
import { decodeState } from '../../src/ui/permalink';
import { qrPath } from '../../src/ui/qr';
import { appState, choosePreset, linkFollows, settle } from './helpers';

test.beforeEach(async ({ page }) => {
  await page.goto('/');
  await settle(page);
});

test('the five-light exercise: right answers are graded right, typical mistakes are named; the solution matches phong-lab solve', async ({ page }) => {
  const cli = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: JSON.stringify(lectureTask().scene), encoding: 'utf8' });
  expect(cli.status, cli.stderr).toBe(0);
  const point = JSON.parse(cli.stdout).points[0] as { I: number[]; ambient: number[]; lights: Array<{ diffuseFactor: number; specularFactor: number; NdotL: number; RdotV: number; fatt: number; diffuse: number[]; specular: number[] }> };
  const solved = point.lights;
  const typed = (x: number) => x.toFixed(3).replace('.', ',');
  const rows = page.locator('.exercise-table tbody tr[data-light]');
  await expect(rows).toHaveCount(5);
  for (let i = 0; i < 5; i++) {
    await rows.nth(i).locator('[data-answer="diffuse"]').fill(typed(solved[i].diffuseFactor));
    await rows.nth(i).locator('[data-answer="specular"]').fill(solved[i].specularFactor.toFixed(3));
  }
  // the far light's f_att and share, and I, typed as a student types them
  const far = solved[4];
  await page.locator('[data-answer="fatt"]').click();
  await page.keyboard.type(typed(far.fatt));
  await page.locator('[data-answer="share"]').fill(typed(far.diffuse[0] + far.specular[0]));
  await page.locator('[data-answer="total"]').fill(typed(point.I[0]));
  await page.locator('[data-action="check"]').click();
  await expect(page.locator('.exercise-summary')).toHaveText('5 von 5 Lichtquellen vollständig richtig. 3 von 3 weiteren Antworten richtig.');
  await expect(page.locator('.exercise-table .result .wrong')).toHaveCount(0);
  await expect(page.locator('.exercise-table .result .ok')).toHaveCount(10);
  // typical mistakes: the raw negative cosine behind the surface, R·V without the power, max(0, N·L)ⁿ for the highlight,
  // f_att in a factor, reflect(L, N); f_att left out of the share; I without the ambient part
  const n = lectureTask().scene.material.n;
  await rows.nth(2).locator('[data-answer="diffuse"]').fill(solved[2].NdotL.toFixed(3));
  await rows.nth(3).locator('[data-answer="specular"]').fill(solved[3].RdotV.toFixed(3));
  await rows.nth(0).locator('[data-answer="specular"]').fill(typed(Math.pow(solved[0].NdotL, n)));
  await rows.nth(4).locator('[data-answer="specular"]').fill(typed(far.fatt * far.specularFactor));
  await rows.nth(1).locator('[data-answer="specular"]').fill(typed(Math.pow(Math.max(0, -solved[1].RdotV), n)));
  await page.locator('[data-answer="share"]').fill(typed((far.diffuse[0] + far.specular[0]) / far.fatt));
  await page.locator('[data-answer="total"]').fill(typed(point.I[0] - point.ambient[0]));
  await page.locator('[data-action="check"]').click();
  await expect(page.locator('.exercise-summary')).toHaveText('0 von 5 Lichtquellen vollständig richtig. 1 von 3 weiteren Antworten richtig.');
  await expect(rows.nth(2).locator('.wrong')).toHaveText('✗ diffus');
  await expect(rows.nth(2).locator('[data-hint="hint.maxDiffuse"]')).toContainText('hinter der Fläche');
  await expect(rows.nth(3).locator('[data-hint="hint.power"]')).toContainText('hoch n');
  await expect(rows.nth(0).locator('[data-hint="hint.NdotLForSpecular"]')).toContainText('zwischen R und V');
  await expect(rows.nth(4).locator('[data-hint="hint.fattIncluded"]')).toContainText('ohne f_att');
  // light 2: reflect(L, N) makes R·V negative here, so the student's 0 is explained by the sign
  await expect(rows.nth(1).locator('[data-hint="hint.reflectSign"]')).toContainText('reflect(−L, N)');
  await expect(page.locator('[data-extra="share"] [data-hint="hint.shareNoFatt"]')).toBeVisible();
  await expect(page.locator('[data-extra="total"] [data-hint="hint.totalNoAmbient"]')).toContainText('I_a·k_a');
  await expect(page.locator('[data-extra="fatt"] .ok')).toHaveText('✓');
  // the worked solution's numbers are the solver's
  await rows.nth(3).locator('[data-action="solution"]').click();
  const step = async (key: string) => JSON.parse((await page.locator(`[data-solution="3"] [data-step="${key}"]`).getAttribute('data-value'))!);
  expect(Math.abs((await step('NdotL')) - solved[3].diffuseFactor)).toBeLessThan(1e-12);
  expect(Math.abs((await step('RdotV')) - solved[3].specularFactor)).toBeLessThan(1e-12);
  expect(Math.abs((await step('fatt')) - solved[3].fatt)).toBeLessThan(1e-12);
  // progress survives a reload
  await page.reload();
  await settle(page);
  const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('phong-lab.progress.v1')!));
  expect(stored.exercises.lecture).toEqual([[true, false], [true, false], [false, true], [true, false], [true, false]]);
});

test('the preset "Übung: fünf Lichtquellen" is the exercise: its table shows the answer key, and "In der Szene zeigen" selects it', async ({ page }) => {
  const cli = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: JSON.stringify(lectureTask().scene), encoding: 'utf8' });
  expect(cli.status, cli.stderr).toBe(0);
  const key = JSON.parse(cli.stdout).points[0].lights as Array<{ diffuseFactor: number; specularFactor: number }>;
  const tableValues = async () => page.locator('#table tbody tr[data-light]').evaluateAll((rows) => rows.map((r) => ({
    diffuseFactor: Number((r.querySelector('.col-diffuseFactor') as HTMLElement).dataset.value),
    specularFactor: Number((r.querySelector('.col-specularFactor') as HTMLElement).dataset.value),
  })));
  await choosePreset(page, 'fiveLights');
  const shown = await tableValues();
  expect(shown).toHaveLength(5);
  shown.forEach((row, i) => {
    expect(Math.abs(row.diffuseFactor - key[i].diffuseFactor), `light ${i + 1} diffuse`).toBeLessThan(1e-12);
    expect(Math.abs(row.specularFactor - key[i].specularFactor), `light ${i + 1} specular`).toBeLessThan(1e-12);
  });
  // the 0 and 1 guesses do not pass for any light but the one behind the surface
  expect(key.filter((l) => l.specularFactor > 0.05).length).toBe(4);
  // from the exercise panel: the same scene, and the menu says so
  await choosePreset(page, 'sphere');
  await page.locator('.exercise-bar [data-action="show"]').click();
  await settle(page);
  await expect(page.locator('#preset')).toHaveValue('fiveLights');
  const again = await tableValues();
  again.forEach((row, i) => expect(Math.abs(row.specularFactor - key[i].specularFactor)).toBeLessThan(1e-12));
});

test('a seed gives the same task every time, and the seed travels in the link', async ({ page }) => {
  await page.locator('.exercise-bar [data-field="seed"]').fill('4711');
  await page.locator('.exercise-bar [data-field="seed"]').press('Enter');
  await expect(page.locator('.exercise-task')).toHaveAttribute('data-task', '4711');
  const positions = await page.locator('.exercise-table tbody tr[data-light] td:nth-child(2)').allTextContents();
  // the address is written once the state settles: wait for the link that holds the seed, not a fixed time
  await expect.poll(() => { const d = decodeState(new URL(page.url()).hash, null); return d && d.ok ? d.task : null; }, { timeout: 10_000 }).toBe(4711);
  const url = page.url();
  await page.goto('about:blank');
  await page.goto(url);
  await settle(page);
  await expect(page.locator('.exercise-task')).toHaveAttribute('data-task', '4711');
  expect(await page.locator('.exercise-table tbody tr[data-light] td:nth-child(2)').allTextContents()).toEqual(positions);
  await page.locator('.exercise-bar [data-field="seed"]').fill('4712');
  await page.locator('.exercise-bar [data-field="seed"]').press('Enter');
  expect(await page.locator('.exercise-table tbody tr[data-light] td:nth-child(2)').allTextContents()).not.toEqual(positions);
  await page.locator('.exercise-bar [data-field="seed"]').fill('abc');
  await page.locator('.exercise-bar [data-field="seed"]').press('Enter');
  await expect(page.locator('.message-error')).toContainText('Aufgabe Nr.');
});

test('quizzes: predict, then reveal which choices are right and why', async ({ page }) => {
  const q = page.locator('.quiz[data-question="products"]');
  await q.getByLabel('als Skalarprodukt').check();
  await q.getByRole('button', { name: 'Auflösen' }).click();
  await expect(q.locator('.quiz-result')).toHaveAttribute('data-result', 'wrong');
  await expect(q.locator('.quiz-explanation')).toContainText('Rot wird mit Rot multipliziert');
  await expect(q.locator('.choice.is-right')).toContainText('komponentenweise');
  await q.getByRole('button', { name: 'Noch einmal' }).click();
  await q.getByLabel('komponentenweise').check();
  await q.getByRole('button', { name: 'Auflösen' }).click();
  await expect(q.locator('.quiz-result')).toHaveAttribute('data-result', 'right');
  const r = page.locator('.quiz[data-question="reflect"]');
  await r.getByLabel('R = 2·N·(N·L) − L').check();
  await r.getByRole('button', { name: 'Auflösen' }).click();
  await expect(r.locator('.quiz-result')).toHaveAttribute('data-result', 'wrong'); // reflect(−L, N) is right too
});

test('corrupt stored progress is ignored with a notice', async ({ page }) => {
  await page.evaluate(() => localStorage.setItem('phong-lab.progress.v1', '{"version":1,"exercises":{"lecture":"oops"}}'));
  await page.reload();
  await expect(page.locator('.message-info')).toContainText('unlesbar');
  await settle(page);
  await page.locator('[data-action="check"]').click();
  const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('phong-lab.progress.v1')!));
  expect(stored.version).toBe(1);
  expect(Array.isArray(stored.exercises.lecture)).toBe(true);
});

test('presenter mode at 1280×720: every step and part by the keys alone, large type, nothing cut off or below the fold, survives a reload', async ({ page }) => {
  test.setTimeout(240_000);
  await page.keyboard.press('p');
  await expect(page.locator('body')).toHaveClass(/presenter/);
  // the lecture's order; a step's parts (and the stepper's eight steps) come one PageDown each
  const sequence: string[] = [
    ...[0, 1, 2, 3].map((k) => `equation:${k}`), ...[0, 1, 2, 3].map((k) => `coefficients:${k}`), 'discussion:-',
    'reflection:0', 'reflection:1', 'examples:0', 'examples:1', 'examples:2',
    ...[1, 2, 3, 4, 5, 6, 7, 8].map((k) => `implementation:${k}/8`), 'normals:0', 'normals:1', 'normals:2', 'shaderLab:0', 'shaderLab:1',
  ];
  const where = () => page.evaluate(() => {
    const step = document.body.dataset.presenterStep!;
    const part = document.querySelector<HTMLElement>('.presenter-current')?.dataset.presenterPart;
    const progress = document.querySelector('.stepper-progress')?.textContent?.replace(/\s/g, '');
    return `${step}:${step === 'implementation' ? progress : part ?? '-'}`;
  });
  const inspect = () => page.evaluate(() => {
    const panel = document.querySelector<HTMLElement>('.presenter-current')!;
    let smallest = Infinity;
    let small = '';
    const walker = document.createTreeWalker(panel, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement!;
      if (!n.textContent!.trim() || el.closest('.katex') || el.closest('svg') || el.offsetParent === null) continue;
      const size = parseFloat(getComputedStyle(el).fontSize);
      if (size < smallest) { smallest = size; small = n.textContent!.slice(0, 30); }
    }
    // KaTeX: the base size, so that first-level sub- and superscripts (70 %) stay above 24 px
    const katexSizes = [...panel.querySelectorAll<HTMLElement>('.katex')].filter((k) => k.getBoundingClientRect().width > 0).map((k) => parseFloat(getComputedStyle(k).fontSize));
    // anything visible reaching past the window's right or bottom edge (MathML is KaTeX's hidden copy for
    // screen readers; the paths inside KaTeX's brace SVGs are clipped by their boxes)
    const shown = [...panel.querySelectorAll<HTMLElement>('*')].filter((e) => !e.closest('.katex-mathml') && !e.closest('.katex svg') && e.getBoundingClientRect().width > 0 && e.getBoundingClientRect().height > 0);
    const name = (e: Element) => `${e.tagName}.${e.getAttribute('class') ?? ''} in ${e.parentElement?.closest('[class]')?.getAttribute('class')}`;
    const right = shown.filter((e) => e.getBoundingClientRect().right > innerWidth + 1).map(name).slice(0, 3);
    const below = shown.filter((e) => e.getBoundingClientRect().bottom > innerHeight + 1).map((e) => `${name(e)} to ${Math.round(e.getBoundingClientRect().bottom)}`).slice(0, 3);
    return { smallest, small, katexMin: Math.min(...katexSizes, Infinity), right, below, scrollY, docWidth: document.documentElement.scrollWidth, win: innerWidth, caption: parseFloat(getComputedStyle(document.querySelector('.presenter-caption')!).fontSize), captionText: document.querySelector('.presenter-caption')!.textContent! };
  });
  const seen: string[] = [];
  for (let i = 0; i < sequence.length; i++) {
    await settle(page);
    const at = await where();
    seen.push(at);
    const check = await inspect();
    expect(check.smallest, `${at}: "${check.small}"`).toBeGreaterThanOrEqual(24);
    expect(check.katexMin, at).toBeGreaterThanOrEqual(34);
    expect(check.caption).toBeGreaterThanOrEqual(24);
    expect(check.right, at).toEqual([]);
    expect(check.below, `${at}: below the fold at 1280×720`).toEqual([]);
    expect(check.scrollY, at).toBe(0);
    expect(check.docWidth).toBeLessThanOrEqual(check.win);
    // a step in parts says which part it shows
    if (/:\d$/.test(at)) expect(check.captionText, at).toMatch(/\(\d\/\d\)/);
    if (at.endsWith(':0') || at.endsWith(':-') || at === 'implementation:1/8') await page.screenshot({ path: `docs/screenshots/presenter-${seen.filter((x) => x.endsWith(':0') || x.endsWith(':-') || x === 'implementation:1/8').length}-${at.split(':')[0]}.png` });
    await page.keyboard.press('PageDown');
  }
  expect(seen).toEqual(sequence);
  // the last PageDown stays on the last part
  await expect.poll(where).toBe('shaderLab:1');
  // PageUp walks the same way back, part by part, to the start
  const back: string[] = [];
  for (let i = 0; i < sequence.length - 1; i++) {
    await page.keyboard.press('PageUp');
    back.push(await where());
  }
  expect(back).toEqual(sequence.slice(0, -1).reverse());
  for (let i = 0; i < 11; i++) await page.keyboard.press('PageDown');
  await expect.poll(where).toBe('examples:0');
  await page.reload();
  await settle(page);
  await expect(page.locator('body')).toHaveClass(/presenter/);
  await expect(page.locator('body')).toHaveAttribute('data-presenter-step', 'examples');
  // after the reload every part starts at 0; a step entered backwards still opens at its last part, as slides do
  await page.keyboard.press('PageUp');
  await expect.poll(where).toBe('reflection:1');
  await page.keyboard.press('p');
  await expect(page.locator('body')).not.toHaveClass(/presenter/);
});

test('a permalink restores the whole state exactly', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  await page.locator('[data-control="shading"] select').selectOption('gouraud');
  await page.locator('.light-chip[data-light="2"]').click();
  const canvas = page.locator('.view3d-canvas');
  const b = (await canvas.boundingBox())!;
  await page.mouse.click(b.x + b.width * 0.45, b.y + b.height * 0.5);
  await settle(page);
  await page.getByRole('button', { name: 'Switch to English' }).click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await linkFollows(page);
  const before = await appState(page);
  const url = page.url();
  const context = await page.context().browser()!.newContext();
  const other = await context.newPage();
  await other.goto(url);
  await settle(other);
  const after = await appState(other);
  expect(after).toEqual(before);
  await expect(other.locator('html')).toHaveAttribute('lang', 'en');
  await context.close();
});

test('malformed links give a message and the default scene; nothing is inserted as HTML', async ({ page }) => {
  const defaults = await appState(page);
  const good = page.url().includes('#') ? page.url() : null;
  void good;
  const cases = [
    '#v1.eyJ2IjoxLCJzY2VuZSI6',
    '#v9.abc',
    `#v1.${Buffer.from(JSON.stringify({ v: 1, scene: { ambient: [1e400, 0, 0] } })).toString('base64url')}`,
    `#v1.${Buffer.from('{"v":1,"lang":"<img src=x onerror=window.__pwned=1>"}').toString('base64url')}`,
    '#<script>window.__pwned=1</script>',
    `#v1.${'A'.repeat(120_000)}`,
  ];
  for (const hash of cases) {
    await page.goto('about:blank');
    await page.goto(`/${hash}`);
    await settle(page);
    await expect(page.locator('.message-error')).toContainText('Link');
    const s = await appState(page);
    expect(s.material).toEqual(defaults.material);
    expect(s.lights).toEqual(defaults.lights);
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(await page.locator('.message-error img, .message-error script').count()).toBe(0);
  }
});

test('a damaged link leaves the scene kept from the last visit alone until another scene is chosen, and offers to open it', async ({ page }) => {
  // the last visit: n = 77, kept in localStorage
  await page.locator('[data-param="n-value"]').fill('77');
  await page.locator('[data-param="n-value"]').press('Enter');
  const keptN = async () => {
    const d = decodeState((await page.evaluate(() => localStorage.getItem('phong-lab.scene.v1'))) ?? '', null);
    return d?.ok ? d.state.material.n : null;
  };
  await expect.poll(keptN).toBe(77);
  const kept = await page.evaluate(() => localStorage.getItem('phong-lab.scene.v1'));
  // a damaged link: the default scene, a message; then the student works with the default for a while
  await page.goto('about:blank');
  await page.goto('/#v1.eyJ2IjoxLCJzY2VuZSI6');
  await settle(page);
  await expect(page.locator('.message-error')).toContainText('bleibt gespeichert');
  expect((await appState(page)).material.n).not.toBe(77);
  await page.locator('[data-param="n-value"]').fill('5');
  await page.locator('[data-param="n-value"]').press('Enter');
  await page.waitForTimeout(800);
  expect(await page.evaluate(() => localStorage.getItem('phong-lab.scene.v1'))).toBe(kept);
  // reopening the app (no link) gives the kept scene
  await page.goto('about:blank');
  await page.goto('/');
  await settle(page);
  expect((await appState(page)).material.n).toBe(77);
  // the message's button opens the kept scene, by keyboard
  await page.goto('about:blank');
  await page.goto('/#v1.eyJ2IjoxLCJzY2VuZSI6');
  await settle(page);
  await page.locator('.message-error [data-action="open-kept"]').focus();
  await page.keyboard.press('Enter');
  await settle(page);
  expect((await appState(page)).material.n).toBe(77);
  // a scene chosen on purpose (a preset) is kept again
  await page.locator('#preset').selectOption('reflection');
  await settle(page);
  await expect.poll(() => page.evaluate(() => localStorage.getItem('phong-lab.scene.v1'))).not.toBe(kept);
});

test('presenter mode shows the QR code of the projected state: uqr\'s modules for the permalink, and the link opens the same state', async ({ page, browser }) => {
  await choosePreset(page, 'fiveLights');
  await page.locator('[data-param="n-value"]').fill('11');
  await page.locator('[data-param="n-value"]').press('Enter');
  await settle(page);
  // out of the number field (keys typed into a field are the field's), then P
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('p');
  await expect(page.locator('body')).toHaveClass(/presenter/);
  await expect(page.locator('[data-action="qr"]')).toBeVisible();
  await page.keyboard.press('q');
  const overlay = page.locator('.qr-overlay');
  await expect(overlay).toBeVisible();
  const url = (await overlay.getAttribute('data-url'))!;
  // the text encoded is the permalink of the state on the projector
  const state = await appState(page);
  const decoded = decodeState(url.slice(url.indexOf('#')), null);
  expect(decoded && decoded.ok && decoded.state).toEqual(state);
  expect(url.startsWith('http://127.0.0.1:')).toBe(true);
  // the modules drawn are the library's for exactly that text
  expect(await overlay.locator('svg.qr-code path').getAttribute('d')).toBe(qrPath(url).d);
  // large enough to scan from the back of the room
  const box = (await overlay.locator('svg.qr-code').boundingBox())!;
  expect(Math.min(box.width, box.height)).toBeGreaterThanOrEqual(400);
  await page.screenshot({ path: 'docs/screenshots/presenter-qr.png' });
  await page.keyboard.press('Escape');
  await expect(overlay).toHaveCount(0);
  await expect(page.locator('body')).toHaveClass(/presenter/);
  await page.locator('[data-action="qr"]').click();
  await expect(overlay).toBeVisible();
  await page.locator('[data-action="qr-close"]').click();
  await expect(overlay).toHaveCount(0);
  // a student's phone opens the link: the same scene
  const phone = await browser.newPage({ viewport: { width: 390, height: 844 } });
  await phone.goto(url);
  await settle(phone);
  const opened = await appState(phone);
  expect(opened).toEqual(state);
  expect(opened.material.n).toBe(11);
  await phone.close();
});
