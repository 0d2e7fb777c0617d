/**
 * The symbol legend: a focusable chip per symbol of the equation; pointing
 * at a chip, or at a symbol anywhere on the page, highlights that symbol
 * everywhere (the `hl-<name>` class on the body, rules from symbols.ts).
 */
import { legendSymbols, symbolText } from './symbols';

export function bindLegend(doc: Document, legend: HTMLElement): void {
  const highlight = (name: string | null) => {
    for (const c of [...doc.body.classList]) if (c.startsWith('hl-') && c !== `hl-${name}`) doc.body.classList.remove(c);
    if (name) doc.body.classList.add(`hl-${name}`);
  };
  legend.replaceChildren(...legendSymbols().map((name) => {
    const b = doc.createElement('button');
    b.type = 'button';
    b.className = `sym-chip sym sym-${name}`;
    b.textContent = symbolText(name);
    b.addEventListener('mouseenter', () => highlight(name));
    b.addEventListener('mouseleave', () => highlight(null));
    b.addEventListener('focus', () => highlight(name));
    b.addEventListener('blur', () => highlight(null));
    return b;
  }));
  doc.addEventListener('mouseover', (e) => {
    const target = (e.target as Element | null)?.closest?.('.sym');
    if (!target || target.classList.contains('sym-chip')) return;
    const name = [...target.classList].find((c) => c.startsWith('sym-'))?.slice(4);
    if (name) highlight(name);
  });
  doc.addEventListener('mouseout', (e) => {
    if ((e.target as Element | null)?.closest?.('.sym') && !(e.target as Element).classList.contains('sym-chip')) highlight(null);
  });
}
