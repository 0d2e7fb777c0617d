/**
 * Updating a panel in place: a freshly built subtree is copied into the one
 * on the page when both have the same shape (tags and child counts), so the
 * page keeps its elements, their focus and their layout objects, and only
 * text and attributes change. A different shape replaces the children.
 */

/** Makes `old` look like `next` if the shapes match; returns false (and changes nothing) if they do not. */
function sameShape(old: Node, next: Node): boolean {
  if (old.nodeType !== next.nodeType || old.nodeName !== next.nodeName || old.childNodes.length !== next.childNodes.length) return false;
  for (let i = 0; i < old.childNodes.length; i++) if (!sameShape(old.childNodes[i], next.childNodes[i])) return false;
  return true;
}

function copy(old: Node, next: Node): void {
  if (old.nodeType === Node.TEXT_NODE) {
    if (old.nodeValue !== next.nodeValue) old.nodeValue = next.nodeValue;
    return;
  }
  if (old instanceof Element && next instanceof Element) {
    for (const name of old.getAttributeNames()) if (!next.hasAttribute(name)) old.removeAttribute(name);
    for (const name of next.getAttributeNames()) {
      const v = next.getAttribute(name)!;
      if (old.getAttribute(name) !== v) old.setAttribute(name, v);
    }
  }
  for (let i = 0; i < old.childNodes.length; i++) copy(old.childNodes[i], next.childNodes[i]);
}

/** Sets el's children to `children`, in place where the shape is unchanged. */
export function patchChildren(el: Element, children: readonly Node[]): void {
  const same = el.childNodes.length === children.length && children.every((c, i) => sameShape(el.childNodes[i], c));
  if (!same) {
    el.replaceChildren(...children);
    return;
  }
  children.forEach((c, i) => copy(el.childNodes[i], c));
}

/**
 * Sets an element's text, changing the data of its one text node where it has one: replacing the node
 * (what assigning textContent does) makes the browser style and lay out a new node, and the live numbers
 * change in every frame of a drag.
 */
export function setTextContent(el: Node, value: string): void {
  const t = el.firstChild;
  if (t && t === el.lastChild && t.nodeType === Node.TEXT_NODE) {
    if (t.nodeValue !== value) t.nodeValue = value;
  } else if (el.textContent !== value) el.textContent = value;
}
