import { expect, type Page } from '@playwright/test';
import type { AppState } from '../../src/ui/state';
import { encodeState } from '../../src/ui/permalink';

/**
 * Waits until the page's link holds its current state: the URL follows the
 * state 300 ms after the last change (debounced), later on a loaded machine,
 * so a fixed wait can read a link one change behind.
 */
export async function linkFollows(page: Page): Promise<void> {
  await expect.poll(async () => new URL(page.url()).hash === encodeState(await appState(page)), { timeout: 10_000 }).toBe(true);
}

/** The app's state, read from the page. */
export async function appState(page: Page): Promise<AppState> {
  return page.evaluate(() => structuredClone((window as unknown as { phongLab: { store: { state: AppState } } }).phongLab.store.state));
}

/** Waits for two animation frames: whatever the last change scheduled has been drawn and composited. */
export async function nextFrames(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Waits until the app has drawn and is idle (no frame scheduled). */
export async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => {
    const app = (window as unknown as { phongLab?: { store: { pending: boolean }; panels: { pending: boolean }; exercise: unknown; view: { renderer: { pending: boolean; stats: { frames: number } } | null } } }).phongLab;
    const r = app?.view.renderer;
    // the exercise panel is a chunk that loads right after the first screen
    return !!app && !app.store.pending && !app.panels.pending && app.exercise !== null && (!r || (!r.pending && r.stats.frames > 0));
  }, null, { timeout: 30_000 });
  await nextFrames(page);
}

/**
 * Waits until the page's text and panels are up to date (no state update or panel render pending),
 * without waiting for the 3D view: for checks of the page's text and layout, which need no finished
 * frame and no warmed shader variant (each preset's variants take SwiftShader seconds to compile).
 */
export async function panelsSettled(page: Page): Promise<void> {
  await page.waitForFunction(() => {
    const app = (window as unknown as { phongLab?: { store: { pending: boolean }; panels: { pending: boolean } } }).phongLab;
    return !!app && !app.store.pending && !app.panels.pending;
  }, null, { timeout: 30_000 });
  await nextFrames(page);
}

export async function choosePreset(page: Page, name: string): Promise<void> {
  await page.locator('#preset').selectOption(name);
  await settle(page);
}

/** Parses a number as the page shows it (German decimal comma, or English point). */
export function shown(text: string | null): number {
  return Number((text ?? '').trim().replace('−', '-').replace(',', '.').replace('°', ''));
}

/** A digest of the 3D view's pixels as drawn (FNV-1a over RGBA, with the size), to compare frames without moving them over the protocol. */
export async function canvasDigest(page: Page): Promise<string> {
  return page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { canvas: HTMLCanvasElement; readCanvas(): Uint8Array } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    let h = 0x811c9dc5;
    for (let i = 0; i < px.length; i++) h = Math.imul(h ^ px[i], 0x01000193) >>> 0;
    return `${r.canvas.width}x${r.canvas.height}:${h.toString(16)}`;
  });
}

/**
 * Console messages that mean a number went wrong on its way to the page: an SVG attribute given NaN
 * (`<line> attribute x2: Expected length, "NaN"`), and KaTeX's warnings about its input (an unknown
 * character, strict mode). Collected from now on; a test asserts the list stays empty.
 */
export function watchConsole(page: Page): string[] {
  const problems: string[] = [];
  page.on('console', (m) => {
    const text = m.text();
    if (/attribute/.test(text) && /NaN/.test(text)) problems.push(text);
    else if (/LaTeX-incompatible|No character metrics|KaTeX/i.test(text) && m.type() !== 'log') problems.push(text);
  });
  return problems;
}

/**
 * The 3D view's pixels as drawn (RGBA rows, bottom row first, as readPixels gives them). They cross the
 * protocol as one base64 string: as an array of numbers, a 560×440 image took seconds to serialise.
 */
export async function canvasPixels(page: Page): Promise<Uint8Array> {
  const base64 = await page.evaluate(() => {
    const px = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer.readCanvas();
    let binary = '';
    for (let i = 0; i < px.length; i += 0x8000) binary += String.fromCharCode(...px.subarray(i, i + 0x8000));
    return btoa(binary);
  });
  return new Uint8Array(Buffer.from(base64, 'base64'));
}
