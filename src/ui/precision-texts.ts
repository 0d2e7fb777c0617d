// The numerics lesson's words (src/ui/precision.ts), German and English.
/** The lesson's words, in its own chunk (the first screen does not carry them); the summary is in the message table. */
export const texts = {
  intro: { de: 'Bei großem Exponenten rechnet pow(R·V, n) auf der GPU ungenau: float32 kennt R·V nahe 1 nur auf etwa 6·10⁻⁸, und die Potenz vergrößert diesen Rundungsfehler n-fach. Die stabile Form bildet 1 − R·V aus Größen, die an der Spitze des Glanzlichts klein sind, nie aus R·V selbst. Hier füllt das Glanzlicht einer Kugel mit n = {n} das Bild; beide Formen werden auf dieser GPU gerechnet und Pixel für Pixel mit der float64-Referenz verglichen.', en: 'With a large exponent, pow(R·V, n) is inaccurate on the GPU: float32 knows R·V near 1 only to about 6·10⁻⁸, and the power multiplies that rounding error by n. The stable form builds 1 − R·V from quantities that are small at the peak of the highlight, never from R·V itself. Here the highlight of a sphere with n = {n} fills the image; both forms are computed on this GPU and compared pixel by pixel with the float64 reference.' },
  measure: { de: 'Auf dieser GPU messen', en: 'Measure on this GPU' },
  again: { de: 'Noch einmal messen', en: 'Measure again' },
  measuring: { de: 'Misst …', en: 'Measuring …' },
  done: { de: 'Gemessen auf dieser GPU, eben jetzt.', en: 'Measured on this GPU, just now.' },
  failed: { de: 'Messen geht hier nicht: dieser Browser bietet kein WebGL2 mit float-Bildern.', en: 'Cannot measure here: this browser offers no WebGL2 with float images.' },
  naive: { de: 'naiv, pow(R·V, n)', en: 'naive, pow(R·V, n)' },
  stable: { de: 'stabil', en: 'stable' },
  max: { de: 'größter Fehler {value}/255', en: 'largest error {value}/255' },
  imageLabel: { de: 'Fehlerbild, {form}: größter Fehler {value}/255; je heller, desto größer der Fehler', en: 'Error image, {form}: largest error {value}/255; the brighter, the larger the error' },
  scale: { de: 'Fehler je Pixel in 1/255, logarithmisch (grau: nicht verglichen)', en: 'Error per pixel in 1/255, logarithmic (grey: not compared)' },
  figures: { de: 'Im Glanzlicht (Faktor ≥ 0,01) liegen {samples} Pixel. Größter Fehler dort: naiv {naive}/255, also etwa {steps} Stufe(n) des 8-Bit-Bildes; stabil {stable}/255, {ratio}-mal kleiner.', en: 'The highlight (factor ≥ 0.01) covers {samples} pixels. Largest error there: naive {naive}/255, about {steps} step(s) of the 8-bit image; stable {stable}/255, {ratio} times smaller.' },
} satisfies Record<string, { de: string; en: string }>;
