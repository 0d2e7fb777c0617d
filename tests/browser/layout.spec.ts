import { expect, test } from '@playwright/test';
import { choosePreset, panelsSettled, settle } from './helpers';

const sizes: Array<[string, number, number]> = [
  ['projector-1280x720', 1280, 720],
  ['projector-1920x1080', 1920, 1080],
  ['phone-390x844', 390, 844],
  ['tiny-320x480', 320, 480],
];

for (const [name, width, height] of sizes) {
  test(`layout at ${width}×${height}: panels do not overlap, nothing is cut off`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await page.goto('/');
    await settle(page);
    await choosePreset(page, 'shinyThree');
    // click a point on the teapot so the vectors are drawn
    const canvas = page.locator('.view3d-canvas');
    await canvas.scrollIntoViewIfNeeded();
    const b = (await canvas.boundingBox())!;
    await page.mouse.click(b.x + b.width * 0.42, b.y + b.height * 0.45);
    await settle(page);
    await page.evaluate(() => window.scrollTo(0, 0));
    await settle(page);
    const boxes = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('main > .panel, header.topbar')].map((el) => {
        const r = el.getBoundingClientRect();
        return { id: el.className, left: r.left, right: r.right, top: r.top + scrollY, bottom: r.bottom + scrollY };
      }),
    );
    // no two panels overlap
    for (let i = 0; i < boxes.length; i++) {
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i], c = boxes[j];
        const overlap = a.left < c.right - 1 && c.left < a.right - 1 && a.top < c.bottom - 1 && c.top < a.bottom - 1;
        expect(overlap, `${a.id} overlaps ${c.id}`).toBe(false);
      }
    }
    // every scene's name whole in the scene menu: the menu as wide as the browser makes one that holds its
    // longest name (a copy without a width limit), at least where the screen has room for that
    const menu = await page.evaluate(() => {
      const select = document.getElementById('preset') as HTMLSelectElement;
      const copy = select.cloneNode(true) as HTMLSelectElement;
      copy.style.maxWidth = 'none';
      copy.style.width = 'auto';
      copy.style.position = 'absolute';
      select.after(copy);
      const needed = copy.getBoundingClientRect().width;
      copy.remove();
      return { width: select.getBoundingClientRect().width, needed, names: [...select.options].map((o) => o.textContent) };
    });
    if (width >= 390) expect(menu.width, `the scene menu holds its longest name (${menu.names.join(', ')})`).toBeGreaterThanOrEqual(menu.needed - 0.5);
    // nothing wider than the window: no horizontal scrolling of the page, every panel inside
    const widths = await page.evaluate(() => ({ doc: document.documentElement.scrollWidth, win: innerWidth }));
    expect(widths.doc).toBeLessThanOrEqual(widths.win);
    for (const box of boxes) {
      expect(box.left).toBeGreaterThanOrEqual(0);
      expect(box.right).toBeLessThanOrEqual(width + 0.5);
    }
    // the 3D canvas follows its element, at the device pixel ratio (capped at 2)
    const canvasSize = await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('.view3d-canvas')!;
      return { w: c.width, cw: c.clientWidth, dpr: devicePixelRatio };
    });
    expect(canvasSize.w).toBe(Math.round(canvasSize.cw * Math.min(2, canvasSize.dpr)));
    // the 3D view's words stay inside what they name: the camera inset's caption inside its frame
    // (at 390 px it used to run out of it, cut to "Bild der Kame"), every label inside the view
    const overlay = await page.evaluate(() => {
      const svg = document.querySelector<SVGSVGElement>('.view3d-overlay')!;
      const box = (el: SVGGraphicsElement) => {
        const b = el.getBBox();
        return { left: b.x, top: b.y, right: b.x + b.width, bottom: b.y + b.height };
      };
      const frame = svg.querySelector<SVGRectElement>('.inset-frame');
      const caption = svg.querySelector<SVGTextElement>('.inset-label');
      return {
        view: { width: svg.viewBox.baseVal.width, height: svg.viewBox.baseVal.height },
        frame: frame && box(frame),
        caption: caption && { ...box(caption), text: caption.textContent },
        labels: [...svg.querySelectorAll<SVGTextElement>('text')].map((el) => ({ ...box(el), text: el.textContent })),
      };
    });
    expect(overlay.frame, 'the observer view shows the camera inset').not.toBeNull();
    const inside = (a: { left: number; top: number; right: number; bottom: number }, b: { left: number; top: number; right: number; bottom: number }) =>
      a.left >= b.left - 0.5 && a.top >= b.top - 0.5 && a.right <= b.right + 0.5 && a.bottom <= b.bottom + 0.5;
    if (overlay.caption) expect(inside(overlay.caption, overlay.frame!), `inset caption "${overlay.caption.text}" inside the inset ${JSON.stringify(overlay.frame)}: ${JSON.stringify(overlay.caption)}`).toBe(true);
    if (width >= 390) expect(overlay.caption?.text, 'a caption names the inset').toMatch(/Kamera/);
    if (width >= 1280) expect(overlay.caption?.text).toBe('Bild der Kamera');
    const viewBox = { left: 0, top: 0, right: overlay.view.width, bottom: overlay.view.height };
    for (const label of overlay.labels) expect(inside(label, viewBox), `3D label "${label.text}" inside the view`).toBe(true);
    // text stays readable: nothing smaller than 12 px in the panels
    const smallest = await page.evaluate(() => {
      let min = Infinity;
      for (const el of document.querySelectorAll<HTMLElement>('main p, main label, main td, main th, main li, main dd, main dt')) {
        if (el.offsetParent === null || !el.textContent?.trim()) continue;
        min = Math.min(min, parseFloat(getComputedStyle(el).fontSize));
      }
      return min;
    });
    expect(smallest).toBeGreaterThanOrEqual(12);
    // the first screen shows the view and the equation at projector sizes
    if (width >= 1280) {
      const eq = boxes.find((x) => x.id.includes('panel-equation'))!;
      const view = boxes.find((x) => x.id.includes('panel-view'))!;
      expect(eq.top).toBeLessThan(height);
      expect(view.bottom).toBeLessThanOrEqual(height + 1);
    }
    if (width > 320) await page.screenshot({ path: `docs/screenshots/${name}.png`, fullPage: false });
    if (width < 700 && width > 320) await page.screenshot({ path: `docs/screenshots/${name}-full.png`, fullPage: true });
    // each discussion question inside its box: a question on the box's border (a fieldset's legend as
    // browsers place it) cut the border in the middle of its text once it wrapped to two lines
    await page.locator('#quiz-panel').scrollIntoViewIfNeeded();
    await expect(page.locator('#quiz .quiz legend').first()).toBeVisible();
    const questions = await page.evaluate(() => [...document.querySelectorAll<HTMLFieldSetElement>('#quiz .quiz')].map((fs) => {
      const box = fs.getBoundingClientRect(), q = fs.querySelector('legend')!.getBoundingClientRect();
      const first = fs.querySelector('legend + *')!.getBoundingClientRect();
      return { text: fs.querySelector('legend')!.textContent, lines: Math.round(q.height / parseFloat(getComputedStyle(fs.querySelector('legend')!).lineHeight)), below: q.top - box.top - parseFloat(getComputedStyle(fs).borderTopWidth), left: q.left - box.left, right: box.right - q.right, gap: first.top - q.bottom };
    }));
    expect(questions.length).toBeGreaterThan(5);
    if (width <= 1280) expect(questions.some((q) => q.lines >= 2), 'some question wraps to two lines here').toBe(true);
    for (const q of questions) {
      expect(q.below, `question "${q.text}" below its box's top border`).toBeGreaterThanOrEqual(2);
      expect(Math.min(q.left, q.right), `question "${q.text}" inside its box's sides`).toBeGreaterThan(0);
      expect(q.gap, `question "${q.text}" above its first answer`).toBeGreaterThanOrEqual(0);
    }
  });
}

