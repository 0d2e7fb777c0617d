/**
 * The messages of the shader lab (the editor, the grader), in both languages: loaded
 * with the code that shows them, not with the first screen (addMessages in i18n.ts).
 */
import { addMessages } from './i18n';

const de = {
  'lab.noFloat': 'Übersetzt. Dieser Browser kann keine Gleitkomma-Bilder rendern (EXT_color_buffer_float fehlt), deshalb kann der Shader hier nicht Pixel für Pixel bewertet werden.',
  'lab.editorLabel': 'GLSL-Code der Stufe',
  'lab.docsTitle': 'Was die Vorlage bereitstellt',
  'lab.docs': 'Die Vorlage ruft auf: I = ambient() + Σ lightTerm(i, normal, P).\nEingaben (alle Vektoren in Kamerakoordinaten, das Auge ist der Ursprung):\n  normal  interpolierte Normale (nicht normiert!)\n  P       der Punkt\nUniforms:\n  vec3 u_Ia, u_ka, u_kd, u_ks;  float u_n;\n  vec3 u_lightPosition[i]  Lichtposition (Kamera)   vec3 u_lightWorld[i]  (Welt)\n  vec3 u_Id[i], u_Is[i], u_attenuation[i] (c1, c2, c3)\n  mat4 u_view, u_modelView\nStufe 6 zusätzlich: vec3 cameraNormal(vec3 nObject), vec3 cameraLight(int i).\nSchleifen sind nicht erlaubt und nicht nötig: die Vorlage summiert.',
  'lab.reset': 'Zurücksetzen',
  'lab.export': 'Als Datei speichern',
  'lab.import': 'Datei laden …',
  'lab.link': 'Link zu dieser Stufe',
  'lab.tooLarge': '{file}: zu groß (höchstens 100 kB)',
  'lab.corrupt': 'Gespeicherter Shader-Code war unlesbar und wurde verworfen.',
  'lab.notCompiled': 'Nicht übersetzt – die Hauptansicht läuft unverändert weiter:',
  'lab.forbidden': '„{word}“ ist hier nicht erlaubt: die Vorlage summiert über die Lichter, Schleifen und Präprozessor braucht es nicht.',
  'lab.passed': 'Bestanden: jedes Pixel liegt innerhalb der Toleranz.',
  'lab.failed': 'Noch nicht: höchstens {tol}/255 Abweichung pro Pixel erlaubt.',
  'lab.metrics': 'max. Fehler {max}/255 · mittlerer Fehler {mean}/255 · {within} % der Pixel innerhalb {tol}/255 · NaN-Pixel: {nan}',
  'lab.imageStudent': 'Dein Shader',
  'lab.imageReference': 'Referenz (float64)',
  'lab.imageDifference': 'Differenz: rot zu hell, blau zu dunkel (volle Farbe = {scale}/255)',
  'lab.hint.nan': 'Manche Pixel sind NaN: pow() einer negativen Zahl ist in GLSL undefiniert – fehlt max(0, ·) vor dem Potenzieren?',
  'lab.hint.generic': 'Vergleiche die Differenz mit der Referenz: wo ist dein Bild zu hell (rot) oder zu dunkel (blau)?',
  'lab.neutral': 'Noch kein Versuch: links dein Bild, in der Mitte das Ziel. Ergänze den Code: er wird nach einer Tipp-Pause übersetzt und geprüft (oder mit „Jetzt übersetzen“).',
  'lab.showSolution': 'Lösung zeigen',
  'lab.hideSolution': 'Lösung ausblenden',
  'lab.useSolution': 'Lösung in den Editor übernehmen',
  'lab.err.undeclared': 'Unbekannter Name: Tippfehler, oder nicht deklariert?',
  'lab.err.syntax': 'Syntaxfehler: fehlt ein Semikolon oder eine Klammer?',
  'lab.err.overload': 'Diese Funktion gibt es nicht für diese Argumenttypen (float und vec3 gemischt?).',
  'lab.err.types': 'Die Typen passen nicht: int und float mischen geht in GLSL nicht, schreibe z. B. 1.0 statt 1.',
  'lab.err.redefinition': 'Der Name ist schon vergeben.',
  'lab.err.return': 'Die Funktion muss einen Wert zurückgeben.',
  'lab.err.missing': 'Eine Funktion der Vorlage fehlt (ambient, lightTerm, in Stufe 6 auch cameraNormal und cameraLight).',
} as const;

