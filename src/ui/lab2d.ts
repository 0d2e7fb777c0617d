/**
 * The 2D vector lab: the plane through the selected point spanned by N and
 * the selected light's L, in world coordinates. N, the light and the eye are
 * draggable (mouse, touch, arrow keys); R is drawn with the lecture's
 * construction on request, and both R formulas are shown with the numbers.
 */
import { mat4Identity, transformPoint } from '../math/mat4';
import { cross, dot, negate, normalize, scale, subtract, type Vec3 } from '../math/vec3';
import { cameraAxes, directionToWorld, viewMatrix } from '../scene/camera-space';
import type { SolvedPoint } from '../scene/solve';
import { formatNumber, t } from './i18n';
import { enabledIndex, type AppState, type Store } from './state';
import { LabelPlacer } from './labels';
import { patchChildren } from './patch';
import { el, setText, SVG } from './svg';
import { plotNodes, readoutNodes, reflectionSteps } from './lab2d-numbers';
import { moveInPlane, placeInPlane, rotateNormalInPlane, setNormalInPlane, type Basis } from './lab2d-input';

const W = 440, H = 300, CX = 220, CY = 205, U = 105;


/** How the figure draws: an arrow from a point (default: the surface point), a direction into the lab's plane, a tip's place. */
interface LabDraw {
  arrow: (v: [number, number], cls: string, label: string, len?: number, dash?: string, from?: [number, number]) => [number, number];
  dir2: (v: ArrayLike<number>) => [number, number];
  at: (v: [number, number], len?: number) => [number, number];
}

/** A camera-space vector of the solution back in world coordinates, where the lab draws. */
const toWorld = (view: ArrayLike<number>, v: readonly number[]): Vec3 => directionToWorld([0, 0, 0], view as number[], v as Vec3);

/** The unit circle (every drawn direction has length 1) and the surface through the point, perpendicular to N (n2 in the drawing). */
function drawPlane(svg: SVGSVGElement, n2: [number, number]): void {
  const defs = el('defs', {}, svg);
  defs.innerHTML = '<marker id="lab-head" viewBox="0 0 10 10" refX="8" refY="5" markerUnits="userSpaceOnUse" markerWidth="14" markerHeight="14" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker>';
  el('circle', { cx: CX, cy: CY, r: U, class: 'unit-circle' }, svg);
  const t2: [number, number] = [n2[1], -n2[0]];
  el('line', { x1: CX - t2[0] * 200, y1: CY + t2[1] * 200, x2: CX + t2[0] * 200, y2: CY - t2[1] * 200, class: 'surface' }, svg);
  const hatch = el('g', { class: 'surface-hatch' }, svg);
  for (let i = -9; i <= 9; i++) {
    const x = CX + t2[0] * i * 20, y = CY - t2[1] * i * 20;
    el('line', { x1: x, y1: y, x2: x - n2[0] * 10 - t2[0] * 8, y2: y + n2[1] * 10 + t2[1] * 8 }, hatch);
  }
}

export class Lab2D {
  readonly svg: SVGSVGElement;
  private readouts: HTMLElement;
  private note: HTMLElement;
  private steps: HTMLElement;
  private plots: HTMLElement;
  private constructionBox: HTMLInputElement;
  private basis: Basis | null = null;
  private basisKey = '';
  private dragging: 'N' | 'light' | 'eye' | null = null;
  private focusAfterDrag: string | null = null;
  private last: { state: AppState; point: SolvedPoint | null } | null = null;
  /** the drawing of this frame, built detached and then patched into the page's SVG (only changed attributes and text touch the page) */
  private draft: SVGSVGElement = document.createElementNS(SVG, 'svg');
  /** the drawing's place on the page, read once when a drag starts (reading it per move forced a layout of the changed page) */
  private dragRect: DOMRect | null = null;
  /** where this frame's handles and angle labels are (kept free of arrow labels) */
  private handleSpots: Array<[number, number]> = [];
  private angleSpots: Array<[number, number]> = [];

