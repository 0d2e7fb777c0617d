/**
 * The GPU image against the float64 reference: every covered interior pixel
 * of a G-buffer is lit again with `src/math` from exactly the float32 values
 * the shader's lighting received (the fragment's camera-space P and N, and
 * the uniforms as uploaded: the eye, light positions and attenuation after
 * conditioning, I_a, k_a, k_d, k_s, n, I_d, I_s), and the difference is
 * measured in units of 1/255. This is the error of the shader's arithmetic
 * alone; the error against the float64 scene itself (the transforms, the
 * rounding of the scene to float32 and the conditioning included) is
 * compareEndToEnd's.
 */
import { createPointShading, shade, type CameraLight, type LightingOptions, type PointShading } from '../math/lighting';
import { pickMesh, type PickableMesh } from '../mesh/pick';
import { mat3TransformVec3, mat4Identity, transformPoint } from '../math/mat4';
import { lightsToCamera, toCameraSpace, viewMatrix } from '../scene/camera-space';
import type { Vec3 } from '../math/vec3';
import type { GBuffer, RenderOptions, RenderScene } from './renderer';
import { viewedLights } from './renderer';

/** specular factors from this on count as inside the highlight */
export const highlightThreshold = 0.01;

export interface AccuracyReport {
  /** interior pixels compared (covered, with all 8 neighbours covered) */
  pixels: number;
  /** largest |GPU − reference| over channels and interior pixels, in 1/255 */
  max255: number;
  mean255: number;
  /** pixels of the whole image (not only the interior) with a NaN or infinite channel */
  nonFinite: number;
  worst: { x: number; y: number; gpu: number[]; reference: number[] } | null;
  /** with an 8-bit image of the same view: max |canvas − round(255·clamp(reference))| over interior pixels */
  max8?: number;
  /** the interior pixels inside the highlight: some light's reference factor max(0, R·V)^n (or N·H) ≥ highlightThreshold */
  highlight: {
    pixels: number;
    /** the largest reference factor sampled: near 1 when the peak is in the image */
    peakFactor: number;
    /** largest error over those pixels, in 1/255 */
    max255: number;
  };
}

/** The reference's lighting options and which terms the render options show. */
function referenceChoice(scene: RenderScene, options: RenderOptions) {
  const lighting: LightingOptions = { ...scene.options, highlight: options.reflectionModel === 'blinn' ? 'blinn' : 'phong', renormalize: options.renormalize };
  const terms = options.terms;
  const useAmbient = terms === 'full' || terms === 'ambient';
  const useDiffuse = terms !== 'ambient' && terms !== 'specular';
  const useSpecular = terms !== 'ambient' && terms !== 'diffuse';
  return { lighting, useAmbient, useDiffuse, useSpecular };
}

/** referenceChoice with the scene's lights in its camera's coordinates, in float64 (the end-to-end reference). */
function referenceSetup(scene: RenderScene, options: RenderOptions) {
  const lights = lightsToCamera(viewMatrix(mat4Identity(), scene.camera), viewedLights(scene, options));
  return { ...referenceChoice(scene, options), lights, shading: createPointShading(lights.length) };
}

/** I of the terms the render options show (the terms switch), from a shaded point. */
function chosenTerms(shading: PointShading, ambient: boolean, diffuse: boolean, specular: boolean): number[] {
  const ref = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    let v = ambient ? shading.ambient[c] : 0;
    for (const t of shading.lights) v += (diffuse ? t.diffuse[c] : 0) + (specular ? t.specular[c] : 0);
    ref[c] = v;
  }
  return ref;
}

/**
 * Where a light's highlight peaks on a sphere of `radius` about the origin
 * (world coordinates): the point whose normal bisects the directions to the
 * light and to the eye, so that R = V (and N = H). Fixed-point iteration.
 */
export function highlightPeak(light: readonly number[], eye: readonly number[], radius: number): [number, number, number] {
  let N = [0, 0, 1];
  for (let i = 0; i < 60; i++) {
    const P = N.map((x) => x * radius);
    const l = light.map((x, j) => x - P[j]), e = eye.map((x, j) => x - P[j]);
    const ll = Math.hypot(...l), le = Math.hypot(...e);
    const h = l.map((x, j) => x / ll + e[j] / le);
    const lh = Math.hypot(...h);
    if (!(lh > 0)) break;
    N = h.map((x) => x / lh);
  }
  return N.map((x) => x * radius) as [number, number, number];
}

