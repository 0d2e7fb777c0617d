/**
 * The lecture's "Implementierung" part as a stepper: given the light
 * positions (world), the vertex and its normal (object), Model and View,
 * find N, L, R and V in camera coordinates, one step at a time.
 */
import { createPointShading, defaultOptions } from '../math/lighting';
import { mat4Identity, mat4Multiply, normalMatrix } from '../math/mat4';
import { lightsToCamera, modelViewMatrix, normalTransform, toCameraSpace, viewMatrix } from '../scene/camera-space';
import { shadePoint } from '../scene/solve';
import { t, type Language, type MessageKey } from './i18n';
import { num as liveNum, typesetLive } from './equation';
import type { AppState, Store } from './state';

const steps = ['given', 'vertex', 'light', 'L', 'N', 'V', 'R', 'result'] as const;
type Step = (typeof steps)[number];

/** Numbers as live boxes (equation.ts), so a drag patches the stepper's digits instead of typesetting it again. */
function num(x: number, lang: Language, digits = 3): string {
  return liveNum(x, lang, digits);
}
function col(v: readonly number[], lang: Language): string {
  return `\\begin{pmatrix}${v.map((x) => num(x, lang)).join('\\\\')}\\end{pmatrix}`;
}
function mat(m: ArrayLike<number>, n: 3 | 4, lang: Language): string {
  const rows: string[] = [];
  for (let r = 0; r < n; r++) {
    const cells: string[] = [];
    for (let c = 0; c < n; c++) cells.push(num(m[c * n + r], lang, 2));
    rows.push(cells.join(' & '));
  }
  return `\\begin{bmatrix}${rows.join('\\\\')}\\end{bmatrix}`;
}

export interface StepperResult {
  /** the pipeline's matrices (camera-space.ts): View, Model·View and the exact (T^T)^-1 shown in step 'N' */
  view: number[];
  modelView: number[];
  normalMatrix: number[];
  P: number[];
  N: number[];
  V: number[];
  lights: Array<{ position: number[]; L: number[]; R: number[]; d: number; NdotL: number; RdotV: number }>;
  singular: boolean;
  determinant: number;
}

/** The stepper's numbers: the camera-space pipeline and the equation of phong-lab solve, for the state's point. */
export function stepperResult(s: AppState): StepperResult {
  const lights = s.lights.filter((l) => l.enabled);
  const cs = toCameraSpace({ camera: s.camera, model: s.model, lights });
  const sh = createPointShading(lights.length);
  const P = [...shadePoint(sh, cs, s.point, s, s.options)];
  // the lecture's (T^T)^-1 itself, with its length, for the step that shows it
  const nm = new Array<number>(9).fill(0);
  const determinant = normalMatrix(nm, cs.modelView);
  return {
    view: [...cs.view], modelView: [...cs.modelView], normalMatrix: nm,
    P, N: [...sh.N], V: [...sh.V], singular: cs.singular, determinant,
    lights: sh.lights.map((term, i) => ({ position: [...cs.lights[i].position], L: [...term.L], R: [...term.R], d: term.d, NdotL: term.NdotL, RdotV: term.RdotV })),
  };
}

/**
 * N·L and R·V computed in other coordinates (for the rigid-View check): in
 * world coordinates, and in the camera coordinates of a View stretched along
 * y. The same pipeline with View replaced; world coordinates are taken
 * relative to the eye (a translation, which changes no dot product), so that
 * the eye is at the origin there too.
 */
export function worldCheck(s: AppState, stretch: number): { world: number[][]; stretched: number[][] } {
  const lights = s.lights.filter((l) => l.enabled);
  const sh = createPointShading(lights.length);
  const compute = (A: number[]) => {
    const modelView = modelViewMatrix(mat4Identity(), A, s.model);
    const normalMatrix = new Array<number>(9).fill(0);
    const singular = normalTransform(normalMatrix, modelView);
    shadePoint(sh, { view: A, modelView, normalMatrix, singular, lights: lightsToCamera(A, lights) }, s.point, s, defaultOptions);
    return sh.lights.map((term) => [term.NdotL, term.RdotV]);
  };
  const e = s.camera.eye;
  const relativeToEye = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -e[0], -e[1], -e[2], 1];
  const stretchMatrix = [1, 0, 0, 0, 0, stretch, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  const view = viewMatrix(mat4Identity(), s.camera);
  return { world: compute(relativeToEye), stretched: compute(mat4Multiply(mat4Identity(), stretchMatrix, view) as number[]) };
}

export class Stepper {
  private revealed = 1;
  /** 'shown': every step was revealed without a guess, the answer is given without a verdict */
  private guess: 'none' | 'right' | 'wrong' | 'shown' = 'none';
  private guessValues = ['', '', ''];
  private body: HTMLElement;
  private nav: HTMLElement;
  /** what decides the stepper's elements (steps shown, lights, feedback); while it stays the same, only digits change */
  private structure = '';

  constructor(container: HTMLElement, private store: Store) {
    this.nav = document.createElement('div');
    this.nav.className = 'stepper-nav';
    this.body = document.createElement('div');
    this.body.className = 'stepper-body';
    container.append(this.nav, this.body);
  }

