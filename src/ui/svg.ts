/** Small helpers for the SVG drawings (the 2D lab and its plots). */
import { setTextContent } from './patch';

export const SVG = 'http://www.w3.org/2000/svg';

/** An SVG element with these attributes, appended to `parent` when given. */
export function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number>, parent?: Element): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

/** Sets an attribute (or, with null, the text) only when it differs: an unchanged write still invalidates layout. */
export function setText(e: Element, attribute: string | null, value: string): void {
  if (attribute === null) {
    setTextContent(e, value);
  } else if (e.getAttribute(attribute) !== value) e.setAttribute(attribute, value);
}
