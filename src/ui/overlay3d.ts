/**
 * The 3D view's overlay: the selected point with N, V, L_i, R_i (and H) as
 * labelled arrows, the scene's camera as an eye with its frustum, the light
 * numbers, the axes of the chosen space and the captions of side-by-side
 * views. It reads the state and draws; the view it belongs to handles input.
 */
import { mat4Identity, transformPoint } from '../math/mat4';
import { cameraAxes, viewMatrix } from '../scene/camera-space';
import { normalize, type Vec3 } from '../math/vec3';
import { worldVectors, type ViewCamera } from '../scene/observer';
import { formatNumber, t } from './i18n';
import { edgePoint, fitCaption, LabelPlacer } from './labels';
import type { OverlayPainter } from './overlay-paint';
import { patchChildren } from './patch';
import { enabledIndex, type AppState, type Store } from './state';

const SVG = 'http://www.w3.org/2000/svg';

/** A vector drawn at the point: its direction (unit, world), label, colour class and drawn length. */
interface Arrow {
  dir: Vec3;
  label: string;
  cls: string;
  dash?: string;
  /** the tip can be dragged */
  handle?: 'N' | 'L';
  length: number;
}

/** What the overlay needs of its view. */
export interface OverlayHost {
  readonly canvas: HTMLCanvasElement;
  readonly renderer: { options: { fovY: number } } | null;
  readonly store: Store;
  /** the canvas' size in CSS pixels, without a layout where the view knows it */
  canvasSize(): { width: number; height: number };
  compareDiff: number | null;
  displayCamera(s?: AppState): ViewCamera;
  project(world: ArrayLike<number>, rect?: { width: number; height: number }): [number, number] | null;
  /** the inset in CSS pixels; `cssWidth`: the canvas' CSS width, where the caller has measured it */
  insetRect(cssWidth?: number): { x: number; y: number; width: number; height: number } | null;
  /** a pointer went down on a handle: the tip of N or L, or the eye */
  beginHandleDrag(e: PointerEvent, handle: 'N' | 'L' | 'eye', at: [number, number]): void;
}

/** Whether the view shows the scene camera's own image (the side-by-side views compare that image). */
export function throughCamera(r: AppState['render']): boolean {
  return r.viewpoint === 'camera' || r.compare !== 'none' || r.splitNormals;
}

/** Markup parsed once and cloned into every frame's drawing (lazily: the module loads before any document is needed). */
const parsed = new Map<string, SVGElement>();
function svgFrom(tag: 'defs' | 'g', html: string): SVGElement {
  let t = parsed.get(html);
  if (!t) {
    t = document.createElementNS(SVG, tag);
    t.innerHTML = html;
    parsed.set(html, t);
  }
  return t.cloneNode(true) as SVGElement;
}
/** the arrowhead's marker */
const markerDefs = '<marker id="arrowhead" viewBox="0 0 10 10" refX="8" refY="5" markerUnits="userSpaceOnUse" markerWidth="16" markerHeight="16" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker>';
/** the scene camera's eye, drawn at the origin and moved by a transform */
const eyeGlyph = '<circle r="13"></circle><path class="eye-lid" d="M-10,0 Q0,-10 10,0 Q0,10 -10,0 Z"></path><circle class="eye-pupil" r="3.5"></circle>';

export class Overlay3D {
  /**
   * Each frame is drawn into this detached element and then copied into the page's overlay in
   * place (patch.ts): the page keeps its elements while the arrows move, so a drag restyles and
   * repaints a few attributes instead of building the overlay anew every frame.
   */
  private draft = document.createElementNS(SVG, 'svg');
  /** where each draggable handle is in this frame, in CSS pixels */
  private handleAt = new Map<'N' | 'L' | 'eye', [number, number]>();
  /** what the drawn overlay was drawn from, and its arrows' length: a frame that changed none of it keeps the overlay */
  private drawnFrom = '';
  private drawnLength = 0;
  /** how many times the overlay was built (tests: a frame that changed nothing it shows builds nothing) */
  builds = 0;

  /** paints what the SVG shows onto a canvas (overlay-paint.ts); null while the SVG shows itself */
  painter: OverlayPainter | null = null;

