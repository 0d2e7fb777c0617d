/**
 * The 3D view's input: orbit and zoom (mouse, wheel, pinch, keys), picking
 * a surface point, dragging a light or the scene's eye, and pointing N or L
 * by their arrow tips. Every gesture becomes a change of the state; the
 * view and its overlay follow the state.
 */
import { lookAtProblem, mat4Identity, objectNormalFromWorld, transformPoint } from '../math/mat4';
import { normalize, type Vec3 } from '../math/vec3';
import type { Mesh } from '../mesh/types';
import { boundingSphere } from '../mesh/types';
import { cameraAxes, directionToWorld, viewMatrix } from '../scene/camera-space';
import { orbitEye, worldVectors, zoomDistance, type ViewCamera } from '../scene/observer';
import type { XYZ } from '../scene/types';
import { throughCamera } from './overlay3d';
import type { AppState, Store } from './state';

/** What the input needs of its view. */
export interface InputHost {
  readonly canvas: HTMLCanvasElement;
  readonly store: Store;
  /** the mesh on screen (picking and the zoom's lower bound) */
  readonly mesh: Mesh;
  /** the drawn vectors' length in world units (the sphere a dragged tip moves on) */
  readonly arrowScale: number;
  readonly fovY: number;
  displayCamera(s?: AppState): ViewCamera;
  project(world: ArrayLike<number>, rect?: { width: number; height: number }): [number, number] | null;
  pickAt(clientX: number, clientY: number): boolean;
}

interface Drag {
  mode: 'orbit' | 'light' | 'vector' | 'eye';
  x: number;
  y: number;
  moved: boolean;
  light: number;
  axis: boolean;
  start: XYZ;
  vector?: 'N' | 'L';
}

/** The camera the 3D view moves: the observer, or the scene's camera when the view looks through it. */
const movedCamera = (d: AppState): ViewCamera => (throughCamera(d.render) ? d.camera : d.observer);

export class View3DInput {
  private drag: Drag | null = null;
  private pointers = new Map<number, { x: number; y: number }>();
  private pinch = 0;
  private boundsOf: { mesh: Mesh; center: XYZ; radius: number } | null = null;

