/**
 * Accessibility audited by axe-core (the standard engine), not only by hand:
 * no violation of the WCAG 2.x A/AA rules at projector and phone sizes, in
 * presenter mode, in English, and with the optional parts open.
 */
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import { settle } from './helpers';

async function audit(page: Page, where: string): Promise<void> {
  const result = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']).analyze();
  const found = result.violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
  expect(found, where).toEqual([]);
}

for (const [width, height] of [[1280, 720], [1920, 1080], [390, 844]] as const) {
  test(`no WCAG A/AA violation at ${width}×${height}`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await page.goto('/');
    await settle(page);
    await page.locator('.lab-editor .cm-editor').waitFor();
    await audit(page, `${width}×${height}`);
  });
}

test('no WCAG A/AA violation in English, with the construction, every stepper step and presenter mode', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await page.locator('.lab-editor .cm-editor').waitFor();
  await page.locator('#lang-toggle').click();
  await settle(page);
  await page.locator('#lab-construction').check();
  for (let i = 0; i < 10; i++) {
    const next = page.locator('#stepper button[data-action="next"]');
    if (!(await next.count()) || !(await next.isEnabled())) break;
    await next.click();
  }
  await settle(page);
  await audit(page, 'English, everything open');
  await page.keyboard.press('p');
  await settle(page);
  await audit(page, 'presenter mode');
});