  constructor(private svg: SVGSVGElement, private host: OverlayHost) {
    // one listener for every handle: the elements stay from frame to frame, their positions do not
    svg.addEventListener('pointerdown', (e) => {
      const handle = (e.target as Element).closest?.('[data-handle]')?.getAttribute('data-handle') as 'N' | 'L' | 'eye' | undefined;
      const at = handle ? this.handleAt.get(handle) : undefined;
      if (handle && at) this.host.beginHandleDrag(e, handle, at);
    });
  }

  /** From now on the painter shows the overlay: the next draw paints, even if nothing else changed. */
  usePainter(painter: OverlayPainter): void {
    this.painter = painter;
    this.drawnFrom = '';
  }

  /** Length of the drawn vectors, in world units: a fixed share of the view's height at the point's depth. */
  private arrowLength(s: AppState, P: Vec3, cssHeight: number): number {
    const cam = this.host.displayCamera(s);
    const dist = Math.hypot(cam.eye[0] - P[0], cam.eye[1] - P[1], cam.eye[2] - P[2]);
    // a larger share on a small view (a phone), so a foreshortened vector is still an arrow
    const share = 0.3 * Math.min(1.6, Math.max(1, 400 / Math.max(1, cssHeight)));
    return share * dist * Math.tan((this.host.renderer?.options.fovY ?? 0.8) / 2);
  }

