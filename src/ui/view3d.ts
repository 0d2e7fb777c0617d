/**
 * The 3D view: the renderer on a canvas, an orbit camera (mouse, wheel,
 * touch, keyboard), picking a surface point, dragging lights, and the
 * vectors N, L_i, R_i, V drawn as labelled arrows at the selected point.
 */
import { Renderer, type RenderOptions, type RenderScene } from '../gl/renderer';
import { lookAtProblem, mat4Identity, mat4Invert, objectNormalFromWorld, transformDirection, transformPoint } from '../math/mat4';
import { cameraAxes, directionToWorld, modelViewMatrix, viewMatrix } from '../scene/camera-space';
import { cross, normalize, type Vec3 } from '../math/vec3';
import { pickMesh } from '../mesh/pick';
import { cube, plane, torus } from '../mesh/shapes';
import { icoSphere, uvSphere } from '../mesh/sphere';
import { teapot } from '../mesh/teapot';
import { boundingSphere, fitToUnitSphere, type Mesh } from '../mesh/types';
import type { XYZ } from '../scene/types';
import { quoteName } from '../scene/validate';
import type { ObjResult } from '../mesh/obj';
import { formatCount, t, type MessageText } from './i18n';
import { autoShading } from '../gl/quality';
import { enabledIndex, sceneOf, type AppState, type MeshKind, type Store } from './state';
import { worldVectors, zoomDistance, type ViewCamera } from '../scene/observer';
import { Overlay3D, throughCamera } from './overlay3d';
export { throughCamera } from './overlay3d';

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
  const { axes: _axes, viewpoint: _viewpoint, ...render } = state.render;
  void _axes;
  void _viewpoint;
  return { ...render, shading: render.shading === 'auto' ? autoShading() : render.shading, soloLight: Math.max(0, enabledIndex(state, state.selectedLight)) };
}

export class View3D {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  renderer: Renderer | null = null;
  private overlay: SVGSVGElement;
  private overlayView: Overlay3D;
  private message: HTMLElement;
  private mesh: Mesh;
  private meshKey = '';
  private objMesh: Mesh | null = null;
  private unsubscribe: () => void;
  private drag: { mode: 'orbit' | 'light' | 'vector' | 'eye'; x: number; y: number; moved: boolean; light: number; axis: boolean; start: XYZ; vector?: 'N' | 'L' } | null = null;
  private pointers = new Map<number, { x: number; y: number }>();
  private pinch = 0;
  private arrowScale = 1;
  private visibility: IntersectionObserver | null = null;
  private compareTimer = 0;
  /** the comparison's largest difference in 1/255, once measured */
  compareDiff: number | null = null;

