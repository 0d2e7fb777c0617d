/**
 * Grading a student's shader pixel by pixel against the float64 reference
 * (src/math), from the G-buffer the lab's template writes: the student's I,
 * the camera-space position, the true interpolated normal and the object
 * normal. Typical mistakes are recognised by re-rendering them in float64
 * ("mistake models") and finding the one the student's image matches.
 */
import { attenuation } from '../math/attenuation';
import { createPointShading, shade, type CameraLight } from '../math/lighting';
import { reflectLecture } from '../math/reflect';
import { diffuseFactor, specularFactor } from '../math/specular';
import type { Vec3 } from '../math/vec3';
import { mat4Identity, normalMatrix } from '../math/mat4';
import { lightToCamera, lightsToCamera, modelViewMatrix, viewMatrix } from '../scene/camera-space';
import type { Stage } from './shader-stages';
import type { LabFrame, LabImages } from '../gl/shader-lab-gl';

/** A stage passes when every interior pixel is within this of the reference. */
export const passTolerance255 = 0.5;

export type { LabImages } from '../gl/shader-lab-gl';

export interface Grade {
  pixels: number;
  max255: number;
  mean255: number;
  /** share of interior pixels within passTolerance255 */
  within: number;
  nonFinite: number;
  passed: boolean;
  /** message keys of recognised mistakes */
  hints: string[];
  /** reference I per pixel (rgb), NaN outside the mesh */
  reference: Float32Array;
}

export const labEye: [number, number, number] = [0, 0.4, 4.4];

export function labMatrices(stage: Stage) {
  const view = viewMatrix(mat4Identity(), { eye: labEye, target: [0, 0, 0], up: [0, 1, 0] });
  const [sx, sy, sz] = stage.scene.scale;
  const model = [sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, sz, 0, 0, 0, 0, 1];
  const modelView = modelViewMatrix(mat4Identity(), view, model);
  return { view, model, modelView };
}

export function cameraLights(stage: Stage): CameraLight[] {
  return lightsToCamera(labMatrices(stage).view, stage.scene.lights);
}

/** The stage as the lab's GL code draws it: matrices, material and lights as plain data. */
export function labFrame(stage: Stage): LabFrame {
  const { view, modelView } = labMatrices(stage);
  const s = stage.scene;
  const nm = new Array<number>(9).fill(0);
  normalMatrix(nm, modelView);
  return {
    lightCount: stage.terms.diffuse || stage.terms.specular ? s.lights.length : 0,
    vertexSide: stage.vertexSide ?? false,
    view, modelView, normalMatrix: nm,
    Ia: s.ambient, ka: s.ka, kd: s.kd, ks: s.ks, n: s.n,
    // cameraLights' positions, by the view matrix already at hand
    lights: s.lights.map((l) => ({ world: l.position, camera: lightToCamera([0, 0, 0], view, l.position), Id: l.Id, Is: l.Is, attenuation: l.attenuation })),
  };
}

type Mistake = 'noNormalize' | 'reversedL' | 'noMaxDiffuse' | 'noMaxSpecular' | 'normalsByM' | 'lightWorld' | 'noAttenuation' | 'noSpecularPower'
  | 'reflectLN' | 'vFromP' | 'plusL' | 'lNotNormalized' | 'IdKdDot' | 'inverseNoTranspose' | 'lightByModelView' | 'noMinFatt';