  /** Draws the overlay for the current state; returns the arrows' length in world units. */
  draw(): number {
    const s = this.host.store.state;
    const svg = this.draft;
    // the size once, from the view (no layout): every size read after the overlay's own changes
    // (clientHeight, clientWidth) made the browser lay the page out again, several times a frame
    const r = this.host.canvasSize();
    const presenter = document.body.classList.contains('presenter');
    const inset = this.host.insetRect(r.width);
    // everything the overlay is drawn from: the material (k_d, n, the intensities, …) is not among it,
    // so a slider held on one of them redraws the mesh but leaves the overlay as it is
    const from = JSON.stringify([s.camera, s.observer, s.model, s.point, s.selectedLight, s.lang, s.render,
      s.lights.map((l) => [l.position, l.enabled]), presenter, r.width, r.height, this.host.canvas.width,
      this.host.canvas.height, this.host.renderer?.options.fovY, inset, this.host.compareDiff]);
    if (from === this.drawnFrom) return this.drawnLength;
    this.builds++;
    svg.replaceChildren(svgFrom('defs', markerDefs));
    this.handleAt.clear();
    const viewBox = `0 0 ${r.width} ${r.height}`;
    if (this.svg.getAttribute('viewBox') !== viewBox) this.svg.setAttribute('viewBox', viewBox);
    const labels = new LabelPlacer(r.width, r.height, presenter ? 26 : 17);
    const observer = !throughCamera(s.render);
    const proj = (p: ArrayLike<number>) => this.host.project(p, r);
    // the point and its vectors in world coordinates (N by (M^T)^-1), lit by the scene's eye
    const enabled = s.lights.map((l, i) => ({ l, i })).filter(({ l }) => l.enabled);
    const w = worldVectors({ camera: s.camera, model: s.model, lights: enabled.map(({ l }) => l) }, s.point);
    const P = w.P;
    const len = this.arrowLength(s, P, r.height);
    const arrows = this.arrows(s, w, enabled, len);
    const p0 = proj(P);
    // every mark is blocked before any label is placed: the eye, the light gizmos, arrowheads and shafts
    // no label on the camera's inset: it is an image of its own, with its own caption
    if (inset) labels.blockRect(inset);
    const eyeAt = observer ? this.drawEye(s, proj, len, P) : null;
    if (eyeAt) labels.block(eyeAt[0], eyeAt[1], 15);
    const gizmoAt = s.lights.map((l) => (s.render.gizmos && l.enabled ? proj(l.position) : null));
    for (const q of gizmoAt) if (q) labels.block(q[0], q[1], 8);
    // a light or the eye outside the view is shown at the edge, in its direction from the view's centre
    const centre: [number, number] = [r.width / 2, r.height / 2];
    // (not on the camera's inset, nor so close to it that the arrowhead reaches into it)
    const avoid = inset && { x: inset.x - 12, y: inset.y - 12, width: inset.width + 24, height: inset.height + 24 };
    // a mark behind the viewpoint has no projection: its arrowhead points the way to turn towards it
    const view = viewMatrix(mat4Identity(), this.host.displayCamera(s));
    const behind = (world: ArrayLike<number>) => {
      const c = transformPoint([0, 0, 0], view, [world[0], world[1], world[2]]);
      const l = Math.hypot(c[0], c[1]);
      return l > 0 && Number.isFinite(l) ? edgePoint(centre, [centre[0] + (c[0] / l) * 1e4, centre[1] - (c[1] / l) * 1e4], r.width, r.height, EDGE_MARGIN, avoid) : null;
    };
    const edgeAt = gizmoAt.map((q, i) => (q ? edgePoint(centre, q, r.width, r.height, EDGE_MARGIN, avoid) : s.render.gizmos && s.lights[i].enabled ? behind(s.lights[i].position) : null));
    const eyeEdge = eyeAt ? edgePoint(centre, eyeAt, r.width, r.height, EDGE_MARGIN, avoid) : observer ? behind(s.camera.eye) : null;
    for (const e of [...edgeAt, eyeEdge]) if (e) labels.block(e.at[0] - e.dir[0] * 5, e.at[1] - e.dir[1] * 5, 8);
    if (p0) {
      labels.block(p0[0], p0[1], 9);
      const tips = arrows.map((a) => (a.dir[0] === 0 && a.dir[1] === 0 && a.dir[2] === 0 ? null : proj([P[0] + a.dir[0] * a.length, P[1] + a.dir[1] * a.length, P[2] + a.dir[2] * a.length])));
      for (const tip of tips) {
        if (!tip) continue;
        labels.block(tip[0], tip[1], 9);
        labels.blockLine(p0, tip);
      }
      arrows.forEach((a, idx) => this.drawArrow(a, p0, tips[idx], labels));
      const dot = document.createElementNS(SVG, 'circle');
      dot.setAttribute('cx', String(p0[0]));
      dot.setAttribute('cy', String(p0[1]));
      dot.setAttribute('r', '5');
      dot.classList.add('picked-point');
      svg.append(dot);
    }
    this.drawAxes(s, proj, labels, len);
    this.drawCaptions(s, r);
    // light labels beside the gizmos (numbers, so colour is not the only cue)
    if (s.render.gizmos) {
      gizmoAt.forEach((q, i) => {
        const edge = edgeAt[i];
        if (!q && !edge) return;
        const selected = i === s.selectedLight ? ' selected' : '';
        let text: SVGTextElement;
        if (edge) {
          // an arrowhead at the edge points at the light, its number inside the view beside it
          this.drawEdgeMark(edge, `light-offscreen${selected}`).dataset.light = String(i);
          text = this.placeAtEdge(labels, edge, String(i + 1), `light-label offscreen${selected}`);
        } else text = labels.place(svg, String(i + 1), `light-label${selected}`, null, q!);
        text.setAttribute('data-light', String(i));
      });
    }
    const eyeTexts = [t(s.lang, 'view3d.eyeLabel'), t(s.lang, 'view3d.eyeLabelShort')];
    if (eyeEdge) {
      this.drawEdgeMark(eyeEdge, 'eye-offscreen sym-V');
      this.placeAtEdge(labels, eyeEdge, eyeTexts, 'eye-label offscreen');
    } else if (eyeAt) labels.place(svg, eyeTexts, 'eye-label', null, eyeAt);
    if (inset) this.drawInsetFrame(s, inset, presenter);
    patchChildren(this.svg, [...svg.childNodes]);
    this.painter?.paint(r.width, r.height, presenter);
    this.drawnFrom = from;
    this.drawnLength = len;
    return len;
  }

