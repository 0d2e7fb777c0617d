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
});
