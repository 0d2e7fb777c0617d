/**
 * Places text labels in an SVG overlay so that none lies on another, on an
 * arrowhead or on the selected point: each label tries a few spots near its
 * anchor (beyond the tip along the arrow first, then to either side) and takes
 * the first free one. Boxes are estimated from the font size, so the pass
 * needs no layout read-back.
 */
const SVG = 'http://www.w3.org/2000/svg';

export interface Box { x: number; y: number; width: number; height: number }

export function overlaps(a: Box, b: Box, gap = 0): boolean {
  return a.x < b.x + b.width + gap && b.x < a.x + a.width + gap && a.y < b.y + b.height + gap && b.y < a.y + a.height + gap;
}

export class LabelPlacer {
  readonly taken: Box[] = [];

  constructor(private width: number, private height: number, readonly fontSize: number) {}

  /** Keeps a round mark (arrowhead, point, handle) free of labels. */
  block(x: number, y: number, radius: number): void {
    this.taken.push({ x: x - radius, y: y - radius, width: 2 * radius, height: 2 * radius });
  }

  /** Keeps a rectangle free of labels (the camera's inset). */
  blockRect(box: Box): void {
    this.taken.push({ ...box });
  }

  /** Keeps the shaft of an arrow free of labels (sampled as small marks along the line). */
  blockLine(a: [number, number], b: [number, number], radius = 3): void {
    const n = Math.min(60, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / (2 * radius)));
    for (let i = 1; i < n; i++) this.block(a[0] + ((b[0] - a[0]) * i) / n, a[1] + ((b[1] - a[1]) * i) / n, radius);
  }

  /** The estimated box of a text whose left end of the baseline is at (x, y). */
  boxOf(text: string, x: number, y: number, fontSize = this.fontSize): Box {
    // bold sans-serif with a 4 px halo: about 0.7 em a character, plus the halo on both sides
    const w = fontSize * (0.7 * [...text].length + 0.1) + 6;
    return { x, y: y - fontSize * 0.85, width: w, height: fontSize * 1.1 + 4 };
  }

  /**
   * Adds a label for an arrow from `from` to `tip` (or for a mark at `tip`
   * when `from` is null) at the first free spot inside the view; returns the
   * text element. Given several texts (a long and a short form), the first
   * that finds a free spot is drawn, else the last one at its best spot.
   */
  place(svg: SVGElement, text: string | readonly string[], cls: string, from: [number, number] | null, tip: [number, number], fontSize = this.fontSize): SVGTextElement {
    const texts = typeof text === 'string' ? [text] : text;
    let spot = this.spot(texts[0], from, tip, fontSize);
    let drawn = texts[0];
    for (let k = 1; k < texts.length && !spot.free; k++) {
      spot = this.spot(texts[k], from, tip, fontSize);
      drawn = texts[k];
    }
    const { box } = spot;
    const f = fontSize;
    this.taken.push(box);
    const el = document.createElementNS(SVG, 'text');
    el.setAttribute('x', String(box.x + 3));
    el.setAttribute('y', String(box.y + f * 0.85 + 2));
    // inline, so no style sheet can make the label smaller than the box it was given
    el.style.fontSize = `${f}px`;
    el.setAttribute('class', cls);
    el.textContent = drawn;
    svg.append(el);
    return el;
  }

  /** The box a label would take, and whether it lies inside the view on nothing taken. */
  private spot(text: string, from: [number, number] | null, tip: [number, number], f: number): { box: Box; free: boolean } {
    const dx = from ? tip[0] - from[0] : 1, dy = from ? tip[1] - from[1] : -1;
    const len = Math.hypot(dx, dy) || 1;
    const ux = dx / len, uy = dy / len;
    const { width, height } = this.boxOf(text, 0, 0, f);
    const isFree = (box: Box) => !this.taken.some((b) => overlaps(b, box, 1));
    // centres to try: beyond the tip, then turned to either side, then further out
    const candidates: Array<[number, number]> = [];
    for (const dist of [0.9 * f, 1.6 * f, 2.4 * f, 3.4 * f, 4.6 * f, 6 * f]) {
      for (const turn of [0, 0.6, -0.6, 1.2, -1.2, 1.9, -1.9, Math.PI]) {
        const c = Math.cos(turn), s = Math.sin(turn);
        const vx = ux * c - uy * s, vy = ux * s + uy * c;
        candidates.push([tip[0] + vx * (dist + width / 2 * Math.abs(vx)), tip[1] + vy * (dist + height / 2 * Math.abs(vy))]);
      }
    }
    let fallback: Box | null = null;
    for (const [cx, cy] of candidates) {
      const box = { x: cx - width / 2, y: cy - height / 2, width, height };
      const inside = box.x >= 0 && box.y >= 0 && box.x + width <= this.width && box.y + height <= this.height;
      const free = isFree(box);
      if (free && inside) return { box, free };
      if (free && !fallback) fallback = box;
    }
    // none both free and inside: the same spots shifted into the view (a label near the edge
    // moves in rather than out of sight), the first of them that is free, else the nearest one
    // (a label over an arrow, on its halo, still reads; one outside the view does not)
    if (width <= this.width && height <= this.height) {
      const shifted = candidates.map(([cx, cy]) => ({ x: Math.min(this.width - width, Math.max(0, cx - width / 2)), y: Math.min(this.height - height, Math.max(0, cy - height / 2)), width, height }));
      const free = shifted.find(isFree);
      return free ? { box: free, free: true } : { box: shifted[0], free: false };
    }
    // wider than the view: a free spot partly outside, else beyond the tip; neither counts as free
    return { box: fallback ?? { x: tip[0] + ux * f - width / 2, y: tip[1] + uy * f - height / 2, width, height }, free: false };
  }
}