  /** An arrowhead at the view's edge pointing at a mark outside it. */
  private drawEdgeMark(edge: { at: [number, number]; dir: [number, number] }, cls: string): SVGPolygonElement {
    const [x, y] = edge.at, [ux, uy] = edge.dir;
    const mark = document.createElementNS(SVG, 'polygon');
    mark.setAttribute('points', [[x, y], [x - ux * 11 - uy * 6, y - uy * 11 + ux * 6], [x - ux * 11 + uy * 6, y - uy * 11 - ux * 6]].map((p) => p.join(',')).join(' '));
    mark.setAttribute('class', cls);
    this.draft.append(mark);
    return mark;
  }

  /** The label of a mark outside the view, inside it beside the arrowhead at its edge. */
  private placeAtEdge(labels: LabelPlacer, edge: { at: [number, number]; dir: [number, number] }, text: string | readonly string[], cls: string): SVGTextElement {
    const [x, y] = edge.at, [ux, uy] = edge.dir;
    return labels.place(this.draft, text, cls, [x + ux * 10, y + uy * 10], [x - ux * 11, y - uy * 11]);
  }

  /** N, V, then L_i and R_i of every enabled light (and H of the selected one in Blinn-Phong), with their drawn lengths. */
  private arrows(s: AppState, w: ReturnType<typeof worldVectors>, enabled: ReadonlyArray<{ l: AppState['lights'][number]; i: number }>, len: number): Arrow[] {
    const P = w.P;
    const eye = s.camera.eye;
    const eyeDistance = Math.hypot(eye[0] - P[0], eye[1] - P[1], eye[2] - P[2]);
    const arrows: Arrow[] = [
      { dir: w.N, label: 'N', cls: 'sym-N', handle: 'N', length: len },
      // V and L_i end before the eye and the light they point at
      { dir: w.V, label: 'V', cls: 'sym-V', dash: '2 3', length: Math.min(len, eyeDistance * 0.85) },
    ];
    const many = enabled.length > 1;
    enabled.forEach(({ i }, k) => {
      const sub = many ? String(i + 1) : '';
      const lp = enabled[k].l.position;
      const lightDistance = Math.hypot(lp[0] - P[0], lp[1] - P[1], lp[2] - P[2]);
      arrows.push({ dir: w.L[k], label: `L${sub}`, cls: 'sym-L', handle: i === s.selectedLight ? 'L' : undefined, length: Math.min(len, lightDistance * 0.85) });
      arrows.push({ dir: w.R[k], label: `R${sub}`, cls: 'sym-R', dash: '6 3', length: len });
    });
    if (s.render.reflectionModel === 'blinn') {
      // Blinn-Phong's halfway vector H = (L + V)/|L + V| of the selected light
      const k = enabledIndex(s, s.selectedLight);
      if (k >= 0) {
        const H: Vec3 = [w.L[k][0] + w.V[0], w.L[k][1] + w.V[1], w.L[k][2] + w.V[2]];
        if (normalize(H, H) > 0) arrows.push({ dir: H, label: many ? `H${s.selectedLight + 1}` : 'H', cls: 'sym-H', dash: '1 3', length: len });
      }
    }
    return arrows;
  }

  /** One arrow from the point to its tip: a halo, the arrow, its label, and a handle at the tip of N and the selected L. */
  private drawArrow(a: Arrow, p0: [number, number], tip: [number, number] | null, labels: LabelPlacer): void {
    const svg = this.draft;
    if (!tip) return;
    // a dark halo under each arrow keeps it readable on the highlight without hiding it
    for (const cls of ['arrow-halo', 'arrow']) {
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('x1', String(p0[0]));
      line.setAttribute('y1', String(p0[1]));
      line.setAttribute('x2', String(tip[0]));
      line.setAttribute('y2', String(tip[1]));
      if (cls === 'arrow') {
        line.setAttribute('marker-end', 'url(#arrowhead)');
        line.classList.add('arrow', a.cls);
        line.dataset.vector = a.label;
        if (a.dash) line.setAttribute('stroke-dasharray', a.dash);
      } else line.classList.add('arrow-halo');
      svg.append(line);
    }
    labels.place(svg, a.label, `arrow-label ${a.cls}`, p0, tip);
    if (a.handle) {
      // the tip is a handle: drag it over the sphere of directions around the point
      const h = document.createElementNS(SVG, 'circle');
      h.setAttribute('cx', String(tip[0]));
      h.setAttribute('cy', String(tip[1]));
      h.setAttribute('r', '9');
      h.classList.add('tip-handle', a.cls);
      h.dataset.vector = a.handle;
      h.dataset.handle = a.handle;
      this.handleAt.set(a.handle, tip);
      svg.append(h);
    }
  }

