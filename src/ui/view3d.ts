/**
 * The 3D view: the renderer on a canvas, an orbit camera (mouse, wheel,
 * touch, keyboard), picking a surface point, dragging lights, and the
 * vectors N, L_i, R_i, V drawn as labelled arrows at the selected point.
 */
import { Renderer, type RenderOptions, type RenderScene } from '../gl/renderer';
import { lookAt, lookAtProblem, mat4Identity, mat4Invert, mat4Multiply, objectNormalFromWorld, transformDirection, transformPoint } from '../math/mat4';
import { cross, normalize, type Vec3 } from '../math/vec3';
import { fitToUnitSphere, parseObj } from '../mesh/obj';
import { pickMesh } from '../mesh/pick';
import { cube, plane, torus } from '../mesh/shapes';
import { icoSphere, uvSphere } from '../mesh/sphere';
import { teapot } from '../mesh/teapot';
import type { Mesh } from '../mesh/types';
import type { XYZ } from '../scene/types';
import { formatNumber, t } from './i18n';
import { autoShading } from '../gl/quality';
import { enabledIndex, sceneOf, type AppState, type MeshKind, type Store } from './state';
import { worldVectors, type ViewCamera } from '../scene/observer';
import { LabelPlacer } from './labels';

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

/**
 * Whether the view shows the scene camera's own image: when chosen, and for
 * the side-by-side comparisons, which compare that image.
 */
