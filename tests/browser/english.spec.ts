/**
 * English complete (#14, item 8): with the page switched to English, every
 * panel opened, presenter mode walked and the common errors triggered, no
 * text from the German side of the app (the message table, the inline
 * {de, en} texts of parameters, quizzes and shader stages) is on screen or in
 * an accessible name.
 */
import { expect, test, type Page } from '@playwright/test';
import { messages } from '../../src/ui/i18n';
// the messages the later chunks bring join the table: all of them are checked
import '../../src/ui/messages-exercise';
import '../../src/ui/messages-shader-lab';
import { sceneParams, lightParams, pointParams, modeParams, modelParams, normalModeParams } from '../../src/ui/params';
import { questions } from '../../src/lesson/quiz';
import { stages } from '../../src/lesson/shader-stages';
import { texts as precisionTexts } from '../../src/ui/precision-texts';
import { settle } from './helpers';

/** Every { de, en } pair of strings reachable from `root`. */
function pairs(root: unknown, out: Array<{ de: string; en: string }> = [], seen = new Set<unknown>()): Array<{ de: string; en: string }> {
  if (typeof root !== 'object' || root === null || seen.has(root)) return out;
  seen.add(root);
  const o = root as Record<string, unknown>;
  if (typeof o.de === 'string' && typeof o.en === 'string') out.push({ de: o.de, en: o.en });
  for (const v of Object.values(o)) pairs(v, out, seen);
  return out;
}

/** Pieces of German text at least 8 characters long that no English text contains (placeholders cut out). */
function germanFragments(): string[] {
  const de = Object.values(messages.de);
  const en = Object.values(messages.en);
  for (const p of pairs([sceneParams, lightParams, pointParams, modeParams, modelParams, normalModeParams, questions, stages, precisionTexts])) { de.push(p.de); en.push(p.en); }
  const english = en.join('\n');
  const out = new Set<string>();
  for (const text of de) {
    for (const piece of text.split(/\{[^}]*\}|\n/)) {
      const f = piece.trim();
      if (f.length >= 8 && /[a-zäöüß]{3}/i.test(f) && !english.includes(f)) out.add(f);
    }
  }
  return [...out];
}

/** The page's rendered text, its accessible names and tooltips, and KaTeX's MathML (what a screen reader reads). */
async function pageText(page: Page): Promise<string> {
  return page.evaluate(() => {
    const parts: string[] = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!el || el.closest('script, style')) continue;
      const mathml = el.closest('.katex-mathml');
      if (mathml || el.getClientRects().length > 0) parts.push(n.textContent!);
    }
    for (const el of document.querySelectorAll('[aria-label], [title], [placeholder], [alt]')) {
      if ((el as HTMLElement).getClientRects().length === 0) continue;
      for (const a of ['aria-label', 'title', 'placeholder', 'alt']) if (el.getAttribute(a)) parts.push(el.getAttribute(a)!);
    }
    return parts.join('\n');
  });
}