  /** The side-by-side views: what each half shows, in words (not colour alone), a divider, and the largest difference. */
  private drawCaptions(s: AppState, r: { width: number; height: number }): void {
    const svg = this.draft;
    if (s.render.compare !== 'none' && !s.render.splitNormals) {
      const left = s.render.shading === 'flat' ? 'Flat' : s.render.shading === 'gouraud' ? 'Gouraud' : 'Phong';
      const leftName = s.render.compare === 'blinn' ? (s.render.reflectionModel === 'blinn' ? 'Blinn-Phong' : 'Phong (R·V)') : left;
      this.drawSplit(leftName, s.render.compare === 'gouraud' ? 'Gouraud' : 'Blinn-Phong', r);
      if (this.host.compareDiff !== null) {
        // the largest difference over the camera's image
        const diff = document.createElementNS(SVG, 'text');
        diff.setAttribute('x', String(r.width / 2));
        diff.setAttribute('y', '44');
        diff.setAttribute('text-anchor', 'middle');
        diff.classList.add('split-label', 'compare-diff');
        diff.dataset.value = String(this.host.compareDiff);
        diff.textContent = t(s.lang, 'view3d.compareDiff', { value: formatNumber(this.host.compareDiff, s.lang, 1) });
        svg.append(diff);
      }
    }
    if (s.render.splitNormals) {
      this.drawSplit(t(s.lang, 'view3d.splitWrong'), t(s.lang, 'view3d.splitRight'), r);
    }
  }

  /** The frame and caption of the camera's own image, inset in the lower right. */
  private drawInsetFrame(s: AppState, inset: { x: number; y: number; width: number; height: number }, presenter: boolean): void {
    const svg = this.draft;
    const frame = document.createElementNS(SVG, 'rect');
    frame.setAttribute('x', String(inset.x));
    frame.setAttribute('y', String(inset.y));
    frame.setAttribute('width', String(inset.width));
    frame.setAttribute('height', String(inset.height));
    frame.classList.add('inset-frame');
    svg.append(frame);
    const fit = fitCaption([t(s.lang, 'view3d.insetLabel'), t(s.lang, 'view3d.insetLabelShort')], inset.width - 2 * INSET_CAPTION_MARGIN, presenter ? 22 : 13);
    if (fit) {
      const caption = document.createElementNS(SVG, 'text');
      caption.setAttribute('x', String(inset.x + INSET_CAPTION_MARGIN));
      caption.setAttribute('y', String(inset.y + fit.fontSize * 1.2));
      caption.classList.add('inset-label');
      // inline, like the arrow labels: the size the caption was fitted at is the size drawn
      caption.style.fontSize = `${fit.fontSize}px`;
      caption.textContent = fit.text;
      svg.append(caption);
    }
  }

  /** The two captions of a side-by-side view and the line between its halves. */
  private drawSplit(leftText: string, rightText: string, r: { width: number; height: number }): void {
    for (const [x, text, anchor] of [[8, leftText, 'start'], [r.width - 8, rightText, 'end']] as const) {
      const label = document.createElementNS(SVG, 'text');
      label.setAttribute('x', String(x));
      label.setAttribute('y', '22');
      label.setAttribute('text-anchor', anchor);
      label.classList.add('split-label');
      label.textContent = text;
      this.draft.append(label);
    }
    const divider = document.createElementNS(SVG, 'line');
    divider.setAttribute('x1', String(r.width / 2));
    divider.setAttribute('x2', String(r.width / 2));
    divider.setAttribute('y1', '0');
    divider.setAttribute('y2', String(r.height));
    divider.classList.add('split-divider');
    this.draft.append(divider);
  }

