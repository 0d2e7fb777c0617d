/**
 * When the 3D view draws. Nothing is drawn unless something changed: a
 * change requests a frame, and requests before the next animation frame
 * collapse into one. Off screen, a change is drawn once the changes pause,
 * not in every frame of a drag elsewhere on the page.
 *
 * Progressive refinement: while the student drags or types and the last
 * full-quality frame took longer than the budget, frames are drawn at a
 * reduced resolution and scaled up; a pause in the input brings one
 * full-quality frame, the same pixels as a frame drawn without interaction.
 */
import { createTarget, deleteTarget, type Target } from './target';

export interface RenderStats {
  /** time from the last draw() to the next animation frame, ms (how long a frame really took) */
  lastFrameMs: number;
  /** frames drawn to the canvas */
  frames: number;
  /** frames drawn with the generic program */
  genericFrames: number;
  /** draws of the mesh by the deferred lighting pass (a frame with an inset or halves has several) */
  deferredDraws: number;
  /**
   * what the last deferred lighting pass drew over: the mesh's clusters' screen tiles (cut to the outline of its
   * bounding box or of the polyhedron around its sphere), one of those two alone, or the whole viewport
   */
  lightingOutline?: 'tiles' | 'tiles∩box' | 'tiles∩hull' | 'box' | 'hull' | 'viewport';
  /** off-screen warm-up draws of upcoming variants */
  warmups: number;
  /** frames drawn at reduced resolution during an interaction (progressive refinement) */
  reducedFrames: number;
  /**
   * What a full-quality frame costs: the median of the last five, each its GPU time where the context
   * times frames on the GPU (the timer's result comes a frame or more later), else its lastFrameMs.
   * What decides whether the next interaction frame is reduced.
   */
  fullFrameMs: number;
  /** whether fullFrameMs and the reduced frames' costs are GPU times (EXT_disjoint_timer_query_webgl2) */
  timedOnGpu: boolean;
}

/**
 * Runs a function once changes have paused for a delay and the student's
 * interaction is over (`whenQuiet`, where there is one); arming it again
 * before then starts the wait anew. What is off screen waits like this.
 */
export class QuietWait {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private armed = false;

  constructor(private readonly delayMs: () => number, private readonly whenQuiet: () => ((fn: () => void) => void) | null) {}

  arm(run: () => void): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.armed = true;
    this.timer = setTimeout(() => {
      this.timer = null;
      const go = () => {
        if (!this.armed) return;
        this.armed = false;
        run();
      };
      const quiet = this.whenQuiet();
      if (quiet) quiet(go);
      else go();
    }, this.delayMs());
  }

  /** Whether a run is waiting. */
  get waiting(): boolean {
    return this.armed;
  }

  cancel(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    this.armed = false;
  }
}

export class DrawSchedule {
  /** Whether the canvas is on screen (the view sets it through setVisible). */
  visible = true;
  /** off screen, a change is drawn this long after the last one */
  hiddenDelayMs = 150;
  /**
   * Set by the app: calls its argument once the student's interaction is
   * over (a pointer still held counts as going on). Off screen, a frame waits
   * for it, so a drag elsewhere on the page draws nothing here until it ends.
   */
  whenQuiet: ((fn: () => void) => void) | null = null;
  private frameRequest = 0;
  private disposed = false;
  private readonly hidden = new QuietWait(() => this.hiddenDelayMs, () => this.whenQuiet);

  /** `draw` draws one frame; nothing is scheduled while `blocked` (a lost context), nor once disposed. */
  constructor(private readonly draw: () => void, private readonly blocked: () => boolean) {}

  /** Schedules one frame; several requests before it collapse into one. A request after dispose() (a late callback) is dropped. */
  request(): void {
    if (this.disposed || this.blocked()) return;
    if (this.visible) {
      this.now();
      return;
    }
    this.hidden.arm(() => this.now());
  }

  private now(): void {
    if (this.frameRequest || this.disposed || this.blocked()) return;
    this.frameRequest = requestAnimationFrame(() => {
      this.frameRequest = 0;
      this.draw();
    });
  }

  /** The canvas came on screen or left it: a change that waited is drawn now. */
  setVisible(visible: boolean): void {
    this.visible = visible;
    if (visible && this.hidden.waiting) {
      this.hidden.cancel();
      this.now();
    }
  }

