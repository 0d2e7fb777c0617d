/**
 * The lecture's normal-transformation example, interactive: the plane
 * through V1 = (1,0,0) and V2 = (0,1,0) with normal N = (1,1,0), transformed
 * by an editable T (default: the non-uniform scaling diag(2,1,1)). T·N
 * leaves the plane's perpendicular, (T^T)^-1·N stays on it.
 */
import katex from 'katex';
import { mat4Identity, mat4Invert, mat4Transpose, normalMatrix, mat3TransformVec3, transformDirection, transformPoint, type Mat4 } from '../math/mat4';
import { dot, subtract } from '../math/vec3';
import { formatNumber, t, type Language, type MessageText } from './i18n';
import { LabelPlacer } from './labels';

const SVG = 'http://www.w3.org/2000/svg';
const V1: [number, number, number] = [1, 0, 0];
const V2: [number, number, number] = [0, 1, 0];
const N: [number, number, number] = [1, 1, 0];

export interface NormalLabNumbers {
  V1: number[];
  V2: number[];
  TN: number[];
  /** null when T is singular */
  correct: number[] | null;
  edge: number[];
  dotWrong: number;
  dotRight: number | null;
  det: number;
  transpose: number[];
  inverseTranspose: number[] | null;
}

/** Every number of the figure, from src/math. T is the upper 3×3, column-major. */
export function normalLabNumbers(T3: readonly number[]): NormalLabNumbers {
  const T: Mat4 = [T3[0], T3[1], T3[2], 0, T3[3], T3[4], T3[5], 0, T3[6], T3[7], T3[8], 0, 0, 0, 0, 1];
  const v1 = transformPoint([0, 0, 0], T, V1), v2 = transformPoint([0, 0, 0], T, V2);
  const TN = transformDirection([0, 0, 0], T, N);
  const nm = new Array<number>(9).fill(0);
  const det = normalMatrix(nm, T);
  const singular = !(det !== 0 && Number.isFinite(det));
  const correct = singular ? null : [...mat3TransformVec3([0, 0, 0], nm, N)];
  const edge = [...subtract([0, 0, 0], v2, v1)];
  const transpose = mat4Transpose(mat4Identity(), T);
  const inv = singular ? null : mat4Invert(mat4Identity(), transpose);
  return {
    V1: [...v1], V2: [...v2], TN: [...TN], correct, edge,
    dotWrong: dot(TN, edge as [number, number, number]),
    dotRight: correct ? dot(correct as [number, number, number], edge as [number, number, number]) : null,
    det: Number.isFinite(det) ? det : 0,
    transpose: [...transpose],
    inverseTranspose: inv ? [...inv] : null,
  };
}

function num(x: number, lang: Language, d = 3): string {
  return formatNumber(x, lang, d).replace(',', '{,}');
}

/** the figure's drawing area, in its own units (x right, y down), and how many of the labels' units make one */
const VIEW = { x: -3.2, y: -3.2, width: 6.4, height: 6.4 };
const PX = 100;

export class NormalLab {
  T = [2, 0, 0, 0, 1, 0, 0, 0, 1];
  private inputs: HTMLInputElement[] = [];
  private figure: SVGSVGElement;
  private out: HTMLElement;
  private note: HTMLElement;
  private lang: Language = 'de';