  /** The scene's camera as an object: an eye with a small view frustum, a dashed line to the point, draggable. */
  private drawEye(s: AppState, proj: (p: ArrayLike<number>) => [number, number] | null, len: number, P: Vec3): [number, number] | null {
    const svg = this.draft;
    const { eye, target, up } = s.camera;
    const e = proj(eye);
    const p = proj(P);
    if (e && p) {
      const ray = document.createElementNS(SVG, 'line');
      ray.setAttribute('x1', String(p[0]));
      ray.setAttribute('y1', String(p[1]));
      ray.setAttribute('x2', String(e[0]));
      ray.setAttribute('y2', String(e[1]));
      ray.classList.add('eye-ray', 'sym-V');
      svg.append(ray);
    }
    // the frustum: the camera looks down its −z axis; corners at a depth of 0.8 arrow lengths
    const { right, up: upv, back } = cameraAxes(viewMatrix(mat4Identity(), { eye, target, up }));
    const depth = len * 0.8, tan = Math.tan((this.host.renderer?.options.fovY ?? 0.8) / 2);
    const aspect = this.host.canvas.width / Math.max(1, this.host.canvas.height);
    const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([a, b]) => proj([0, 1, 2].map((k) => eye[k] - back[k] * depth + right[k] * a * depth * tan * aspect + upv[k] * b * depth * tan)));
    if (e && corners.every((c) => c)) {
      const path = document.createElementNS(SVG, 'path');
      const c = corners as Array<[number, number]>;
      path.setAttribute('d', `M${c.map((q) => q.join(',')).join(' L')} Z ${c.map((q) => `M${e[0]},${e[1]} L${q[0]},${q[1]}`).join(' ')}`);
      path.classList.add('eye-frustum');
      svg.append(path);
    }
    if (!e) return null;
    const g = svgFrom('g', eyeGlyph);
    g.classList.add('eye-handle', 'sym-V');
    g.dataset.handle = 'eye';
    g.setAttribute('transform', `translate(${e[0]},${e[1]})`);
    this.handleAt.set('eye', e);
    svg.append(g);
    return e;
  }

  /** Axes of the chosen space: object (M's columns at M·0), world, or camera (at the eye, the origin of camera coordinates). */
  private drawAxes(s: AppState, proj: (p: ArrayLike<number>) => [number, number] | null, labels: LabelPlacer, len: number): void {
    if (s.render.axes === 'none') return;
    let origin: number[] = [0, 0, 0];
    let axes: number[][] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    let names = ['x', 'y', 'z'];
    if (s.render.axes === 'object') {
      origin = transformPoint([0, 0, 0], s.model, [0, 0, 0]) as number[];
      axes = [0, 1, 2].map((c) => [s.model[c * 4], s.model[c * 4 + 1], s.model[c * 4 + 2]]);
      names = ['x_obj', 'y_obj', 'z_obj'];
    } else if (s.render.axes === 'camera') {
      origin = [...s.camera.eye];
      // the rows of View's rotation are the camera axes in world coordinates, drawn at the arrows' length
      const { right, up, back } = cameraAxes(viewMatrix(mat4Identity(), s.camera));
      axes = [right, up, back].map((a) => [a[0] * len, a[1] * len, a[2] * len]);
      names = ['x_cam', 'y_cam', 'z_cam'];
    } else names = ['x_welt', 'y_welt', 'z_welt'];
    const o = proj(origin);
    if (!o) return;
    const colours = ['#e53935', '#43a047', '#1e88e5'];
    axes.forEach((a, i) => {
      const tip = proj([origin[0] + a[0], origin[1] + a[1], origin[2] + a[2]]);
      if (!tip) return;
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('x1', String(o[0]));
      line.setAttribute('y1', String(o[1]));
      line.setAttribute('x2', String(tip[0]));
      line.setAttribute('y2', String(tip[1]));
      line.setAttribute('stroke', colours[i]);
      line.setAttribute('stroke-width', '2.5');
      line.classList.add('axis-line');
      this.draft.append(line);
      labels.place(this.draft, names[i], 'axis-label', o, tip);
    });
  }

}

/** Distance from the view's edge of the marks for lights outside it, CSS pixels. */
const EDGE_MARGIN = 4;

/** Space between the inset's frame and its caption, CSS pixels. */
const INSET_CAPTION_MARGIN = 6;