  /** Whether a frame is scheduled or waiting. */
  get pending(): boolean {
    return this.frameRequest !== 0 || this.hidden.waiting;
  }

  /** Drops the scheduled frame (the context is lost; the restore requests a new one). */
  cancel(): void {
    cancelAnimationFrame(this.frameRequest);
    this.frameRequest = 0;
  }

  dispose(): void {
    this.disposed = true;
    this.cancel();
    this.hidden.cancel();
  }
}

export class Refinement {
  /** Set by the app: whether the student is dragging or typing right now. */
  interacting: (() => boolean) | null = null;
  /** a full frame over this (from its draw to the next animation frame) is too slow, where frames are timed so */
  frameBudgetMs = 34;
  /** a full frame whose GPU time is over this is too slow, where the GPU times frames: it cannot come every refresh */
  gpuBudgetMs = 16;
  /** Set by the renderer: whether the costs it reports are GPU times. */
  timedOnGpu = false;
  /** a reduced frame has 1/reduction of the width and of the height */
  reduction = 2;
  /** the full-quality frame comes this long after the last reduced one, once the input pauses */
  refineDelayMs = 120;
  /**
   * Whether reduced frames are worth it here, measured: where a frame's cost
   * is not in its pixels (SwiftShader: per draw and per vertex), a reduced
   * frame plus its upscale costs as much as a full one, and reducing stops.
   * Where the GPU times frames, the costs compared are GPU times (on
   * SwiftShader's GPU path a reduced frame took more of the GPU than a full
   * one, which the time to the next animation frame does not show).
   * Measured apart for each canvas size and mesh, and for the frames that copy
   * the camera's kept inset (an orbit: one mesh draw instead of two) and those
   * that draw it anew (a light, the camera or the material moved: as many mesh
   * draws as a full frame). Tests switch the measuring off to force reduced frames.
   */
  adaptiveReduction = true;
  /** per kind of frame (`kindOf`): the costs of its last five full frames, and what its reduced frames cost */
  private readonly costs = new Map<string, { full: number[]; sum: number; count: number; drawn: number }>();
  /** the costs of the last five full frames of any kind */
  private readonly fullCosts: number[] = [];
  /** the kind of the last reduced frame, which `measured` is told the cost of */
  private measuring = '';
  /** interaction frames in a row, each within `streakGapMs` of the one before: the first of them is drawn at full quality */
  private streak = 0;
  private lastInteractionFrame = -Infinity;
  streakGapMs = 250;
  /** reduced frames of a kind drawn beyond the three measured ones while no cost comes in, before reducing stops */
  unmeasuredLimit = 8;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private lowRes: Target | null = null;

  /** `drawFull` draws one frame as if nobody interacted. */
  constructor(private readonly drawFull: () => void) {}

  /** The kind of a frame, which its costs are kept for: the canvas' size, the mesh's, and whether the camera's inset is drawn anew. */
  static kindOf(width: number, height: number, mesh: string, insetAnew: boolean): string {
    return `${width}x${height}|${mesh}|${insetAnew ? 'inset drawn' : 'inset kept'}`;
  }

  private costsOf(kind: string) {
    if (!this.costs.has(kind) && this.costs.size >= 32) this.costs.clear();
    let c = this.costs.get(kind);
    if (!c) this.costs.set(kind, (c = { full: [], sum: 0, count: 0, drawn: 0 }));
    return c;
  }

