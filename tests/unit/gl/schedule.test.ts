import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { QuietWait, Refinement } from '../../../src/gl/schedule';

describe('QuietWait: what is off screen waits for a pause and the end of the interaction', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('runs once, the delay after the last arm', () => {
    const run = vi.fn();
    const w = new QuietWait(() => 150, () => null);
    w.arm(run);
    vi.advanceTimersByTime(100);
    w.arm(run);
    vi.advanceTimersByTime(100);
    expect(run).not.toHaveBeenCalled();
    expect(w.waiting).toBe(true);
    vi.advanceTimersByTime(60);
    expect(run).toHaveBeenCalledTimes(1);
    expect(w.waiting).toBe(false);
  });

  it('waits for the interaction to be over, and a cancel in between drops the run', () => {
    const run = vi.fn();
    let over: (() => void) | null = null;
    const w = new QuietWait(() => 10, () => (fn) => { over = fn; });
    w.arm(run);
    vi.advanceTimersByTime(20);
    expect(run).not.toHaveBeenCalled();
    over!();
    expect(run).toHaveBeenCalledTimes(1);
    w.arm(run);
    vi.advanceTimersByTime(20);
    w.cancel();
    over!();
    expect(run).toHaveBeenCalledTimes(1);
  });
});

describe('Refinement: reduced frames only while interacting, over budget, and where they pay', () => {
  it('reduces only during an interaction whose full frames are over the budget', () => {
    const r = new Refinement(() => {});
    let interacting = false;
    r.interacting = () => interacting;
    expect(r.shouldReduce(800, 600, 1, 100)).toBe(false);
    interacting = true;
    expect(r.shouldReduce(800, 600, 1, 20)).toBe(false);
    expect(r.shouldReduce(800, 600, 1, 100)).toBe(true);
    // a canvas too small to be halved
    expect(r.shouldReduce(3, 3, 1, 100)).toBe(false);
  });

  it('stops reducing where three reduced frames were not clearly cheaper than a full one, and measures anew for a new size', () => {
    const r = new Refinement(() => {});
    r.interacting = () => true;
    for (let i = 0; i < 3; i++) {
      expect(r.shouldReduce(800, 600, 1, 100)).toBe(true);
      r.measured(95);
    }
    expect(r.shouldReduce(800, 600, 1, 100)).toBe(false);
    expect(r.shouldReduce(1024, 600, 1, 100)).toBe(true);
    r.adaptiveReduction = false;
    expect(r.shouldReduce(800, 600, 1, 100)).toBe(true);
  });

  it('draws the full frame once the input pauses, as if nobody interacted', () => {
    vi.useFakeTimers();
    let seen: boolean | null = null;
    let interacting = true;
    const r = new Refinement(() => { seen = r.interacting?.() ?? false; });
    r.interacting = () => interacting;
    r.scheduleFull();
    vi.advanceTimersByTime(r.refineDelayMs + 1);
    // still interacting: it waits another delay
    expect(seen).toBeNull();
    interacting = false;
    vi.advanceTimersByTime(r.refineDelayMs + 1);
    expect(seen).toBe(false);
    expect(r.interacting).not.toBeNull();
    expect(r.pending).toBe(false);
    vi.useRealTimers();
  });
});
