/**
 * Where the scene lives between visits: in the link (the URL's fragment)
 * and in localStorage, both written shortly after every change, so that a
 * crash or a reload loses nothing. A damaged link never costs the scene
 * kept from the last visit.
 */
import { t } from './i18n';
import type { MessageAction, MessageKind } from './messages';
import type { MessageText } from './i18n';
import { decodeState, encodeState, type Decoded } from './permalink';
import type { Store } from './state';

const sceneKey = 'phong-lab.scene.v1';

export interface Opening {
  /** what the link (or, without one, the kept scene) decoded to; null when there was neither */
  fromLink: Decoded | null;
  /** after a damaged link: the scene kept from the last visit, which stays kept */
  kept: Decoded | null;
  /**
   * After a damaged link, the default scene is shown, and edits of it are not
   * stored over the kept scene until the user chooses a whole scene (a preset,
   * a file, the exercise's scene, the kept one): a replacement of the state.
   * The store's replacement count while that protection holds, or −1.
   */
  protectKept: number;
  /** the part of the page a fragment names (#shader-lab, #exercise), or null */
  target: HTMLElement | null;
}

/**
 * The state the page opens with: a permalink restores the whole state; no
 * link, the scene from the last visit. A fragment naming a part of the page
 * (#shader-lab, #exercise) is navigation, not a scene: the kept scene stays.
 */
export function openScene(doc: Document, store: Store): Opening {
  let saved: string | null = null;
  try {
    saved = localStorage.getItem(sceneKey);
  } catch {
    saved = null;
  }
  const target = /^#[A-Za-z][\w-]*$/.test(location.hash) ? doc.getElementById(location.hash.slice(1)) : null;
  const navigation = target !== null;
  const fromLink = (navigation ? null : decodeState(location.hash, null)) ?? (saved ? decodeState(saved, null) : null);
  if (fromLink?.ok) store.replace(fromLink.state);
  const kept = fromLink && !fromLink.ok && saved ? decodeState(saved, null) : null;
  return { fromLink, kept, protectKept: kept?.ok ? store.replacements : -1, target };
}

/** A damaged link: say what is wrong with it, and offer the kept scene when there is one. */
export function reportDamagedLink(opening: Opening, store: Store, show: (text: MessageText, kind: MessageKind, action?: MessageAction) => void): void {
  const { fromLink, kept } = opening;
  if (!fromLink || fromLink.ok) return;
  const problem = fromLink.problem;
  const bad = (l: Parameters<typeof t>[0]) => t(l, 'permalink.bad', { reason: t(l, problem.key, problem.vars) });
  if (kept?.ok) {
    const state = kept.state;
    show((l) => `${bad(l)}\n${t(l, 'permalink.keptStays')}`, 'error', { label: (l) => t(l, 'permalink.openKept'), name: 'open-kept', run: () => store.replace(state) });
  } else show(bad, 'error');
}

/** Keeps the state in the URL and in localStorage (replaceState adds no history entries). */
export class Persistence {
  private timer = 0;
  private lastChange = -Infinity;
  private readonly protectKept: number;
  /** a change came while a pointer was held and is not written yet */
  private dragged = false;

  /** @param drag whether a pointer is held (a drag is going on), and its release (the app's Interaction) */
  constructor(private readonly store: Store, opening: Opening, private readonly drag: { readonly held: boolean; onRelease(fn: () => void): void } | null = null) {
    this.protectKept = opening.protectKept;
    // a change after a quiet spell is written at once (a reload right after a switch keeps it: the
    // reload's URL is fixed before the page could still write); a stream of changes once it pauses
    // for quietMs (written during a drag, every write serialised the scene and sent the browser a new
    // URL every few frames, which the frames of a drag on a busy GPU thread felt); a drag when the
    // pointer is released, not at its first move, which is the frame the drag's start costs most
    store.subscribe(() => {
      const now = performance.now();
      const afterQuiet = now - this.lastChange >= Persistence.quietMs;
      this.lastChange = now;
      if (this.drag?.held) this.dragged = true;
      else if (afterQuiet) {
        this.keep();
        return;
      }
      clearTimeout(this.timer);
      this.timer = window.setTimeout(() => this.keep(), Persistence.quietMs);
    });
    // the drag's end at once, its last move included: a reload right after it keeps where it ended
    drag?.onRelease(() => {
      if (!this.dragged) return;
      this.store.flush();
      this.keep();
    });
  }

  static readonly quietMs = 300;

  /** Writes the state now (the error boundary does, before anything else can fail). */
  keep(): void {
    clearTimeout(this.timer);
    this.timer = 0;
    this.dragged = false;
    const hash = encodeState(this.store.state);
    history.replaceState(null, '', hash);
    if (this.store.replacements === this.protectKept) return;
    try {
      localStorage.setItem(sceneKey, hash);
    } catch {
      // private mode: the URL still holds the scene
    }
  }
}
