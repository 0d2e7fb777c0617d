/**
 * Message tables. German is the default; the choice is kept in localStorage
 * (when it is available: private modes may refuse it).
 */
export type Language = 'de' | 'en';

const de = {
  'app.title': 'Phong Lab',
  'app.subtitle': 'Die Beleuchtungsgleichung zum Anfassen',
  'lang.toggle': 'English',
  'lang.toggleLabel': 'Switch to English',
  'equation.heading': 'Die Beleuchtungsgleichung',
  'equation.ambient': 'ambient',
  'equation.diffuse': 'diffus',
  'equation.specular': 'spekular',
  'equation.live': 'Mit den aktuellen Zahlen (gewählter Punkt, Licht {light})',
  'equation.noLight': 'Keine Lichtquelle eingeschaltet: nur der ambiente Term bleibt.',
  'equation.channels': 'Jeder Vektor steht für (Rot, Grün, Blau).',
  'legend.products': 'I·k: Komponentenprodukt (Rot, Grün und Blau einzeln). N·L und R·V: Skalarprodukt.',
  'legend.symbols': 'N Normale · L Richtung zur Lichtquelle · R an N gespiegeltes L · V Richtung zur Kamera · n Glanzexponent · f_att Abschwächung mit c₁, c₂, c₃',
  'legend.hint': 'Symbol anfassen oder fokussieren: es wird in allen Ansichten hervorgehoben.',
  'intro.heading': 'Worum es geht',
  'intro.p1': 'Wie hell erscheint ein Punkt einer Oberfläche? Die Gleichung setzt die Antwort aus drei Teilen zusammen: einem gleichmäßigen Grundlicht (ambient), dem matten Anteil, der nur vom Winkel zwischen Normale und Lichtrichtung abhängt (diffus), und dem Glanzlicht, das dort entsteht, wo das gespiegelte Licht in die Kamera fällt (spekular).',
  'intro.p2': 'Jede Lichtquelle i liefert ihren eigenen diffusen und spekularen Beitrag, gewichtet mit der Abschwächung f_att über die Entfernung d. Die Beiträge aller Lichtquellen werden addiert.',
  'intro.p3': 'Alle Vektoren liegen in Kamerakoordinaten. Verschiebe Normale, Licht und Kamera und beobachte, wie sich jede Zahl der Gleichung verändert.',
  'view3d.heading': '3D-Ansicht',
  'view3d.label': '3D-Ansicht der beleuchteten Oberfläche. Ziehen dreht die Kamera, Mausrad zoomt, Klick wählt einen Punkt. Tastatur: Pfeiltasten drehen, Plus und Minus zoomen, Eingabe wählt die Bildmitte.',
  'view3d.help': 'Ziehen: Kamera drehen · Rad: Zoom · Klick: Punkt wählen · Lichtpunkt ziehen: Licht verschieben (Umschalt: entlang einer Achse)',
  'view3d.noWebGL': 'Dieser Browser bietet kein WebGL2: die 3D-Ansicht fehlt, alle Zahlen, die Gleichung und das 2D-Labor funktionieren weiter.',
  'obj.line': 'Zeile',
  'obj.loaded': 'Dreiecke geladen.',
  'obj.computedNormals': 'Normalen fehlten und wurden aus den Flächen berechnet.',
  'obj.upload': 'OBJ-Datei laden …',
  'lab.heading': '2D-Vektorlabor (Weltkoordinaten, Ebene von N und L)',
  'lab.label': '2D-Zeichnung von Oberfläche, N, L, R und V',
  'lab.handleN': 'Normale N drehen (Pfeiltasten)',
  'lab.handleLight': 'Licht {light} verschieben (Pfeiltasten)',
  'lab.handleEye': 'Kamera (V) verschieben (Pfeiltasten)',
  'lab.construction': 'Konstruktion von R zeigen (N·cosθ, S)',
  'lab.outOfPlane': 'Anteil von V außerhalb der Ebene: {value}',
  'lab.specPlot': 'max(0, cos α)ⁿ über α',
  'lab.attPlot': 'f_att über d',
  'lab.rLecture': 'R laut Vorlesung',
  'lab.rGlsl': 'R mit GLSL reflect',
  'table.heading': 'Werte am gewählten Punkt (Kamerakoordinaten)',
  'table.light': 'Licht',
  'table.sum': 'Summe I',
  'table.display': 'angezeigt',
  'table.point': 'Punkt P',
  'controls.heading': 'Parameter',
  'controls.material': 'Material und Szene',
  'controls.lights': 'Lichtquellen',
  'controls.modes': 'Darstellung',
  'controls.point': 'Punkt und Kamera',
  'controls.badCamera': 'Kameraposition: darf nicht auf dem Zielpunkt liegen und nicht genau über ihm (parallel zur Oben-Richtung); die alte Position bleibt.',
  'controls.add': 'Licht hinzufügen',
  'controls.remove': 'Entfernen',
  'controls.duplicate': 'Duplizieren',
  'controls.select': 'Auswählen',
  'controls.invalid': '{field}: muss eine Zahl von {min} bis {max} sein, eingegeben: „{value}“',
  'controls.maxLights': 'Höchstens 8 Lichtquellen.',
  'scene.preset': 'Szene',
  'scene.import': 'Szene laden …',
  'scene.export': 'Szene speichern',
  'scene.imported': 'Szene geladen: {file}',
  'scene.importFailed': '{file} wurde nicht geladen, die aktuelle Szene bleibt:',
  'preset.reflection': 'Vorlesung: Reflexionsbeispiel',
  'preset.sphere': 'Kugel unter weißem Licht',
  'preset.fiveLights': 'Übung: fünf Lichtquellen',
  'preset.shinyThree': 'Glänzende Teekanne, drei Farben',
  'preset.scaled': 'Vorlesung: nicht-uniform skaliert',
  'flag.degenerate-normal': 'Normale ohne Richtung',
  'flag.light-at-point': 'Licht im Punkt',
  'flag.eye-at-point': 'Auge im Punkt',
  'flag.specular-behind-surface': 'Glanz hinter der Fläche (N·L ≤ 0)',
  'flag.overexposed': 'überbelichtet (I > 1)',
  'message.close': 'Schließen',
} as const;

