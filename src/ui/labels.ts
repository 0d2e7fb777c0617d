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
   * when `from` is null) at the first free spot; returns the text element.
   */
  place(svg: SVGElement, text: string, cls: string, from: [number, number] | null, tip: [number, number], fontSize = this.fontSize): SVGTextElement {
    const dx = from ? tip[0] - from[0] : 1, dy = from ? tip[1] - from[1] : -1;
    const len = Math.hypot(dx, dy) || 1;
    const ux = dx / len, uy = dy / len;
    const { width, height } = this.boxOf(text, 0, 0, fontSize);
    const f = fontSize;
    // centres to try: beyond the tip, then turned to either side, then further out
    const candidates: Array<[number, number]> = [];
    for (const dist of [0.9 * f, 1.6 * f, 2.4 * f, 3.4 * f, 4.6 * f, 6 * f]) {
      for (const turn of [0, 0.6, -0.6, 1.2, -1.2, 1.9, -1.9, Math.PI]) {
        const c = Math.cos(turn), s = Math.sin(turn);
        const vx = ux * c - uy * s, vy = ux * s + uy * c;
        candidates.push([tip[0] + vx * (dist + width / 2 * Math.abs(vx)), tip[1] + vy * (dist + height / 2 * Math.abs(vy))]);
      }
    }
    let chosen: Box | null = null;
    let fallback: Box | null = null;
    for (const [cx, cy] of candidates) {
      const box = { x: cx - width / 2, y: cy - height / 2, width, height };
      const inside = box.x >= 0 && box.y >= 0 && box.x + width <= this.width && box.y + height <= this.height;
      const free = !this.taken.some((b) => overlaps(b, box, 1));
      if (free && inside) {
        chosen = box;
        break;
      }
      if (free && !fallback) fallback = box;
    }
    const box = chosen ?? fallback ?? { x: tip[0] + ux * f - width / 2, y: tip[1] + uy * f - height / 2, width, height };
    this.taken.push(box);
    const el = document.createElementNS(SVG, 'text');
    el.setAttribute('x', String(box.x + 3));
    el.setAttribute('y', String(box.y + f * 0.85 + 2));
    // inline, so no style sheet can make the label smaller than the box it was given
    el.style.fontSize = `${f}px`;
    el.setAttribute('class', cls);
    el.textContent = text;
    svg.append(el);
    return el;
  }
}
