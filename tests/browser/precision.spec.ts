/**
 * The numerics lesson (#17, item 7): opened by keyboard, it measures pow(R·V, n)
 * and the stable form on this GPU at n = 10⁴ with the highlight filling the
 * image, and shows error images and figures that are the measurement: the
 * naive form about one 8-bit step off at the peak, the stable one within the
 * renderer's bound; the images bright where the error is large.
 */
import { expect, test, type Page } from '@playwright/test';
import { settle, shown } from './helpers';

/** Share of the error image's pixels brighter than `luma` (0–255), top row first as shown. */
async function brightShare(page: Page, form: 'naive' | 'stable', luma: number): Promise<number> {
  return page.evaluate(([f, l]) => {
    const c = document.querySelector<HTMLCanvasElement>(`.precision figure[data-form="${f}"] canvas`)!;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let bright = 0;
    for (let i = 0; i < d.length; i += 4) if (0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2] > (l as number)) bright++;
    return bright / (d.length / 4);
  }, [form, luma] as const);
}

/** A figure as the page shows it: "0,86" or "1,7·10⁻³" (German or English). */
function parseShown(text: string): number {
  const m = /^([\d.,]+)(?:·10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+))?$/.exec(text.trim());
  if (!m) return NaN;
  const digits: Record<string, string> = { '⁻': '-', '⁰': '0', '¹': '1', '²': '2', '³': '3', '⁴': '4', '⁵': '5', '⁶': '6', '⁷': '7', '⁸': '8', '⁹': '9' };
  const exp = m[2] ? Number(m[2].split('').map((c) => digits[c]).join('')) : 0;
  return shown(m[1]) * 10 ** exp;
}

test('the numerics lesson measures naive pow against the stable form on this GPU', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const summary = page.locator('#precision-details > summary');
  await summary.focus();
  await page.keyboard.press('Enter');
  const lesson = page.locator('#precision');
  await expect(lesson).toHaveAttribute('data-precision', 'done', { timeout: 30_000 });

  const max = async (form: 'naive' | 'stable') => Number(await page.locator(`.precision figure[data-form="${form}"] canvas`).getAttribute('data-max'));
  const naive = await max('naive'), stable = await max('stable');
  console.log(`lesson at n = 10⁴: naive ${naive.toExponential(2)}/255, stable ${stable.toExponential(2)}/255`);
  // pow(R·V, n) multiplies R·V's rounding by n near the peak: several tenths of an 8-bit step and more
  expect(naive).toBeGreaterThan(0.3);
  expect(stable).toBeLessThanOrEqual(0.01);
  expect(stable * 50).toBeLessThan(naive);

  // the captions and the sentence show these figures, in German
  const naiveCaption = await page.locator('.precision figure[data-form="naive"] figcaption').textContent();
  const value = /Fehler ([^/]+)\/255/.exec(naiveCaption ?? '')?.[1] ?? '';
  expect(Math.abs(parseShown(value) - naive)).toBeLessThanOrEqual(0.005 + naive * 0.01);
  const figures = (await page.locator('.precision-figures').textContent()) ?? '';
  const samples = Number(/liegen ([\d.]+) Pixel/.exec(figures)?.[1].replace(/\./g, '') ?? NaN);
  expect(samples).toBeGreaterThan(10_000);
  const stableShown = /stabil ([^/]+)\/255/.exec(figures)?.[1] ?? '';
  expect(Math.abs(parseShown(stableShown) - stable)).toBeLessThanOrEqual(stable * 0.06);

  // the images carry the values in brightness: the naive one is bright at the highlight (≥ 0.1/255), the stable one nowhere
  expect(await brightShare(page, 'naive', 150)).toBeGreaterThan(0.03);
  expect(await brightShare(page, 'stable', 150)).toBe(0);
  await expect(page.locator('.precision figure[data-form="naive"] canvas')).toHaveAttribute('aria-label', /Fehlerbild/);

  // in English the same measurement, in English words, without measuring again
  await page.locator('#lang-toggle').click();
  await expect(page.locator('.precision-figures')).toContainText('The highlight (factor ≥ 0.01) covers');
  await expect(page.locator('.precision-measure')).toHaveText('Measure again');
  expect(await max('naive')).toBe(naive);
  const caption = (await page.locator('.precision figure[data-form="stable"] figcaption').textContent()) ?? '';
  expect(Math.abs(parseShown(/error ([^/]+)\/255/.exec(caption)?.[1] ?? '') - stable)).toBeLessThanOrEqual(stable * 0.06);

  // measuring again by the button gives the same figures (the GPU is deterministic)
  await page.locator('.precision-measure').click();
  await expect(lesson).toHaveAttribute('data-precision', 'done', { timeout: 30_000 });
  expect(await max('naive')).toBe(naive);
  expect(await max('stable')).toBe(stable);
});