  constructor(container: HTMLElement, private store: Store) {
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    this.svg.classList.add('lab2d');
    this.svg.setAttribute('role', 'group');
    const options = document.createElement('label');
    options.className = 'check';
    this.constructionBox = document.createElement('input');
    this.constructionBox.type = 'checkbox';
    this.constructionBox.id = 'lab-construction';
    this.constructionBox.addEventListener('change', () => this.redraw());
    const span = document.createElement('span');
    options.append(this.constructionBox, span);
    this.readouts = document.createElement('dl');
    this.readouts.className = 'readouts';
    this.note = document.createElement('p');
    this.note.className = 'out-of-plane';
    const readoutsBox = document.createElement('div');
    readoutsBox.className = 'readouts-box';
    readoutsBox.append(this.readouts, this.note);
    this.plots = document.createElement('div');
    this.plots.className = 'plots';
    this.steps = document.createElement('div');
    this.steps.className = 'r-steps';
    const drawing = document.createElement('div');
    drawing.className = 'lab-drawing';
    drawing.append(options, this.svg);
    container.append(drawing, readoutsBox, this.plots, this.steps);
    // handles are found by delegation: the page keeps its handle elements across frames, the draft's copies have no listeners
    this.svg.addEventListener('pointerdown', (e) => {
      const g = (e.target as Element).closest?.('g.handle') as SVGGElement | null;
      const name = g?.dataset.handle as 'N' | 'light' | 'eye' | undefined;
      if (!g || !name) return;
      e.preventDefault();
      this.dragging = name;
      this.dragRect = this.svg.getBoundingClientRect();
      this.svg.setPointerCapture(e.pointerId);
      g.focus();
    });
    this.svg.addEventListener('keydown', (e) => {
      const g = (e.target as Element).closest?.('g.handle') as SVGGElement | null;
      const name = g?.dataset.handle as 'N' | 'light' | 'eye' | undefined;
      if (name) this.onKey(name, e);
    });
    this.svg.addEventListener('pointermove', (e) => this.onMove(e));
    this.svg.addEventListener('pointerup', () => this.endDrag());
    this.svg.addEventListener('pointercancel', () => this.endDrag());
  }

  private endDrag(): void {
    this.dragging = null;
    this.dragRect = null;
    // focus moves back to the dragged handle once, not in every frame of the drag (focus() forces a layout)
    if (this.focusAfterDrag) (this.svg.querySelector(`[data-handle="${this.focusAfterDrag}"]`) as SVGElement | null)?.focus();
    this.focusAfterDrag = null;
  }

  private redraw(): void {
    if (this.last) this.render(this.last.state, this.last.point);
  }

  /** Screen position of a world point in the lab's plane. */
  private toScreen(b: Basis, world: readonly number[]): [number, number] {
    const d = subtract([0, 0, 0], world as Vec3, b.P);
    return [CX + dot(d, b.e1) * b.scale, CY - dot(d, b.e2) * b.scale];
  }