  constructor(private readonly view: InputHost) {
    const c = view.canvas;
    c.addEventListener('pointerdown', (e) => this.down(e));
    c.addEventListener('pointermove', (e) => this.move(e));
    c.addEventListener('pointerup', (e) => this.end(e));
    c.addEventListener('pointercancel', (e) => this.end(e));
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      this.zoom(Math.exp(Math.sign(e.deltaY) * 0.1));
    }, { passive: false });
    c.addEventListener('keydown', (e) => this.key(e));
  }

  private get store(): Store {
    return this.view.store;
  }

  private down(e: PointerEvent): void {
    this.view.canvas.setPointerCapture(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (this.pointers.size === 2) {
      const [a, b] = [...this.pointers.values()];
      this.pinch = Math.hypot(a.x - b.x, a.y - b.y);
      this.drag = null;
      return;
    }
    const light = this.lightAt(e.clientX, e.clientY);
    const start = light >= 0 ? [...this.store.state.lights[light].position] as XYZ : [0, 0, 0] as XYZ;
    this.drag = { mode: light >= 0 ? 'light' : 'orbit', x: e.clientX, y: e.clientY, moved: false, light, axis: e.shiftKey, start };
    if (light >= 0) this.store.update((d) => { d.selectedLight = light; });
  }

  private move(e: PointerEvent): void {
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
  }

  private end(e: PointerEvent): void {
    this.pointers.delete(e.pointerId);
    if (this.pointers.size < 2) this.pinch = 0;
    const drag = this.drag;
    this.drag = null;
    if (drag && !drag.moved && drag.mode === 'orbit' && e.type === 'pointerup') this.view.pickAt(e.clientX, e.clientY);
  }

  private key(e: KeyboardEvent): void {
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
        const r = this.view.canvas.getBoundingClientRect();
        this.view.pickAt(r.left + r.width / 2, r.top + r.height / 2);
      },
    };
    const action = keys[e.key];
    if (action) {
      e.preventDefault();
      action();
    }
  }

  /** A pointer went down on a handle of the overlay: the tip of N or L, or the scene's eye. */
  beginHandleDrag(e: PointerEvent, handle: 'N' | 'L' | 'eye', tip: [number, number]): void {
    const s = this.store.state;
    e.preventDefault();
    e.stopPropagation();
    this.view.canvas.setPointerCapture(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    const start = { x: e.clientX, y: e.clientY, moved: false, axis: e.shiftKey };
    if (handle === 'eye') {
      this.drag = { ...start, mode: 'eye', light: -1, start: [...s.camera.eye] as XYZ };
      return;
    }
    // where a light's dot and the tip overlap, the nearer of the two is what the student grabbed
    const light = this.lightAt(e.clientX, e.clientY);
    const r = this.view.canvas.getBoundingClientRect();
    const dot = light >= 0 ? this.view.project(s.lights[light].position) : null;
    const toDot = dot ? Math.hypot(dot[0] + r.left - e.clientX, dot[1] + r.top - e.clientY) : Infinity;
    const toTip = Math.hypot(tip[0] + r.left - e.clientX, tip[1] + r.top - e.clientY);
    this.drag = light >= 0 && toDot < toTip
      ? { ...start, mode: 'light', light, start: [...s.lights[light].position] as XYZ }
      : { ...start, mode: 'vector', vector: handle, light: s.selectedLight, axis: false, start: [0, 0, 0] };
  }

  /** Index of the enabled light whose gizmo is within 14 px, or −1. */
  private lightAt(clientX: number, clientY: number): number {
    const s = this.store.state;
    if (!s.render.gizmos) return -1;
    const r = this.view.canvas.getBoundingClientRect();
    let best = -1, bestD = 14;
    s.lights.forEach((l, i) => {
      if (!l.enabled) return;
      const q = this.view.project(l.position);
      if (!q) return;
      const d = Math.hypot(q[0] + r.left - clientX, q[1] + r.top - clientY);
      if (d < bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }

  /** Turns the eye around the target (orbitEye). */
  orbit(yaw: number, pitch: number): void {
    this.store.update((d) => {
      const cam = movedCamera(d);
      orbitEye(cam.eye as XYZ, cam, yaw, pitch);
    });
  }

  /** Moves the eye towards its target (factor < 1) or away, never into the mesh's bounding sphere (zoomDistance). */
  zoom(factor: number): void {
    this.store.update((d) => {
      const { eye, target } = movedCamera(d);
      const off = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
      const r = Math.hypot(off[0], off[1], off[2]);
      if (!(r > 0) || !Number.isFinite(r)) return;
      const { center, radius } = this.worldBounds(d.model);
      const next = zoomDistance(r, factor, target, off.map((x) => x / r), center, radius);
      for (let k = 0; k < 3; k++) eye[k] = target[k] + (off[k] * next) / r;
    });
  }

  /** A sphere around the mesh in world coordinates: M·centre, and the radius times M's largest axis scale. */
  private worldBounds(model: readonly number[]): { center: XYZ; radius: number } {
    const mesh = this.view.mesh;
    if (this.boundsOf?.mesh !== mesh) this.boundsOf = { mesh, ...boundingSphere(mesh.positions) };
    const { center, radius } = this.boundsOf;
    const m = model;
    const scale = Math.max(Math.hypot(m[0], m[1], m[2]), Math.hypot(m[4], m[5], m[6]), Math.hypot(m[8], m[9], m[10]));
    return { center: transformPoint([0, 0, 0], m, center) as XYZ, radius: radius * scale };
  }

  /**
   * Points N or the selected light's L at the direction under the pointer:
   * the pointer's ray meets the sphere of directions around the point (front
   * side), or, beside it, its outline.
   */
  dragVector(which: 'N' | 'L', clientX: number, clientY: number): void {
    const s = this.store.state;
    const canvas = this.view.canvas;
    const r = canvas.getBoundingClientRect();
    const { P } = worldVectors({ camera: s.camera, model: s.model, lights: [] }, s.point);
    const xn = ((clientX - r.left) / r.width) * 2 - 1, yn = 1 - ((clientY - r.top) / r.height) * 2;
    const tan = Math.tan(this.view.fovY / 2);
    const cam = this.view.displayCamera(s);
    // the eye ray through the pointer, from camera to world coordinates
    const d = directionToWorld([0, 0, 0], viewMatrix(mat4Identity(), cam), [xn * tan * (canvas.width / canvas.height), yn * tan, -1]);
    normalize(d, d);
    const o = cam.eye;
    const oc = [o[0] - P[0], o[1] - P[1], o[2] - P[2]];
    const b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
    const arrow = this.view.arrowScale;
    const c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - arrow * arrow;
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
    const cam = this.view.displayCamera(this.store.state);
    const view = viewMatrix(mat4Identity(), cam);
    const cStart = transformPoint([0, 0, 0], view, start);
    const r = this.view.canvas.getBoundingClientRect();
    const perPixel = (2 * -cStart[2] * Math.tan(this.view.fovY / 2)) / r.height;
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
}