export type MessageKey = keyof typeof de;

const en: Record<MessageKey, string> = {
  'app.title': 'Phong Lab',
  'app.subtitle': 'The lighting equation, hands on',
  'lang.toggle': 'Deutsch',
  'lang.toggleLabel': 'Auf Deutsch umschalten',
  'equation.heading': 'The lighting equation',
  'equation.ambient': 'ambient',
  'equation.diffuse': 'diffuse',
  'equation.specular': 'specular',
  'equation.live': 'With the current numbers (selected point, light {light})',
  'equation.noLight': 'No light is switched on: only the ambient term remains.',
  'equation.channels': 'Each vector stands for (red, green, blue).',
  'legend.products': 'I·k: componentwise product (red, green and blue separately). N·L and R·V: dot product.',
  'legend.symbols': 'N normal · L direction to the light · R L mirrored about N · V direction to the camera · n shininess exponent · f_att attenuation with c₁, c₂, c₃',
  'legend.hint': 'Hover or focus a symbol to highlight it in every view.',
  'intro.heading': 'What this is about',
  'intro.p1': 'How bright does a point on a surface look? The equation builds the answer from three parts: an even base light (ambient), the matte part that depends only on the angle between the normal and the light direction (diffuse), and the highlight that appears where mirrored light reaches the camera (specular).',
  'intro.p2': 'Each light i adds its own diffuse and specular contribution, weighted by the attenuation f_att over the distance d. The contributions of all lights are summed.',
  'intro.p3': 'All vectors are in camera coordinates. Move the normal, the light and the camera and watch every number in the equation change.',
  'view3d.heading': '3D view',
  'view3d.label': '3D view of the lit surface. Drag to turn the camera, wheel to zoom, click to select a point. Keyboard: arrow keys turn, plus and minus zoom, Enter selects the centre.',
  'view3d.help': 'Drag: turn camera · Wheel: zoom · Click: select point · Drag a light dot: move the light (Shift: along an axis)',
  'view3d.noWebGL': 'This browser offers no WebGL2: the 3D view is missing; all numbers, the equation and the 2D lab keep working.',
  'obj.line': 'line',
  'obj.loaded': 'triangles loaded.',
  'obj.computedNormals': 'Normals were missing and have been computed from the faces.',
  'obj.upload': 'Load OBJ file …',
  'lab.heading': '2D vector lab (world coordinates, plane of N and L)',
  'lab.label': '2D drawing of the surface, N, L, R and V',
  'lab.handleN': 'Turn the normal N (arrow keys)',
  'lab.handleLight': 'Move light {light} (arrow keys)',
  'lab.handleEye': 'Move the camera (V) (arrow keys)',
  'lab.construction': 'Show the construction of R (N·cosθ, S)',
  'lab.outOfPlane': 'Part of V outside the plane: {value}',
  'lab.specPlot': 'max(0, cos α)ⁿ over α',
  'lab.attPlot': 'f_att over d',
  'lab.rLecture': 'R as in the lecture',
  'lab.rGlsl': 'R with GLSL reflect',
  'table.heading': 'Values at the selected point (camera coordinates)',
  'table.light': 'Light',
  'table.sum': 'Sum I',
  'table.display': 'displayed',
  'table.point': 'Point P',
  'controls.heading': 'Parameters',
  'controls.material': 'Material and scene',
  'controls.lights': 'Lights',
  'controls.modes': 'Display',
  'controls.point': 'Point and camera',
  'controls.badCamera': 'Camera position: must not lie on the target nor straight above it (parallel to the up direction); the old position stays.',
  'controls.add': 'Add light',
  'controls.remove': 'Remove',
  'controls.duplicate': 'Duplicate',
  'controls.select': 'Select',
  'controls.invalid': '{field}: must be a number from {min} to {max}, entered: "{value}"',
  'controls.maxLights': 'At most 8 lights.',
  'scene.preset': 'Scene',
  'scene.import': 'Load scene …',
  'scene.export': 'Save scene',
  'scene.imported': 'Scene loaded: {file}',
  'scene.importFailed': '{file} was not loaded; the current scene stays:',
  'preset.reflection': 'Lecture: reflection example',
  'preset.sphere': 'Sphere under white light',
  'preset.fiveLights': 'Exercise: five lights',
  'preset.shinyThree': 'Shiny teapot, three colours',
  'preset.scaled': 'Lecture: non-uniformly scaled',
  'flag.degenerate-normal': 'normal has no direction',
  'flag.light-at-point': 'light at the point',
  'flag.eye-at-point': 'eye at the point',
  'flag.specular-behind-surface': 'specular behind the surface (N·L ≤ 0)',
  'flag.overexposed': 'overexposed (I > 1)',
  'message.close': 'Close',
};

