/**
 * The 3D view: the renderer on a canvas, an orbit camera (mouse, wheel,
 * touch, keyboard), picking a surface point, dragging lights, and the
 * vectors N, L_i, R_i, V drawn as labelled arrows at the selected point.
 */
import { Renderer, type RenderOptions, type RenderScene } from '../gl/renderer';
import { createPointShading, shade } from '../math/lighting';
import { lookAt, mat3TransformVec3, mat4Identity, mat4Invert, mat4Multiply, normalMatrixDirection, objectNormalFromWorld, transformDirection, transformPoint } from '../math/mat4';
import { cross, normalize, type Vec3 } from '../math/vec3';
import { fitToUnitSphere, parseObj } from '../mesh/obj';
import { pickMesh } from '../mesh/pick';
import { cube, plane, torus } from '../mesh/shapes';
import { icoSphere, uvSphere } from '../mesh/sphere';
import { teapot } from '../mesh/teapot';
import type { Mesh } from '../mesh/types';
import type { XYZ } from '../scene/types';
import { t } from './i18n';
import { autoShading } from '../gl/quality';
import { enabledIndex, sceneOf, type AppState, type MeshKind, type Store } from './state';

const SVG = 'http://www.w3.org/2000/svg';

export function buildMesh(kind: Exclude<MeshKind, 'obj'>, detail: number): Mesh {
  const d = Math.max(1, Math.min(4, Math.round(detail)));
  switch (kind) {
    case 'uvSphere': return uvSphere(8 * 2 ** d, 4 * 2 ** d);
    case 'icoSphere': return icoSphere(d + 1);
    case 'torus': return torus(0.7, 0.3, 12 * 2 ** d, 6 * 2 ** d);
    case 'cube': return cube(0.6);
    case 'plane': return plane(1, 2 ** (d + 1));
    case 'teapot': return fitToUnitSphere(teapot(2 + 3 * d));
  }
}

export function renderSceneOf(state: AppState): RenderScene {
  const { points: _points, ...rest } = sceneOf(state);
  void _points;
  return rest;
}

export function renderOptionsOf(state: AppState): Partial<RenderOptions> {
  const { axes: _axes, ...render } = state.render;
  void _axes;
  return { ...render, shading: render.shading === 'auto' ? autoShading() : render.shading, soloLight: Math.max(0, enabledIndex(state, state.selectedLight)) };
}

export class View3D {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  renderer: Renderer | null = null;
  private overlay: SVGSVGElement;
  private message: HTMLElement;
  private mesh: Mesh;
  private meshKey = '';
  private objMesh: Mesh | null = null;
  private unsubscribe: () => void;
  private drag: { mode: 'orbit' | 'light' | 'vector'; x: number; y: number; moved: boolean; light: number; axis: boolean; start: XYZ; vector?: 'N' | 'L' } | null = null;
  private pointers = new Map<number, { x: number; y: number }>();
  private pinch = 0;
  private arrowScale = 1;

  constructor(container: HTMLElement, private store: Store, private onMessage: (text: string, kind: 'error' | 'info') => void) {
    this.element = container;
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'view3d-canvas';
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute('role', 'img');
    this.overlay = document.createElementNS(SVG, 'svg');
    this.overlay.classList.add('view3d-overlay');
    this.overlay.setAttribute('aria-hidden', 'true');
    this.message = document.createElement('p');
    this.message.className = 'view3d-message';
    this.message.hidden = true;
    container.append(this.canvas, this.overlay, this.message);
    this.mesh = this.currentMesh(store.state);
    try {
      this.renderer = new Renderer(this.canvas, renderSceneOf(store.state), renderOptionsOf(store.state));
      this.renderer.setMesh(this.mesh);
      this.renderer.observeSize();
      this.renderer.onFrame = () => {
        this.drawOverlay();
        // a scene beyond the GPU's float32 range: say so in the view's place
        const out = this.renderer!.outOfRange;
        if (out !== (this.message.dataset.i18n === 'view3d.outOfRange')) {
          this.message.hidden = !out;
          if (out) {
            this.message.dataset.i18n = 'view3d.outOfRange';
            this.message.textContent = t(this.store.state.lang, 'view3d.outOfRange');
          } else delete this.message.dataset.i18n;
        }
      };
      // a very slow machine: say so once, with what helps
      let slow = 0, told = false;
      this.renderer.onFrameTime = (ms) => {
        slow = ms > 400 ? slow + 1 : 0;
        if (slow >= 3 && !told) {
          told = true;
          this.onMessage(t(this.store.state.lang, 'view3d.slow', { ms: String(Math.round(ms)) }), 'info');
        }
      };
    } catch {
      this.renderer = null;
      this.canvas.hidden = true;
      this.message.hidden = false;
      this.message.dataset.i18n = 'view3d.noWebGL';
      this.message.textContent = t(store.state.lang, 'view3d.noWebGL');
    }
    this.unsubscribe = store.subscribe((s) => this.update(s));
    this.update(store.state);
    this.bindInput();
  }

