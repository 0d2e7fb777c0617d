/**
 * The 3D view: the renderer on a canvas with its state adapters, picking
 * and projection through the displayed camera, and the mesh catalogue. The
 * overlay (overlay3d.ts) draws N, L_i, R_i, V as labelled arrows at the
 * selected point; the input (view3d-input.ts) turns gestures into changes.
 */
import { Renderer, type RenderOptions, type RenderScene } from '../gl/renderer';
import { mat4Identity, mat4Invert, transformDirection, transformPoint } from '../math/mat4';
import { modelViewMatrix, viewMatrix } from '../scene/camera-space';
import type { Vec3 } from '../math/vec3';
import { pickMesh } from '../mesh/pick';
import type { Mesh } from '../mesh/types';
import { buildMesh } from './meshes';
import type { XYZ } from '../scene/types';
import { quoteName } from '../scene/validate';
import type { ObjResult } from '../mesh/obj';
import { formatCount, t, type MessageText } from './i18n';
import { autoShading } from '../gl/quality';
import { enabledIndex, sceneOf, type AppState, type Store } from './state';
import type { ViewCamera } from '../scene/observer';
import { View3DInput } from './view3d-input';
import { Overlay3D, throughCamera } from './overlay3d';
export { throughCamera } from './overlay3d';

const SVG = 'http://www.w3.org/2000/svg';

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
  /** the mesh on screen */
  mesh: Mesh;
  private meshKey = '';
  private objMesh: Mesh | null = null;
  private unsubscribe: () => void;
  private readonly input: View3DInput;
  /** the drawn vectors' length in world units (the overlay measures it each frame) */
  arrowScale = 1;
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
    this.loadPainter();
    this.mesh = this.currentMesh(store.state);
    try {
      this.renderer = this.startRenderer();
    } catch {
      this.renderer = null;
      this.canvas.hidden = true;
      this.message.hidden = false;
      this.message.dataset.i18n = 'view3d.noWebGL';
      this.message.textContent = t(store.state.lang, 'view3d.noWebGL');
    }
    this.unsubscribe = store.subscribe((s) => this.update(s));
    this.update(store.state);
    this.input = new View3DInput(this);
  }

  /** The renderer on the canvas, drawn when on screen, followed by the overlay after each frame. */
  private startRenderer(): Renderer {
    const r = new Renderer(this.canvas, renderSceneOf(this.store.state), renderOptionsOf(this.store.state));
    r.setMesh(this.mesh);
    r.observeSize();
    // off screen (the student works in the 2D lab or the table), the view is drawn when the changes pause
    if (typeof IntersectionObserver === 'function') {
      this.visibility = new IntersectionObserver((records) => r.setVisible(records[records.length - 1].isIntersecting));
      this.visibility.observe(this.canvas);
    }
    r.onFrame = () => this.frameDrawn(r);
    // a very slow machine: say so once, with what helps
    let slow = 0, told = false;
    r.onFrameTime = (ms) => {
      slow = ms > 400 ? slow + 1 : 0;
      if (slow >= 3 && !told) {
        told = true;
        // added below what is shown: a slow machine must not hide a message about the link or the storage
        this.onMessage((lang) => t(lang, 'view3d.slow', { ms: String(Math.round(ms)) }), 'notice');
      }
    };
    return r;
  }

  /**
   * What the overlay shows is painted on a canvas under it (overlay-paint.ts), loaded after the first
   * screen (its JavaScript is not needed for the first image: until it arrives, the SVG shows itself);
   * the SVG above stays, transparent, for the pointer.
   */
  private loadPainter(): void {
    void import('./overlay-paint').then(({ OverlayPainter }) => {
      const canvas = document.createElement('canvas');
      canvas.className = 'view3d-overlay-paint';
      canvas.setAttribute('aria-hidden', 'true');
      const painter = new OverlayPainter(this.overlay, canvas);
      if (!painter.available) return;
      this.overlay.before(canvas);
      this.overlay.classList.add('painted');
      this.overlayView.usePainter(painter);
      if (this.renderer) this.arrowScale = this.overlayView.draw();
    }).catch(() => { /* the SVG keeps showing the overlay */ });
  }

  /** After each frame: the overlay, the comparison's difference once the view is still, the out-of-range note. */
  private frameDrawn(r: Renderer): void {
    this.arrowScale = this.overlayView.draw();
    // side by side: the largest difference over the whole image, measured once the view is still
    clearTimeout(this.compareTimer);
    if (this.store.state.render.compare !== 'none') {
      this.compareTimer = window.setTimeout(() => {
        this.compareDiff = r.compareDifference();
        this.arrowScale = this.overlayView.draw();
      }, 300);
    } else this.compareDiff = null;
    // a scene beyond the GPU's float32 range: say so in the view's place
    const out = r.outOfRange;
    if (out !== (this.message.dataset.i18n === 'view3d.outOfRange')) {
      this.message.hidden = !out;
      if (out) {
        this.message.dataset.i18n = 'view3d.outOfRange';
        this.message.textContent = t(this.store.state.lang, 'view3d.outOfRange');
      } else delete this.message.dataset.i18n;
    }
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

  /**
   * The canvas' size in CSS pixels. The renderer's ResizeObserver keeps it from the last layout, so
   * that the overlay, drawn after each frame, reads it without making the browser lay out the page
   * again (the panels have changed the page by then: getBoundingClientRect there cost about 0.7 ms a
   * frame in a drag); measured where no layout has been observed yet.
   */
  canvasSize(): { width: number; height: number } {
    const kept = this.renderer?.cssSize;
    if (kept && kept.width > 0) return kept;
    const r = this.canvas.getBoundingClientRect();
    return { width: r.width, height: r.height };
  }

  /** The inset showing the scene camera's image, in CSS pixels from the canvas' top left, or null. */
  insetRect(cssWidth?: number): { x: number; y: number; width: number; height: number } | null {
    const r = this.renderer?.insetRect();
    if (!r || this.canvas.width === 0) return null;
    const k = (cssWidth ?? this.canvas.clientWidth) / this.canvas.width;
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
    const inset = this.insetRect(r.width);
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

  /** A pointer went down on a handle of the overlay: the tip of N or L, or the scene's eye (view3d-input.ts). */
  beginHandleDrag(e: PointerEvent, handle: 'N' | 'L' | 'eye', tip: [number, number]): void {
    this.input.beginHandleDrag(e, handle, tip);
  }

  get fovY(): number {
    return this.renderer?.options.fovY ?? 0.8;
  }

  dispose(): void {
    clearTimeout(this.compareTimer);
    this.visibility?.disconnect();
    this.unsubscribe();
    this.renderer?.dispose();
  }
}
