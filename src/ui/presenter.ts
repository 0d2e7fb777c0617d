/**
 * Presenter mode for the lecture hall: one panel at a time in large type,
 * high contrast, side panels hidden, stepped by keyboard (PageDown/PageUp, as
 * presentation remotes send, or . and ,) in the lecture's order. The key P
 * toggles it; the mode and the step survive a reload.
 */
import { t, type Language, type MessageKey } from './i18n';

/**
 * The steps in the lecture's order. `parts`: notes of the step's own parts,
 * shown one after another by PageDown (see partSteps); a step without parts
 * may still have sub-steps of its own (the stepper's eight).
 */
export const presenterSteps: ReadonlyArray<{ id: string; panel: string; title: MessageKey; note: MessageKey; parts?: readonly MessageKey[] }> = [
  { id: 'equation', panel: 'panel-equation', title: 'presenter.equation', note: 'presenter.equationNote', parts: ['presenter.equationNote', 'presenter.equationAmbientNote', 'presenter.equationDiffuseNote', 'presenter.equationSpecularNote'] },
  { id: 'coefficients', panel: 'panel-quiz', title: 'presenter.coefficients', note: 'presenter.coefficientsNote', parts: ['presenter.coefficientsNote', 'presenter.coefficientsProductsNote', 'presenter.coefficientsVectorsNote', 'presenter.coefficientsSpacesNote'] },
  { id: 'discussion', panel: 'panel-view', title: 'presenter.discussion', note: 'presenter.discussionNote' },
  { id: 'reflection', panel: 'panel-lab', title: 'presenter.reflection', note: 'presenter.reflectionNote', parts: ['presenter.reflectionNote', 'presenter.reflectionStepsNote'] },
  { id: 'examples', panel: 'panel-exercise', title: 'presenter.examples', note: 'presenter.examplesNote', parts: ['presenter.examplesTaskNote', 'presenter.examplesNote', 'presenter.examplesExtraNote'] },
  { id: 'implementation', panel: 'panel-spaces', title: 'presenter.implementation', note: 'presenter.implementationNote' },
  { id: 'normals', panel: 'panel-normals', title: 'presenter.normals', note: 'presenter.normalsNote', parts: ['presenter.normalsNote', 'presenter.normalsWrongNote', 'presenter.normalsRightNote'] },
  { id: 'shaderLab', panel: 'panel-shaderlab', title: 'presenter.shaderLab', note: 'presenter.shaderLabNote', parts: ['presenter.shaderLabNote', 'presenter.shaderLabResultNote'] },
];

const key = 'phong-lab.presenter.v1';

/** A step with steps of its own (the stepper's eight): PageDown and PageUp walk them before leaving the step. */
export interface SubSteps {
  /** shows one more; false when all are shown */
  advance(): boolean;
  /** shows one fewer; false when only the first is shown */
  retreat(): boolean;
  /** the part shown, from 0, for a step whose parts the caption names */
  part?(): number;
  /** entering the step: from the step before at its first part, from the step after at its last, as slides do */
  enter?(from: 'start' | 'end'): void;
}

/**
 * Parts of one panel shown one after another in presenter mode: the panel's
 * `data-presenter-part` says which, and the style sheet shows what belongs to
 * it (the equation, then its numbers at the top of the screen).
 */
export function partSteps(panel: HTMLElement, count: number): SubSteps {
  let part = 0;
  const show = () => { panel.dataset.presenterPart = String(part); };
  show();
  return {
    advance: () => { if (part >= count - 1) return false; part++; show(); return true; },
    retreat: () => { if (part <= 0) return false; part--; show(); return true; },
    part: () => part,
    enter: (from) => { part = from === 'start' ? 0 : count - 1; show(); },
  };
}

export class Presenter {
  on = false;
  step = 0;
  private caption: HTMLElement;
  private lang: Language = 'de';
  /** sub-steps by step id (set by the app) */
  readonly subSteps: Record<string, SubSteps> = {};
  /** the link to the current state (set by the app): what the QR code holds */
  permalink: () => string = () => location.href;
  private qrButton: HTMLButtonElement;
  private qrBox: HTMLElement | null = null;

  constructor(private doc: Document, private onChange: () => void) {
    this.caption = doc.createElement('div');
    this.caption.className = 'presenter-caption';
    this.caption.setAttribute('role', 'status');
    this.caption.hidden = true;
    doc.body.prepend(this.caption);
    // in presenter mode: the QR code of the projected state (key Q or this button), for students' phones
    this.qrButton = doc.createElement('button');
    this.qrButton.type = 'button';
    this.qrButton.className = 'presenter-qr-button';
    this.qrButton.dataset.action = 'qr';
    this.qrButton.hidden = true;
    this.qrButton.addEventListener('click', () => void this.toggleQr());
    this.caption.after(this.qrButton);
    try {
      const saved = JSON.parse(localStorage.getItem(key) ?? 'null') as unknown;
      if (saved && typeof saved === 'object' && typeof (saved as { on: unknown }).on === 'boolean' && Number.isInteger((saved as { step: unknown }).step)) {
        this.on = (saved as { on: boolean }).on;
        this.step = Math.max(0, Math.min(presenterSteps.length - 1, (saved as { step: number }).step));
      }
    } catch {
      // no storage or a corrupt entry: start outside presenter mode
    }
    doc.addEventListener('keydown', (e) => this.onKey(e));
  }

