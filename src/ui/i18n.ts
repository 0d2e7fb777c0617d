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
  'stepper.heading': 'Implementierung: alles in Kamerakoordinaten',
  'stepper.back': 'Zurück',
  'stepper.next': 'Nächster Schritt',
  'stepper.all': 'Alle Schritte',
  'stepper.given': 'Gegeben und gesucht',
  'stepper.givenText': 'Gegeben: Lichtpositionen (Welt), Vertex und Normale (Objekt), Model-Matrix M und View-Matrix. Gesucht: N, L, R und V in Kamerakoordinaten.',
  'stepper.vertex': 'Vertex: Objekt → Kamera (Model, dann View)',
  'stepper.light': 'Lichtposition: Welt → Kamera (View)',
  'stepper.L': 'L: vom Vertex zum Licht',
  'stepper.N': 'N: Normale mit der inversen Transponierten',
  'stepper.V': 'V: vom Vertex zur Kamera',
  'stepper.R': 'R: L an N gespiegelt',
  'stepper.result': 'Ergebnis und Probe',
  'stepper.question': 'Wo liegt die Kamera in Kamerakoordinaten? Tippe x, y, z und prüfe.',
  'stepper.camera': 'Kamera in Kamerakoordinaten',
  'stepper.check': 'Prüfen',
  'stepper.right': 'Richtig: die Kamera ist der Ursprung (0, 0, 0) ihrer eigenen Koordinaten. Also ist V = normalize(0 − P) = normalize(−P).',
  'stepper.wrong': 'Nicht ganz: in Kamerakoordinaten sitzt die Kamera immer im Ursprung (0, 0, 0). Also ist V = normalize(−P).',
  'stepper.singular': 'Model·View ist singulär (eine Skalierung ist 0): es gibt keine Inverse, die Fläche ist plattgedrückt und die Normale nicht definiert. N gilt als (0, 0, 0), diffuser und spekularer Anteil sind 0.',
  'stepper.mirror': 'Die Matrix spiegelt (Determinante < 0). (Mᵀ)⁻¹ liefert trotzdem die nach außen zeigende Normale der gespiegelten Fläche.',
  'stepper.inWorld': 'in Weltkoord.',
  'stepper.stretched': 'mit gestreckter View',
  'stepper.rigid': 'Die View-Matrix ist starr (Drehung und Verschiebung): Längen und Winkel bleiben, daher sind N·L und R·V in Welt- und Kamerakoordinaten gleich. Eine gestreckte View (y mal 2) verzerrt Winkel, und die Skalarprodukte stimmen nicht mehr.',
  'stepper.model': 'Model-Transformation',
  'stepper.axes': 'Achsen zeigen',
  'axes.none': 'keine',
  'axes.object': 'Objektkoordinaten',
  'axes.world': 'Weltkoordinaten',
  'axes.camera': 'Kamerakoordinaten',
  'normals.heading': 'Normalentransformation: (Tᵀ)⁻¹',
  'normals.reset': 'Vorlesungsbeispiel T = diag(2, 1, 1)',
  'normals.figure': 'Ebene durch V1 und V2 nach der Transformation, mit T·N und (Tᵀ)⁻¹·N',
  'normals.row': 'Zeile',
  'normals.column': 'Spalte',
  'normals.invalid': '{cell}: muss eine Zahl sein (Betrag höchstens 1000000), eingegeben: „{value}“',
  'normals.explain': 'T·N steht nicht mehr senkrecht auf der Ebene (Skalarprodukt ≠ 0), (Tᵀ)⁻¹·N schon (Skalarprodukt 0): Normalen werden mit der inversen Transponierten transformiert.',
  'normals.same': 'Für diese Matrix stehen T·N und (Tᵀ)⁻¹·N beide senkrecht: bei Drehungen und gleichmäßiger Skalierung zeigen beide in dieselbe Richtung.',
  'normals.singular': 'T ist singulär (Determinante 0): es gibt keine Inverse, die Ebene wird zu einer Linie oder einem Punkt, und eine Normale ist nicht definiert.',
  'normals.mirror': 'T spiegelt (Determinante < 0). (Tᵀ)⁻¹·N bleibt senkrecht auf der Ebene und zeigt zur Außenseite der gespiegelten Fläche.',
  'normals.mode': 'In der 3D-Ansicht',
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
  'stepper.heading': 'Implementation: everything in camera coordinates',
  'stepper.back': 'Back',
  'stepper.next': 'Next step',
  'stepper.all': 'All steps',
  'stepper.given': 'Given and wanted',
  'stepper.givenText': 'Given: light positions (world), vertex and normal (object), the model matrix M and the view matrix. Wanted: N, L, R and V in camera coordinates.',
  'stepper.vertex': 'Vertex: object → camera (Model, then View)',
  'stepper.light': 'Light position: world → camera (View)',
  'stepper.L': 'L: from the vertex to the light',
  'stepper.N': 'N: the normal by the inverse transpose',
  'stepper.V': 'V: from the vertex to the camera',
  'stepper.R': 'R: L mirrored about N',
  'stepper.result': 'Result and check',
  'stepper.question': 'Where is the camera in camera coordinates? Type x, y, z and check.',
  'stepper.camera': 'camera in camera coordinates',
  'stepper.check': 'Check',
  'stepper.right': 'Right: the camera is the origin (0, 0, 0) of its own coordinates. So V = normalize(0 − P) = normalize(−P).',
  'stepper.wrong': 'Not quite: in camera coordinates the camera always sits at the origin (0, 0, 0). So V = normalize(−P).',
  'stepper.singular': 'Model·View is singular (a scale is 0): there is no inverse, the surface is flattened and its normal is undefined. N counts as (0, 0, 0); diffuse and specular are 0.',
  'stepper.mirror': 'The matrix mirrors (determinant < 0). (Mᵀ)⁻¹ still gives the outward normal of the mirrored surface.',
  'stepper.inWorld': 'in world coords',
  'stepper.stretched': 'with stretched View',
  'stepper.rigid': 'The view matrix is rigid (rotation and translation): lengths and angles stay, so N·L and R·V agree in world and camera coordinates. A stretched View (y times 2) distorts angles, and the dot products no longer agree.',
  'stepper.model': 'Model transform',
  'stepper.axes': 'Show axes',
  'axes.none': 'none',
  'axes.object': 'object coordinates',
  'axes.world': 'world coordinates',
  'axes.camera': 'camera coordinates',
  'normals.heading': 'Normal transformation: (Tᵀ)⁻¹',
  'normals.reset': 'Lecture example T = diag(2, 1, 1)',
  'normals.figure': 'Plane through V1 and V2 after the transformation, with T·N and (Tᵀ)⁻¹·N',
  'normals.row': 'row',
  'normals.column': 'column',
  'normals.invalid': '{cell}: must be a number (magnitude at most 1000000), entered: "{value}"',
  'normals.explain': 'T·N is no longer perpendicular to the plane (dot product ≠ 0), (Tᵀ)⁻¹·N is (dot product 0): normals are transformed by the inverse transpose.',
  'normals.same': 'For this matrix T·N and (Tᵀ)⁻¹·N are both perpendicular: for rotations and uniform scaling both point the same way.',
  'normals.singular': 'T is singular (determinant 0): there is no inverse, the plane collapses to a line or a point, and a normal is undefined.',
  'normals.mirror': 'T mirrors (determinant < 0). (Tᵀ)⁻¹·N stays perpendicular to the plane and points to the outside of the mirrored surface.',
  'normals.mode': 'In the 3D view',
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
