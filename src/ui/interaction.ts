/**
 * Whether the student is in the middle of an interaction: a pointer held
 * down anywhere on the page (a drag in the 3D view, the 2D lab, a slider),
 * or an input event less than `quietMs` ago (keys held on a slider, a number
 * being typed). Work that nobody sees during an interaction (panels and the
 * 3D view off screen) waits until it is over; the 3D view draws cheaper
 * frames during it and one full-quality frame after it.
 */
export class Interaction {
  private pointers = new Set<number>();
  private last = -Infinity;
  private endListeners = new Set<() => void>();
  private endTimer: ReturnType<typeof setTimeout> | null = null;
  private releaseListeners = new Set<() => void>();

  constructor(target: EventTarget | null, readonly quietMs = 150, private now: () => number = () => performance.now()) {
    if (!target) return;
    const opts = { capture: true, passive: true } as const;
    target.addEventListener('pointerdown', (e) => {
      this.pointers.add((e as PointerEvent).pointerId);
      this.touch();
    }, opts);
    const up = (e: Event) => {
      const wasHeld = this.held;
      this.pointers.delete((e as PointerEvent).pointerId);
      this.touch();
      if (wasHeld && !this.held) this.released();
    };
    target.addEventListener('pointerup', up, opts);
    target.addEventListener('pointercancel', up, opts);
    // a pointer released outside the window sends no pointerup: losing focus ends the drag too
    // (the window's own blur, not an element's, which a capturing listener sees as well)
    target.addEventListener('blur', (e) => {
      if (e.target !== target) return;
      const wasHeld = this.held;
      this.pointers.clear();
      this.touch();
      if (wasHeld) this.released();
    }, opts);
    for (const type of ['pointermove', 'keydown', 'input', 'wheel'] as const) target.addEventListener(type, () => this.touch(), opts);
  }

  /** An input happened now (called by the listeners; the app may call it for its own inputs). */
  touch(): void {
    this.last = this.now();
    if (this.endListeners.size) this.scheduleEnd();
  }

  /** True while a pointer is down or the last input was less than quietMs ago. */
  get active(): boolean {
    return this.pointers.size > 0 || this.now() - this.last < this.quietMs;
  }

  /** True while a pointer is down (a drag, or a click not yet released). */
  get held(): boolean {
    return this.pointers.size > 0;
  }

  /** Calls fn each time the last held pointer is released (its pointerup or pointercancel, or the window's blur). */
  onRelease(fn: () => void): void {
    this.releaseListeners.add(fn);
  }

  private released(): void {
    for (const fn of this.releaseListeners) fn();
  }

  /** True when the last input was less than quietMs ago (a pointer held still is not an input). */
  get recent(): boolean {
    return this.now() - this.last < this.quietMs;
  }

  /** Milliseconds until the interaction counts as over (0 when it is; Infinity while a pointer is down). */
  get remaining(): number {
    if (this.pointers.size > 0) return Infinity;
    return Math.max(0, this.quietMs - (this.now() - this.last));
  }

  /** Calls fn once when the interaction is over (at once if it is). */
  whenOver(fn: () => void): void {
    if (!this.active) return fn();
    this.endListeners.add(fn);
    this.scheduleEnd();
  }

  private scheduleEnd(): void {
    if (this.endTimer !== null) clearTimeout(this.endTimer);
    const wait = this.remaining;
    // a held pointer: its pointerup calls touch(), which schedules again
    if (wait === Infinity) {
      this.endTimer = null;
      return;
    }
    this.endTimer = setTimeout(() => {
      this.endTimer = null;
      if (this.active) return this.scheduleEnd();
      const fns = [...this.endListeners];
      this.endListeners.clear();
      for (const fn of fns) fn();
    }, wait + 1);
  }

  /** Whether some work waits for the end (for tests: the app is idle when false). */
  get waiting(): boolean {
    return this.endListeners.size > 0;
  }
}