  /**
   * Whether the next frame of a canvas this size, for this mesh, is drawn reduced. Called once per
   * frame. `mesh` names the mesh's size (a preset chosen again gives the same mesh: what was measured
   * for it holds); `fullFrameMs` is what a full frame of any kind costs (`fullFrame`); `insetAnew` says
   * whether the frame has to draw the camera's inset anew (a function is asked only when the answer
   * matters: not while idle, nor when the full frames are fast enough).
   */
  shouldReduce(width: number, height: number, mesh: string, fullFrameMs: number, insetAnew: boolean | (() => boolean) = true): boolean {
    const interacting = !!this.interacting?.();
    const now = performance.now();
    this.streak = !interacting ? 0 : now - this.lastInteractionFrame < this.streakGapMs ? this.streak + 1 : 1;
    if (interacting) this.lastInteractionFrame = now;
    const budget = this.timedOnGpu ? this.gpuBudgetMs : this.frameBudgetMs;
    if (!(this.reduction > 1 && interacting && fullFrameMs > budget && width >= 2 * this.reduction)) return false;
    if (!this.adaptiveReduction) return true;
    // a single change (a preset chosen, a key pressed once) would get a reduced frame and then a full
    // one, two frames for one: the first frame of an interaction is a full one, the reduced start with the second
    if (this.streak < 2) return false;
    const anew = typeof insetAnew === 'function' ? insetAnew() : insetAnew;
    const kind = Refinement.kindOf(width, height, mesh, anew);
    const cost = this.costsOf(kind);
    this.measuring = kind;
    // full frames of this very kind, where some were measured (an orbit's copy the inset: cheaper than the
    // preset's frames before it, which drew it), are what a reduced frame is held against; the quickest of
    // the last five, because what else the machine does only ever adds to a frame's time (the GPU thread
    // preempted, a pipeline built), and no full frame of the kind comes to correct a high one while reducing lasts
    const full = cost.full.length ? Math.min(...cost.full) : fullFrameMs;
    if (full <= budget) return false;
    // after three reduced frames: keep reducing only if they took clearly less than a full one
    if (cost.count >= 3) return cost.sum / cost.count < 0.8 * full;
    // a cost comes a frame or more later (a GPU time); where none comes, what is not measured is not reduced
    if (cost.drawn >= 3 + this.unmeasuredLimit) return false;
    cost.drawn++;
    return true;
  }

  /**
   * A full frame of this kind cost `ms`; returns what a full frame of any kind costs now: the median of
   * the last five, so that one slow frame (a drag's first, which builds a pipeline or takes a new light's
   * numbers) does not count as the cost of every full frame of the interaction.
   */
  fullFrame(ms: number, kind?: string): number {
    if (kind !== undefined) {
      const own = this.costsOf(kind).full;
      own.push(ms);
      if (own.length > 5) own.shift();
    }
    this.fullCosts.push(ms);
    if (this.fullCosts.length > 5) this.fullCosts.shift();
    return median(this.fullCosts);
  }

  /** The reduced-resolution target of this size (made on first use, remade when the size changes). */
  target(gl: WebGL2RenderingContext, width: number, height: number): Target {
    if (this.lowRes && (this.lowRes.width !== width || this.lowRes.height !== height)) this.release(gl);
    return (this.lowRes ??= createTarget(gl, width, height, 'canvas'));
  }

  /** The kind of frame the last reduced one was (for `measured`, which is told its cost a frame later). */
  get measuredKind(): string {
    return this.measuring;
  }

  /** A reduced frame of this kind took `ms`. */
  measured(ms: number, kind = this.measuring): void {
    const cost = this.costs.get(kind);
    if (!cost) return;
    cost.sum += ms;
    cost.count++;
  }

  /** After a reduced frame: the full-quality frame once the input pauses (the next input's frame re-arms this). */
  scheduleFull(): void {
    this.cancelFull();
    this.timer = setTimeout(() => {
      this.timer = null;
      if (this.interacting?.()) this.timer = setTimeout(() => this.full(), this.refineDelayMs);
      else this.full();
    }, this.refineDelayMs);
  }

  cancelFull(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  private full(): void {
    this.timer = null;
    const saved = this.interacting;
    this.interacting = null;
    try {
      this.drawFull();
    } finally {
      this.interacting = saved;
    }
  }

  get pending(): boolean {
    return this.timer !== null;
  }

  release(gl: WebGL2RenderingContext): void {
    if (this.lowRes) deleteTarget(gl, this.lowRes);
    this.lowRes = null;
  }

  /** Costs measured so far are dropped (a restored context may time its frames differently). */
  forgetCosts(): void {
    this.fullCosts.length = 0;
    this.costs.clear();
  }

  /** After a context loss: the target went with the context. */
  forget(): void {
    this.lowRes = null;
  }
}

function median(xs: number[]): number {
  const sorted = [...xs].sort((a, b) => a - b);
  return sorted[sorted.length >> 1];
}
