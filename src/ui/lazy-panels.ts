/**
 * Brings the page's panels up to date without rebuilding the whole page per
 * frame. A panel on screen is drawn in the frame that changed its inputs; a
 * panel off screen is only marked stale and drawn when it scrolls into view,
 * or once the interaction has been quiet for `quietMs` (so the page is never
 * left stale, and a link, a print or a test reads current numbers).
 *
 * A panel of numbers may ask to be drawn at most every `interactionMs` while
 * the student interacts: digits that change sixty times a second cannot be
 * read, and each change repaints the text (on a GPU-less machine in the same
 * thread that draws the 3D view). It then shows the numbers of a state at
 * most that old, never a mix of two, and the current ones once drawn after
 * the last change.
 */
import { QuietWait } from '../gl/schedule';
export interface LazyPanel {
  /** what the panel shows; observed for visibility */
  element: Element;
  /** draws the panel from the current state */
  render: () => void;
  /** the inputs the panel depends on, as a comparable key; unchanged → no redraw */
  key?: () => string;
  /** while the student interacts, drawn at most this often (ms); the last change is drawn when this has passed */
  interactionMs?: number;
}

interface Entry extends LazyPanel {
  visible: boolean;
  stale: boolean;
  lastKey: string | null;
  /** when it was last drawn (performance.now()) */
  drawnAt: number;
  /** the draw that comes once interactionMs has passed */
  later: ReturnType<typeof setTimeout> | null;
}

export class LazyPanels {
  private entries: Entry[] = [];
  private observer: IntersectionObserver | null = null;
  private readonly quiet: QuietWait;
  /** how many panel draws were done, and how many were deferred (for tests and the benchmark) */
  readonly stats = { drawn: 0, deferred: 0 };

  /**
   * @param quietMs how long after the last change a panel off screen is drawn
   * @param whenQuiet calls its argument once the student's interaction is over (a held pointer defers the off-screen panels further)
   */
  constructor(quietMs = 150, whenQuiet: ((fn: () => void) => void) | null = null, private readonly interacting: () => boolean = () => false) {
    this.quiet = new QuietWait(() => quietMs, () => whenQuiet);
    if (typeof IntersectionObserver === 'function') {
      // a margin so that a panel scrolled just into view is already current
      this.observer = new IntersectionObserver((records) => {
        for (const r of records) {
          const e = this.entries.find((x) => x.element === r.target);
          if (!e) continue;
          e.visible = r.isIntersecting;
          if (e.visible && e.stale) this.draw(e);
        }
      }, { rootMargin: '120px' });
    }
  }

  add(panel: LazyPanel): void {
    // until the observer has reported, a panel counts as visible (drawn at once)
    const e: Entry = { ...panel, visible: true, stale: true, lastKey: null, drawnAt: -Infinity, later: null };
    this.entries.push(e);
    this.observer?.observe(panel.element);
  }

  /** Something changed: draw what is visible now, the rest when seen or when quiet. */
  refresh(): void {
    let deferred = false;
    for (const e of this.entries) {
      e.stale = true;
      if (e.visible) this.drawSoon(e);
      else {
        deferred = true;
        this.stats.deferred++;
      }
    }
    if (deferred) this.quiet.arm(() => this.flush());
  }

  /**
   * The state changed and the numbers follow in the next frame: until then every panel counts as
   * stale (`pending`), so that nobody reads a panel between the change and its redraw as current.
   */
  invalidate(): void {
    for (const e of this.entries) e.stale = true;
  }

  /** Draws every stale panel now, visible or not. */
  flush(): void {
    this.quiet.cancel();
    for (const e of this.entries) if (e.stale) this.draw(e);
  }

  /** A visible panel: drawn now, unless it asks for fewer draws while the student interacts and had one lately. */
  private drawSoon(e: Entry): void {
    if (e.later !== null) return;
    const wait = e.interactionMs && this.interacting() ? e.drawnAt + e.interactionMs - performance.now() : 0;
    if (wait <= 0) return this.draw(e);
    e.later = setTimeout(() => {
      e.later = null;
      if (e.stale) this.draw(e);
    }, wait);
  }

  /** Whether some panel still shows older numbers than the state. */
  get pending(): boolean {
    return this.entries.some((e) => e.stale);
  }

  private draw(e: Entry): void {
    if (e.later !== null) clearTimeout(e.later);
    e.later = null;
    e.stale = false;
    e.drawnAt = performance.now();
    const key = e.key ? e.key() : null;
    if (key !== null && key === e.lastKey) return;
    e.lastKey = key;
    this.stats.drawn++;
    e.render();
  }

  dispose(): void {
    this.observer?.disconnect();
    this.quiet.cancel();
    for (const e of this.entries) if (e.later !== null) clearTimeout(e.later);
  }
}