/** One pixel under a mistake model, float64 (the lecture's terms with one thing done wrong). */
function mistakeColor(kind: Mistake, stage: Stage, P: number[], Nraw: number[], nObj: number[], lights: CameraLight[], mv: number[], out: number[]): void {
  const s = stage.scene;
  const t = stage.terms;
  let N = Nraw;
  if (kind === 'normalsByM') {
    N = [0, 1, 2].map((r) => mv[r] * nObj[0] + mv[4 + r] * nObj[1] + mv[8 + r] * nObj[2]);
  } else if (kind === 'inverseNoTranspose') {
    // normalMatrix gives (M⁻¹)ᵀ column by column, so its rows read as columns are M⁻¹
    const nm = new Array<number>(9).fill(0);
    normalMatrix(nm, mv);
    N = [0, 1, 2].map((r) => nm[r * 3] * nObj[0] + nm[r * 3 + 1] * nObj[1] + nm[r * 3 + 2] * nObj[2]);
  }
  const len = Math.hypot(N[0], N[1], N[2]) || 1;
  if (kind !== 'noNormalize') N = N.map((x) => x / len);
  const lenP = Math.hypot(P[0], P[1], P[2]) || 1;
  // V = normalize(P): from the eye to the point instead of back
  const V = P.map((x) => (kind === 'vFromP' ? x : -x) / lenP);
  for (let c = 0; c < 3; c++) out[c] = t.ambient ? s.ambient[c] * s.ka[c] : 0;
  lights.forEach((l, i) => {
    const w = s.lights[i].position;
    // the world position as it is, or multiplied by Model·View instead of View
    const lp = kind === 'lightWorld' ? w : kind === 'lightByModelView' ? [0, 1, 2].map((r) => mv[r] * w[0] + mv[4 + r] * w[1] + mv[8 + r] * w[2] + mv[12 + r]) : l.position;
    let toL = [lp[0] - P[0], lp[1] - P[1], lp[2] - P[2]];
    if (kind === 'reversedL') toL = toL.map((x) => -x);
    const d = Math.hypot(toL[0], toL[1], toL[2]) || 1;
    const L = kind === 'lNotNormalized' ? toL : toL.map((x) => x / d);
    const NdotL = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
    // reflect(L, N) = L − 2(N·L)N is −R; R = 2N(N·L) + L has the wrong sign on L
    const R = kind === 'reflectLN' ? [0, 1, 2].map((k) => L[k] - 2 * N[k] * NdotL) : kind === 'plusL' ? [0, 1, 2].map((k) => 2 * N[k] * NdotL + L[k]) : reflectLecture([0, 0, 0], N as Vec3, L as Vec3);
    const RdotV = R[0] * V[0] + R[1] * V[1] + R[2] * V[2];
    // where the mistake is elsewhere, the equation's own factors (src/math), unclamped above as a shader's
    const c = l.attenuation;
    const fatt = kind === 'noAttenuation' ? 1 : kind === 'noMinFatt' ? 1 / (c[0] + c[1] * d + c[2] * d * d) : attenuation(c[0], c[1], c[2], d);
    const diff = kind === 'noMaxDiffuse' ? NdotL : diffuseFactor(NdotL, Infinity);
    // pow of a negative number is undefined in GLSL; some drivers give NaN, others |x|^n
    const spec = kind === 'noSpecularPower' ? Math.max(0, RdotV) : kind === 'noMaxSpecular' ? Math.pow(Math.abs(RdotV), s.n) : specularFactor(RdotV, s.n, Infinity);
    // I_d·k_d and I_s·k_s as dot products: one grey number instead of a colour
    const dotDiffuse = l.Id[0] * s.kd[0] + l.Id[1] * s.kd[1] + l.Id[2] * s.kd[2], dotSpecular = l.Is[0] * s.ks[0] + l.Is[1] * s.ks[1] + l.Is[2] * s.ks[2];
    for (let k = 0; k < 3; k++) {
      const id = kind === 'IdKdDot' ? dotDiffuse : l.Id[k] * s.kd[k], is = kind === 'IdKdDot' ? dotSpecular : l.Is[k] * s.ks[k];
      out[k] += fatt * ((t.diffuse ? id * diff : 0) + (t.specular ? is * spec : 0));
    }
  });
}

const mistakesFor = (stage: Stage): Mistake[] => {
  const m: Mistake[] = [];
  if (stage.terms.diffuse) m.push('noNormalize', 'reversedL', 'noMaxDiffuse', 'lNotNormalized', 'IdKdDot', 'lightWorld');
  if (stage.terms.specular) m.push('noSpecularPower', 'noMaxSpecular', 'reflectLN', 'vFromP', 'plusL');
  if (stage.scene.lights.some((l) => l.attenuation[1] !== 0 || l.attenuation[2] !== 0 || l.attenuation[0] !== 1)) m.push('noAttenuation');
  if (stage.scene.lights.some((l) => l.attenuation[0] < 1)) m.push('noMinFatt');
  if (stage.vertexSide) m.push('normalsByM', 'inverseNoTranspose', 'lightByModelView');
  return m;
};

/**
 * reflect(L, N) and V = normalize(P) give the same picture ((−R)·V = R·(−V)):
 * the student's code says which of the two it is.
 */
