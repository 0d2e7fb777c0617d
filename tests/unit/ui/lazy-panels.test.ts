// @vitest-environment node
import { describe, expect, it, vi } from 'vitest';
import { LazyPanels } from '../../../src/ui/lazy-panels';

/** An IntersectionObserver stand-in the test drives: report(el, visible). */
function fakeObserver() {
  let callback: ((records: Array<{ target: object; isIntersecting: boolean }>) => void) | null = null;
  (globalThis as { IntersectionObserver?: unknown }).IntersectionObserver = class {
    constructor(cb: typeof callback) { callback = cb; }
    observe() {}
    disconnect() {}
  };
  return { report: (target: object, isIntersecting: boolean) => callback!([{ target, isIntersecting }]) };
}

describe('LazyPanels', () => {
  it('draws a visible panel on refresh, defers a hidden one until it is seen or the changes pause', () => {
    vi.useFakeTimers();
    const io = fakeObserver();
    const panels = new LazyPanels(150);
    const shown = { element: {} as Element, render: vi.fn() };
    const hidden = { element: {} as Element, render: vi.fn() };
    panels.add(shown);
    panels.add(hidden);
    io.report(hidden.element, false);
    panels.refresh();
    panels.refresh();
    expect(shown.render).toHaveBeenCalledTimes(2);
    expect(hidden.render).toHaveBeenCalledTimes(0);
    expect(panels.pending).toBe(true);
    vi.advanceTimersByTime(100);
    panels.refresh(); // a change within the pause restarts it
    vi.advanceTimersByTime(100);
    expect(hidden.render).toHaveBeenCalledTimes(0);
    vi.advanceTimersByTime(60);
    expect(hidden.render).toHaveBeenCalledTimes(1);
    expect(panels.pending).toBe(false);
    // scrolled into view while stale: drawn at once
    panels.refresh();
    io.report(hidden.element, true);
    expect(hidden.render).toHaveBeenCalledTimes(2);
    expect(panels.pending).toBe(false);
    panels.dispose();
    vi.useRealTimers();
  });

  it('counts every panel as pending from a change until the refresh that draws it (invalidate draws nothing)', () => {
    delete (globalThis as { IntersectionObserver?: unknown }).IntersectionObserver;
    const panels = new LazyPanels();
    const p = { element: {} as Element, render: vi.fn() };
    panels.add(p);
    panels.refresh();
    expect(panels.pending).toBe(false);
    panels.invalidate();
    expect(panels.pending).toBe(true);
    expect(p.render).toHaveBeenCalledTimes(1);
    panels.refresh();
    expect(panels.pending).toBe(false);
    expect(p.render).toHaveBeenCalledTimes(2);
  });

  it('skips a redraw whose inputs (key) did not change', () => {
    delete (globalThis as { IntersectionObserver?: unknown }).IntersectionObserver;
    const panels = new LazyPanels();
    let key = 'a';
    const p = { element: {} as Element, render: vi.fn(), key: () => key };
    panels.add(p);
    panels.refresh();
    panels.refresh();
    expect(p.render).toHaveBeenCalledTimes(1);
    key = 'b';
    panels.refresh();
    expect(p.render).toHaveBeenCalledTimes(2);
    expect(panels.stats.drawn).toBe(2);
  });

  it('draws a panel of numbers at most every interactionMs while the student interacts, the last change after it, and at once otherwise', () => {
    vi.useFakeTimers();
    delete (globalThis as { IntersectionObserver?: unknown }).IntersectionObserver;
    const t0 = performance.now();
    let interacting = false;
    const panels = new LazyPanels(150, null, () => interacting);
    let state = 0;
    const seen: number[] = [];
    const numbers = { element: {} as Element, interactionMs: 100, render: () => seen.push(state) };
    const drawing = { element: {} as Element, render: vi.fn() };
    panels.add(numbers);
    panels.add(drawing);
    // no interaction: every change is drawn at once
    for (let i = 0; i < 3; i++) {
      state++;
      panels.refresh();
    }
    expect(seen).toEqual([1, 2, 3]);
    // a drag, a while later: a change every 16 ms for 250 ms
    vi.advanceTimersByTime(500);
    expect(performance.now() - t0, 'the clock the panels read is the fake one').toBe(500);
    interacting = true;
    for (let t = 0; t < 250; t += 16) {
      state++;
      panels.refresh();
      vi.advanceTimersByTime(16);
    }
    // the first change at once, then one draw per 100 ms, each of the state then
    expect(seen.length - 3).toBe(3);
    expect(seen[3]).toBe(4);
    expect(drawing.render).toHaveBeenCalledTimes(3 + 16);
    // the last change is drawn within 100 ms, not left stale
    const last = state;
    vi.advanceTimersByTime(100);
    expect(seen[seen.length - 1]).toBe(last);
    expect(panels.pending).toBe(false);
    // flush draws it at once
    state++;
    panels.refresh();
    expect(panels.pending).toBe(true);
    panels.flush();
    expect(seen[seen.length - 1]).toBe(state);
    expect(panels.pending).toBe(false);
    panels.dispose();
    vi.useRealTimers();
  });
});