  private currentMesh(s: AppState): Mesh {
    if (s.mesh === 'obj') return this.objMesh ?? buildMesh('uvSphere', s.detail);
    return buildMesh(s.mesh, s.detail);
  }

  /** Loads an OBJ file; on any problem the current mesh stays and the problems are shown. */
  loadObj(text: string, fileName: string): boolean {
    const result = parseObj(text);
    if (!result.ok) {
      const lines = result.problems.map((p) => `${fileName}, ${t(this.store.state.lang, 'obj.line')} ${p.line}: ${p.message}`);
      this.onMessage(lines.join('\n'), 'error');
      return false;
    }
    this.objMesh = fitToUnitSphere(result.mesh);
    this.meshKey = '';
    this.onMessage(`${fileName}: ${result.triangles} ${t(this.store.state.lang, 'obj.loaded')}${result.computedNormals ? ` ${t(this.store.state.lang, 'obj.computedNormals')}` : ''}`, 'info');
    this.store.update((d) => {
      d.mesh = 'obj';
    });
    return true;
  }

  private update(s: AppState): void {
    this.canvas.setAttribute('aria-label', t(s.lang, 'view3d.label'));
    if (this.message.dataset.i18n) this.message.textContent = t(s.lang, this.message.dataset.i18n as 'view3d.noWebGL');
    const key = `${s.mesh}:${s.detail}:${s.mesh === 'obj' ? (this.objMesh ? 'own' : 'none') : ''}`;
    if (key !== this.meshKey) {
      this.meshKey = key;
      this.mesh = this.currentMesh(s);
      this.renderer?.setMesh(this.mesh);
    }
    if (!this.renderer) return;
    this.renderer.setScene(renderSceneOf(s));
    this.renderer.setOptions(renderOptionsOf(s));
  }

  /** The camera ray through a canvas pixel (CSS pixels), in object coordinates. */
  rayAt(clientX: number, clientY: number): { origin: number[]; dir: number[] } | null {
    const r = this.canvas.getBoundingClientRect();
    if (!this.renderer || r.width === 0) return null;
    const s = this.store.state;
    const xn = ((clientX - r.left) / r.width) * 2 - 1;
    const yn = 1 - ((clientY - r.top) / r.height) * 2;
    const tan = Math.tan(this.renderer.options.fovY / 2);
    const aspect = this.canvas.width / this.canvas.height;
    const view = lookAt(mat4Identity(), s.camera.eye, s.camera.target, s.camera.up);
    const mv = mat4Multiply(mat4Identity(), view, s.model);
    const inv = mat4Invert(mat4Identity(), mv);
    if (!inv) return null;
    const dirCam: Vec3 = [xn * tan * aspect, yn * tan, -1];
    return { origin: transformPoint([0, 0, 0], inv, [0, 0, 0]) as number[], dir: transformDirection([0, 0, 0], inv, dirCam) as number[] };
  }

  /** Selects the surface point under a canvas position; returns whether the mesh was hit. */
  pickAt(clientX: number, clientY: number): boolean {
    const ray = this.rayAt(clientX, clientY);
    if (!ray) return false;
    const hit = pickMesh(this.mesh, ray.origin, ray.dir, this.store.state.render.backFaces === 'cull');
    if (!hit) return false;
    this.store.update((d) => {
      d.point = { position: hit.position, normal: hit.normal };
    });
    return true;
  }

  /** World point → CSS pixel position in the canvas, or null behind the eye. */
  project(world: ArrayLike<number>): [number, number] | null {
    if (!this.renderer) return null;
    const s = this.store.state;
    const view = lookAt(mat4Identity(), s.camera.eye, s.camera.target, s.camera.up);
    const c = transformPoint([0, 0, 0], view, world as XYZ);
    if (c[2] >= -1e-9) return null;
    const tan = Math.tan(this.renderer.options.fovY / 2);
    const aspect = this.canvas.width / this.canvas.height;
    const xn = c[0] / (-c[2] * tan * aspect), yn = c[1] / (-c[2] * tan);
    const r = this.canvas.getBoundingClientRect();
    return [((xn + 1) / 2) * r.width, ((1 - yn) / 2) * r.height];
  }

