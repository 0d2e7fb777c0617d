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
  'legend.products': 'I·k: Komponentenprodukt (Rot, Grün und Blau einzeln). N·L und R·V: Skalarprodukt.',
  'legend.symbols': 'N Normale · L Richtung zur Lichtquelle · R an N gespiegeltes L · V Richtung zur Kamera · n Glanzexponent · f_att Abschwächung mit c₁, c₂, c₃',
  'intro.heading': 'Worum es geht',
  'intro.p1': 'Wie hell erscheint ein Punkt einer Oberfläche? Die Gleichung setzt die Antwort aus drei Teilen zusammen: einem gleichmäßigen Grundlicht (ambient), dem matten Anteil, der nur vom Winkel zwischen Normale und Lichtrichtung abhängt (diffus), und dem Glanzlicht, das dort entsteht, wo das gespiegelte Licht in die Kamera fällt (spekular).',
  'intro.p2': 'Jede Lichtquelle i liefert ihren eigenen diffusen und spekularen Beitrag, gewichtet mit der Abschwächung f_att über die Entfernung d. Die Beiträge aller Lichtquellen werden addiert.',
  'intro.p3': 'Alle Vektoren liegen in Kamerakoordinaten. Verschiebe Normale, Licht und Kamera und beobachte, wie sich jede Zahl der Gleichung verändert.',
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
  'legend.products': 'I·k: componentwise product (red, green and blue separately). N·L and R·V: dot product.',
  'legend.symbols': 'N normal · L direction to the light · R L mirrored about N · V direction to the camera · n shininess exponent · f_att attenuation with c₁, c₂, c₃',
  'intro.heading': 'What this is about',
  'intro.p1': 'How bright does a point on a surface look? The equation builds the answer from three parts: an even base light (ambient), the matte part that depends only on the angle between the normal and the light direction (diffuse), and the highlight that appears where mirrored light reaches the camera (specular).',
  'intro.p2': 'Each light i adds its own diffuse and specular contribution, weighted by the attenuation f_att over the distance d. The contributions of all lights are summed.',
  'intro.p3': 'All vectors are in camera coordinates. Move the normal, the light and the camera and watch every number in the equation change.',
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

export function t(lang: Language, key: MessageKey): string {
  return messages[lang][key];
}
