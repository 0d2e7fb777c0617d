// @vitest-environment node
import { afterEach, describe, expect, it, vi } from 'vitest';
import { Interaction } from '../../../src/ui/interaction';
import { LazyPanels } from '../../../src/ui/lazy-panels';

const pointer = (type: string, pointerId = 1) => Object.assign(new Event(type), { pointerId });

describe('Interaction', () => {
  afterEach(() => vi.useRealTimers());

  it('is active while a pointer is held and for quietMs after the last input, then calls what waited once', () => {
    vi.useFakeTimers();
    const target = new EventTarget();
    const it = new Interaction(target, 150, () => Date.now());
    expect(it.active).toBe(false);
    const done = vi.fn();
    it.whenOver(done);
    expect(done).toHaveBeenCalledTimes(1); // nothing going on: at once

    expect(it.held).toBe(false);
    target.dispatchEvent(pointer('pointerdown'));
    const later = vi.fn();
    it.whenOver(later);
    vi.advanceTimersByTime(5000); // a held pointer: however long
    expect(it.active).toBe(true);
    expect(it.held).toBe(true);
    expect(it.remaining).toBe(Infinity);
    expect(later).not.toHaveBeenCalled();
    target.dispatchEvent(pointer('pointermove'));
    target.dispatchEvent(pointer('pointerup'));
    expect(it.held).toBe(false);
    vi.advanceTimersByTime(100);
    expect(later).not.toHaveBeenCalled();
    vi.advanceTimersByTime(60);
    expect(later).toHaveBeenCalledTimes(1);
    expect(it.active).toBe(false);
    expect(it.waiting).toBe(false);
  });

  it('keys held restart the quiet time; an element blur does not end a drag, the window blur does', () => {
    vi.useFakeTimers();
    const target = new EventTarget();
    const it = new Interaction(target, 150, () => Date.now());
    const fn = vi.fn();
    target.dispatchEvent(new Event('keydown'));
    it.whenOver(fn);
    for (let i = 0; i < 10; i++) {
      vi.advanceTimersByTime(100);
      target.dispatchEvent(new Event('keydown'));
    }
    expect(fn).not.toHaveBeenCalled();
    vi.advanceTimersByTime(200);
    expect(fn).toHaveBeenCalledTimes(1);

    target.dispatchEvent(pointer('pointerdown', 7));
    const child = new EventTarget();
    // an element's blur seen by a capturing listener has another target
    const blurOfChild = new Event('blur');
    Object.defineProperty(blurOfChild, 'target', { value: child });
    target.dispatchEvent(blurOfChild);
    vi.advanceTimersByTime(1000);
    expect(it.active).toBe(true);
    target.dispatchEvent(new Event('blur'));
    vi.advanceTimersByTime(200);
    expect(it.active).toBe(false);
  });

  it('says when the last held pointer is released: by pointerup, pointercancel or the window blur, once each', () => {
    const target = new EventTarget();
    const it = new Interaction(target, 150, () => Date.now());
    const released = vi.fn();
    it.onRelease(released);
    target.dispatchEvent(pointer('pointerup')); // nothing was held
    expect(released).not.toHaveBeenCalled();
    target.dispatchEvent(pointer('pointerdown', 1));
    target.dispatchEvent(pointer('pointerdown', 2));
    target.dispatchEvent(pointer('pointerup', 1)); // another pointer still held
    expect(released).not.toHaveBeenCalled();
    target.dispatchEvent(pointer('pointercancel', 2));
    expect(released).toHaveBeenCalledTimes(1);
    target.dispatchEvent(pointer('pointerdown', 3));
    target.dispatchEvent(new Event('blur'));
    expect(released).toHaveBeenCalledTimes(2);
    target.dispatchEvent(new Event('blur')); // nothing held any more
    expect(released).toHaveBeenCalledTimes(2);
  });

  it('holds back LazyPanels off screen until a drag ends', () => {
    vi.useFakeTimers();
    let callback: ((records: Array<{ target: object; isIntersecting: boolean }>) => void) | null = null;
    (globalThis as { IntersectionObserver?: unknown }).IntersectionObserver = class {
      constructor(cb: typeof callback) { callback = cb; }
      observe() {}
      disconnect() {}
    };
    const target = new EventTarget();
    const it = new Interaction(target, 150, () => Date.now());
    const panels = new LazyPanels(150, (fn) => it.whenOver(fn));
    const hidden = { element: {} as Element, render: vi.fn() };
    panels.add(hidden);
    callback!([{ target: hidden.element, isIntersecting: false }]);
    target.dispatchEvent(pointer('pointerdown'));
    panels.refresh();
    vi.advanceTimersByTime(2000);
    expect(hidden.render).not.toHaveBeenCalled();
    expect(panels.pending).toBe(true);
    target.dispatchEvent(pointer('pointerup'));
    vi.advanceTimersByTime(400);
    expect(hidden.render).toHaveBeenCalledTimes(1);
    expect(panels.pending).toBe(false);
    delete (globalThis as { IntersectionObserver?: unknown }).IntersectionObserver;
  });
});
