import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { DrawSchedule, QuietWait, Refinement } from '../../../src/gl/schedule';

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
  it('reduces only during an interaction whose full frames are over the budget, from its second frame on', () => {
    const r = new Refinement(() => {});
    let interacting = false;
    r.interacting = () => interacting;
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(false);
    interacting = true;
    // the first frame of an interaction: a single change gets one full frame, not a reduced and a full one
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(false);
    expect(r.shouldReduce(800, 600, 'm', 20)).toBe(false);
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(true);
    // a canvas too small to be halved
    expect(r.shouldReduce(3, 3, 'm', 100)).toBe(false);
    // a pause starts a new interaction
    interacting = false;
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(false);
    interacting = true;
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(false);
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(true);
  });

  it('stops reducing where three reduced frames were not clearly cheaper than a full one, measured apart per size, mesh and inset', () => {
    const r = new Refinement(() => {});
    r.interacting = () => true;
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(false);
    for (let i = 0; i < 3; i++) {
      expect(r.shouldReduce(800, 600, 'm', 100, true)).toBe(true);
      r.measured(95);
    }
    expect(r.shouldReduce(800, 600, 'm', 100, true)).toBe(false);
    // another size, another mesh, or frames that copy the kept inset are measured on their own
    expect(r.shouldReduce(1024, 600, 'm', 100, true)).toBe(true);
    expect(r.shouldReduce(800, 600, 'other mesh', 100, true)).toBe(true);
    const kept = r.shouldReduce(800, 600, 'm', 100, false);
    expect(kept).toBe(true);
    const kind = r.measuredKind;
    // a cost told a frame late goes to the frame it belongs to
    expect(r.shouldReduce(800, 600, 'other mesh', 100, true)).toBe(true);
    for (let i = 0; i < 3; i++) r.measured(40, kind);
    expect(r.shouldReduce(800, 600, 'm', 100, false)).toBe(true);
    // and the frames that draw the inset anew are still not reduced
    expect(r.shouldReduce(800, 600, 'm', 100, true)).toBe(false);
    r.adaptiveReduction = false;
    expect(r.shouldReduce(800, 600, 'm', 100, true)).toBe(true);
  });

  it('where the costs are GPU times, they are held against the GPU budget (one refresh), not the frame budget', () => {
    const r = new Refinement(() => {});
    r.interacting = () => true;
    r.timedOnGpu = true;
    expect(r.shouldReduce(800, 600, 'm', 20)).toBe(false);
    // 20 ms of GPU a frame is over one refresh though under the 34 ms a frame may take from draw to draw
    expect(r.shouldReduce(800, 600, 'm', 20)).toBe(true);
    expect(r.shouldReduce(800, 600, 'm', r.gpuBudgetMs)).toBe(false);
    r.timedOnGpu = false;
    expect(r.shouldReduce(800, 600, 'm', 20)).toBe(false);
    expect(r.shouldReduce(800, 600, 'm', 40)).toBe(true);
  });

  it('a full frame costs the median of the last five: one slow first frame of a drag does not count for all', () => {
    const r = new Refinement(() => {});
    expect(r.fullFrame(10)).toBe(10);
    expect(r.fullFrame(170)).toBe(170);
    expect(r.fullFrame(12)).toBe(12);
    for (const ms of [11, 13]) r.fullFrame(ms);
    expect(r.fullFrame(14)).toBe(13);
    // only the last five count: slow frames from now on are the cost after three of them
    r.fullFrame(40);
    expect(r.fullFrame(40)).toBe(14);
    expect(r.fullFrame(40)).toBe(40);
    r.forgetCosts();
    expect(r.fullFrame(5)).toBe(5);
  });

  it('holds reduced frames against the full frames of their own kind, where there are some', () => {
    const r = new Refinement(() => {});
    r.interacting = () => true;
    const kept = Refinement.kindOf(800, 600, 'm', false), drawn = Refinement.kindOf(800, 600, 'm', true);
    // the preset's frames drew the inset (slow), the orbit's first frame copied it (fast)
    for (let i = 0; i < 3; i++) r.fullFrame(40, drawn);
    const overall = r.fullFrame(10, kept);
    expect(overall).toBe(40);
    r.shouldReduce(800, 600, 'm', overall, false);
    // an orbit frame: full ones of its kind take 10 ms, under the budget, so none is reduced
    expect(r.shouldReduce(800, 600, 'm', overall, false)).toBe(false);
    // a light drag's frames draw the inset: their full ones are over it
    expect(r.shouldReduce(800, 600, 'm', overall, true)).toBe(true);
    for (let i = 0; i < 3; i++) r.measured(35, drawn);
    // 35 against 40 is not clearly cheaper
    expect(r.shouldReduce(800, 600, 'm', overall, true)).toBe(false);
  });

  it('holds them against the quickest of the last five full frames of the kind: a slow one among them (a pipeline built) does not make reducing pay', () => {
    const r = new Refinement(() => {});
    r.interacting = () => true;
    const drawn = Refinement.kindOf(800, 600, 'm', true);
    for (const ms of [180, 70, 50]) r.fullFrame(ms, drawn);
    r.shouldReduce(800, 600, 'm', 70, true);
    for (let i = 0; i < 3; i++) {
      expect(r.shouldReduce(800, 600, 'm', 70, true)).toBe(true);
      r.measured(45, drawn);
    }
    // 45 is clearly less than the median (70) but not than the quickest (50)
    expect(r.shouldReduce(800, 600, 'm', 70, true)).toBe(false);
    // where the last five full frames are all slower, it pays
    for (let i = 0; i < 5; i++) r.fullFrame(60, drawn);
    expect(r.shouldReduce(800, 600, 'm', 60, true)).toBe(true);
  });

  it('stops reducing a kind whose costs do not come in (a GPU that never answers its timer)', () => {
    const r = new Refinement(() => {});
    r.interacting = () => true;
    r.shouldReduce(800, 600, 'm', 100);
    let reduced = 0;
    for (let i = 0; i < 30; i++) if (r.shouldReduce(800, 600, 'm', 100)) reduced++;
    expect(reduced).toBe(3 + r.unmeasuredLimit);
    // where they do come in, the three measured decide as before
    const kind = r.measuredKind;
    for (let i = 0; i < 3; i++) r.measured(20, kind);
    expect(r.shouldReduce(800, 600, 'm', 100)).toBe(true);
  });

  it('asks whether the inset is drawn anew only when the answer decides something', () => {
    const r = new Refinement(() => {});
    let interacting = false;
    r.interacting = () => interacting;
    let asked = 0;
    const anew = () => { asked++; return false; };
    // idle, fast full frames, the first frame of an interaction: the (costly) question is not asked
    expect(r.shouldReduce(800, 600, 'm', 100, anew)).toBe(false);
    interacting = true;
    expect(r.shouldReduce(800, 600, 'm', 10, anew)).toBe(false);
    expect(asked).toBe(0);
    // from the second slow frame of an interaction on it is asked, and its answer picks the measured kind
    expect(r.shouldReduce(800, 600, 'm', 100, anew)).toBe(true);
    expect(asked).toBe(1);
    expect(r.measuredKind).toContain('inset kept');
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

describe('DrawSchedule', () => {
  it('draws one frame per burst of requests, and nothing for a request after dispose (a late callback)', () => {
    const frames: Array<() => void> = [];
    vi.stubGlobal('requestAnimationFrame', (f: () => void) => frames.push(f));
    vi.stubGlobal('cancelAnimationFrame', () => {});
    try {
      let drawn = 0;
      const schedule = new DrawSchedule(() => drawn++, () => false);
      schedule.request();
      schedule.request();
      expect(frames.length).toBe(1);
      frames.shift()!();
      expect(drawn).toBe(1);
      schedule.dispose();
      schedule.request();
      expect(frames.length).toBe(0);
      expect(schedule.pending).toBe(false);
    } finally {
      vi.unstubAllGlobals();
    }
  });
});
