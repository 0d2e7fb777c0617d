/**
 * The shader lab's stages: each names what the student's GLSL must compute,
 * the scene it is graded on, the code to start from and a model solution.
 * The student writes functions only; a fixed template around them sums over
 * the lights, so no student code needs (or may contain) a loop.
 */
import type { Text } from './text';

export interface StageScene {
  ambient: [number, number, number];
  ka: [number, number, number];
  kd: [number, number, number];
  ks: [number, number, number];
  n: number;
  lights: Array<{ position: [number, number, number]; Id: [number, number, number]; Is: [number, number, number]; attenuation: [number, number, number] }>;
  /** model matrix: a non-uniform scale for the vertex-side stage */
  scale: [number, number, number];
}

export interface Stage {
  id: string;
  title: Text;
  task: Text;
  /** which terms the reference contains */
  terms: { ambient: boolean; diffuse: boolean; specular: boolean };
  /** the student computes the normal and the light positions in camera coordinates */
  vertexSide: boolean;
  /** text the source must contain (e.g. GLSL's reflect) */
  requires?: { token: string; message: Text };
  scene: StageScene;
  start: string;
  solution: string;
}

const oneLight: StageScene['lights'] = [{ position: [2.5, 2.5, 2.5], Id: [0.9, 0.85, 0.8], Is: [1, 1, 1], attenuation: [1, 0, 0] }];
const threeLights: StageScene['lights'] = [
  { position: [2.5, 2.5, 2.5], Id: [0.8, 0.3, 0.2], Is: [0.9, 0.9, 0.9], attenuation: [1, 0.05, 0.02] },
  // c₁ < 1: near this light the denominator drops below 1, so an f_att without min(1, ·) shows
  { position: [-3, 1, 2], Id: [0.2, 0.7, 0.3], Is: [0.6, 0.6, 0.6], attenuation: [0.3, 0.05, 0.02] },
  { position: [0, -3, 3], Id: [0.2, 0.3, 0.9], Is: [0.5, 0.5, 0.8], attenuation: [1, 0, 0.04] },
];
const material = { ambient: [0.2, 0.2, 0.2] as [number, number, number], ka: [0.5, 0.4, 0.4] as [number, number, number], kd: [0.7, 0.5, 0.4] as [number, number, number], ks: [0.8, 0.8, 0.8] as [number, number, number], n: 24 };

const ambientSolution = `vec3 ambient() {
  return u_Ia * u_ka;
}`;

const diffuseSolution = `vec3 lightTerm(int i, vec3 normal, vec3 P) {
  vec3 N = normalize(normal);
  vec3 L = normalize(u_lightPosition[i] - P);
  return u_Id[i] * u_kd * max(0.0, dot(N, L));
}`;

const specularLecture = `vec3 lightTerm(int i, vec3 normal, vec3 P) {
  vec3 N = normalize(normal);
  vec3 L = normalize(u_lightPosition[i] - P);
  vec3 V = normalize(-P);
  float NdotL = dot(N, L);
  vec3 R = 2.0 * N * NdotL - L;
  vec3 diffuse = u_Id[i] * u_kd * max(0.0, NdotL);
  vec3 specular = u_Is[i] * u_ks * pow(max(0.0, dot(R, V)), u_n);
  return diffuse + specular;
}`;

const specularReflect = specularLecture.replace('vec3 R = 2.0 * N * NdotL - L;', 'vec3 R = reflect(-L, N);');

const attenuated = `vec3 lightTerm(int i, vec3 normal, vec3 P) {
  vec3 N = normalize(normal);
  vec3 toLight = u_lightPosition[i] - P;
  float d = length(toLight);
  vec3 L = toLight / d;
  vec3 V = normalize(-P);
  vec3 R = reflect(-L, N);
  vec3 c = u_attenuation[i];
  float fatt = min(1.0, 1.0 / (c.x + c.y * d + c.z * d * d));
  vec3 diffuse = u_Id[i] * u_kd * max(0.0, dot(N, L));
  vec3 specular = u_Is[i] * u_ks * pow(max(0.0, dot(R, V)), u_n);
  return fatt * (diffuse + specular);
}`;

const vertexSide = `vec3 cameraNormal(vec3 nObject) {
  // normals by the inverse transpose of Model·View's 3×3
  return transpose(inverse(mat3(u_modelView))) * nObject;
}

vec3 cameraLight(int i) {
  // world → camera: multiply by the view matrix
  return (u_view * vec4(u_lightWorld[i], 1.0)).xyz;
}

${attenuated.replace('u_lightPosition[i] - P', 'cameraLight(i) - P')}`;

const emptyLight = `vec3 lightTerm(int i, vec3 normal, vec3 P) {
  // normal: the interpolated normal in camera coordinates (not unit length!)
  // P: the point in camera coordinates
  return vec3(0.0);
}`;