  private ensureBasis(s: AppState, p: SolvedPoint, view: number[]): Basis {
    const P = transformPoint([0, 0, 0], s.model, s.point.position) as Vec3;
    const N = toWorld(view, p.N);
    const k = enabledIndex(s, s.selectedLight);
    const L = k >= 0 && p.lights[k] ? toWorld(view, p.lights[k].L) : toWorld(view, p.V);
    const lightPos = k >= 0 ? s.lights[s.selectedLight].position : s.camera.eye;
    const dist = Math.max(Math.hypot(...subtract([0, 0, 0], lightPos, P)), Math.hypot(...subtract([0, 0, 0], s.camera.eye, P)), 1e-9);
    // keep the basis while dragging within the plane; build a new one when the plane changes
    const e3: Vec3 = [0, 0, 0];
    const planeOk = normalize(e3, cross(e3, L, N)) > 1e-6;
    // seen from the camera's side of the plane, as the camera sees it (and as on the slides: x right, y up,
    // z towards the viewer), so the drawing is never the mirror image of its numbers
    const { back: towardViewer, right: cameraRight } = cameraAxes(view);
    if (planeOk) {
      const facing = dot(e3, towardViewer);
      const e1probe = cross([0, 0, 0], N, e3);
      if (facing < -1e-9 || (Math.abs(facing) <= 1e-9 && dot(e1probe, cameraRight) < 0)) negate(e3, e3);
    }
    const key = `${s.point.position.join()}|${s.selectedLight}|${planeOk ? e3.map((x) => x.toFixed(6)).join() : 'none'}`;
    if (this.basis && (this.dragging || key === this.basisKey)) {
      this.basis.P = P;
      if (!this.dragging) this.basis.scale = (U * 1.45) / dist;
      return this.basis;
    }
    this.basisKey = key;
    const e2: Vec3 = [N[0], N[1], N[2]];
    if (!(Math.hypot(...e2) > 0)) e2[1] = 1;
    const e1: Vec3 = [0, 0, 0];
    if (planeOk) normalize(e1, cross(e1, e2, e3));
    else {
      const ref: Vec3 = Math.abs(e2[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
      normalize(e1, subtract(e1, ref, scale([0, 0, 0], e2, dot(ref, e2))));
    }
    const e3b = cross([0, 0, 0], e1, e2);
    this.basis = { e1, e2, e3: e3b, P, scale: (U * 1.45) / dist };
    return this.basis;
  }

  render(s: AppState, p: SolvedPoint | null): void {
    this.last = { state: s, point: p };
    const lang = s.lang;
    setText(this.svg, 'aria-label', t(lang, 'lab.label'));
    setText(this.constructionBox.nextElementSibling as HTMLElement, null, t(lang, 'lab.construction'));
    const active = document.activeElement;
    const focused = active && this.svg.contains(active) ? active.getAttribute('data-handle') : null;
    const svg = this.draft;
    svg.replaceChildren();
    if (!p) {
      this.svg.replaceChildren();
      return;
    }
    const view = viewMatrix(mat4Identity(), s.camera) as number[];
    const b = this.ensureBasis(s, p, view);
    const k = enabledIndex(s, s.selectedLight);
    const term = k >= 0 ? p.lights[k] : undefined;
    const N = toWorld(view, p.N), V = toWorld(view, p.V);
    const L = term ? toWorld(view, term.L) : null;
    const R = term ? toWorld(view, term.R) : null;
    const dir2 = (v: ArrayLike<number>): [number, number] => [dot(v as Vec3, b.e1), dot(v as Vec3, b.e2)];
    const at = (v: [number, number], len = U): [number, number] => [CX + v[0] * len, CY - v[1] * len];

    const n2 = dir2(N);
    drawPlane(svg, n2);

    // labels are placed after every line, arc and handle is down, so that none lies on another or on a mark
    this.handleSpots.length = 0;
    this.angleSpots.length = 0;
    const labels = new LabelPlacer(W, H, 17);
    const pending: Array<{ label: string; cls: string; from: [number, number]; end: [number, number]; size: number }> = [];
    labels.block(CX, CY, 6);
    const arrow = (v: [number, number], cls: string, label: string, len = U, dash?: string, from: [number, number] = [CX, CY]) => {
      const end: [number, number] = [from[0] + v[0] * len, from[1] - v[1] * len];
      const line = el('line', { x1: from[0], y1: from[1], x2: end[0], y2: end[1], class: `arrow sym ${cls}`, 'marker-end': 'url(#lab-head)' }, svg);
      if (dash) line.setAttribute('stroke-dasharray', dash);
      labels.block(end[0], end[1], 7);
      labels.blockLine(from, end, 3);
      if (label) pending.push({ label, cls, from, end, size: cls === 'construction' ? 13 : 17 });
      return end;
    };
    const sub = s.lights.filter((l) => l.enabled).length > 1 ? String(s.selectedLight + 1) : '';
    if (L && R && term) this.drawLightVectors({ arrow, dir2, at }, N, V, L, R, term, term.H ? toWorld(view, term.H) : null, sub);
    arrow(n2, 'sym-N', 'N');
    arrow(dir2(V), 'sym-V', 'V', U, '2 3');
    el('circle', { cx: CX, cy: CY, r: 4, class: 'lab-point' }, svg);

    this.drawHandles(s, b, at(n2, U), k >= 0);
    for (const [x, y] of this.handleSpots) labels.block(x, y, 12);
    for (const [x, y] of this.angleSpots) labels.block(x + 4, y - 4, 7);
    for (const p of pending) labels.place(svg, p.label, `arrow-label sym ${p.cls}`, p.from, p.end, p.size);
    patchChildren(this.svg, [...svg.childNodes]);
    patchChildren(this.readouts, readoutNodes(s, p, term));
    // how far V leaves the lab's plane: the drawing shows its projection
    setText(this.note, null, t(lang, 'lab.outOfPlane', { value: formatNumber(dot(V, b.e3), lang, 3) }));
    patchChildren(this.plots, term ? plotNodes(s, term) : []);
    patchChildren(this.steps, L ? reflectionSteps(lang, N, L) : []);
    this.restoreFocus(focused);
  }

  /** The handles: the selected light (when one is on), the eye, the tip of N. */
  private drawHandles(s: AppState, b: Basis, tipN: [number, number], light: boolean): void {
    const lang = s.lang;
    if (light) this.handle('light', this.toScreen(b, s.lights[s.selectedLight].position), t(lang, 'lab.handleLight', { light: s.selectedLight + 1 }), 'sym-L', String(s.selectedLight + 1));
    this.handle('eye', this.toScreen(b, s.camera.eye), t(lang, 'lab.handleEye'), 'sym-V', 'eye');
    this.handle('N', tipN, t(lang, 'lab.handleN'), 'sym-N', '');
  }

  /** A handle that was replaced (the drawing changed its shape) gets the focus back; during a drag, once it ends. */
  private restoreFocus(focused: string | null): void {
    if (!focused || this.svg.contains(document.activeElement)) return;
    if (this.dragging) this.focusAfterDrag = focused;
    else (this.svg.querySelector(`[data-handle="${focused}"]`) as SVGElement | null)?.focus();
  }

  /** The selected light's L and R (H in Blinn-Phong), the angle arcs θ, θ and α, and on request the construction of R = N·cos θ + S. */
  private drawLightVectors(d: LabDraw, N: Vec3, V: Vec3, L: Vec3, R: Vec3, term: SolvedPoint['lights'][number], H: Vec3 | null, sub: string): void {
    const { arrow, dir2, at } = d;
    const n2 = dir2(N);
    const cos = term.NdotL;
    // angle arcs: θ between N and L, θ between N and R, α between R and V
    this.arc(dir2(N), dir2(L), 34, 'θ', 'angle sym sym-L');
    this.arc(dir2(N), dir2(R), 44, 'θ', 'angle sym sym-R');
    this.arc(dir2(R), dir2(V), 58, 'α', 'angle sym sym-V');
    if (this.constructionBox.checked) {
      const nc: [number, number] = [n2[0] * cos, n2[1] * cos];
      const ncEnd = arrow(nc, 'construction', 'N·cosθ', U, '3 3');
      const Sv = dir2(subtract([0, 0, 0], scale([0, 0, 0], N, cos), L));
      arrow(Sv, 'construction', 'S', U, '3 3', at(dir2(L)));
      arrow(Sv, 'construction', 'S', U, '3 3', ncEnd);
    }
    arrow(dir2(L), 'sym-L', `L${sub}`);
    arrow(dir2(R), 'sym-R', `R${sub}`, U, '7 4');
    // Blinn-Phong: the half vector H between L and V, whose angle to N sets the highlight
    if (H) arrow(dir2(H), 'sym-H', `H${sub}`, U, '1 3');
  }

  private arc(a: [number, number], c: [number, number], r: number, label: string, cls: string): void {
    const a1 = Math.atan2(a[1], a[0]), a2 = Math.atan2(c[1], c[0]);
    let d = a2 - a1;
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    if (Math.abs(d) < 1e-3 || !Number.isFinite(d)) return;
    const p1 = [CX + Math.cos(a1) * r, CY - Math.sin(a1) * r], p2 = [CX + Math.cos(a2) * r, CY - Math.sin(a2) * r];
    el('path', { d: `M${p1[0]},${p1[1]} A${r},${r} 0 0 ${d > 0 ? 0 : 1} ${p2[0]},${p2[1]}`, class: cls, fill: 'none' }, this.draft);
    const mid = a1 + d / 2;
    const x = CX + Math.cos(mid) * (r + 10) - 4, y = CY - Math.sin(mid) * (r + 10) + 4;
    this.angleSpots.push([x, y]);
    const tx = el('text', { x, y, class: `angle-label ${cls}` }, this.draft);
    tx.textContent = label;
  }

  private handle(name: 'N' | 'light' | 'eye', pos: [number, number], label: string, cls: string, text: string): void {
    const x = Math.max(12, Math.min(W - 12, pos[0])), y = Math.max(12, Math.min(H - 12, pos[1]));
    this.handleSpots.push([x, y]);
    // a slider whose value is the handle's direction in the drawing (degrees from the surface), as a screen reader reads it
    const angle = Math.round((Math.atan2(CY - pos[1], pos[0] - CX) * 180) / Math.PI);
    const g = el('g', { class: `handle ${cls}`, tabindex: 0, role: 'slider', 'aria-label': label, 'aria-valuemin': -180, 'aria-valuemax': 180, 'aria-valuenow': angle, 'aria-valuetext': `${angle}°`, 'data-handle': name, transform: `translate(${x},${y})` }, this.draft);
    el('circle', { r: 11 }, g);
    if (text === 'eye') {
      // an eye: lid outline and pupil
      el('path', { d: 'M-8,0 Q0,-8 8,0 Q0,8 -8,0 Z', class: 'eye-lid' }, g);
      el('circle', { r: 2.6, class: 'eye-pupil' }, g);
    } else if (text) {
      const tx = el('text', { y: 5, 'text-anchor': 'middle' }, g);
      tx.textContent = text;
    }
  }

  private onKey(name: 'N' | 'light' | 'eye', e: KeyboardEvent): void {
    const big = e.shiftKey;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const m = moves[e.key];
    if (!m) return;
    e.preventDefault();
    if (name === 'N') {
      const deg = (big ? 5 : 1) * (m[0] !== 0 ? -m[0] : m[1]);
      if (this.basis) rotateNormalInPlane(this.store, this.basis, (deg * Math.PI) / 180);
    } else {
      const step = big ? 0.25 : 0.05;
      if (this.basis) moveInPlane(this.store, this.basis, name, m[0] * step, m[1] * step);
    }
  }

  private onMove(e: PointerEvent): void {
    if (!this.dragging || !this.basis) return;
    const r = this.dragRect ?? this.svg.getBoundingClientRect();
    const x = ((e.clientX - r.left) / r.width) * W, y = ((e.clientY - r.top) / r.height) * H;
    const b = this.basis;
    const u = (x - CX) / b.scale, v = (CY - y) / b.scale;
    if (this.dragging === 'N') {
      const len = Math.hypot(x - CX, CY - y);
      if (len < 5) return;
      setNormalInPlane(this.store, b, [(x - CX) / len, (CY - y) / len]);
      return;
    }
    placeInPlane(this.store, b, this.dragging, u, v);
  }


}