  private onKey(e: KeyboardEvent): void {
    const target = e.target as HTMLElement | null;
    const typing = target && (target.tagName === 'INPUT' || target.tagName === 'SELECT' || target.tagName === 'TEXTAREA' || target.isContentEditable);
    if (typing || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'p' || e.key === 'P') {
      e.preventDefault();
      this.toggle();
      return;
    }
    if (!this.on) return;
    if (e.key === 'q' || e.key === 'Q') {
      e.preventDefault();
      void this.toggleQr();
      return;
    }
    if (e.key === 'Escape' && this.qrBox) {
      e.preventDefault();
      this.closeQr();
      return;
    }
    const sub = this.subSteps[presenterSteps[this.step].id];
    if (e.key === 'PageDown' || e.key === '.') {
      e.preventDefault();
      // a presentation remote reaches every sub-step: the step's own first, then the next step
      if (sub?.advance()) return this.apply();
      this.move(1);
    } else if (e.key === 'PageUp' || e.key === ',') {
      e.preventDefault();
      if (sub?.retreat()) return this.apply();
      this.move(-1);
    } else if (e.key === 'Escape') {
      this.toggle();
    }
  }

  toggle(): void {
    this.on = !this.on;
    if (!this.on) this.closeQr();
    this.apply();
  }

  /** Shows the QR code of the current link, or hides it. Its code (uqr) loads on first use. */
  async toggleQr(): Promise<void> {
    if (this.qrBox) return this.closeQr();
    const { qrSvg } = await import('./qr');
    if (this.qrBox || !this.on) return;
    const lang = this.lang;
    const url = this.permalink();
    const box = this.doc.createElement('div');
    box.className = 'qr-overlay';
    box.setAttribute('role', 'dialog');
    box.setAttribute('aria-label', t(lang, 'presenter.qrTitle'));
    box.dataset.url = url;
    const title = this.doc.createElement('p');
    title.className = 'qr-title';
    title.textContent = t(lang, 'presenter.qrTitle');
    const link = this.doc.createElement('p');
    link.className = 'qr-url';
    link.textContent = url.length > 90 ? `${url.slice(0, 60)}…${url.slice(-20)}` : url;
    const close = this.doc.createElement('button');
    close.type = 'button';
    close.dataset.action = 'qr-close';
    close.textContent = t(lang, 'presenter.qrClose');
    close.addEventListener('click', () => this.closeQr());
    box.append(title, qrSvg(this.doc, url, t(lang, 'presenter.qrLabel')), link, close);
    this.doc.body.append(box);
    this.qrBox = box;
    close.focus();
  }

  closeQr(): void {
    this.qrBox?.remove();
    this.qrBox = null;
  }

  /** to the next (+1) or previous (−1) step, entering it at its first or last part */
  private move(by: 1 | -1): void {
    const next = Math.max(0, Math.min(presenterSteps.length - 1, this.step + by));
    if (next !== this.step) this.subSteps[presenterSteps[next].id]?.enter?.(by > 0 ? 'start' : 'end');
    this.go(next);
  }

  go(step: number): void {
    this.step = Math.max(0, Math.min(presenterSteps.length - 1, step));
    this.apply();
  }

  apply(lang: Language = this.lang): void {
    this.lang = lang;
    const body = this.doc.body;
    body.classList.toggle('presenter', this.on);
    const current = presenterSteps[this.step];
    for (const s of presenterSteps) this.doc.querySelector(`.${s.panel}`)?.classList.toggle('presenter-current', this.on && s === current);
    body.dataset.presenterStep = this.on ? current.id : '';
    this.caption.hidden = !this.on;
    this.qrButton.hidden = !this.on;
    this.qrButton.textContent = t(lang, 'presenter.qr');
    // an open code shows the state it was opened with; a change closes it, so it never shows an old link
    if (this.qrBox && this.qrBox.dataset.url !== this.permalink()) this.closeQr();
    if (this.on) {
      // a step in parts names the part: "1/8 · Die Beleuchtungsgleichung (2/2) — mit den aktuellen Zahlen"
      const part = current.parts ? Math.min(current.parts.length - 1, this.subSteps[current.id]?.part?.() ?? 0) : 0;
      const partLabel = current.parts ? ` (${part + 1}/${current.parts.length})` : '';
      const note = current.parts ? current.parts[part] : current.note;
      this.caption.textContent = `${this.step + 1}/${presenterSteps.length} · ${t(lang, current.title)}${partLabel} — ${t(lang, note)} (${t(lang, 'presenter.keys')})`;
      window.scrollTo(0, 0);
    }
    try {
      localStorage.setItem(key, JSON.stringify({ on: this.on, step: this.step }));
    } catch {
      // private mode: the mode lasts for this page only
    }
    this.onChange();
  }
}