/**
 * A vertical field of view (radians) that just holds the region around the
 * peak where the factor is at least highlightThreshold: there the angle
 * between R and V is at most acos(0.01^(1/n)), which the normal reaches after
 * half that turn (Phong) or the whole of it (Blinn-Phong, N·H); seen from
 * `distance`, with a margin of a third. At most 45°; 45° for n = 0.
 */
export function highlightFieldOfView(n: number, distance: number, radius: number, blinn: boolean): number {
  const wide = (45 * Math.PI) / 180;
  if (!(n > 0)) return wide;
  const alpha = Math.acos(Math.min(1, highlightThreshold ** (1 / n)));
  const turn = blinn ? alpha : alpha / 2;
  return Math.min(wide, (2 * 1.33 * radius * turn) / distance);
}

/**
 * Compares a G-buffer with the reference (see the top of this file). With
 * `errorMap` (width·height entries), each interior pixel's largest channel
 * error in 1/255 is written there, and −1 for the other pixels.
 */
export function compareWithReference(g: GBuffer, scene: RenderScene, options: RenderOptions, canvas8?: Uint8Array, errorMap?: Float32Array): AccuracyReport {
  const { lighting, useAmbient, useDiffuse, useSpecular } = referenceChoice(scene, options);
  // the reference is lit from what the GPU was given, in its (scaled) camera coordinates
  const inputs = g.inputs;
  // the core puts the eye at the origin: everything moved by −eye, exactly in float64 (float32 values and sums of two)
  const e = inputs.eye;
  const lights: CameraLight[] = inputs.lights.map((l) => ({ ...l, position: [l.position[0] - e[0], l.position[1] - e[1], l.position[2] - e[2]] }));
  const material = { ka: inputs.ka, kd: inputs.kd, ks: inputs.ks, n: inputs.n };
  const shading = createPointShading(lights.length);
  const { width, height, color, position, normal } = g;
  const covered = (x: number, y: number) => x >= 0 && y >= 0 && x < width && y < height && position[(y * width + x) * 4 + 3] === 1;
  let pixels = 0, sum = 0, max = 0, nonFinite = 0, max8 = 0;
  const highlight = { pixels: 0, peakFactor: 0, max255: 0 };
  let worst: AccuracyReport['worst'] = null;
  const P = [0, 0, 0] as [number, number, number];
  const N = [0, 0, 0] as [number, number, number];
  for (let i = 0; i < width * height * 4; i += 4) {
    if (!Number.isFinite(color[i]) || !Number.isFinite(color[i + 1]) || !Number.isFinite(color[i + 2])) nonFinite++;
  }
  errorMap?.fill(-1);
  for (let y = 1; y < height - 1; y++) {
    for (let x = 1; x < width - 1; x++) {
      let interior = true;
      for (let dy = -1; dy <= 1 && interior; dy++) for (let dx = -1; dx <= 1; dx++) if (!covered(x + dx, y + dy)) { interior = false; break; }
      if (!interior) continue;
      const i = (y * width + x) * 4;
      let pixelError = 0;
      P[0] = position[i] - e[0]; P[1] = position[i + 1] - e[1]; P[2] = position[i + 2] - e[2];
      N[0] = normal[i]; N[1] = normal[i + 1]; N[2] = normal[i + 2];
      shade(shading, P, N, inputs.Ia, material, lights, lighting);
      const ref = chosenTerms(shading, useAmbient, useDiffuse, useSpecular);
      let factor = 0;
      if (useSpecular) for (const t of shading.lights) factor = Math.max(factor, t.specularFactor);
      const inHighlight = factor >= highlightThreshold;
      if (inHighlight) {
        highlight.pixels++;
        highlight.peakFactor = Math.max(highlight.peakFactor, factor);
      }
      pixels++;
      if (canvas8) {
        for (let c = 0; c < 3; c++) {
          const expected = Math.round(255 * Math.min(1, Math.max(0, ref[c])));
          max8 = Math.max(max8, Math.abs(canvas8[i + c] - expected));
        }
      }
      for (let c = 0; c < 3; c++) {
        const e = Math.abs(color[i + c] - ref[c]) * 255;
        const err = Number.isFinite(e) ? e : Infinity;
        sum += err;
        if (!(err <= pixelError)) pixelError = err;
        if (inHighlight && !(err <= highlight.max255)) highlight.max255 = err;
        if (err > max || worst === null) {
          if (err > max) max = err;
          if (err >= max) worst = { x, y, gpu: [color[i], color[i + 1], color[i + 2]], reference: ref };
        }
      }
      if (errorMap) errorMap[y * width + x] = pixelError;
    }
  }
  const report: AccuracyReport = { pixels, max255: max, mean255: pixels ? sum / (pixels * 3) : 0, nonFinite, worst, highlight };
  if (canvas8) report.max8 = max8;
  return report;
}

