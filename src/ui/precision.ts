/**
 * The numerics lesson: pow(R·V, n) against the stable form, measured on the
 * student's own GPU. A sphere whose highlight fills the image at n = 10⁴ is
 * drawn both ways into float G-buffers, and each pixel is compared with the
 * float64 reference lit from the GPU's own inputs (compareWithReference).
 * The two error images share one logarithmic scale, and the figures beside
 * them are the measured ones, not quoted from the docs.
 */
import { compareWithReference, highlightFieldOfView, highlightPeak, type AccuracyReport } from '../gl/accuracy';
import { Renderer, type RenderScene } from '../gl/renderer';
import { uvSphere } from '../mesh/sphere';
import { formatCount, formatNumber, type Language } from './i18n';

import { texts } from './precision-texts';

/** A text of the lesson with {name} filled in. */
function t(lang: Language, key: keyof typeof texts, vars: Record<string, string | number> = {}): string {
  return texts[key][lang].replace(/\{(\w+)\}/g, (_, name: string) => String(vars[name] ?? `{${name}}`));
}

/** the exponent of the lesson: the naive form's error is about n·6·10⁻⁸, about one 8-bit step here */
export const lessonExponent = 10000;
/** the G-buffer's side in pixels */
const size = 256;
/** the error images' scale: 10^lowest … 1 (in 1/255), logarithmic */
const lowest = -4;

/** The lesson's scene: a unit sphere, one white light, I_s·k_s = 1, the camera looking at the highlight's peak. */
export function lessonScene(n = lessonExponent): { scene: RenderScene; fovY: number } {
  const light = [2, 2.4, 2.9];
  const eye: [number, number, number] = [0, 0, 3.2];
  const peak = highlightPeak(light, eye, 1);
  const scene: RenderScene = {
    ambient: [0.2, 0.2, 0.2],
    material: { ka: [0.3, 0.2, 0.2], kd: [0.8, 0.4, 0.3], ks: [1, 1, 1], n },
    lights: [{ position: light as [number, number, number], Id: [0.9, 0.7, 0.5], Is: [1, 1, 1], attenuation: [1, 0, 0] }],
    camera: { eye, target: peak, up: [0, 1, 0] },
    model: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    options: { specular: 'lecture', reflect: 'lecture' },
  };
  const distance = Math.hypot(eye[0] - peak[0], eye[1] - peak[1], eye[2] - peak[2]);
  return { scene, fovY: highlightFieldOfView(n, distance, 1, false) };
}

export interface LessonMeasurement {
  stable: AccuracyReport;
  naive: AccuracyReport;
  /** per pixel, largest channel error in 1/255 (−1 off the sphere's interior), rows from the bottom */
  stableMap: Float32Array;
  naiveMap: Float32Array;
  size: number;
}

/** Draws the lesson's scene both ways on a canvas of its own and compares each with the float64 reference. */
export function measureLesson(): LessonMeasurement {
  const canvas = document.createElement('canvas');
  canvas.width = size;
  canvas.height = size;
  const { scene, fovY } = lessonScene();
  // one pass: a small canvas read back once, where the deferred pass would only add programs to compile
  const renderer = new Renderer(canvas, scene, { shading: 'phong', terms: 'full', gizmos: false, fovY, program: 'specialised', lightingPass: 'forward' });
  try {
    renderer.setMesh(uvSphere(64, 32));
    const one = (specularPower: 'stable' | 'naive') => {
      renderer.setOptions({ specularPower });
      const g = renderer.renderGBuffer(size, size, 'specialised');
      const map = new Float32Array(size * size);
      return { report: compareWithReference(g, scene, renderer.options, undefined, map), map };
    };
    const stable = one('stable');
    const naive = one('naive');
    return { stable: stable.report, naive: naive.report, stableMap: stable.map, naiveMap: naive.map, size };
  } finally {
    renderer.dispose();
    // the context is not needed again: give it back at once rather than when the canvas is collected
    canvas.getContext('webgl2')?.getExtension('WEBGL_lose_context')?.loseContext();
  }
}

/** the colour ramp of the error images, dark (small) to light (large): brightness alone carries the value */
const ramp: Array<[number, number, number]> = [[0, 0, 0], [58, 16, 110], [190, 55, 82], [246, 140, 40], [252, 240, 150]];

/** Position on the scale (0 … 1) of an error in 1/255. */
export function scalePosition(error: number): number {
  if (!(error > 0)) return 0;
  return Math.min(1, Math.max(0, (Math.log10(error) - lowest) / -lowest));
}

function rampColour(s: number): [number, number, number] {
  const x = s * (ramp.length - 1);
  const i = Math.min(ramp.length - 2, Math.floor(x)), f = x - i;
  return [0, 1, 2].map((c) => Math.round(ramp[i][c] + (ramp[i + 1][c] - ramp[i][c]) * f)) as [number, number, number];
}

/** An error map as an image: the ramp on the scale, grey where no interior pixel was compared; top row first. */
export function drawErrorMap(canvas: HTMLCanvasElement, map: Float32Array, side: number): void {
  canvas.width = side;
  canvas.height = side;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  const image = ctx.createImageData(side, side);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) {
      const e = map[(side - 1 - y) * side + x];
      const o = (y * side + x) * 4;
      const [r, g, b] = e < 0 ? [110, 110, 110] : rampColour(scalePosition(e));
      image.data[o] = r; image.data[o + 1] = g; image.data[o + 2] = b; image.data[o + 3] = 255;
    }
  }
  ctx.putImageData(image, 0, 0);
}

const superscript: Record<string, string> = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };

