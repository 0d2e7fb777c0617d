/**
 * What the shader lab shows of a graded shader: the metrics in words and the
 * three images (the student's, the float64 reference and the signed
 * difference: red too bright, blue too dark), and where its code is kept.
 */
import { passTolerance255, type Grade, type LabImages } from '../lesson/shader-grading';
import { stages } from '../lesson/shader-stages';
import { formatNumber, t, type Language, type MessageKey } from './i18n';
import './messages-shader-lab';

export const storageKey = 'phong-lab.shaderlab.v1';

export interface Stored {
  version: 1;
  code: Record<string, string>;
}

/** The code kept per stage; `corrupt` when an entry was there and had to be ignored. */
export function readStoredCode(): { code: Record<string, string>; corrupt: boolean } {
  const code: Record<string, string> = {};
  let raw: string | null = null;
  try {
    raw = localStorage.getItem(storageKey);
  } catch {
    // no storage at all (private mode): the exercise panel says so for the whole app
  }
  if (raw === null) return { code, corrupt: false };
  try {
    const v = JSON.parse(raw) as unknown;
    const ok = typeof v === 'object' && v !== null && (v as Stored).version === 1 && typeof (v as Stored).code === 'object' && (v as Stored).code !== null &&
      Object.values((v as Stored).code).every((c) => typeof c === 'string' && c.length < 100_000);
    if (!ok) return { code, corrupt: true };
    for (const [k, c] of Object.entries((v as Stored).code)) if (stages.some((s) => s.id === k)) code[k] = c;
    return { code, corrupt: false };
  } catch {
    return { code, corrupt: true };
  }
}

/** A difference in 1/255 as the metrics write it: "> 255" beyond the 8-bit range (a wrong formula gave "477122666/255"). */
function difference255(x: number, lang: Language, digits: number): string {
  if (!Number.isFinite(x) || x > 255) return '> 255';
  return x < 0.01 ? x.toExponential(1) : formatNumber(x, lang, digits);
}

/** The grade's largest and mean difference, the share within the tolerance and the non-finite pixels, in words. */
export function metricsText(g: Grade, lang: Language): string {
  return t(lang, 'lab.metrics', {
    max: difference255(g.max255, lang, 2),
    mean: difference255(g.mean255, lang, 3),
    within: formatNumber(100 * g.within, lang, 1), tol: formatNumber(passTolerance255, lang, 1), nan: String(g.nonFinite),
  });
}

/** Draws one image of the lab's size from a per-pixel colour (null: background), rows flipped from WebGL's order. */
function drawImage(c: HTMLCanvasElement, images: LabImages, f: (p: number) => [number, number, number] | null): void {
  const n = images.width;
  const ctx = c.getContext('2d')!;
  const data = ctx.createImageData(n, n);
  for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) {
    const p = (n - 1 - y) * n + x; // WebGL rows are bottom first
    const o = (y * n + x) * 4;
    const v = images.position[p * 4 + 3] === 1 ? f(p) : null;
    const rgb = v ?? [30, 33, 40];
    data.data[o] = rgb[0]; data.data[o + 1] = rgb[1]; data.data[o + 2] = rgb[2]; data.data[o + 3] = 255;
  }
  ctx.putImageData(data, 0, 0);
}

/** The student's image, the reference and the signed difference (scaled to the largest error up to 50/255), with captions. */
export function drawLabImages(canvases: readonly HTMLCanvasElement[], images: LabImages, g: Grade, lang: Language): void {
  const scale = Math.max(1, Math.ceil(g.max255 > 50 ? 50 : g.max255));
  const to8 = (x: number) => (Number.isFinite(x) ? Math.round(255 * Math.min(1, Math.max(0, x))) : 255);
  const c = images.color, ref = g.reference;
  drawImage(canvases[0], images, (p) => (Number.isFinite(c[p * 4]) && Number.isFinite(c[p * 4 + 1]) && Number.isFinite(c[p * 4 + 2]) ? [to8(c[p * 4]), to8(c[p * 4 + 1]), to8(c[p * 4 + 2])] : [255, 0, 255]));
  drawImage(canvases[1], images, (p) => [to8(ref[p * 3]), to8(ref[p * 3 + 1]), to8(ref[p * 3 + 2])]);
  drawImage(canvases[2], images, (p) => {
    let d = 0;
    for (let k = 0; k < 3; k++) {
      const e = (c[p * 4 + k] - ref[p * 3 + k]) * 255;
      if (Math.abs(e) > Math.abs(d)) d = e;
    }
    if (!Number.isFinite(d)) return [255, 0, 255];
    const k = Math.min(1, Math.abs(d) / scale);
    return d > 0 ? [Math.round(255 * k), 0, 0] : [0, 0, Math.round(255 * k)];
  });
  const caps = canvases.map((cv) => cv.nextElementSibling as HTMLElement);
  caps[0].textContent = t(lang, 'lab.imageStudent');
  caps[1].textContent = t(lang, 'lab.imageReference');
  caps[2].textContent = t(lang, 'lab.imageDifference', { scale: String(scale) });
}

/** What the tool buttons do. */
export interface LabActions {
  compile(): void;
  reset(): void;
  /** the code in the editor (exported as a file) */
  code(): string;
  /** code read from a file the student chose */
  load(code: string): void;
  tooLarge(fileName: string): void;
}

/** Compile, reset, export, import (at most 100 kB) and a link to this stage. */
export function labTools(lang: Language, stageNumber: number, act: LabActions): HTMLElement[] {
  const button = (key: MessageKey, action: string, fn: () => void) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = t(lang, key);
    b.dataset.action = action;
    b.addEventListener('click', fn);
    return b;
  };
  const exportCode = () => {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([act.code()], { type: 'text/plain' }));
    a.download = `phong-lab-stage-${stageNumber}.glsl`;
    a.click();
  };
  const importLabel = document.createElement('label');
  importLabel.className = 'file-button lab-import';
  importLabel.textContent = t(lang, 'lab.import');
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = '.glsl,.frag,.txt,text/plain';
  input.addEventListener('change', async () => {
    const f = input.files?.[0];
    input.value = '';
    if (!f) return;
    if (f.size > 100_000) return act.tooLarge(f.name);
    act.load(await f.text());
  });
  importLabel.append(input);
  const link = document.createElement('a');
  link.href = `?stage=${stageNumber}#shader-lab`;
  link.textContent = t(lang, 'lab.link');
  link.dataset.action = 'link';
  return [button('lab.compile', 'compile', act.compile), button('lab.reset', 'reset', act.reset), button('lab.export', 'export', exportCode), importLabel, link];
}
