/**
 * The mesh program's uniforms, as a table from each scene field and option
 * to its uniform. A uniform the variant does not use (a term it left out,
 * the generic program's switches) has no location and is skipped.
 */
import type { SceneLight } from '../scene/types';
import type { GpuLight } from './conditioning';
import { gpuLights, type Frame } from './frame';
import type { Program } from './program';
import type { RenderOptions } from './render-options';
import { termSwitches, type RenderScene } from './variants';

type XYZ = [number, number, number];

/** What the shader's lighting was given, rounded to float32 as uploaded: the reference of compareWithReference. */
export interface GpuInputs {
  /** the eye relative to the frame's origin (−origin): V = normalize(eye − P) */
  eye: XYZ;
  Ia: XYZ;
  ka: XYZ;
  kd: XYZ;
  ks: XYZ;
  n: number;
  /** camera coordinates divided by the frame's scale, relative to its origin, with c1–c3 for those distances (conditioning.ts) */
  lights: Array<{ position: XYZ; Id: XYZ; Is: XYZ; attenuation: XYZ }>;
}

const float32 = (v: readonly number[]): XYZ => [Math.fround(v[0]), Math.fround(v[1]), Math.fround(v[2])];

/** The lecture's symbols: I_a, k_a, k_d, k_s (vec3) and n. */
const material: ReadonlyArray<[string, (s: RenderScene) => readonly number[]]> = [
  ['u_Ia', (s) => s.ambient],
  ['u_ka', (s) => s.material.ka],
  ['u_kd', (s) => s.material.kd],
  ['u_ks', (s) => s.material.ks],
];

/** Per light, an array of vec3: the position and c1–c3 as conditioned for the GPU, I_d and I_s as given. */
const perLight: ReadonlyArray<[string, (g: GpuLight, l: SceneLight) => readonly number[]]> = [
  ['u_lightPosition', (g) => g.position],
  ['u_Id', (_, l) => l.Id],
  ['u_Is', (_, l) => l.Is],
  ['u_attenuation', (g) => g.attenuation],
];

/** Switches outside the light loop: the generic program's (a specialised one has them as #define). */
const switches: ReadonlyArray<[string, (o: RenderOptions) => boolean]> = [
  ['u_flipBackFaces', (o) => o.backFaces === 'flip'],
  ['u_renormalize', (o) => o.renormalize],
  ['u_overexposure', (o) => o.overexposure],
];

/** The generic program's modes, in the order of its ivec4 u_modes. */
const modes: ReadonlyArray<(s: RenderScene, o: RenderOptions) => boolean> = [
  (_, o) => o.reflectionModel === 'blinn',
  (s) => s.options.specular === 'gated',
  (s) => s.options.reflect === 'glsl',
  (_, o) => o.specularPower === 'naive',
];

/** Uploads everything the mesh program reads; returns the lighting inputs as the GPU got them. */
export function uploadMeshUniforms(gl: WebGL2RenderingContext, p: Program, scene: RenderScene, options: RenderOptions, lights: readonly SceneLight[], generic: boolean, frame: Frame): GpuInputs {
  const u = p.uniforms;
  const at = (name: string) => u.get(name) ?? null;
  gl.uniformMatrix4fv(at('u_modelView'), false, frame.modelView);
  gl.uniformMatrix4fv(at('u_projection'), false, frame.projection);
  gl.uniformMatrix3fv(at('u_normalMatrix'), false, frame.normalMatrix);
  for (const [name, get] of material) {
    const v = get(scene);
    gl.uniform3f(at(name), v[0], v[1], v[2]);
  }
  gl.uniform1f(at('u_n'), scene.material.n);
  const eye = [-frame.origin[0], -frame.origin[1], -frame.origin[2]];
  gl.uniform3f(at('u_eye'), eye[0], eye[1], eye[2]);
  const gpu = gpuLights(frame, lights);
  if (lights.length) {
    for (const [name, get] of perLight) {
      const loc = at(name);
      if (loc) gl.uniform3fv(loc, Float32Array.from(lights.flatMap((l, i) => get(gpu[i], l))));
    }
  }
  for (const [name, get] of switches) gl.uniform1i(at(name), get(options) ? 1 : 0);
  if (generic) {
    gl.uniform1i(at('u_lightCount'), lights.length);
    const t = termSwitches(options);
    gl.uniform3f(at('u_terms'), t[0], t[1], t[2]);
    const [a, b, c, d] = modes.map((m) => (m(scene, options) ? 1 : 0));
    gl.uniform4i(at('u_modes'), a, b, c, d);
  }
  const m = scene.material;
  return {
    eye: float32(eye),
    Ia: float32(scene.ambient), ka: float32(m.ka), kd: float32(m.kd), ks: float32(m.ks), n: Math.fround(m.n),
    lights: lights.map((l, i) => ({ position: float32(gpu[i].position), Id: float32(l.Id), Is: float32(l.Is), attenuation: float32(gpu[i].attenuation) })),
  };
}