export type ShaderLabMessageKey = keyof typeof de;

const en: Record<ShaderLabMessageKey, string> = {
  'lab.noFloat': 'Compiled. This browser cannot render floating-point images (EXT_color_buffer_float is missing), so the shader cannot be graded pixel by pixel here.',
  'lab.editorLabel': 'GLSL code of the stage',
  'lab.docsTitle': 'What the template provides',
  'lab.docs': 'The template calls: I = ambient() + Σ lightTerm(i, normal, P).\nInputs (all vectors in camera coordinates, the eye is the origin):\n  normal  the interpolated normal (not unit length!)\n  P       the point\nUniforms:\n  vec3 u_Ia, u_ka, u_kd, u_ks;  float u_n;\n  vec3 u_lightPosition[i]  light position (camera)   vec3 u_lightWorld[i]  (world)\n  vec3 u_Id[i], u_Is[i], u_attenuation[i] (c1, c2, c3)\n  mat4 u_view, u_modelView\nStage 6 also: vec3 cameraNormal(vec3 nObject), vec3 cameraLight(int i).\nLoops are neither allowed nor needed: the template sums.',
  'lab.reset': 'Reset',
  'lab.export': 'Save as file',
  'lab.import': 'Load file …',
  'lab.link': 'Link to this stage',
  'lab.tooLarge': '{file}: too large (at most 100 kB)',
  'lab.corrupt': 'Stored shader code was unreadable and has been discarded.',
  'lab.notCompiled': 'Not compiled – the main view keeps running unchanged:',
  'lab.forbidden': '"{word}" is not allowed here: the template sums over the lights, no loops or preprocessor needed.',
  'lab.passed': 'Passed: every pixel is within the tolerance.',
  'lab.failed': 'Not yet: at most {tol}/255 difference per pixel allowed.',
  'lab.metrics': 'max error {max}/255 · mean error {mean}/255 · {within} % of pixels within {tol}/255 · NaN pixels: {nan}',
  'lab.imageStudent': 'Your shader',
  'lab.imageReference': 'Reference (float64)',
  'lab.imageDifference': 'Difference: red too bright, blue too dark (full colour = {scale}/255)',
  'lab.hint.nan': 'Some pixels are NaN: pow() of a negative number is undefined in GLSL – is max(0, ·) missing before the power?',
  'lab.hint.generic': 'Compare the difference with the reference: where is your image too bright (red) or too dark (blue)?',
  'lab.neutral': 'No attempt yet: your image on the left, the goal in the middle. Complete the code: it is compiled and checked after a pause in typing (or with "Compile now").',
  'lab.showSolution': 'Show solution',
  'lab.hideSolution': 'Hide solution',
  'lab.useSolution': 'Put the solution into the editor',
  'lab.err.undeclared': 'Unknown name: a typo, or not declared?',
  'lab.err.syntax': 'Syntax error: a missing semicolon or bracket?',
  'lab.err.overload': 'No such function for these argument types (float and vec3 mixed?).',
  'lab.err.types': 'The types do not match: GLSL does not mix int and float, write 1.0 rather than 1.',
  'lab.err.redefinition': 'That name is taken already.',
  'lab.err.return': 'The function must return a value.',
  'lab.err.missing': 'A function of the template is missing (ambient, lightTerm, in stage 6 also cameraNormal and cameraLight).',
};

export const shaderLabMessages = { de, en };
addMessages(shaderLabMessages);