test('no formula sticks out of its panel: every preset at 1280×720, 1440×900, 1920×1080, 390×844 and in presenter mode, Phong and Blinn-Phong', async ({ page }) => {
  // 40 scenes at 4 sizes; the formulas only need the panels up to date, not the 3D view's frame
  test.setTimeout(150_000);
  const outside = () => page.evaluate(() => {
    const bad: string[] = [];
    for (const k of document.querySelectorAll<HTMLElement>('#equation .katex, #live-equation .katex')) {
      const panel = k.closest('.panel')!;
      const p = panel.getBoundingClientRect();
      const pad = parseFloat(getComputedStyle(panel).paddingRight);
      const r = k.getBoundingClientRect();
      if (r.width > 0 && r.right > p.right - pad + 1) bad.push(`${k.closest('[id]')?.id}: ${Math.round(r.right - p.right + pad)} px past: ${(k.textContent ?? '').slice(0, 40)}`);
    }
    return bad;
  });
  for (const [w, h] of [[1280, 720], [1440, 900], [1920, 1080], [390, 844]]) {
    await page.setViewportSize({ width: w, height: h });
    await page.goto('/');
    await settle(page);
    for (const preset of ['sphere', 'reflection', 'fiveLights', 'shinyThree', 'scaled']) {
      for (const model of ['phong', 'blinn']) {
        await page.locator('#preset').selectOption(preset);
        await page.locator('select[data-param="model"]').first().selectOption(model);
        await panelsSettled(page);
        expect(await outside(), `${w}×${h}, ${preset}, ${model}`).toEqual([]);
      }
    }
  }
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.keyboard.press('p');
  await settle(page);
  expect(await outside(), 'presenter mode').toEqual([]);
});