export function throughCamera(r: AppState['render']): boolean {
  return r.viewpoint === 'camera' || r.compare !== 'none' || r.splitNormals;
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
      // off screen (the student works in the 2D lab or the table), the view is drawn when the changes pause
      if (typeof IntersectionObserver === 'function') {
        const r = this.renderer;
        this.visibility = new IntersectionObserver((records) => r.setVisible(records[records.length - 1].isIntersecting));
        this.visibility.observe(this.canvas);
      }
      this.renderer.onFrame = () => {
        this.drawOverlay();
        // side by side: the largest difference over the whole image, measured once the view is still
        clearTimeout(this.compareTimer);
        if (this.store.state.render.compare !== 'none') {
          this.compareTimer = window.setTimeout(() => {
            this.compareDiff = this.renderer?.compareDifference() ?? null;
            this.drawOverlay();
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
    const view = lookAt(mat4Identity(), cam.eye, cam.target, cam.up);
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

  /** World point → CSS pixel position in the canvas, as the view shows it, or null behind the viewer. */
  project(world: ArrayLike<number>, rect: { width: number; height: number } = this.canvas.getBoundingClientRect()): [number, number] | null {
    if (!this.renderer) return null;
    const cam = this.displayCamera();
    const view = lookAt(mat4Identity(), cam.eye, cam.target, cam.up);
    const c = transformPoint([0, 0, 0], view, world as XYZ);
    if (!(c[2] < 0)) return null;
    const tan = Math.tan(this.renderer.options.fovY / 2);
    const aspect = this.canvas.width / this.canvas.height;
    const xn = c[0] / (-c[2] * tan * aspect), yn = c[1] / (-c[2] * tan);
    if (!Number.isFinite(xn) || !Number.isFinite(yn)) return null;
    return [((xn + 1) / 2) * rect.width, ((1 - yn) / 2) * rect.height];
  }

  /** Length of the drawn vectors, in world units: a fixed share of the view's height at the point's depth. */
  private arrowLength(s: AppState, P: Vec3): number {
    const cam = this.displayCamera(s);
    const dist = Math.hypot(cam.eye[0] - P[0], cam.eye[1] - P[1], cam.eye[2] - P[2]);
    // a larger share on a small view (a phone), so a foreshortened vector is still an arrow
    const share = 0.3 * Math.min(1.6, Math.max(1, 400 / Math.max(1, this.canvas.clientHeight)));
    return share * dist * Math.tan((this.renderer?.options.fovY ?? 0.8) / 2);
  }

  private drawOverlay(): void {
    const s = this.store.state;
    const svg = this.overlay;
    svg.replaceChildren();
    const r = this.canvas.getBoundingClientRect();
    svg.setAttribute('viewBox', `0 0 ${r.width} ${r.height}`);
    const defs = document.createElementNS(SVG, 'defs');
    defs.innerHTML = '<marker id="arrowhead" viewBox="0 0 10 10" refX="8" refY="5" markerUnits="userSpaceOnUse" markerWidth="16" markerHeight="16" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker>';
    svg.append(defs);
    const presenter = document.body.classList.contains('presenter');
    const labels = new LabelPlacer(r.width, r.height, presenter ? 26 : 17);
    const observer = !throughCamera(s.render);
    const proj = (p: ArrayLike<number>) => this.project(p, r);
    // the point and its vectors in world coordinates (N by (M^T)^-1), lit by the scene's eye
    const enabled = s.lights.map((l, i) => ({ l, i })).filter(({ l }) => l.enabled);
    const w = worldVectors({ camera: s.camera, model: s.model, lights: enabled.map(({ l }) => l) }, s.point);
    const P = w.P;
    const len = this.arrowLength(s, P);
    this.arrowScale = len;
    const eye = s.camera.eye;
    const eyeDistance = Math.hypot(eye[0] - P[0], eye[1] - P[1], eye[2] - P[2]);
    const arrows: Array<{ dir: Vec3; label: string; cls: string; dash?: string; handle?: 'N' | 'L'; length: number }> = [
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
    const p0 = proj(P);
    // every mark is blocked before any label is placed: the eye, the light gizmos, arrowheads and shafts
    const eyeAt = observer ? this.drawEye(s, proj, len, P) : null;
    if (eyeAt) labels.block(eyeAt[0], eyeAt[1], 15);
    const gizmoAt = s.lights.map((l) => (s.render.gizmos && l.enabled ? proj(l.position) : null));
    for (const q of gizmoAt) if (q) labels.block(q[0], q[1], 8);
    if (p0) {
      labels.block(p0[0], p0[1], 9);
      const tips = arrows.map((a) => (a.dir[0] === 0 && a.dir[1] === 0 && a.dir[2] === 0 ? null : proj([P[0] + a.dir[0] * a.length, P[1] + a.dir[1] * a.length, P[2] + a.dir[2] * a.length])));
      for (const tip of tips) {
        if (!tip) continue;
        labels.block(tip[0], tip[1], 9);
        labels.blockLine(p0, tip);
      }
      arrows.forEach((a, idx) => {
        const tip = tips[idx];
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
          h.addEventListener('pointerdown', (e) => {
            e.preventDefault();
            e.stopPropagation();
            this.canvas.setPointerCapture(e.pointerId);
            this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
            // where a light's dot and the tip overlap, the nearer of the two is what the student grabbed
            const light = this.lightAt(e.clientX, e.clientY);
            const r = this.canvas.getBoundingClientRect();
            const dot = light >= 0 ? this.project(this.store.state.lights[light].position) : null;
            const toDot = dot ? Math.hypot(dot[0] + r.left - e.clientX, dot[1] + r.top - e.clientY) : Infinity;
            const toTip = Math.hypot(tip[0] + r.left - e.clientX, tip[1] + r.top - e.clientY);
            this.drag = light >= 0 && toDot < toTip
              ? { mode: 'light', x: e.clientX, y: e.clientY, moved: false, light, axis: e.shiftKey, start: [...this.store.state.lights[light].position] as XYZ }
              : { mode: 'vector', vector: a.handle, x: e.clientX, y: e.clientY, moved: false, light: s.selectedLight, axis: false, start: [0, 0, 0] };
          });
          svg.append(h);
        }
      });
      const dot = document.createElementNS(SVG, 'circle');
      dot.setAttribute('cx', String(p0[0]));
      dot.setAttribute('cy', String(p0[1]));
      dot.setAttribute('r', '5');
      dot.classList.add('picked-point');
      svg.append(dot);
    }
    this.drawAxes(s, proj, labels, len);
    if (s.render.compare !== 'none' && !s.render.splitNormals) {
      // the comparison: what each half shows, in words, and the largest difference over the image
      const left = s.render.shading === 'flat' ? 'Flat' : s.render.shading === 'gouraud' ? 'Gouraud' : 'Phong';
      const right = s.render.compare === 'gouraud' ? 'Gouraud' : 'Blinn-Phong';
      const leftName = s.render.compare === 'blinn' ? (s.render.reflectionModel === 'blinn' ? 'Blinn-Phong' : 'Phong (R·V)') : left;
      for (const [x, text, anchor] of [[8, leftName, 'start'], [r.width - 8, right, 'end']] as const) {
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
      if (this.compareDiff !== null) {
        const diff = document.createElementNS(SVG, 'text');
        diff.setAttribute('x', String(r.width / 2));
        diff.setAttribute('y', '44');
        diff.setAttribute('text-anchor', 'middle');
        diff.classList.add('split-label', 'compare-diff');
        diff.dataset.value = String(this.compareDiff);
        diff.textContent = t(s.lang, 'view3d.compareDiff', { value: formatNumber(this.compareDiff, s.lang, 1) });
        svg.append(diff);
      }
    }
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
      gizmoAt.forEach((q, i) => {
        if (!q) return;
        const text = labels.place(svg, String(i + 1), `light-label${i === s.selectedLight ? ' selected' : ''}`, null, q);
        text?.setAttribute('data-light', String(i));
      });
    }
    if (eyeAt) labels.place(svg, t(s.lang, 'view3d.eyeLabel'), 'eye-label', null, eyeAt);
    const inset = this.insetRect();
    if (inset) {
      const frame = document.createElementNS(SVG, 'rect');
      frame.setAttribute('x', String(inset.x));
      frame.setAttribute('y', String(inset.y));
      frame.setAttribute('width', String(inset.width));
      frame.setAttribute('height', String(inset.height));
      frame.classList.add('inset-frame');
      const caption = document.createElementNS(SVG, 'text');
      caption.setAttribute('x', String(inset.x + 6));
      caption.setAttribute('y', String(inset.y + 16));
      caption.classList.add('inset-label');
      caption.textContent = t(s.lang, 'view3d.insetLabel');
      svg.append(frame, caption);
    }
  }

  /** The scene's camera as an object: an eye with a small view frustum, a dashed line to the point, draggable. */
  private drawEye(s: AppState, proj: (p: ArrayLike<number>) => [number, number] | null, len: number, P: Vec3): [number, number] | null {
    const svg = this.overlay;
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
    const view = lookAt(mat4Identity(), eye, target, up);
    const right = [view[0], view[4], view[8]], upv = [view[1], view[5], view[9]], back = [view[2], view[6], view[10]];
    const depth = len * 0.8, tan = Math.tan((this.renderer?.options.fovY ?? 0.8) / 2);
    const aspect = this.canvas.width / Math.max(1, this.canvas.height);
    const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([a, b]) => proj([0, 1, 2].map((k) => eye[k] - back[k] * depth + right[k] * a * depth * tan * aspect + upv[k] * b * depth * tan)));
    if (e && corners.every((c) => c)) {
      const path = document.createElementNS(SVG, 'path');
      const c = corners as Array<[number, number]>;
      path.setAttribute('d', `M${c.map((q) => q.join(',')).join(' L')} Z ${c.map((q) => `M${e[0]},${e[1]} L${q[0]},${q[1]}`).join(' ')}`);
      path.classList.add('eye-frustum');
      svg.append(path);
    }
    if (!e) return null;
    const g = document.createElementNS(SVG, 'g');
    g.classList.add('eye-handle', 'sym-V');
    g.setAttribute('transform', `translate(${e[0]},${e[1]})`);
    g.innerHTML = '<circle r="13"></circle><path class="eye-lid" d="M-10,0 Q0,-10 10,0 Q0,10 -10,0 Z"></path><circle class="eye-pupil" r="3.5"></circle>';
    g.addEventListener('pointerdown', (ev) => {
      ev.preventDefault();
      ev.stopPropagation();
      this.canvas.setPointerCapture(ev.pointerId);
      this.pointers.set(ev.pointerId, { x: ev.clientX, y: ev.clientY });
      this.drag = { mode: 'eye', x: ev.clientX, y: ev.clientY, moved: false, light: -1, axis: ev.shiftKey, start: [...s.camera.eye] as XYZ };
    });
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
      const view = lookAt(mat4Identity(), s.camera.eye, s.camera.target, s.camera.up);
      axes = [0, 1, 2].map((r) => [view[r] * len, view[4 + r] * len, view[8 + r] * len]);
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
      this.overlay.append(line);
      labels.place(this.overlay, names[i], 'axis-label', o, tip);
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

  zoom(factor: number): void {
    this.store.update((d) => {
      const { eye, target } = throughCamera(d.render) ? d.camera : d.observer;
      const off = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
      const r = Math.hypot(off[0], off[1], off[2]);
      const next = Math.max(0.2, Math.min(200, r * factor));
      for (let k = 0; k < 3; k++) eye[k] = target[k] + (off[k] * next) / r;
    });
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
    const view = lookAt(mat4Identity(), cam.eye, cam.target, cam.up);
    // camera-space direction to world: the transpose of View's rotation
    const dc = [xn * tan * (this.canvas.width / this.canvas.height), yn * tan, -1];
    const d: Vec3 = [view[0] * dc[0] + view[1] * dc[1] + view[2] * dc[2], view[4] * dc[0] + view[5] * dc[1] + view[6] * dc[2], view[8] * dc[0] + view[9] * dc[1] + view[10] * dc[2]];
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
    const view = lookAt(mat4Identity(), cam.eye, cam.target, cam.up);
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