  /** One more step shown (presenter mode's PageDown); false when all are. */
  advance(): boolean {
    if (this.revealed >= steps.length) return false;
    this.revealed++;
    this.render(this.store.state);
    return true;
  }

  /** One step fewer (PageUp); false at the first. */
  retreat(): boolean {
    if (this.revealed <= 1) return false;
    this.revealed--;
    this.render(this.store.state);
    return true;
  }

  /** How many of the steps are shown. */
  get shown(): number {
    return this.revealed;
  }

  render(s: AppState): void {
    const lang = s.lang;
    const r = stepperResult(s);
    const lights = s.lights.filter((l) => l.enabled);
    // the same structure as drawn: the page keeps its elements and each line gets its new digits in place
    // (a drag elsewhere rebuilt the whole stepper in every frame before)
    const structure = JSON.stringify([lang, this.revealed, this.guess, lights.length, r.singular, r.determinant < 0]);
    const patching = structure === this.structure;
    this.structure = structure;
    // the lines typeset last time, reused in order: one with the same formula only gets new digits
    const reuse = [...this.body.querySelectorAll<HTMLElement>('.step-line')];
    if (!patching) this.nav.replaceChildren();
    const button = (key: MessageKey, fn: () => void, disabled = false) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = t(lang, key);
      b.disabled = disabled;
      b.addEventListener('click', () => {
        fn();
        this.render(this.store.state);
      });
      this.nav.append(b);
      return b;
    };
    if (!patching) this.renderNav(button);
    if (!patching) this.body.replaceChildren();
    // in place, the sections and texts are built into a scratch element and dropped; only the lines are used
    const scratch = document.createElement('div');
    const tex = (el: HTMLElement, src: string) => typesetLive(el, src, { throwOnError: false });
    const add = (step: Step, build: (div: HTMLElement) => void) => {
      if (patching) return build(scratch);
      const div = document.createElement('section');
      div.className = `step step-${step}`;
      div.dataset.step = step;
      const h = document.createElement('h3');
      h.textContent = t(lang, `stepper.${step}` as MessageKey);
      div.append(h);
      build(div);
      this.body.append(div);
    };
    const line = (div: HTMLElement, src: string, data?: Record<string, string>) => {
      const p = reuse.shift() ?? document.createElement('div');
      p.className = 'step-line';
      for (const k of Object.keys(p.dataset)) if (!data || !(k in data)) delete p.dataset[k];
      if (data) for (const [k, v] of Object.entries(data)) if (p.dataset[k] !== v) p.dataset[k] = v;
      tex(p, src);
      if (!patching) div.append(p);
    };
    const text = (div: HTMLElement, key: MessageKey, vars: Record<string, string> = {}) => {
      const p = document.createElement('p');
      p.textContent = t(lang, key, vars);
      div.append(p);
    };
    this.renderSteps(s, r, lights, add, line, text);
  }

  private renderNav(button: (key: MessageKey, fn: () => void, disabled?: boolean) => HTMLButtonElement): void {
    button('stepper.back', () => { this.revealed = Math.max(1, this.revealed - 1); }, this.revealed <= 1);
    button('stepper.next', () => { this.revealed = Math.min(steps.length, this.revealed + 1); }, this.revealed >= steps.length).dataset.action = 'next';
    button('stepper.all', () => { this.revealed = steps.length; this.guess = this.guess === 'none' ? 'shown' : this.guess; });
    const progress = document.createElement('span');
    progress.className = 'stepper-progress';
    progress.textContent = `${this.revealed} / ${steps.length}`;
    this.nav.append(progress);
  }

  private renderSteps(s: AppState, r: StepperResult, lights: AppState['lights'],
    add: (step: Step, build: (div: HTMLElement) => void) => void,
    line: (div: HTMLElement, src: string, data?: Record<string, string>) => void,
    text: (div: HTMLElement, key: MessageKey, vars?: Record<string, string>) => void): void {
    const lang = s.lang;
    const shown = steps.slice(0, this.revealed);
    if (shown.includes('given')) add('given', (div) => {
      text(div, 'stepper.givenText');
      // two lines, side by side where they fit (presenter mode's large type)
      line(div, `M = ${mat(s.model, 4, lang)}`);
      line(div, `\\text{View} = ${mat(r.view, 4, lang)}`);
      line(div, `v_{\\text{obj}} = ${col([...s.point.position, 1], lang)},\\quad n_{\\text{obj}} = ${col([...s.point.normal, 0], lang)}` +
        lights.map((l, i) => `,\\quad p_{L_${i + 1}}^{\\text{${t(lang, 'stepper.worldSup')}}} = ${col([...l.position, 1], lang)}`).join(''));
    });
    if (shown.includes('vertex')) add('vertex', (div) => {
      line(div, `P = \\text{View} \\cdot M \\cdot v_{\\text{obj}} = ${mat(r.modelView, 4, lang)} \\cdot ${col([...s.point.position, 1], lang)} = ${col(r.P, lang)}`, { vector: 'P', value: JSON.stringify(r.P) });
    });
    if (shown.includes('light')) add('light', (div) => {
      r.lights.forEach((l, i) => line(div, `p_{L_${i + 1}} = \\text{View} \\cdot p_{L_${i + 1}}^{\\text{${t(lang, 'stepper.worldSup')}}} = ${col(l.position, lang)}`, { vector: `light${i}`, value: JSON.stringify(l.position) }));
      if (r.lights.length === 0) text(div, 'equation.noLight');
    });
    if (shown.includes('L')) add('L', (div) => {
      r.lights.forEach((l, i) => line(div, `L_${i + 1} = \\frac{p_{L_${i + 1}} - P}{\\lVert p_{L_${i + 1}} - P \\rVert} = ${col(l.L, lang)},\\quad d_${i + 1} = ${num(l.d, lang)}`, { vector: `L${i}`, value: JSON.stringify(l.L) }));
    });
    if (shown.includes('N')) add('N', (div) => {
      if (r.singular) {
        text(div, 'stepper.singular');
        line(div, `N = ${col(r.N, lang)}`, { vector: 'N', value: JSON.stringify(r.N) });
        return;
      }
      // the lecture's notation: T is the 3×3 part of Model·View, normals go by (T^T)^-1
      line(div, `T = (\\text{View} \\cdot M)_{3\\times3},\\quad (T^T)^{-1} = ${mat(r.normalMatrix, 3, lang)},\\quad \\det T = ${num(r.determinant, lang)}`);
      line(div, `N = \\frac{(T^T)^{-1} \\cdot n_{\\text{obj}}}{\\lVert (T^T)^{-1} \\cdot n_{\\text{obj}} \\rVert} = ${col(r.N, lang)}`, { vector: 'N', value: JSON.stringify(r.N) });
      if (r.determinant < 0) text(div, 'stepper.mirror');
    });
    if (shown.includes('V')) add('V', (div) => this.guessStep(div, r, lang, line, text));
    if (shown.includes('R')) add('R', (div) => {
      r.lights.forEach((l, i) => line(div, `R_${i + 1} = 2 \\cdot N \\cdot (N \\cdot L_${i + 1}) - L_${i + 1} = ${col(l.R, lang)}`, { vector: `R${i}`, value: JSON.stringify(l.R) }));
    });
    if (shown.includes('result')) add('result', (div) => {
      const check = worldCheck(s, 2);
      r.lights.forEach((l, i) => {
        // three groups, each kept on one line (braces), the line broken only between them: a label never
        // ends a line apart from its numbers
        line(div, `{N \\cdot L_${i + 1} = ${num(l.NdotL, lang, 4)},\\quad R_${i + 1} \\cdot V = ${num(l.RdotV, lang, 4)}}` +
          `\\qquad\\allowbreak {\\text{${t(lang, 'stepper.inWorld')}}: ${num(check.world[i][0], lang, 4)},\\ ${num(check.world[i][1], lang, 4)}}` +
          `\\qquad\\allowbreak {\\text{${t(lang, 'stepper.stretched')}}: ${num(check.stretched[i][0], lang, 4)},\\ ${num(check.stretched[i][1], lang, 4)}}`,
        { check: String(i), value: JSON.stringify({ camera: [l.NdotL, l.RdotV], world: check.world[i], stretched: check.stretched[i] }) });
      });
      text(div, 'stepper.rigid');
    });
  }

  /** Where is the camera in camera coordinates? The student's guess (the origin), checked, then V = (0 − P)/‖0 − P‖. */
  private guessStep(div: HTMLElement, r: StepperResult, lang: Language,
    line: (div: HTMLElement, src: string, data?: Record<string, string>) => void,
    text: (div: HTMLElement, key: MessageKey, vars?: Record<string, string>) => void): void {
    text(div, 'stepper.question');
    const form = document.createElement('form');
    form.className = 'guess';
    const inputs = ['x', 'y', 'z'].map((axis, i) => {
      const input = document.createElement('input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.value = this.guessValues[i];
      input.setAttribute('aria-label', `${t(lang, 'stepper.camera')} ${axis}`);
      input.dataset.guess = axis;
      form.append(input);
      return input;
    });
    const check = document.createElement('button');
    check.type = 'submit';
    check.textContent = t(lang, 'stepper.check');
    form.append(check);
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      this.guessValues = inputs.map((x) => x.value);
      const values = inputs.map((x) => Number(x.value.trim().replace(',', '.')));
      this.guess = values.every((v, i) => inputs[i].value.trim() !== '' && Number.isFinite(v) && Math.abs(v) < 1e-9) ? 'right' : 'wrong';
      this.render(this.store.state);
    });
    div.append(form);
    if (this.guess !== 'none') {
      const p = document.createElement('p');
      p.className = `feedback feedback-${this.guess}`;
      p.textContent = t(lang, this.guess === 'right' ? 'stepper.right' : this.guess === 'wrong' ? 'stepper.wrong' : 'stepper.answer');
      div.append(p);
      line(div, `V = \\frac{0 - P}{\\lVert 0 - P \\rVert} = ${col(r.V, lang)}`, { vector: 'V', value: JSON.stringify(r.V) });
    }
  }
}