test('in English no German text is shown: every panel open, presenter mode walked, the common errors triggered', async ({ page }) => {
  test.setTimeout(240_000);
  const fragments = germanFragments();
  expect(fragments.length).toBeGreaterThan(300);
  const texts: Array<[string, string]> = [];
  const collect = async (where: string) => { texts.push([where, await pageText(page)]); };

  await page.setViewportSize({ width: 1280, height: 720 });
  await page.goto('/');
  await settle(page);
  // a message shown in German follows the switch to English
  await page.locator('#scene-import').setInputFiles({ name: 'before.json', mimeType: 'application/json', buffer: Buffer.from('{"ambient": [0.1,') });
  await expect(page.locator('.message-error')).toContainText('before.json');
  const german = await page.locator('.message-error pre').textContent();
  await page.getByRole('button', { name: 'Switch to English' }).click();
  await settle(page);
  await expect(page.locator('.message-error pre')).not.toHaveText(german!);
  await expect(page.locator('.message-error')).toContainText('before.json');
  await collect('a German message after the switch');
  // every panel opened: the construction, every stepper step, every details element, the shader lab, revealed quizzes, the exercise's solutions
  await page.locator('#lab2d input[type="checkbox"]').first().check();
  await page.getByRole('button', { name: 'All steps' }).click();
  await page.locator('#shader-lab').scrollIntoViewIfNeeded();
  await expect(page.locator('.lab-editor .cm-content')).toBeVisible();
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { (d as HTMLDetailsElement).open = true; }));
  for (const b of await page.locator('#quiz button').all()) await b.click();
  for (const b of await page.locator('#exercise .exercise-table button').all()) await b.click();
  await page.locator('#exercise [data-action="check"]').click();
  await page.locator('select[data-param="model"]').first().selectOption('blinn');
  await settle(page);
  await collect('every panel open');

  // the common errors
  await page.locator('#scene-import').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"ambient": [0.1, 0.1,') });
  await expect(page.locator('.message-error')).toBeVisible();
  await collect('a scene file with a syntax error');
  await page.locator('#scene-import').setInputFiles({ name: 'wrong.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ ambient: [0.1, 0.1], material: {}, lights: 'none' })) });
  await expect(page.locator('.message-error')).toContainText('wrong.json');
  await collect('a scene file with wrong fields');
  await page.locator('#obj-import').setInputFiles({ name: 'bad.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0\nf 1 2 9\nvt x\n') });
  await expect(page.locator('.message-error')).toContainText('bad.obj');
  await collect('a damaged OBJ file');
  const cell = page.locator('#normal-lab input[data-t="00"]');
  await cell.fill('zwei');
  await cell.press('Enter');
  await expect(page.locator('.message-error')).toContainText('T[1][1]');
  await collect('a letter in the normal matrix');
  const field = page.locator('#controls input[type="text"]').first();
  await field.fill('1e999');
  await field.press('Enter');
  await collect('an out-of-range number field');
  await page.locator('.lab-editor .cm-content').click();
  await page.keyboard.press('Control+a');
  await page.keyboard.type('vec3 ambient() { return vec3(1.0) +; }');
  await page.locator('[data-action="compile"]').click();
  await expect(page.locator('.lab-status-error')).toBeVisible();
  await collect('a shader with a syntax error');
  // a link opened anew (a changed fragment alone does not load the page again)
  await page.goto('/#v1.eyJ2IjoxLCJzY2VuZSI6');
  await page.reload();
  await settle(page);
  await expect(page.locator('.message-error')).toContainText('was it cut off?');
  await collect('a link cut off');
  await page.goto('/#v1.AAAA%%%');
  await page.reload();
  await settle(page);
  await expect(page.locator('.message-error')).toContainText('base64url');
  await collect('a link with characters that are not base64url');

  // presenter mode, every screen
  await page.goto('/');
  await settle(page);
  await page.keyboard.press('p');
  for (let i = 0; i < 27; i++) {
    await settle(page);
    await collect(`presenter screen ${i + 1}`);
    await page.keyboard.press('PageDown');
  }
  await page.keyboard.press('q');
  await expect(page.locator('.qr-overlay')).toBeVisible();
  await collect('the QR code');

  const found: string[] = [];
  for (const [where, text] of texts) {
    for (const f of fragments) if (text.includes(f)) found.push(`${where}: "${f}"`);
  }
  expect([...new Set(found)]).toEqual([]);
});

test('the light names the app gives follow the language: the lights list and the table, a preset, the exercise scene, and back', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const names = async () => ({
    chips: await page.locator('#controls .light-chip').allTextContents(),
    rows: await page.locator('table.values tbody tr[data-light] th').allTextContents(),
  });
  expect((await names()).chips).toEqual(['1: Licht 1']);
  await page.locator('#lang-toggle').click();
  await settle(page);
  expect(await names()).toEqual({ chips: ['1: Light 1'], rows: ['1 Light 1'] });
  await page.locator('#preset').selectOption('shinyThree');
  await settle(page);
  expect((await names()).chips).toEqual(['1: Red', '2: Green', '3: Blue']);
  await page.locator('#preset').selectOption('fiveLights');
  await settle(page);
  expect((await names()).chips).toEqual([1, 2, 3, 4, 5].map((i) => `${i}: Light ${i}`));
  // the exercise's own scene, shown from its panel
  await page.locator('#exercise-panel').scrollIntoViewIfNeeded();
  await page.locator('#exercise-panel button[data-action="show"]').click();
  await settle(page);
  expect((await names()).chips).toEqual([1, 2, 3, 4, 5].map((i) => `${i}: Light ${i}`));
  await page.locator('#preset').selectOption('shinyThree');
  await settle(page);
  await page.locator('#lang-toggle').click();
  await settle(page);
  expect((await names()).chips).toEqual(['1: Rot', '2: Grün', '3: Blau']);
  // the preset menu still names the preset: light names are not part of what it compares
  await expect(page.locator('#preset')).toHaveValue('shinyThree');
});