  private drawOverlay(): void {
    const s = this.store.state;
    const svg = this.overlay;
    svg.replaceChildren();
    const r = this.canvas.getBoundingClientRect();
    svg.setAttribute('viewBox', `0 0 ${r.width} ${r.height}`);
    // the selected point in world coordinates, its normal by (M^T)^-1
    const { P, N } = this.worldPoint(s);
    const eye = s.camera.eye;
    const V: Vec3 = [eye[0] - P[0], eye[1] - P[1], eye[2] - P[2]];
    normalize(V, V);
    const scale = 0.45 * Math.hypot(eye[0] - P[0], eye[1] - P[1], eye[2] - P[2]) / 3;
    const arrows: Array<{ dir: Vec3; label: string; cls: string; dash?: string; handle?: 'N' | 'L' }> = [
      { dir: N, label: 'N', cls: 'sym-N', handle: 'N' },
      { dir: V, label: 'V', cls: 'sym-V', dash: '2 3' },
    ];
    this.arrowScale = scale;
    // L_i and R_i of every enabled light, computed by the reference in world coordinates
    const lights = s.lights.map((l, i) => ({ l, i })).filter(({ l }) => l.enabled);
    const sh = createPointShading(lights.length);
    shade(sh, [P[0] - eye[0], P[1] - eye[1], P[2] - eye[2]], N, s.ambient, s.material,
      lights.map(({ l }) => ({ ...l, position: [l.position[0] - eye[0], l.position[1] - eye[1], l.position[2] - eye[2]] as XYZ })), s.options);
    lights.forEach(({ i }, k) => {
      const term = sh.lights[k];
      const sub = lights.length > 1 ? String(i + 1) : '';
      arrows.push({ dir: [term.L[0], term.L[1], term.L[2]], label: `L${sub}`, cls: 'sym-L', handle: i === s.selectedLight ? 'L' : undefined });
      arrows.push({ dir: [term.R[0], term.R[1], term.R[2]], label: `R${sub}`, cls: 'sym-R', dash: '6 3' });
    });
    const p0 = this.project(P);
    if (!p0) return;
    const dot = document.createElementNS(SVG, 'circle');
    dot.setAttribute('cx', String(p0[0]));
    dot.setAttribute('cy', String(p0[1]));
    dot.setAttribute('r', '5');
    dot.classList.add('picked-point');
    svg.append(dot);
    for (const a of arrows) {
      if (a.dir[0] === 0 && a.dir[1] === 0 && a.dir[2] === 0) continue;
      const tip = this.project([P[0] + a.dir[0] * scale, P[1] + a.dir[1] * scale, P[2] + a.dir[2] * scale]);
      if (!tip) continue;
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('x1', String(p0[0]));
      line.setAttribute('y1', String(p0[1]));
      line.setAttribute('x2', String(tip[0]));
      line.setAttribute('y2', String(tip[1]));
      line.setAttribute('marker-end', 'url(#arrowhead)');
      line.classList.add('arrow', a.cls);
      if (a.dash) line.setAttribute('stroke-dasharray', a.dash);
      const label = document.createElementNS(SVG, 'text');
      const dx = tip[0] - p0[0], dy = tip[1] - p0[1];
      const len = Math.hypot(dx, dy) || 1;
      label.setAttribute('x', String(tip[0] + (dx / len) * 14));
      label.setAttribute('y', String(tip[1] + (dy / len) * 14 + 6));
      label.classList.add('arrow-label', a.cls);
      label.textContent = a.label;
      svg.append(line, label);
      if (a.handle) {
        // the tip is a handle: drag it over the sphere of directions around the point
        const h = document.createElementNS(SVG, 'circle');
        h.setAttribute('cx', String(tip[0]));
        h.setAttribute('cy', String(tip[1]));
        h.setAttribute('r', '9');
        h.classList.add('tip-handle', a.cls);
        h.dataset.vector = a.handle;
        h.addEventListener('pointerdown', (e) => {
          e.preventDefault();
          e.stopPropagation();
          this.canvas.setPointerCapture(e.pointerId);
          this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
          this.drag = { mode: 'vector', vector: a.handle, x: e.clientX, y: e.clientY, moved: false, light: s.selectedLight, axis: false, start: [0, 0, 0] };
        });
        svg.append(h);
      }
    }
    const defs = document.createElementNS(SVG, 'defs');
    defs.innerHTML = '<marker id="arrowhead" viewBox="0 0 10 10" refX="8" refY="5" markerUnits="userSpaceOnUse" markerWidth="16" markerHeight="16" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker>';
    svg.prepend(defs);
    this.drawAxes(s);
    if (s.render.splitNormals) {
      // the split's two labels: words, not colour alone
      for (const [x, text, anchor] of [[8, s.lang === 'de' ? 'Normalen × M (falsch)' : 'normals × M (wrong)', 'start'], [r.width - 8, s.lang === 'de' ? 'Normalen × (Mᵀ)⁻¹ (richtig)' : 'normals × (Mᵀ)⁻¹ (right)', 'end']] as const) {
        const label = document.createElementNS(SVG, 'text');
        label.setAttribute('x', String(x));
        label.setAttribute('y', '22');
        label.setAttribute('text-anchor', anchor);
        label.classList.add('split-label');
        label.textContent = text;
        svg.append(label);
      }
      const divider = document.createElementNS(SVG, 'line');
      divider.setAttribute('x1', String(r.width / 2));
      divider.setAttribute('x2', String(r.width / 2));
      divider.setAttribute('y1', '0');
      divider.setAttribute('y2', String(r.height));
      divider.classList.add('split-divider');
      svg.append(divider);
    }
    // light labels beside the gizmos (numbers, so colour is not the only cue)
    if (s.render.gizmos) {
      s.lights.forEach((l, i) => {
        const q = this.project(l.position);
        if (!q || !l.enabled) return;
        const text = document.createElementNS(SVG, 'text');
        text.setAttribute('x', String(q[0] + 12));
        text.setAttribute('y', String(q[1] - 10));
        text.classList.add('light-label');
        if (i === s.selectedLight) text.classList.add('selected');
        text.textContent = String(i + 1);
        svg.append(text);
      });
    }
  }