export interface EndToEndErrors {
  /** largest |P_gpu − P|/|P| */
  position: number;
  /** largest angle in radians between the G-buffer's N and N */
  normal: number;
  /** largest colour difference in 1/255 against the equation at P and N, with the scene's lights by View */
  color255: number;
  /** where each is largest */
  worst: Partial<Record<'P' | 'N' | 'color', { x: number; y: number; gpu: number[]; expected: number[] }>>;
}

export interface EndToEndReport {
  /** sampled interior pixels (facing the eye) whose rays hit the mesh */
  samples: number;
  /**
   * P, N and I where the ray through the pixel centre meets the mesh: this also
   * checks the projection, to the rasteriser's sub-pixel precision (SwiftShader
   * samples about 0.03 px off the centre, which moves P by about 10⁻³ of |P|)
   */
  pixelCentre: EndToEndErrors;
  /**
   * P, N and I where the ray through the GPU's own P meets the mesh: the
   * sub-pixel offset drops out, and what is left is the transforms and the
   * arithmetic, in float32
   */
  alongRay: EndToEndErrors;
}

/** The mesh in camera coordinates, float64: vertices by Model·View, normals by the normal matrix (not normalised). */
function inCameraSpace(mesh: PickableMesh, mv: ArrayLike<number>, nm: ArrayLike<number>): PickableMesh {
  const vertexCount = mesh.positions.length / 3;
  const positions = new Float64Array(vertexCount * 3), normals = new Float64Array(vertexCount * 3);
  const tmp: Vec3 = [0, 0, 0], src: Vec3 = [0, 0, 0];
  for (let v = 0; v < vertexCount; v++) {
    for (let c = 0; c < 3; c++) src[c] = mesh.positions[v * 3 + c];
    transformPoint(tmp, mv as number[], src);
    positions.set(tmp, v * 3);
    for (let c = 0; c < 3; c++) src[c] = mesh.normals[v * 3 + c];
    mat3TransformVec3(tmp, nm as number[], src);
    normals.set(tmp, v * 3);
  }
  return { positions, normals, indices: mesh.indices };
}

const errorFields = { P: 'position', N: 'normal', color: 'color255' } as const;

/** Keeps the larger error and where it was; NaN counts as the worst there is. */
function note(e: EndToEndErrors, what: 'P' | 'N' | 'color', err: number, x: number, y: number, gpu: number[], expected: number[]): void {
  const field = errorFields[what];
  if (!(err <= e[field])) {
    e[field] = Number.isFinite(err) ? err : Infinity;
    e.worst[what] = { x, y, gpu, expected };
  }
}

/**
 * End to end through the transforms: for pixels of a G-buffer (every
 * `stride`-th, interior only) rays are cast in float64 against the mesh's
 * triangles, taken to camera coordinates by the scene's Model·View; the hit
 * point P, the normal interpolated there from the vertex normals by
 * (T^T)^-1, and the equation lit at them with the lights by View, are
 * compared with what the GPU wrote (pixels where the surface is turned from
 * the eye by more than acos(minFacing) are left out). A wrong model-view,
 * normal matrix, light transform or projection upload shows here;
 * compareWithReference (which lights the GPU's own P and N again) cannot see it.
 * `clipFromCamera` is the projection the renderer used (Frame.clipFromCamera,
 * applied to camera coordinates divided by g.positionScale).
 */