export const messages: Record<Language, Record<MessageKey, string>> = { de, en };

const storageKey = 'phong-lab.lang.v1';

export function storedLanguage(): Language {
  try {
    const v = globalThis.localStorage?.getItem(storageKey);
    return v === 'en' ? 'en' : 'de';
  } catch {
    return 'de';
  }
}

export function storeLanguage(lang: Language): void {
  try {
    globalThis.localStorage?.setItem(storageKey, lang);
  } catch {
    // no storage (private mode): the choice lasts for this page only
  }
}

/** The message, with {name} placeholders filled in. */
export function t(lang: Language, key: MessageKey, vars: Record<string, string | number> = {}): string {
  return messages[lang][key].replace(/\{(\w+)\}/g, (m, name: string) => (name in vars ? String(vars[name]) : m));
}

/** Like formatNumber, but tiny non-zero values in scientific notation (3,0·10⁻⁷), so they do not read as 0. */
export function formatSmart(x: number, lang: Language, digits = 4): string {
  if (x !== 0 && Number.isFinite(x) && Math.abs(x) < 0.5 * 10 ** -digits) {
    const [m, e] = x.toExponential(1).split('e');
    const sup = String(Number(e)).replace(/[-0-9]/g, (c) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(c)]);
    return `${lang === 'de' ? m.replace('.', ',') : m}·10${sup}`;
  }
  return formatNumber(x, lang, digits);
}

/** A number as the language writes it (decimal comma in German). */
export function formatNumber(x: number, lang: Language, digits = 3): string {
  if (!Number.isFinite(x)) return '–';
  const v = Math.abs(x) < 0.5 * 10 ** -digits ? 0 : x;
  const s = v.toFixed(digits);
  return lang === 'de' ? s.replace('.', ',') : s;
}
