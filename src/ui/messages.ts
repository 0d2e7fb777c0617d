/**
 * The page's messages: what went wrong or what happened, shown as text
 * (never HTML: messages may quote user input), in the language shown and
 * following a switch of it.
 */
import { t, type Language, type MessageText } from './i18n';

/** 'notice': a message about the machine (a slow frame rate), added below what is shown, never in its place. */
export type MessageKind = 'error' | 'info' | 'notice';

export interface MessageAction {
  label: MessageText;
  /** data-action of its button (tests find it by this) */
  name: string;
  run: () => void;
}

const words = (text: MessageText, lang: Language) => (typeof text === 'function' ? text(lang) : text);

export class Messages {
  private readonly relabels = new WeakMap<Element, (lang: Language) => void>();

  constructor(readonly element: HTMLElement, private readonly lang: () => Language) {}

  /** Shows a message in place of the one shown (a notice: below it), with an optional action button. */
  readonly show = (text: MessageText, kind: MessageKind, action?: MessageAction): void => {
    const doc = this.element.ownerDocument;
    const box = doc.createElement('div');
    // a notice floats at the bottom of the window: it must not push the page (the 3D view) below the fold
    box.className = kind === 'notice' ? 'message message-info message-notice' : `message message-${kind}`;
    box.setAttribute('role', kind === 'error' ? 'alert' : 'status');
    const pre = doc.createElement('pre');
    const close = doc.createElement('button');
    close.type = 'button';
    close.className = 'message-close';
    close.textContent = '×';
    close.addEventListener('click', () => box.remove());
    box.append(pre);
    let actionButton: HTMLButtonElement | null = null;
    if (action) {
      actionButton = doc.createElement('button');
      actionButton.type = 'button';
      actionButton.className = 'message-action';
      actionButton.dataset.action = action.name;
      actionButton.addEventListener('click', () => { box.remove(); action.run(); });
      box.append(actionButton);
    }
    box.append(close);
    const label = (lang: Language) => {
      pre.textContent = words(text, lang);
      close.setAttribute('aria-label', t(lang, 'message.close'));
      if (actionButton && action) actionButton.textContent = words(action.label, lang);
    };
    label(this.lang());
    this.relabel(box, label);
    if (kind === 'notice') this.element.append(box);
    else this.element.replaceChildren(box);
  };

  /** Registers how a box in the messages area is worded in a language (for a switch of it). */
  relabel(box: Element, label: (lang: Language) => void): void {
    this.relabels.set(box, label);
  }

  /** Rewords every message shown. */
  apply(lang: Language): void {
    for (const box of this.element.children) this.relabels.get(box)?.(lang);
  }

  /** The error boundary's message: what failed, and a reload (the scene is kept). */
  showBoundary(detail: string): void {
    const doc = this.element.ownerDocument;
    const l = this.lang();
    const box = doc.createElement('div');
    box.className = 'message message-error error-boundary';
    box.setAttribute('role', 'alert');
    const p = doc.createElement('p');
    p.textContent = t(l, 'error.unexpected', { detail: detail.slice(0, 200) });
    const reload = doc.createElement('button');
    reload.type = 'button';
    reload.textContent = t(l, 'error.reload');
    reload.addEventListener('click', () => location.reload());
    box.append(p, reload);
    this.element.replaceChildren(box);
  }
}