  /** Axes of the chosen space: object (M's columns at M·0), world, or camera (drawn at the target). */
  private drawAxes(s: AppState): void {
    if (s.render.axes === 'none') return;
    const view = lookAt(mat4Identity(), s.camera.eye, s.camera.target, s.camera.up);
    let origin: number[] = [0, 0, 0];
    let axes: number[][] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    let names = ['x', 'y', 'z'];
    if (s.render.axes === 'object') {
      origin = transformPoint([0, 0, 0], s.model, [0, 0, 0]) as number[];
      axes = [0, 1, 2].map((c) => [s.model[c * 4], s.model[c * 4 + 1], s.model[c * 4 + 2]]);
      names = ['x_obj', 'y_obj', 'z_obj'];
    } else if (s.render.axes === 'camera') {
      origin = [...s.camera.target];
      // the rows of View's rotation are the camera axes in world coordinates
      axes = [0, 1, 2].map((r) => [view[r], view[4 + r], view[8 + r]]);
      names = ['x_cam', 'y_cam', 'z_cam'];
    } else names = ['x_welt', 'y_welt', 'z_welt'];
    const o = this.project(origin);
    if (!o) return;
    const colours = ['#e53935', '#43a047', '#1e88e5'];
    axes.forEach((a, i) => {
      const tip = this.project([origin[0] + a[0], origin[1] + a[1], origin[2] + a[2]]);
      if (!tip) return;
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('x1', String(o[0]));
      line.setAttribute('y1', String(o[1]));
      line.setAttribute('x2', String(tip[0]));
      line.setAttribute('y2', String(tip[1]));
      line.setAttribute('stroke', colours[i]);
      line.setAttribute('stroke-width', '2.5');
      line.classList.add('axis-line');
      const text = document.createElementNS(SVG, 'text');
      text.setAttribute('x', String(tip[0] + 4));
      text.setAttribute('y', String(tip[1] - 4));
      text.classList.add('axis-label');
      text.textContent = names[i];
      this.overlay.append(line, text);
    });
  }

  // --- input ------------------------------------------------------------------