/**
 * The caption that fits a width: the first of `texts` that fits at
 * `fontSize`, else the last (the shortest) at a smaller size down to 9 px;
 * null where not even that fits (a caption left out rather than one cut off).
 * Widths are estimated like the labels' boxes (bold sans, about 0.62 em a
 * character: generous, so a fitted caption never runs out of its width).
 */
export function fitCaption(texts: readonly string[], width: number, fontSize: number): { text: string; fontSize: number } | null {
  const perChar = 0.62;
  for (const text of texts) if (fontSize * perChar * [...text].length <= width) return { text, fontSize };
  const last = texts[texts.length - 1];
  if (last === undefined) return null;
  const px = Math.floor(width / (perChar * Math.max(1, [...last].length)));
  return px >= 9 ? { text: last, fontSize: Math.min(px, fontSize) } : null;
}

/**
 * Where a mark outside the view is shown at its edge: the point at which the
 * line from `from` (inside the view) towards `to` leaves the view shrunk by
 * `margin`, and the unit direction of that line. Null when `to` lies inside
 * the shrunk view (the mark itself is visible), coincides with `from` or is
 * not finite (no direction to point in). A point that would fall on `avoid`
 * (the camera's inset, with the margin around it) is moved back along the
 * line to where the line enters it.
 */
export function edgePoint(from: [number, number], to: [number, number], width: number, height: number, margin: number, avoid: Box | null = null): { at: [number, number]; dir: [number, number] } | null {
  const x0 = margin, y0 = margin, x1 = width - margin, y1 = height - margin;
  if (to[0] >= x0 && to[0] <= x1 && to[1] >= y0 && to[1] <= y1) return null;
  const dx = to[0] - from[0], dy = to[1] - from[1];
  const len = Math.hypot(dx, dy);
  if (!(len > 0) || !Number.isFinite(len) || x1 <= x0 || y1 <= y0) return null;
  // the start clamped into the shrunk view, then the largest step along the line that stays in it
  const fx = Math.min(x1, Math.max(x0, from[0])), fy = Math.min(y1, Math.max(y0, from[1]));
  let t = Infinity;
  if (dx > 0) t = Math.min(t, (x1 - fx) / dx);
  if (dx < 0) t = Math.min(t, (x0 - fx) / dx);
  if (dy > 0) t = Math.min(t, (y1 - fy) / dy);
  if (dy < 0) t = Math.min(t, (y0 - fy) / dy);
  const at: [number, number] = [fx + dx * t, fy + dy * t];
  // a point that would lie on `avoid` (the camera's inset) is pulled back to where the line enters it
  if (avoid) {
    const a = { x: avoid.x - margin, y: avoid.y - margin, width: avoid.width + 2 * margin, height: avoid.height + 2 * margin };
    const inside = (p: [number, number]) => p[0] >= a.x && p[0] <= a.x + a.width && p[1] >= a.y && p[1] <= a.y + a.height;
    if (inside(at) && !inside([fx, fy])) {
      // the line's entry into the box: the largest of the slabs' entry parameters
      let enter = 0;
      for (const [d, p, lo, hi] of [[dx, fx, a.x, a.x + a.width], [dy, fy, a.y, a.y + a.height]] as const) {
        if (d !== 0) enter = Math.max(enter, Math.min((lo - p) / d, (hi - p) / d));
      }
      at[0] = fx + dx * enter;
      at[1] = fy + dy * enter;
    }
  }
  return { at, dir: [dx / len, dy / len] };
}