export const stages: readonly Stage[] = [
  {
    id: 'ambient',
    title: { de: '1 · Ambient', en: '1 · Ambient' },
    task: { de: 'Gib in ambient() den ambienten Term I_a·k_a zurück (komponentenweise).', en: 'Return the ambient term I_a·k_a (componentwise) from ambient().' },
    terms: { ambient: true, diffuse: false, specular: false }, vertexSide: false,
    scene: { ...material, lights: oneLight, scale: [1, 1, 1] },
    start: `vec3 ambient() {\n  return vec3(0.0);\n}\n\n${emptyLight}`,
    solution: `${ambientSolution}\n\n${emptyLight}`,
  },
  {
    id: 'diffuse',
    title: { de: '2 · Diffus, ein Licht', en: '2 · Diffuse, one light' },
    task: { de: 'Ergänze lightTerm(): I_d·k_d·max(0, N·L). Vergiss nicht, die interpolierte Normale zu normieren.', en: 'Complete lightTerm(): I_d·k_d·max(0, N·L). Remember to normalise the interpolated normal.' },
    terms: { ambient: true, diffuse: true, specular: false }, vertexSide: false,
    scene: { ...material, ks: [0, 0, 0], lights: oneLight, scale: [1, 1, 1] },
    start: `${ambientSolution}\n\n${emptyLight}`,
    solution: `${ambientSolution}\n\n${diffuseSolution}`,
  },
  {
    id: 'specular',
    title: { de: '3 · Spekular, R laut Vorlesung', en: '3 · Specular, R as in the lecture' },
    task: { de: 'Ergänze den spekularen Term I_s·k_s·max(0, R·V)ⁿ mit R = 2·N·(N·L) − L und V = normalize(−P).', en: 'Add the specular term I_s·k_s·max(0, R·V)ⁿ with R = 2·N·(N·L) − L and V = normalize(−P).' },
    terms: { ambient: true, diffuse: true, specular: true }, vertexSide: false,
    scene: { ...material, lights: oneLight, scale: [1, 1, 1] },
    start: `${ambientSolution}\n\n${diffuseSolution}`,
    solution: `${ambientSolution}\n\n${specularLecture}`,
  },
  {
    id: 'reflect',
    title: { de: '4 · Mit reflect()', en: '4 · With reflect()' },
    task: { de: 'Berechne R nun mit GLSLs reflect. Achtung: reflect erwartet den einfallenden Vektor −L.', en: "Now compute R with GLSL's reflect. Careful: reflect expects the incident vector −L." },
    terms: { ambient: true, diffuse: true, specular: true }, vertexSide: false,
    requires: { token: 'reflect(', message: { de: 'Diese Stufe verlangt GLSLs reflect(…).', en: "This stage asks for GLSL's reflect(…)." } },
    scene: { ...material, lights: oneLight, scale: [1, 1, 1] },
    start: `${ambientSolution}\n\n${specularLecture}`,
    solution: `${ambientSolution}\n\n${specularReflect}`,
  },
  {
    id: 'lights',
    title: { de: '5 · Drei Lichter mit f_att', en: '5 · Three lights with f_att' },
    task: { de: 'Die Vorlage summiert lightTerm(i, …) über drei Lichter. Gewichte mit f_att = min(1, 1/(c₁ + c₂·d + c₃·d²)), c = u_attenuation[i].', en: 'The template sums lightTerm(i, …) over three lights. Weight by f_att = min(1, 1/(c₁ + c₂·d + c₃·d²)), c = u_attenuation[i].' },
    terms: { ambient: true, diffuse: true, specular: true }, vertexSide: false,
    scene: { ...material, lights: threeLights, scale: [1, 1, 1] },
    start: `${ambientSolution}\n\n${specularReflect}`,
    solution: `${ambientSolution}\n\n${attenuated}`,
  },
  {
    id: 'vertex',
    title: { de: '6 · Normalenmatrix und Licht in Kamerakoordinaten', en: '6 · Normal matrix and light in camera coordinates' },
    task: { de: 'Das Objekt ist nicht-uniform skaliert. Schreibe cameraNormal() (Objekt → Kamera, mit (Mᵀ)⁻¹) und cameraLight() (Welt → Kamera mit der View-Matrix) und nutze sie; u_lightPosition ist in dieser Stufe nicht gesetzt.', en: 'The object is scaled non-uniformly. Write cameraNormal() (object → camera, by (Mᵀ)⁻¹) and cameraLight() (world → camera by the view matrix) and use them; u_lightPosition is not set in this stage.' },
    terms: { ambient: true, diffuse: true, specular: true }, vertexSide: true,
    scene: { ...material, lights: threeLights, scale: [1.8, 0.8, 1] },
    start: `${ambientSolution}\n\nvec3 cameraNormal(vec3 nObject) {\n  return nObject;\n}\n\nvec3 cameraLight(int i) {\n  return u_lightWorld[i];\n}\n\n${attenuated.replace('u_lightPosition[i] - P', 'cameraLight(i) - P')}`,
    solution: `${ambientSolution}\n\n${vertexSide}`,
  },
];

/** Words the student's code must not contain: loops (the template loops) and anything that is not plain GLSL functions. */
export function forbidden(source: string): string | null {
  const code = source.replace(/\/\/[^\n]*|\/\*[\s\S]*?\*\//g, ' ');
  const m = /\b(for|while|do|discard|main)\b|#\s*\w+/.exec(code);
  if (!m) return null;
  return m[0].startsWith('#') ? m[0].replace(/\s+/g, '') : m[1];
}