  constructor(container: HTMLElement, private onMessage: (text: MessageText, kind: 'error' | 'info') => void) {
    const grid = document.createElement('div');
    grid.className = 'matrix-input';
    grid.setAttribute('role', 'group');
    for (let r = 0; r < 3; r++) {
      for (let c = 0; c < 3; c++) {
        const input = document.createElement('input');
        input.type = 'text';
        input.inputMode = 'decimal';
        input.className = 'num';
        input.dataset.t = `${r}${c}`;
        input.addEventListener('change', () => this.edit(r, c, input));
        this.inputs[c * 3 + r] = input;
        grid.append(input);
      }
    }
    const reset = document.createElement('button');
    reset.type = 'button';
    reset.className = 'reset';
    reset.addEventListener('click', () => {
      this.T = [2, 0, 0, 0, 1, 0, 0, 0, 1];
      this.render(this.lang);
    });
    this.figure = document.createElementNS(SVG, 'svg');
    this.figure.setAttribute('viewBox', `${VIEW.x} ${VIEW.y} ${VIEW.width} ${VIEW.height}`);
    this.figure.classList.add('normal-figure');
    this.figure.setAttribute('role', 'img');
    this.out = document.createElement('div');
    this.out.className = 'normal-steps';
    this.note = document.createElement('p');
    this.note.className = 'normal-note';
    const left = document.createElement('div');
    left.className = 'normal-left';
    left.append(grid, reset, this.figure);
    container.append(left, this.out);
    container.append(this.note);
  }

  private edit(r: number, c: number, input: HTMLInputElement): void {
    const v = Number(input.value.trim().replace(',', '.'));
    if (input.value.trim() === '' || !Number.isFinite(v) || Math.abs(v) > 1e6) {
      input.setAttribute('aria-invalid', 'true');
      const value = input.value.slice(0, 40);
      this.onMessage((l) => t(l, 'normals.invalid', { cell: `T[${r + 1}][${c + 1}]`, value }), 'error');
      return;
    }
    input.removeAttribute('aria-invalid');
    this.T[c * 3 + r] = v;
    this.render(this.lang);
  }

