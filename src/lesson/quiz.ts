/**
 * The lecture's discussion questions as predict-then-reveal quizzes: choose,
 * then reveal which choices are right and why. Texts in our own words.
 */
import type { Text } from './text';

export interface Question {
  id: string;
  prompt: Text;
  /** several choices may be right */
  multiple: boolean;
  choices: Array<{ id: string; label: Text; correct: boolean }>;
  explanation: Text;
}

const c = (id: string, de: string, en: string, correct: boolean) => ({ id, label: { de, en }, correct });

export const questions: readonly Question[] = [
  {
    id: 'light', multiple: true,
    prompt: { de: 'Welche Eigenschaften der Lichtquellen gehen in die Beleuchtung ein?', en: 'Which properties of the lights enter the lighting?' },
    choices: [c('Id', 'diffuse Intensität I_d', 'diffuse intensity I_d', true), c('Is', 'spekulare Intensität I_s', 'specular intensity I_s', true),
      c('fatt', 'Abschwächung f_att mit c₁, c₂, c₃', 'attenuation f_att with c₁, c₂, c₃', true), c('pos', 'die Position (Punktlicht)', 'the position (point light)', true),
      c('kd', 'der Koeffizient k_d', 'the coefficient k_d', false), c('n', 'der Exponent n', 'the exponent n', false)],
    explanation: { de: 'Jede Lichtquelle bringt ihre eigenen Intensitäten I_d und I_s (je RGB), ihre Abschwächung und ihre Position mit. k_d und n gehören zum Material.', en: 'Each light brings its own intensities I_d and I_s (RGB each), its attenuation and its position. k_d and n belong to the material.' },
  },
  {
    id: 'object', multiple: true,
    prompt: { de: 'Welche Eigenschaften des Objekts gehen ein?', en: 'Which properties of the object enter?' },
    choices: [c('kd', 'k_d (diffus)', 'k_d (diffuse)', true), c('ks', 'k_s (spekular)', 'k_s (specular)', true), c('ka', 'k_a (ambient)', 'k_a (ambient)', true),
      c('n', 'der Glanzexponent n', 'the shininess exponent n', true), c('Ia', 'I_a', 'I_a', false), c('Id', 'I_d', 'I_d', false)],
    explanation: { de: 'Das Material hat drei Reflexionskoeffizienten (je RGB) und den Exponenten n, der die Größe des Glanzpunkts bestimmt.', en: 'The material has three reflection coefficients (RGB each) and the exponent n, which sets the size of the highlight.' },
  },
  {
    id: 'scene', multiple: false,
    prompt: { de: 'Welche allgemeine Eigenschaft der Szene geht ein?', en: 'Which general property of the scene enters?' },
    choices: [c('Ia', 'die ambiente Intensität I_a', 'the ambient intensity I_a', true), c('V', 'die Blickrichtung V', 'the view direction V', false), c('n', 'der Exponent n', 'the exponent n', false)],
    explanation: { de: 'I_a beleuchtet alles gleichmäßig, unabhängig von Lichtquellen und Geometrie. V hängt vom Punkt und von der Kamera ab.', en: 'I_a lights everything evenly, independent of lights and geometry. V depends on the point and the camera.' },
  },
  {
    id: 'products', multiple: false,
    prompt: { de: 'Werden Intensitäten und Koeffizienten (z. B. I_d · k_d) komponentenweise oder als Skalarprodukt multipliziert?', en: 'Are intensities and coefficients (e.g. I_d · k_d) multiplied componentwise or as a dot product?' },
    choices: [c('component', 'komponentenweise', 'componentwise', true), c('dot', 'als Skalarprodukt', 'as a dot product', false)],
    explanation: { de: 'Rot wird mit Rot multipliziert, Grün mit Grün, Blau mit Blau: das Ergebnis ist wieder eine Farbe (vec3). Ein Skalarprodukt gäbe nur eine Zahl.', en: 'Red times red, green times green, blue times blue: the result is again a colour (vec3). A dot product would give a single number.' },
  },
  {
    id: 'dots', multiple: false,
    prompt: { de: 'Und N und L bzw. R und V?', en: 'And N and L, or R and V?' },
    choices: [c('dot', 'als Skalarprodukt', 'as a dot product', true), c('component', 'komponentenweise', 'componentwise', false)],
    explanation: { de: 'Für Einheitsvektoren ist das Skalarprodukt der Kosinus des Winkels zwischen ihnen: 1 bei 0°, 0 bei 90°, negativ darüber, daher max(0, ·).', en: 'For unit vectors the dot product is the cosine of the angle between them: 1 at 0°, 0 at 90°, negative beyond, hence max(0, ·).' },
  },
  {
    id: 'reflect', multiple: true,
    prompt: { de: 'Wie erhält man zu L den Reflexionsvektor R?', en: 'How do you get the reflection vector R from L?' },
    choices: [c('lecture', 'R = 2·N·(N·L) − L', 'R = 2·N·(N·L) − L', true), c('glsl', 'R = reflect(−L, N) in GLSL', 'R = reflect(−L, N) in GLSL', true),
      c('wrongsign', 'R = reflect(L, N)', 'R = reflect(L, N)', false), c('neg', 'R = −L', 'R = −L', false)],
    explanation: { de: 'GLSLs reflect erwartet den einfallenden Vektor, der zur Fläche zeigt, also −L. reflect(L, N) liefert −R.', en: "GLSL's reflect expects the incident vector pointing at the surface, that is −L. reflect(L, N) gives −R." },
  },
  {
    id: 'normals', multiple: false,
    prompt: { de: 'Womit werden Normalen transformiert, wenn Vertices mit T transformiert werden?', en: 'By what are normals transformed when vertices are transformed by T?' },
    choices: [c('inverseTranspose', '(Tᵀ)⁻¹', '(Tᵀ)⁻¹', true), c('T', 'T', 'T', false), c('transpose', 'Tᵀ', 'Tᵀ', false), c('inverse', 'T⁻¹', 'T⁻¹', false)],
    explanation: { de: 'Eine Normale muss senkrecht auf jeder Kante der Fläche bleiben. Mit (Tᵀ)⁻¹ bleibt das Skalarprodukt mit T-transformierten Kanten 0; mit T nur bei Drehungen und gleichmäßiger Skalierung.', en: 'A normal must stay perpendicular to every edge of the surface. With (Tᵀ)⁻¹ the dot product with edges transformed by T stays 0; with T only for rotations and uniform scaling.' },
  },
  {
    id: 'camera', multiple: false,
    prompt: { de: 'Wo liegt die Kamera in Kamerakoordinaten?', en: 'Where is the camera in camera coordinates?' },
    choices: [c('origin', 'im Ursprung (0, 0, 0)', 'at the origin (0, 0, 0)', true), c('eye', 'bei ihrer Weltposition', 'at its world position', false), c('z', 'bei (0, 0, 1)', 'at (0, 0, 1)', false)],
    explanation: { de: 'Die View-Matrix verschiebt die Kamera in den Ursprung. Deshalb ist V = normalize(−P).', en: 'The view matrix moves the camera to the origin. So V = normalize(−P).' },
  },
];

/** Whether a set of chosen ids is exactly the set of right choices. */
export function isCorrect(q: Question, chosen: readonly string[]): boolean {
  const right = q.choices.filter((x) => x.correct).map((x) => x.id).sort();
  return JSON.stringify([...chosen].sort()) === JSON.stringify(right);
}