  private bindInput(): void {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      c.setPointerCapture(e.pointerId);
      this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (this.pointers.size === 2) {
        const [a, b] = [...this.pointers.values()];
        this.pinch = Math.hypot(a.x - b.x, a.y - b.y);
        this.drag = null;
        return;
      }
      const light = this.lightAt(e.clientX, e.clientY);
      this.drag = { mode: light >= 0 ? 'light' : 'orbit', x: e.clientX, y: e.clientY, moved: false, light, axis: e.shiftKey, start: light >= 0 ? [...this.store.state.lights[light].position] as XYZ : [0, 0, 0] };
      if (light >= 0) this.store.update((d) => { d.selectedLight = light; });
    });
    c.addEventListener('pointermove', (e) => {
      const prev = this.pointers.get(e.pointerId);
      if (prev) this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (this.pointers.size === 2 && prev) {
        const [a, b] = [...this.pointers.values()];
        const d = Math.hypot(a.x - b.x, a.y - b.y);
        if (this.pinch > 0 && d > 0) this.zoom(this.pinch / d);
        this.pinch = d;
        return;
      }
      const drag = this.drag;
      if (!drag) return;
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (!drag.moved && Math.hypot(dx, dy) < 4) return;
      drag.moved = true;
      if (drag.mode === 'orbit') {
        drag.x = e.clientX;
        drag.y = e.clientY;
        this.orbit(-dx * 0.01, dy * 0.01);
      } else if (drag.mode === 'vector') {
        this.dragVector(drag.vector!, e.clientX, e.clientY);
      } else {
        this.moveLight(drag.light, drag.start, dx, dy, e.shiftKey);
      }
    });
    const end = (e: PointerEvent) => {
      this.pointers.delete(e.pointerId);
      if (this.pointers.size < 2) this.pinch = 0;
      const drag = this.drag;
      this.drag = null;
      if (drag && !drag.moved && drag.mode === 'orbit' && e.type === 'pointerup') this.pickAt(e.clientX, e.clientY);
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      this.zoom(Math.exp(Math.sign(e.deltaY) * 0.1));
    }, { passive: false });
    c.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.2 : 0.05;
      const keys: Record<string, () => void> = {
        ArrowLeft: () => this.orbit(step, 0),
        ArrowRight: () => this.orbit(-step, 0),
        ArrowUp: () => this.orbit(0, step),
        ArrowDown: () => this.orbit(0, -step),
        '+': () => this.zoom(1 / 1.1),
        '=': () => this.zoom(1 / 1.1),
        '-': () => this.zoom(1.1),
        Enter: () => {
          const r = c.getBoundingClientRect();
          this.pickAt(r.left + r.width / 2, r.top + r.height / 2);
        },
      };
      const action = keys[e.key];
      if (action) {
        e.preventDefault();
        action();
      }
    });
  }

  /** Index of the enabled light whose gizmo is within 14 px, or −1. */
  private lightAt(clientX: number, clientY: number): number {
    const s = this.store.state;
    if (!s.render.gizmos) return -1;
    const r = this.canvas.getBoundingClientRect();
    let best = -1, bestD = 14;
    s.lights.forEach((l, i) => {
      if (!l.enabled) return;
      const q = this.project(l.position);
      if (!q) return;
      const d = Math.hypot(q[0] + r.left - clientX, q[1] + r.top - clientY);
      if (d < bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }

  /** Turns the eye around the target: yaw about the up vector, pitch towards it (kept below 89°). */
  orbit(yaw: number, pitch: number): void {
    this.store.update((d) => {
      const { eye, target, up } = d.camera;
      const u: Vec3 = [0, 0, 0];
      normalize(u, up);
      const off = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
      const r = Math.hypot(off[0], off[1], off[2]);
      // basis: u up, a and b spanning the horizontal plane
      const ref: Vec3 = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
      const a: Vec3 = [0, 0, 0], b: Vec3 = [0, 0, 0];
      normalize(a, cross(a, u, ref));
      cross(b, a, u);
      const h = off[0] * u[0] + off[1] * u[1] + off[2] * u[2];
      const x = off[0] * a[0] + off[1] * a[1] + off[2] * a[2];
      const y = off[0] * b[0] + off[1] * b[1] + off[2] * b[2];
      let theta = Math.atan2(y, x) + yaw;
      let phi = Math.asin(Math.max(-1, Math.min(1, h / r))) + pitch;
      phi = Math.max(-1.553, Math.min(1.553, phi));
      if (!Number.isFinite(theta)) theta = 0;
      const ch = Math.cos(phi), sh = Math.sin(phi);
      for (let k = 0; k < 3; k++) eye[k] = target[k] + r * (ch * (Math.cos(theta) * a[k] + Math.sin(theta) * b[k]) + sh * u[k]);
    });
  }

  zoom(factor: number): void {
    this.store.update((d) => {
      const { eye, target } = d.camera;
      const off = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
      const r = Math.hypot(off[0], off[1], off[2]);
      const next = Math.max(0.2, Math.min(200, r * factor));
      for (let k = 0; k < 3; k++) eye[k] = target[k] + (off[k] * next) / r;
    });
  }

  /** The selected point and its unit normal in world coordinates. */
  private worldPoint(s: AppState): { P: Vec3; N: Vec3 } {
    const P = transformPoint([0, 0, 0], s.model, s.point.position) as Vec3;
    const nm = new Array<number>(9).fill(0);
    normalMatrixDirection(nm, s.model);
    const N: Vec3 = [0, 0, 0];
    mat3TransformVec3(N, nm, s.point.normal);
    normalize(N, N);
    return { P, N };
  }

  /**
   * Points N or the selected light's L at the direction under the pointer:
   * the pointer's ray meets the sphere of directions around the point (front
   * side), or, beside it, its outline.
   */
  dragVector(which: 'N' | 'L', clientX: number, clientY: number): void {
    const s = this.store.state;
    const r = this.canvas.getBoundingClientRect();
    if (!this.renderer) return;
    const { P } = this.worldPoint(s);
    const xn = ((clientX - r.left) / r.width) * 2 - 1, yn = 1 - ((clientY - r.top) / r.height) * 2;
    const tan = Math.tan(this.renderer.options.fovY / 2);
    const view = lookAt(mat4Identity(), s.camera.eye, s.camera.target, s.camera.up);
    // camera-space direction to world: the transpose of View's rotation
    const dc = [xn * tan * (this.canvas.width / this.canvas.height), yn * tan, -1];
    const d: Vec3 = [view[0] * dc[0] + view[1] * dc[1] + view[2] * dc[2], view[4] * dc[0] + view[5] * dc[1] + view[6] * dc[2], view[8] * dc[0] + view[9] * dc[1] + view[10] * dc[2]];
    normalize(d, d);
    const o = s.camera.eye;
    const oc = [o[0] - P[0], o[1] - P[1], o[2] - P[2]];
    const b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
    const c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - this.arrowScale * this.arrowScale;
    const disc = b * b - c;
    const tHit = disc >= 0 ? -b - Math.sqrt(disc) : -b;
    const q: Vec3 = [o[0] + tHit * d[0] - P[0], o[1] + tHit * d[1] - P[1], o[2] + tHit * d[2] - P[2]];
    if (!(normalize(q, q) > 0)) return;
    this.store.update((draft) => {
      if (which === 'N') {
        draft.point.normal = objectNormalFromWorld([0, 0, 0], draft.model, q) as XYZ;
      } else {
        const l = draft.lights[draft.selectedLight];
        if (!l) return;
        const dist = Math.hypot(l.position[0] - P[0], l.position[1] - P[1], l.position[2] - P[2]) || 1;
        l.position = [P[0] + q[0] * dist, P[1] + q[1] * dist, P[2] + q[2] * dist];
      }
    });
  }

  /** Drags a light on the plane facing the camera through its start position; with Shift along the best world axis. */
  private moveLight(index: number, start: XYZ, dx: number, dy: number, axisOnly: boolean): void {
    const s = this.store.state;
    const view = lookAt(mat4Identity(), s.camera.eye, s.camera.target, s.camera.up);
    const cStart = transformPoint([0, 0, 0], view, start);
    const r = this.canvas.getBoundingClientRect();
    const tan = Math.tan((this.renderer?.options.fovY ?? 0.8) / 2);
    const perPixel = (2 * -cStart[2] * tan) / r.height;
    // camera right and up axes in world coordinates (rows of the view matrix)
    const right = [view[0], view[4], view[8]], upv = [view[1], view[5], view[9]];
    let move = [0, 1, 2].map((k) => (right[k] * dx - upv[k] * dy) * perPixel);
    if (axisOnly) {
      let k = 0;
      for (let j = 1; j < 3; j++) if (Math.abs(move[j]) > Math.abs(move[k])) k = j;
      move = move.map((m, j) => (j === k ? m : 0));
    }
    this.store.update((d) => {
      d.lights[index].position = [start[0] + move[0], start[1] + move[1], start[2] + move[2]];
    });
  }

  dispose(): void {
    this.unsubscribe();
    this.renderer?.dispose();
  }
}
