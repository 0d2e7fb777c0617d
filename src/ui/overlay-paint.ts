/**
 * The 3D view's overlay painted by the CPU into a 2D canvas.
 *
 * The overlay stays an SVG (overlay3d.ts builds and patches it; its handles
 * take the pointer, tests and layout read its elements), but made
 * transparent, and this painter draws what it shows: every line, arrowhead,
 * circle, polygon, path and text, with the styles the page's CSS gives them.
 * Why: where the browser rasterises the page on the GPU and the GPU is
 * SwiftShader, painting the SVG took the overlay's whole layer through the
 * rasteriser again on every frame of a drag, and it shares the GPU process's
 * one thread with the 3D view's own frames; the teapot's light drag made
 * frames of 35–47 ms on average with the SVG painted and 24–28 ms with it
 * transparent (docs/performance.md). A canvas read back by the CPU
 * (`willReadFrequently`) is drawn by Skia on the main thread, about a
 * millisecond here, and handed to the compositor as an image.
 *
 * Styles are read with getComputedStyle once per kind of element (its tag,
 * classes, inline style and presentation attributes, and presenter mode),
 * not per frame, so that painting does not make the browser restyle.
 */

/** What the painter needs of an element's computed style. */
interface PaintStyle {
  fill: string | null;
  stroke: string | null;
  strokeWidth: number;
  fillOpacity: number;
  strokeOpacity: number;
  dash: number[];
  cap: CanvasLineCap;
  join: CanvasLineJoin;
  miterLimit: number;
  /** paint-order: stroke, as the labels' halos are drawn under their fill */
  strokeFirst: boolean;
  font: string;
  fontSize: number;
  align: CanvasTextAlign;
  underline: boolean;
  hidden: boolean;
}

/** A computed fill or stroke as a canvas colour; null where nothing is drawn. */
function paintColour(value: string): string | null {
  return value === 'none' || value === '' || value === 'transparent' ? null : value;
}

function readStyle(el: Element): PaintStyle {
  const c = getComputedStyle(el);
  const anchor = c.getPropertyValue('text-anchor');
  const dash = c.getPropertyValue('stroke-dasharray');
  return {
    fill: paintColour(c.getPropertyValue('fill')),
    stroke: paintColour(c.getPropertyValue('stroke')),
    strokeWidth: parseFloat(c.getPropertyValue('stroke-width')) || 0,
    fillOpacity: (parseFloat(c.getPropertyValue('fill-opacity')) || 0) * (parseFloat(c.opacity) || 0),
    strokeOpacity: (parseFloat(c.getPropertyValue('stroke-opacity')) || 0) * (parseFloat(c.opacity) || 0),
    dash: dash === 'none' ? [] : dash.split(/[\s,]+/).map(parseFloat).filter((x) => Number.isFinite(x)),
    cap: c.getPropertyValue('stroke-linecap') as CanvasLineCap,
    join: (c.getPropertyValue('stroke-linejoin') === 'round' ? 'round' : c.getPropertyValue('stroke-linejoin') === 'bevel' ? 'bevel' : 'miter'),
    // SVG's default is 4 (canvas' 10 draws spikes at the letters' sharp corners)
    miterLimit: parseFloat(c.getPropertyValue('stroke-miterlimit')) || 4,
    strokeFirst: c.getPropertyValue('paint-order').startsWith('stroke'),
    font: `${c.fontStyle} ${c.fontWeight} ${c.fontSize} ${c.fontFamily}`,
    fontSize: parseFloat(c.fontSize) || 16,
    align: anchor === 'middle' ? 'center' : anchor === 'end' ? 'right' : 'left',
    underline: c.textDecorationLine.includes('underline'),
    hidden: c.display === 'none' || c.visibility === 'hidden',
  };
}

const num = (el: Element, name: string) => parseFloat(el.getAttribute(name) ?? '') || 0;

export class OverlayPainter {
  private readonly ctx: CanvasRenderingContext2D | null;
  private readonly styles = new Map<string, PaintStyle>();
  /** how many times the overlay was painted (tests: once per change of the overlay, not per frame) */
  paints = 0;

  constructor(private readonly svg: SVGSVGElement, readonly canvas: HTMLCanvasElement) {
    this.ctx = canvas.getContext('2d', { willReadFrequently: true });
  }

  /** Whether the painter can draw (a browser without a 2D context keeps the SVG visible). */
  get available(): boolean {
    return this.ctx !== null;
  }