export function compareEndToEnd(g: GBuffer, mesh: PickableMesh, scene: RenderScene, options: RenderOptions, clipFromCamera: ArrayLike<number>, stride = 3, minFacing = 0.35): EndToEndReport {
  const { lights, lighting, useAmbient, useDiffuse, useSpecular, shading } = referenceSetup(scene, options);
  const { modelView: mv, normalMatrix: nm } = toCameraSpace({ camera: scene.camera, model: scene.model, lights: [] });
  const cameraMesh = inCameraSpace(mesh, mv, nm);
  const P: Vec3 = [0, 0, 0], N: Vec3 = [0, 0, 0];
  const eye = [0, 0, 0];
  /** the nearest hit of the ray from the eye (the origin) along d, into P and N (unit); false for none */
  const cast = (dx: number, dy: number, dz: number): boolean => {
    const hit = pickMesh(cameraMesh, eye, [dx, dy, dz]);
    if (!hit) return false;
    const len = Math.hypot(...hit.normal);
    for (let i = 0; i < 3; i++) {
      P[i] = hit.position[i];
      N[i] = len > 0 ? hit.normal[i] / len : 0;
    }
    return true;
  };
  const { width, height, color, position, normal, origin } = g;
  const k = g.positionScale;
  const covered = (x: number, y: number) => x >= 0 && y >= 0 && x < width && y < height && position[(y * width + x) * 4 + 3] === 1;
  /** the GPU's P in camera coordinates */
  const gpuP = (i4: number) => [(position[i4] + origin[0]) * k, (position[i4 + 1] + origin[1]) * k, (position[i4 + 2] + origin[2]) * k];
  const errors = (): EndToEndErrors => ({ position: 0, normal: 0, color255: 0, worst: {} });
  const report: EndToEndReport = { samples: 0, pixelCentre: errors(), alongRay: errors() };
  const compare = (e: EndToEndErrors, x: number, y: number, i4: number) => {
    const gp = gpuP(i4);
    note(e, 'P', Math.hypot(gp[0] - P[0], gp[1] - P[1], gp[2] - P[2]) / Math.hypot(P[0], P[1], P[2]), x, y, gp, [...P]);
    const gn = [normal[i4], normal[i4 + 1], normal[i4 + 2]];
    const gl = Math.hypot(gn[0], gn[1], gn[2]);
    const cos = gl > 0 ? (gn[0] * N[0] + gn[1] * N[1] + gn[2] * N[2]) / gl : -1;
    note(e, 'N', Math.acos(Math.max(-1, Math.min(1, cos))), x, y, gn, [...N]);
    shade(shading, P, N, scene.ambient, scene.material, lights, lighting);
    const ref = chosenTerms(shading, useAmbient, useDiffuse, useSpecular);
    const gc = [color[i4], color[i4 + 1], color[i4 + 2]];
    note(e, 'color', Math.max(...gc.map((x0, ch) => Math.abs(x0 - ref[ch]))) * 255, x, y, gc, ref);
  };
  for (let y = 1; y < height - 1; y += stride) {
    for (let x = 1; x < width - 1; x += stride) {
      let interior = true;
      for (let dy = -1; dy <= 1 && interior; dy++) for (let dx = -1; dx <= 1; dx++) if (!covered(x + dx, y + dy)) { interior = false; break; }
      if (!interior) continue;
      // the ray through the pixel centre: NDC → camera coordinates of a symmetric perspective
      const nx = ((x + 0.5) / width) * 2 - 1, ny = ((y + 0.5) / height) * 2 - 1;
      const dx = nx / clipFromCamera[0], dy = ny / clipFromCamera[5], dz = -1;
      if (!cast(dx, dy, dz)) continue;
      // towards the silhouette the surface turns away, and a sub-pixel offset moves P along it by that over |N·V|
      if (Math.abs(N[0] * dx + N[1] * dy + N[2] * dz) / Math.hypot(dx, dy, dz) < minFacing) continue;
      const i4 = (y * width + x) * 4;
      report.samples++;
      compare(report.pixelCentre, x, y, i4);
      // and the ray through the GPU's own P
      const gp = gpuP(i4);
      if (cast(gp[0], gp[1], gp[2])) compare(report.alongRay, x, y, i4);
      else note(report.alongRay, 'P', Infinity, x, y, gp, []);
    }
  }
  return report;
}