  render(lang: Language): void {
    this.lang = lang;
    const n = normalLabNumbers(this.T);
    this.inputs.forEach((input, i) => {
      const r = i % 3, c = Math.floor(i / 3);
      input.setAttribute('aria-label', `T ${t(lang, 'normals.row')} ${r + 1}, ${t(lang, 'normals.column')} ${c + 1}`);
      if (document.activeElement !== input) input.value = formatNumber(this.T[i], lang, 2).replace(/([,.]\d*?)0+$/, '$1').replace(/[,.]$/, '');
    });
    (this.inputs[0].parentElement!.nextElementSibling as HTMLElement).textContent = t(lang, 'normals.reset');
    this.figure.setAttribute('aria-label', t(lang, 'normals.figure'));
    this.drawFigure(n);
    const vec = (v: readonly number[] | null) => (v ? `\\begin{pmatrix}${v.map((x) => num(x, lang)).join('\\\\')}\\end{pmatrix}` : '\\text{—}');
    const m3 = (m: readonly number[] | null, n4 = true) => {
      if (!m) return '\\text{—}';
      const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => num(m[c * (n4 ? 4 : 3) + r], lang, 3)).join(' & '));
      return `\\begin{bmatrix}${rows.join('\\\\')}\\end{bmatrix}`;
    };
    const lines: Array<[string, string, string]> = [
      ['V1', `V_1' = T \\cdot V_1 = ${vec(n.V1)},\\quad V_2' = T \\cdot V_2 = ${vec(n.V2)}`, JSON.stringify([n.V1, n.V2])],
      ['TN', `N' = T \\cdot N = ${vec(n.TN)},\\quad N' \\cdot (V_2' - V_1') = ${num(n.dotWrong, lang)}`, JSON.stringify({ TN: n.TN, dot: n.dotWrong })],
      ['transpose', `1.\\ T^T = ${m3(n.transpose)}`, JSON.stringify(n.transpose)],
      ['inverse', `2.\\ (T^T)^{-1} = ${m3(n.inverseTranspose)},\\quad \\det T = ${num(n.det, lang)}`, JSON.stringify(n.inverseTranspose)],
      ['correct', `3.\\ N'' = (T^T)^{-1} \\cdot N = ${vec(n.correct)},\\quad N'' \\cdot (V_2' - V_1') = ${n.dotRight === null ? '\\text{—}' : num(n.dotRight, lang)}`, JSON.stringify({ correct: n.correct, dot: n.dotRight })],
    ];
    this.out.replaceChildren(...lines.map(([key, src, value]) => {
      const div = document.createElement('div');
      div.className = 'normal-line';
      div.dataset.line = key;
      div.dataset.value = value;
      katex.render(src, div, { throwOnError: false, output: 'htmlAndMathml' });
      return div;
    }));
    const note = n.correct === null ? 'normals.singular' : n.det < 0 ? 'normals.mirror' : Math.abs(n.dotWrong) > 1e-12 ? 'normals.explain' : 'normals.same';
    this.note.dataset.note = note;
    this.note.textContent = t(lang, note);
  }

  private drawFigure(n: NormalLabNumbers): void {
    const svg = this.figure;
    svg.replaceChildren();
    const el = (name: string, attrs: Record<string, string | number>) => {
      const e = document.createElementNS(SVG, name);
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
      svg.append(e);
      return e;
    };
    // y up: flip in the drawing
    const X = (x: number) => x, Y = (y: number) => -y;
    el('line', { x1: -3, y1: 0, x2: 3, y2: 0, class: 'axis' });
    el('line', { x1: 0, y1: -3, x2: 0, y2: 3, class: 'axis' });
    const clampLen = (v: readonly number[], len: number) => {
      const l = Math.hypot(v[0], v[1]);
      return l > 0 ? [(v[0] / l) * len, (v[1] / l) * len] : [0, 0];
    };
    // the names are placed by the 3D view's and the 2D lab's label placer, which counts in pixels: in a
    // group of PX units to one of the figure's, each name off every line, point and other name, inside the figure
    const labels = new LabelPlacer(VIEW.width * PX, VIEW.height * PX, 28);
    const px = (x: number, y: number): [number, number] => [(X(x) - VIEW.x) * PX, (Y(y) - VIEW.y) * PX];
    const segment = (a: readonly number[], b: readonly number[], attrs: Record<string, string | number>) => {
      el('line', { x1: X(a[0]), y1: Y(a[1]), x2: X(b[0]), y2: Y(b[1]), ...attrs });
      labels.blockLine(px(a[0], a[1]), px(b[0], b[1]), 5);
    };
    // the original plane, faint, and the transformed one (an edge in this view)
    segment(V1, V2, { class: 'plane original' });
    segment(n.V1, n.V2, { class: 'plane' });
    const mid = [(n.V1[0] + n.V2[0]) / 2, (n.V1[1] + n.V2[1]) / 2];
    const names: Array<(group: SVGGElement) => void> = [];
    const arrow = (v: readonly number[], cls: string, label: string, dash?: string) => {
      const d = clampLen(v, 1.3);
      const tip = [mid[0] + d[0], mid[1] + d[1]];
      segment(mid, tip, { class: `vec ${cls}`, ...(dash ? { 'stroke-dasharray': dash } : {}) });
      labels.block(...px(tip[0], tip[1]), 6);
      names.push((group) => labels.place(group, label, `vec-label ${cls}`, px(mid[0], mid[1]), px(tip[0], tip[1])));
    };
    arrow(n.TN, 'wrong', "T·N", '0.12 0.08');
    if (n.correct) arrow(n.correct, 'right', "(Tᵀ)⁻¹·N");
    // each vertex named beyond its end of the edge first
    for (const [p, other, name] of [[n.V1, n.V2, "V1'"], [n.V2, n.V1, "V2'"]] as const) {
      el('circle', { cx: X(p[0]), cy: Y(p[1]), r: 0.07, class: 'vertex' });
      labels.block(...px(p[0], p[1]), 10);
      const from = p[0] === other[0] && p[1] === other[1] ? null : px(other[0], other[1]);
      names.push((group) => labels.place(group, name, 'vertex-label', from, px(p[0], p[1]), 26));
    }
    // the names last, over every line
    const group = el('g', { transform: `translate(${VIEW.x} ${VIEW.y}) scale(${1 / PX})` }) as SVGGElement;
    for (const place of names) place(group);
  }
}