function whichSign(code: string | undefined): Mistake | null {
  if (!code) return null;
  const c = code.replace(/\/\/[^\n]*|\/\*[\s\S]*?\*\//g, ' ');
  if (/reflect\s*\(\s*L\s*,/.test(c)) return 'reflectLN';
  if (/normalize\s*\(\s*P\s*\)/.test(c)) return 'vFromP';
  return null;
}

export function gradeImages(img: LabImages, stage: Stage, code?: string): Grade {
  const { width, height, color, position, normal, object } = img;
  const lights = cameraLights(stage).slice(0, stage.terms.diffuse || stage.terms.specular ? undefined : 0);
  const s = stage.scene;
  const shading = createPointShading(lights.length);
  const material = { ka: s.ka, kd: s.kd, ks: s.ks, n: s.n };
  const reference = new Float32Array(width * height * 3).fill(NaN);
  const covered = (x: number, y: number) => x >= 0 && y >= 0 && x < width && y < height && position[(y * width + x) * 4 + 3] === 1;
  const interior: number[] = [];
  for (let y = 1; y < height - 1; y++) for (let x = 1; x < width - 1; x++) {
    let ok = true;
    for (let dy = -1; dy <= 1 && ok; dy++) for (let dx = -1; dx <= 1; dx++) if (!covered(x + dx, y + dy)) { ok = false; break; }
    if (ok) interior.push(y * width + x);
  }
  let max = 0, sum = 0, within = 0, nonFinite = 0;
  const P = [0, 0, 0] as [number, number, number], N = [0, 0, 0] as [number, number, number];
  for (let p = 0; p < width * height; p++) {
    if (position[p * 4 + 3] !== 1) continue;
    P[0] = position[p * 4]; P[1] = position[p * 4 + 1]; P[2] = position[p * 4 + 2];
    N[0] = normal[p * 4]; N[1] = normal[p * 4 + 1]; N[2] = normal[p * 4 + 2];
    shade(shading, P, N, s.ambient, material, lights, { specular: 'lecture', reflect: 'lecture' });
    for (let c = 0; c < 3; c++) {
      let v = stage.terms.ambient ? shading.ambient[c] : 0;
      for (const tm of shading.lights) v += (stage.terms.diffuse ? tm.diffuse[c] : 0) + (stage.terms.specular ? tm.specular[c] : 0);
      reference[p * 3 + c] = v;
    }
  }
  for (const p of interior) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const g = color[p * 4 + c];
      if (!Number.isFinite(g)) { nonFinite++; worst = Infinity; break; }
      worst = Math.max(worst, Math.abs(g - reference[p * 3 + c]) * 255);
    }
    if (Number.isFinite(worst)) sum += worst;
    max = Math.max(max, worst);
    if (worst <= passTolerance255) within++;
  }
  const pixels = interior.length;
  const passed = pixels > 0 && max <= passTolerance255;
  const hints: string[] = [];
  if (!passed) {
    if (nonFinite > 0) hints.push('lab.hint.nan');
    // which mistake model does the student's image match?
    const { modelView } = labMatrices(stage);
    const out = [0, 0, 0];
    let best: { kind: Mistake; max: number } | null = null;
    for (const kind of mistakesFor(stage)) {
      let m = 0;
      for (const p of interior) {
        const Pp = [position[p * 4], position[p * 4 + 1], position[p * 4 + 2]];
        mistakeColor(kind, stage, Pp, [normal[p * 4], normal[p * 4 + 1], normal[p * 4 + 2]], [object[p * 4], object[p * 4 + 1], object[p * 4 + 2]], lights, modelView as number[], out);
        for (let c = 0; c < 3; c++) {
          const g = color[p * 4 + c];
          // relative where the mistake makes I huge (R = 2N(N·L) + L raised to n): float32 keeps ~7 digits, not 1/255 of 1e11
          if (Number.isFinite(g)) m = Math.max(m, (Math.abs(g - out[c]) * 255) / Math.max(1, Math.abs(out[c]) * 1e-4 * 255));
        }
        if (m > 4) break;
      }
      if (m <= 1.5 && (!best || m < best.max)) best = { kind, max: m };
    }
    if (best && (best.kind === 'reflectLN' || best.kind === 'vFromP')) best.kind = whichSign(code) ?? best.kind;
    if (best) hints.push(`lab.hint.${best.kind}`);
    if (hints.length === 0) hints.push('lab.hint.generic');
  }
  return { pixels, max255: max, mean255: pixels ? sum / pixels : 0, within: pixels ? within / pixels : 0, nonFinite, passed, hints, reference };
}