  constructor(container: HTMLElement, readonly store: Store, private onMessage: (text: MessageText, kind: 'error' | 'info' | 'notice') => void) {
    this.element = container;
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'view3d-canvas';
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute('role', 'img');
    this.overlay = document.createElementNS(SVG, 'svg');
    this.overlay.classList.add('view3d-overlay');
    this.overlayView = new Overlay3D(this.overlay, this);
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
      // off screen (the student works in the 2D lab or the table), the view is drawn when the changes pause
      if (typeof IntersectionObserver === 'function') {
        const r = this.renderer;
        this.visibility = new IntersectionObserver((records) => r.setVisible(records[records.length - 1].isIntersecting));
        this.visibility.observe(this.canvas);
      }
      this.renderer.onFrame = () => {
        this.arrowScale = this.overlayView.draw();
        // side by side: the largest difference over the whole image, measured once the view is still
        clearTimeout(this.compareTimer);
        if (this.store.state.render.compare !== 'none') {
          this.compareTimer = window.setTimeout(() => {
            this.compareDiff = this.renderer?.compareDifference() ?? null;
            this.arrowScale = this.overlayView.draw();
          }, 300);
        } else this.compareDiff = null;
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
          // added below what is shown: a slow machine must not hide a message about the link or the storage
          this.onMessage((lang) => t(lang, 'view3d.slow', { ms: String(Math.round(ms)) }), 'notice');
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

  /**
   * Shows a read OBJ file (src/ui/file-import.ts reads it in a worker); on any
   * problem the current mesh stays and the problems are shown.
   */
  showObj(result: ObjResult, fileName: string): boolean {
    const name = quoteName(fileName);
    if (!result.ok) {
      const problems = result.problems;
      this.onMessage((l) => problems.map((p) => `${name}, ${t(l, 'obj.line')} ${p.line}: ${p.message}`).join('\n'), 'error');
      return false;
    }
    this.objMesh = result.mesh;
    this.meshKey = '';
    const triangles = result.triangles, computed = result.computedNormals;
    this.onMessage((l) => `${name}: ${formatCount(triangles, l)} ${t(l, 'obj.loaded')}${computed ? ` ${t(l, 'obj.computedNormals')}` : ''}`, 'info');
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
    this.renderer.setViewpoint(throughCamera(s.render) ? null : s.observer, true);
  }

  /** The camera the 3D view is seen from: the observer, or the scene's camera itself. */
  displayCamera(s: AppState = this.store.state): ViewCamera {
    return throughCamera(s.render) ? s.camera : s.observer;
  }

  /** The inset showing the scene camera's image, in CSS pixels from the canvas' top left, or null. */
  insetRect(): { x: number; y: number; width: number; height: number } | null {
    const r = this.renderer?.insetRect();
    if (!r || this.canvas.width === 0) return null;
    const k = this.canvas.clientWidth / this.canvas.width;
    return { x: r.x * k, y: (this.canvas.height - r.y - r.height) * k, width: r.width * k, height: r.height * k };
  }

  /**
   * The ray through a canvas position (CSS pixels), in object coordinates:
   * from the displayed viewpoint, or through the scene's camera where the
   * position lies in the inset.
   */
  rayAt(clientX: number, clientY: number): { origin: number[]; dir: number[] } | null {
    const r = this.canvas.getBoundingClientRect();
    if (!this.renderer || r.width === 0) return null;
    const s = this.store.state;
    let cam = this.displayCamera(s);
    let box = { x: 0, y: 0, width: r.width, height: r.height };
    const inset = this.insetRect();
    const px = clientX - r.left, py = clientY - r.top;
    if (inset && px >= inset.x && px <= inset.x + inset.width && py >= inset.y && py <= inset.y + inset.height) {
      cam = s.camera;
      box = inset;
    }
    const xn = ((px - box.x) / box.width) * 2 - 1;
    const yn = 1 - ((py - box.y) / box.height) * 2;
    const tan = Math.tan(this.renderer.options.fovY / 2);
    const aspect = box.width / box.height;
    const mv = modelViewMatrix(mat4Identity(), viewMatrix(mat4Identity(), cam), s.model);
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

  /** World point → CSS pixel position in the canvas, as the view shows it, or null behind the viewer. */
  project(world: ArrayLike<number>, rect: { width: number; height: number } = this.canvas.getBoundingClientRect()): [number, number] | null {
    if (!this.renderer) return null;
    const cam = this.displayCamera();
    const c = transformPoint([0, 0, 0], viewMatrix(mat4Identity(), cam), world as XYZ);
    if (!(c[2] < 0)) return null;
    const tan = Math.tan(this.renderer.options.fovY / 2);
    const aspect = this.canvas.width / this.canvas.height;
    const xn = c[0] / (-c[2] * tan * aspect), yn = c[1] / (-c[2] * tan);
    if (!Number.isFinite(xn) || !Number.isFinite(yn)) return null;
    return [((xn + 1) / 2) * rect.width, ((1 - yn) / 2) * rect.height];
  }

  /** A pointer went down on a handle of the overlay: the tip of N or L, or the scene's eye. */
  beginHandleDrag(e: PointerEvent, handle: 'N' | 'L' | 'eye', tip: [number, number]): void {
    const s = this.store.state;
    e.preventDefault();
    e.stopPropagation();
    this.canvas.setPointerCapture(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    const start = { x: e.clientX, y: e.clientY, moved: false, axis: e.shiftKey };
    if (handle === 'eye') {
      this.drag = { ...start, mode: 'eye', light: -1, start: [...s.camera.eye] as XYZ };
      return;
    }
    // where a light's dot and the tip overlap, the nearer of the two is what the student grabbed
    const light = this.lightAt(e.clientX, e.clientY);
    const r = this.canvas.getBoundingClientRect();
    const dot = light >= 0 ? this.project(s.lights[light].position) : null;
    const toDot = dot ? Math.hypot(dot[0] + r.left - e.clientX, dot[1] + r.top - e.clientY) : Infinity;
    const toTip = Math.hypot(tip[0] + r.left - e.clientX, tip[1] + r.top - e.clientY);
    this.drag = light >= 0 && toDot < toTip
      ? { ...start, mode: 'light', light, start: [...s.lights[light].position] as XYZ }
      : { ...start, mode: 'vector', vector: handle, light: s.selectedLight, axis: false, start: [0, 0, 0] };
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
        this.moveLight(drag.mode === 'eye' ? 'eye' : drag.light, drag.start, dx, dy, e.shiftKey);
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
      const { eye, target, up } = throughCamera(d.render) ? d.camera : d.observer;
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

  /** Moves the eye towards its target (factor < 1) or away, never into the mesh's bounding sphere (zoomDistance). */
  zoom(factor: number): void {
    this.store.update((d) => {
      const { eye, target } = throughCamera(d.render) ? d.camera : d.observer;
      const off = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
      const r = Math.hypot(off[0], off[1], off[2]);
      if (!(r > 0) || !Number.isFinite(r)) return;
      const { center, radius } = this.worldBounds(d.model);
      const next = zoomDistance(r, factor, target, off.map((x) => x / r), center, radius);
      for (let k = 0; k < 3; k++) eye[k] = target[k] + (off[k] * next) / r;
    });
  }

  private boundsOf: { mesh: Mesh; center: XYZ; radius: number } | null = null;

  /** A sphere around the mesh in world coordinates: M·centre, and the radius times M's largest axis scale. */
  private worldBounds(model: readonly number[]): { center: XYZ; radius: number } {
    if (this.boundsOf?.mesh !== this.mesh) this.boundsOf = { mesh: this.mesh, ...boundingSphere(this.mesh.positions) };
    const { center, radius } = this.boundsOf;
    const m = model;
    const scale = Math.max(Math.hypot(m[0], m[1], m[2]), Math.hypot(m[4], m[5], m[6]), Math.hypot(m[8], m[9], m[10]));
    return { center: transformPoint([0, 0, 0], m, center) as XYZ, radius: radius * scale };
  }

  /** The selected point and its unit normal in world coordinates. */
  private worldPoint(s: AppState): { P: Vec3; N: Vec3 } {
    const { P, N } = worldVectors({ camera: s.camera, model: s.model, lights: [] }, s.point);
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
    const cam = this.displayCamera(s);
    // the eye ray through the pointer, from camera to world coordinates
    const d = directionToWorld([0, 0, 0], viewMatrix(mat4Identity(), cam), [xn * tan * (this.canvas.width / this.canvas.height), yn * tan, -1]);
    normalize(d, d);
    const o = cam.eye;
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

  /** Drags a light (or the scene's eye) on the plane facing the viewer through its start position; with Shift along the best world axis. */
  private moveLight(index: number | 'eye', start: XYZ, dx: number, dy: number, axisOnly: boolean): void {
    const s = this.store.state;
    const cam = this.displayCamera(s);
    const view = viewMatrix(mat4Identity(), cam);
    const cStart = transformPoint([0, 0, 0], view, start);
    const r = this.canvas.getBoundingClientRect();
    const tan = Math.tan((this.renderer?.options.fovY ?? 0.8) / 2);
    const perPixel = (2 * -cStart[2] * tan) / r.height;
    const { right, up: upv } = cameraAxes(view);
    let move = [0, 1, 2].map((k) => (right[k] * dx - upv[k] * dy) * perPixel);
    if (axisOnly) {
      let k = 0;
      for (let j = 1; j < 3; j++) if (Math.abs(move[j]) > Math.abs(move[k])) k = j;
      move = move.map((m, j) => (j === k ? m : 0));
    }
    const next: XYZ = [start[0] + move[0], start[1] + move[1], start[2] + move[2]];
    this.store.update((d) => {
      if (index !== 'eye') d.lights[index].position = next;
      else if (lookAtProblem(next, d.camera.target, d.camera.up) === null) d.camera.eye = next;
    });
  }

  dispose(): void {
    clearTimeout(this.compareTimer);
    this.visibility?.disconnect();
    this.unsubscribe();
    this.renderer?.dispose();
  }
}