  /** Paints the SVG's current content over a view of width × height CSS pixels. */
  paint(width: number, height: number, presenter: boolean): void {
    const ctx = this.ctx;
    if (!ctx) return;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(width * dpr)), h = Math.max(1, Math.round(height * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const children = this.svg.children;
    for (let i = 0; i < children.length; i++) this.paintElement(ctx, children[i], presenter ? 'p' : '-');
    this.paints++;
  }

  /** The element's style, read once per kind of element. */
  private style(el: Element, scope: string): PaintStyle {
    const key = `${scope}|${el.tagName}|${el.getAttribute('class') ?? ''}|${el.getAttribute('style') ?? ''}|${el.getAttribute('stroke') ?? ''}|${el.getAttribute('stroke-width') ?? ''}|${el.getAttribute('stroke-dasharray') ?? ''}|${el.getAttribute('text-anchor') ?? ''}`;
    let s = this.styles.get(key);
    if (!s) {
      // font sizes fitted to the view make new kinds as the window is resized: keep the cache bounded
      if (this.styles.size > 500) this.styles.clear();
      s = readStyle(el);
      this.styles.set(key, s);
    }
    return s;
  }

  private paintElement(ctx: CanvasRenderingContext2D, el: Element, scope: string): void {
    const tag = el.tagName;
    if (tag === 'defs' || tag === 'marker') return;
    const s = this.style(el, scope);
    if (s.hidden) return;
    if (tag === 'g') {
      // the eye: a group moved by translate(x,y); its children's styles depend on their place in it
      const m = /translate\(\s*([-\d.e+]+)[ ,]+([-\d.e+]+)\s*\)/.exec(el.getAttribute('transform') ?? '');
      ctx.save();
      if (m) ctx.translate(parseFloat(m[1]), parseFloat(m[2]));
      const children = el.children;
      for (let i = 0; i < children.length; i++) this.paintElement(ctx, children[i], `${scope}>${el.getAttribute('class') ?? ''}#${i}`);
      ctx.restore();
      return;
    }
    if (tag === 'text') {
      this.paintText(ctx, el, s);
      return;
    }
    const path = new Path2D();
    let closed = true;
    if (tag === 'line') {
      path.moveTo(num(el, 'x1'), num(el, 'y1'));
      path.lineTo(num(el, 'x2'), num(el, 'y2'));
      closed = false;
    } else if (tag === 'circle') {
      path.arc(num(el, 'cx'), num(el, 'cy'), num(el, 'r'), 0, 2 * Math.PI);
    } else if (tag === 'rect') {
      path.rect(num(el, 'x'), num(el, 'y'), num(el, 'width'), num(el, 'height'));
    } else if (tag === 'polygon') {
      const p = (el.getAttribute('points') ?? '').trim().split(/[\s,]+/).map(parseFloat);
      for (let i = 0; i + 1 < p.length; i += 2) {
        if (i === 0) path.moveTo(p[i], p[i + 1]);
        else path.lineTo(p[i], p[i + 1]);
      }
      path.closePath();
    } else if (tag === 'path') {
      path.addPath(new Path2D(el.getAttribute('d') ?? ''));
    } else return;
    if (closed && s.fill && s.fillOpacity > 0) {
      ctx.globalAlpha = s.fillOpacity;
      ctx.fillStyle = s.fill;
      ctx.fill(path);
    }
    if (s.stroke && s.strokeWidth > 0 && s.strokeOpacity > 0) {
      ctx.globalAlpha = s.strokeOpacity;
      ctx.strokeStyle = s.stroke;
      ctx.lineWidth = s.strokeWidth;
      ctx.lineCap = s.cap;
      ctx.lineJoin = s.join;
      ctx.miterLimit = s.miterLimit;
      ctx.setLineDash(s.dash);
      ctx.stroke(path);
      ctx.setLineDash([]);
    }
    ctx.globalAlpha = 1;
    if (tag === 'line' && s.stroke && el.getAttribute('marker-end')) this.paintArrowhead(ctx, el, s.stroke);
  }

  /**
   * overlay3d.ts's arrowhead marker: the triangle (0,0) (10,5) (0,10) of a 10×10 box drawn at
   * 16×16 user units with its point (8,5) on the line's end, turned along the line, filled in the
   * line's stroke colour (fill="context-stroke").
   */
  private paintArrowhead(ctx: CanvasRenderingContext2D, el: Element, colour: string): void {
    const x1 = num(el, 'x1'), y1 = num(el, 'y1'), x2 = num(el, 'x2'), y2 = num(el, 'y2');
    const l = Math.hypot(x2 - x1, y2 - y1);
    // orient="auto" on a line of zero length points along +x
    const ux = l > 0 ? (x2 - x1) / l : 1, uy = l > 0 ? (y2 - y1) / l : 0;
    const at = (a: number, b: number): [number, number] => [x2 + ux * a - uy * b, y2 + uy * a + ux * b];
    const k = 1.6;
    ctx.beginPath();
    ctx.moveTo(...at(-8 * k, -5 * k));
    ctx.lineTo(...at(2 * k, 0));
    ctx.lineTo(...at(-8 * k, 5 * k));
    ctx.closePath();
    ctx.fillStyle = colour;
    ctx.fill();
  }

  private paintText(ctx: CanvasRenderingContext2D, el: Element, s: PaintStyle): void {
    const text = el.textContent ?? '';
    if (!text) return;
    const x = num(el, 'x'), y = num(el, 'y');
    ctx.font = s.font;
    ctx.textAlign = s.align;
    ctx.textBaseline = 'alphabetic';
    // the selected light's number is underlined (a cue beside its colour), halo and all
    let underline: [number, number, number, number] | null = null;
    if (s.underline) {
      const width = ctx.measureText(text).width;
      const left = s.align === 'center' ? x - width / 2 : s.align === 'right' ? x - width : x;
      underline = [left, y + s.fontSize * 0.12, width, Math.max(1, s.fontSize * 0.08)];
    }
    const strokeIt = () => {
      if (!s.stroke || s.strokeWidth <= 0 || s.strokeOpacity <= 0) return;
      ctx.globalAlpha = s.strokeOpacity;
      ctx.strokeStyle = s.stroke;
      ctx.lineWidth = s.strokeWidth;
      ctx.lineJoin = s.join;
      ctx.miterLimit = s.miterLimit;
      ctx.strokeText(text, x, y);
      if (underline) ctx.strokeRect(...underline);
    };
    const fillIt = () => {
      if (!s.fill || s.fillOpacity <= 0) return;
      ctx.globalAlpha = s.fillOpacity;
      ctx.fillStyle = s.fill;
      ctx.fillText(text, x, y);
      if (underline) ctx.fillRect(...underline);
    };
    if (s.strokeFirst) {
      strokeIt();
      fillIt();
    } else {
      fillIt();
      strokeIt();
    }
    ctx.globalAlpha = 1;
  }
}