/** An error in 1/255 for reading: two digits, with a power of ten below 0.1 (2,0·10⁻³). */
export function formatError(x: number, lang: Language): string {
  if (!Number.isFinite(x)) return '–';
  if (x === 0) return '0';
  if (x >= 0.1) return formatNumber(x, lang, 2);
  let exp = Math.floor(Math.log10(x));
  let mantissa = x / 10 ** exp;
  // 9.96·10⁻³ is shown as 1,0·10⁻², not 10,0·10⁻³
  if (Math.round(mantissa * 10) >= 100) { mantissa /= 10; exp += 1; }
  const m = formatNumber(mantissa, lang, 1);
  return `${m}·10${String(exp).split('').map((c) => superscript[c]).join('')}`;
}

/** The lesson's panel: text, a button, two error images on one scale, and the measured figures. */
export class PrecisionLesson {
  private result: LessonMeasurement | null = null;
  private failed = false;
  private readonly status: HTMLElement;
  private readonly figures: HTMLElement;
  private readonly images: Record<'naive' | 'stable', HTMLCanvasElement>;
  private readonly captions: Record<'naive' | 'stable', HTMLElement>;
  private readonly button: HTMLButtonElement;
  private readonly legend: HTMLElement;
  private readonly intro: HTMLElement;

  constructor(readonly root: HTMLElement, private lang: Language) {
    root.classList.add('precision');
    root.dataset.precision = 'idle';
    this.intro = el('p', 'help');
    this.button = el('button', 'precision-measure');
    this.button.type = 'button';
    this.button.addEventListener('click', () => this.run());
    this.status = el('p', 'precision-status');
    this.status.setAttribute('role', 'status');
    const pair = el('div', 'precision-images');
    this.images = { naive: el('canvas', 'precision-image'), stable: el('canvas', 'precision-image') };
    this.captions = { naive: el('figcaption'), stable: el('figcaption') };
    for (const form of ['naive', 'stable'] as const) {
      const fig = el('figure');
      fig.dataset.form = form;
      this.images[form].setAttribute('role', 'img');
      fig.append(this.images[form], this.captions[form]);
      pair.append(fig);
    }
    this.legend = el('div', 'precision-legend');
    this.figures = el('p', 'precision-figures');
    root.append(this.intro, this.button, this.status, pair, this.legend, this.figures);
    this.show();
  }

  setLanguage(lang: Language): void {
    this.lang = lang;
    this.show();
  }

  /** Measures now (a click, or the panel opened for the first time) and shows the result. */
  run(): void {
    this.root.dataset.precision = 'measuring';
    this.status.textContent = t(this.lang, 'measuring');
    // let the status paint before the GPU work blocks the page for a moment
    setTimeout(() => {
      try {
        this.result = measureLesson();
        this.failed = false;
        this.root.dataset.precision = 'done';
      } catch {
        this.failed = true;
        this.root.dataset.precision = 'failed';
      }
      this.show();
    }, 30);
  }

  /** The figures as numbers, for tests: what the text shows, before formatting. */
  get measurement(): LessonMeasurement | null {
    return this.result;
  }

  private show(): void {
    const lang = this.lang;
    this.intro.textContent = t(lang, 'intro', { n: formatCount(lessonExponent, lang) });
    this.button.textContent = t(lang, this.result ? 'again' : 'measure');
    this.legend.replaceChildren(el('span', 'precision-legend-title', t(lang, 'scale')), legendBar());
    const r = this.result;
    if (this.failed) this.status.textContent = t(lang, 'failed');
    else if (!r) this.status.textContent = '';
    else this.status.textContent = t(lang, 'done');
    for (const form of ['naive', 'stable'] as const) {
      const report = r?.[form];
      const name = t(lang, form === 'naive' ? 'naive' : 'stable');
      this.captions[form].textContent = report ? `${name}: ${t(lang, 'max', { value: formatError(report.highlight.max255, lang) })}` : name;
      this.images[form].setAttribute('aria-label', report ? t(lang, 'imageLabel', { form: name, value: formatError(report.highlight.max255, lang) }) : name);
      this.images[form].hidden = !report;
      if (report && r) drawErrorMap(this.images[form], form === 'naive' ? r.naiveMap : r.stableMap, r.size);
      this.images[form].dataset.max = report ? String(report.highlight.max255) : '';
    }
    if (r) {
      const ratio = r.stable.highlight.max255 > 0 ? r.naive.highlight.max255 / r.stable.highlight.max255 : Infinity;
      this.figures.textContent = t(lang, 'figures', {
        samples: formatCount(r.stable.highlight.pixels, lang),
        naive: formatError(r.naive.highlight.max255, lang),
        stable: formatError(r.stable.highlight.max255, lang),
        ratio: Number.isFinite(ratio) ? formatCount(Math.round(ratio), lang) : '∞',
        steps: formatNumber(r.naive.highlight.max255, lang, 1),
      });
    } else this.figures.textContent = '';
  }
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, className = '', text = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text) e.textContent = text;
  return e;
}

/** The scale as a bar with its ticks in words: 10⁻⁴ … 1 (in 1/255). */
function legendBar(): HTMLElement {
  const bar = el('span', 'precision-bar');
  bar.style.background = `linear-gradient(to right, ${ramp.map((c, i) => `rgb(${c.join(',')}) ${(i / (ramp.length - 1)) * 100}%`).join(', ')})`;
  bar.setAttribute('aria-hidden', 'true');
  const ticks = el('span', 'precision-ticks');
  for (let k = lowest; k <= 0; k++) ticks.append(el('span', '', k === 0 ? '1' : `10${String(k).split('').map((c) => superscript[c]).join('')}`));
  const wrap = el('span', 'precision-scale');
  wrap.append(bar, ticks);
  return wrap;
}
