/**
 * The shader lab: students write the lighting functions in GLSL (CodeMirror
 * with GLSL highlighting); a short pause in typing compiles them in the lab's
 * own WebGL2 context, and the image is graded pixel by pixel against the
 * float64 reference, with a difference image and hints for typical mistakes.
 * What a grade shows and the tool buttons are in shader-lab-view.ts; this
 * file keeps the editor, the stages and the compile-and-grade cycle together,
 * which share the editor's state (hence its length).
 */
import { EditorView, minimalSetup } from 'codemirror';
import { Decoration, lineNumbers, type DecorationSet } from '@codemirror/view';
import { StateEffect, StateField } from '@codemirror/state';
import { StreamLanguage } from '@codemirror/language';
import { glsl } from './glsl-mode';
import { ShaderLabGL, type CompileProblem } from '../gl/shader-lab-gl';
import { gradeImages, labFrame, passTolerance255, type Grade, type LabImages } from '../lesson/shader-grading';
import { forbidden, stages, type Stage } from '../lesson/shader-stages';
import { formatNumber, t, type Language, type MessageKey, type MessageText } from './i18n';
import './messages-shader-lab';
import { drawLabImages, labTools, metricsText, readStoredCode, storageKey, type Stored } from './shader-lab-view';


const setErrorLines = StateEffect.define<number[]>();
const errorLines = StateField.define<DecorationSet>({
  create: () => Decoration.none,
  update(deco, tr) {
    deco = deco.map(tr.changes);
    for (const e of tr.effects) {
      if (e.is(setErrorLines)) {
        const marks = e.value
          .filter((n) => n >= 1 && n <= tr.state.doc.lines)
          .map((n) => Decoration.line({ class: 'cm-error-line', attributes: { 'data-error-line': String(n) } }).range(tr.state.doc.line(n).from));
        deco = Decoration.set(marks, true);
      }
    }
    return deco;
  },
  provide: (f) => EditorView.decorations.from(f),
});

/** The driver's words, and ours beside them. */
export function explain(message: string, lang: Language): string {
  const rules: Array<[RegExp, MessageKey]> = [
    [/undeclared identifier/i, 'lab.err.undeclared'],
    [/syntax error/i, 'lab.err.syntax'],
    [/no matching overloaded function/i, 'lab.err.overload'],
    [/(cannot convert|wrong operand types|type mismatch|dimension mismatch)/i, 'lab.err.types'],
    [/(redefinition|already defined)/i, 'lab.err.redefinition'],
    [/(missing return|function does not return|not all control paths)/i, 'lab.err.return'],
    [/(no matching function|undefined function|used but not defined)/i, 'lab.err.missing'],
  ];
  for (const [re, key] of rules) if (re.test(message)) return t(lang, key);
  return '';
}

export class ShaderLab {
  stageIndex = 0;
  private editor: EditorView;
  private lab: ShaderLabGL | null = null;
  private timer = 0;
  private lang: Language = 'de';
  private stored: Stored = { version: 1, code: {} };
  private els: Record<string, HTMLElement> = {};
  private canvases: HTMLCanvasElement[] = [];
  /** the last grade (tests and the presenter read it) */
  lastGrade: Grade | null = null;
  private pendingNotice = false;
  /** compiles so far (tests read it) */
  compiles = 0;
  /** whether the code was checked once (the first check waits until the panel comes near) */
  private attempted = false;
  /** failed attempts per stage: after three the model solution is offered */
  private failures: Record<string, number> = {};
  private solutionShown = false;
  /** after how many failed attempts "Lösung zeigen" appears (always in presenter mode) */
  static readonly triesBeforeSolution = 3;

  constructor(root: HTMLElement, private onMessage: (text: MessageText, kind: 'error' | 'info') => void) {
    const kept = readStoredCode();
    this.stored.code = kept.code;
    this.pendingNotice = kept.corrupt;
    const param = new URLSearchParams(location.search).get('stage');
    if (param && /^[1-9]$/.test(param) && Number(param) <= stages.length) this.stageIndex = Number(param) - 1;
    root.replaceChildren();
    const mk = (tag: string, cls: string, key?: string) => {
      const e = document.createElement(tag);
      e.className = cls;
      if (key) this.els[key] = e;
      return e;
    };
    const bar = mk('div', 'lab-stages', 'stages');
    const task = mk('p', 'lab-task', 'task');
    const docs = mk('details', 'lab-docs', 'docs');
    const editorBox = mk('div', 'lab-editor', 'editor');
    const tools = mk('div', 'lab-tools', 'tools');
    const status = mk('div', 'lab-status', 'status');
    status.setAttribute('role', 'status');
    const images = mk('div', 'lab-images', 'images');
    const metrics = mk('div', 'lab-metrics', 'metrics');
    const hints = mk('ul', 'lab-hints', 'hints');
    const solution = mk('div', 'lab-solution', 'solution');
    root.append(bar, task, docs, editorBox, tools, status, images, metrics, hints, solution);
    // presenter mode offers the solution at once: the lecturer shows it when the room is stuck
    new MutationObserver(() => this.renderSolution()).observe(document.body, { attributes: true, attributeFilter: ['class'] });
    for (let i = 0; i < 3; i++) {
      const fig = document.createElement('figure');
      const c = document.createElement('canvas');
      c.width = c.height = 160;
      c.dataset.image = ['student', 'reference', 'difference'][i];
      const cap = document.createElement('figcaption');
      fig.append(c, cap);
      images.append(fig);
      this.canvases.push(c);
    }
    this.editor = new EditorView({
      doc: this.codeFor(this.stage),
      // long lines wrap: nothing is cut off at a phone's width or in presenter mode's large type
      extensions: [minimalSetup, lineNumbers(), EditorView.lineWrapping, StreamLanguage.define(glsl), errorLines, EditorView.updateListener.of((u) => {
        if (u.docChanged) this.scheduleCompile();
      })],
      parent: editorBox,
    });
    // the editor scrolls: focusable for the keyboard (its text is named in render)
    this.editor.scrollDOM.tabIndex = 0;
    // the lab's own WebGL context exists only while the lab is on screen: made for a compile, released
    // a moment after the panel leaves the view (a second context kept alive all session slowed the main view).
    // Its first compile waits until the panel comes near: a lab loaded while the page is idle costs no
    // context and no compile (about half a second on a software renderer) until a student scrolls to it.
    if (typeof IntersectionObserver === 'function') {
      new IntersectionObserver((records) => {
        const near = records[records.length - 1].isIntersecting;
        clearTimeout(this.releaseTimer);
        if (!near) this.releaseTimer = window.setTimeout(() => this.releaseContext(), this.releaseDelayMs);
        else this.compileFirst();
      }, { rootMargin: '200px' }).observe(root);
    } else {
      requestAnimationFrame(() => this.compileFirst());
    }
  }

  /** Compiles the code unless it was checked once already (the panel came near, or a link asked for the lab). */
  compileFirst(): void {
    if (!this.attempted) this.compileNow();
  }

  /** how long after the panel left the view its WebGL context is released */
  releaseDelayMs = 1000;
  private releaseTimer = 0;
  private noWebGL = false;

  /** Whether the lab holds a WebGL context now (tests read it). */
  get hasContext(): boolean {
    return this.lab !== null;
  }

  /** The lab's context, made on first use after a release; null without WebGL2. */
  private context(): ShaderLabGL | null {
    // a context the browser took away is replaced by a new one
    if (this.lab?.lost) this.lab = null;
    if (this.lab || this.noWebGL) return this.lab;
    try {
      this.lab = new ShaderLabGL(160);
    } catch {
      this.noWebGL = true;
      this.lab = null;
    }
    return this.lab;
  }

  /** Gives the context back to the browser (its programs, targets and buffers with it). */
  releaseContext(): void {
    if (!this.lab) return;
    this.lab.gl.getExtension('WEBGL_lose_context')?.loseContext();
    this.lab = null;
  }

  get stage(): Stage {
    return stages[this.stageIndex];
  }

  get code(): string {
    return this.editor.state.doc.toString();
  }

  setCode(code: string): void {
    this.editor.dispatch({ changes: { from: 0, to: this.editor.state.doc.length, insert: code } });
  }

  private codeFor(stage: Stage): string {
    return this.stored.code[stage.id] ?? stage.start;
  }

  private save(): void {
    this.stored.code[this.stage.id] = this.code;
    try {
      localStorage.setItem(storageKey, JSON.stringify(this.stored));
    } catch {
      // no storage: the code lasts for this page
    }
  }

  /** what the status, images and metrics show for the last compile, drawn again in the other language on a switch */
  private shown: (() => void) | null = null;

  private show(draw: () => void): void {
    this.shown = draw;
    draw();
  }

  selectStage(i: number): void {
    this.save();
    this.stageIndex = i;
    this.solutionShown = false;
    this.editor.dispatch({ changes: { from: 0, to: this.editor.state.doc.length, insert: this.codeFor(this.stage) } });
    this.render(this.lang);
    this.compileNow();
  }

  private scheduleCompile(): void {
    clearTimeout(this.timer);
    // compile on a pause in typing, never on every keystroke
    this.timer = window.setTimeout(() => this.compileNow(), 700);
  }

  /** Compiles and grades now; returns the grade (null when it did not compile). */
  compileNow(): Grade | null {
    clearTimeout(this.timer);
    this.attempted = true;
    this.save();
    const status = this.els.status;
    this.editor.dispatch({ effects: setErrorLines.of([]) });
    const lab = this.context();
    if (!lab) {
      this.show(() => { status.textContent = t(this.lang, 'view3d.noWebGL'); });
      return null;
    }
    const bad = forbidden(this.code);
    if (bad) {
      const line = this.lineOf(bad);
      this.show(() => this.showProblems([{ line, message: t(this.lang, 'lab.forbidden', { word: bad }) }]));
      return null;
    }
    const stage = this.stage;
    const requires = stage.requires;
    if (requires && !this.code.replace(/\/\/[^\n]*/g, '').includes(requires.token)) {
      this.show(() => this.showProblems([{ line: null, message: requires.message[this.lang] }]));
      return null;
    }
    const frame = labFrame(stage);
    const result = lab.compile(this.code, frame);
    this.compiles++;
    if (!result.ok) {
      const problems = result.problems;
      this.show(() => this.showProblems(problems));
      return null;
    }
    if (!lab.floatTargets) {
      lab.gl.deleteProgram(result.program);
      this.show(() => { status.className = 'lab-status lab-status-error'; status.textContent = t(this.lang, 'lab.noFloat'); });
      return null;
    }
    const images = lab.render(result.program, frame);
    lab.gl.deleteProgram(result.program);
    const grade = gradeImages(images, stage, this.code);
    this.lastGrade = grade;
    // the untouched starting code is not an attempt: the images show the goal, the status stays neutral
    const untouched = this.code.trim() === stage.start.trim();
    if (!grade.passed && !untouched) this.failures[stage.id] = (this.failures[stage.id] ?? 0) + 1;
    this.show(() => this.showGrade(images, grade, untouched));
    this.renderSolution();
    return grade;
  }

  /** "Lösung zeigen" after three failed attempts at this stage, or in presenter mode; the model solution below it on request. */
  private renderSolution(): void {
    const box = this.els.solution;
    if (!box) return;
    const lang = this.lang;
    const offered = (this.failures[this.stage.id] ?? 0) >= ShaderLab.triesBeforeSolution || document.body.classList.contains('presenter');
    const key = `${offered}|${this.solutionShown}|${this.stage.id}|${lang}`;
    if (box.dataset.key === key) return;
    box.dataset.key = key;
    box.replaceChildren();
    if (!offered) return;
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.action = 'solution';
    b.setAttribute('aria-expanded', String(this.solutionShown));
    b.textContent = t(lang, this.solutionShown ? 'lab.hideSolution' : 'lab.showSolution');
    b.addEventListener('click', () => {
      this.solutionShown = !this.solutionShown;
      this.renderSolution();
    });
    box.append(b);
    if (this.solutionShown) {
      const pre = document.createElement('pre');
      pre.className = 'lab-solution-code';
      pre.textContent = this.stage.solution;
      const use = document.createElement('button');
      use.type = 'button';
      use.dataset.action = 'use-solution';
      use.textContent = t(lang, 'lab.useSolution');
      use.addEventListener('click', () => {
        this.setCode(this.stage.solution);
        this.compileNow();
      });
      box.append(pre, use);
    }
  }

  private lineOf(word: string): number | null {
    const lines = this.code.split('\n');
    const i = lines.findIndex((l) => new RegExp(`\\b${word.replace('#', '#\\s*')}`).test(l.replace(/\/\/.*$/, '')));
    return i >= 0 ? i + 1 : null;
  }

  private showProblems(problems: CompileProblem[]): void {
    const lang = this.lang;
    const status = this.els.status;
    status.replaceChildren();
    status.className = 'lab-status lab-status-error';
    // not compiled is not graded: no verdict of an earlier attempt stays on it
    delete status.dataset.passed;
    const head = document.createElement('p');
    head.textContent = t(lang, 'lab.notCompiled');
    status.append(head);
    for (const p of problems) {
      const div = document.createElement('div');
      div.className = 'lab-problem';
      if (p.line !== null) div.dataset.line = String(p.line);
      const where = p.line !== null ? `${t(lang, 'obj.line')} ${p.line}: ` : '';
      const ours = explain(p.message, lang);
      div.textContent = `${where}${p.message}${ours ? ` — ${ours}` : ''}`;
      status.append(div);
    }
    this.editor.dispatch({ effects: setErrorLines.of(problems.map((p) => p.line ?? 0)) });
    this.els.metrics.textContent = '';
    this.els.hints.replaceChildren();
  }

  private showGrade(images: LabImages, g: Grade, untouched = false): void {
    const lang = this.lang;
    const status = this.els.status;
    if (untouched && !g.passed) {
      status.className = 'lab-status lab-status-neutral';
      delete status.dataset.passed;
      status.textContent = t(lang, 'lab.neutral');
    } else {
      status.className = `lab-status ${g.passed ? 'lab-status-pass' : 'lab-status-fail'}`;
      status.dataset.passed = String(g.passed);
      status.textContent = g.passed ? `✓ ${t(lang, 'lab.passed')}` : `✗ ${t(lang, 'lab.failed', { tol: formatNumber(passTolerance255, lang, 1) })}`;
    }
    this.els.metrics.dataset.max = String(g.max255);
    this.els.metrics.dataset.mean = String(g.mean255);
    this.els.metrics.textContent = metricsText(g, lang);
    this.els.hints.replaceChildren(...(untouched && !g.passed ? [] : g.hints).map((h) => {
      const li = document.createElement('li');
      li.dataset.hint = h;
      li.textContent = t(lang, h as MessageKey);
      return li;
    }));
    drawLabImages(this.canvases, images, g, lang);
  }

  render(lang: Language): void {
    this.editor.contentDOM.setAttribute('aria-label', t(lang, 'lab.editorLabel'));
    const relabel = lang !== this.lang;
    this.lang = lang;
    // the last result in the new language, without compiling (and counting an attempt) again
    if (relabel) this.shown?.();
    if (this.pendingNotice) {
      this.pendingNotice = false;
      this.onMessage((l) => t(l, 'lab.corrupt'), 'info');
    }
    const bar = this.els.stages;
    bar.replaceChildren(...stages.map((s, i) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = s.title[lang];
      b.dataset.stage = String(i + 1);
      b.setAttribute('aria-pressed', String(i === this.stageIndex));
      b.addEventListener('click', () => this.selectStage(i));
      return b;
    }));
    this.els.task.textContent = this.stage.task[lang];
    this.els.docs.replaceChildren();
    const summary = document.createElement('summary');
    summary.textContent = t(lang, 'lab.docsTitle');
    const pre = document.createElement('pre');
    pre.textContent = t(lang, 'lab.docs');
    this.els.docs.append(summary, pre);
    this.renderTools(lang);
    this.renderSolution();
  }

  /** Compile, reset, export, import (at most 100 kB) and a link to this stage (shader-lab-view.ts). */
  private renderTools(lang: Language): void {
    this.els.tools.replaceChildren(...labTools(lang, this.stageIndex + 1, {
      compile: () => this.compileNow(),
      reset: () => { this.setCode(this.stage.start); this.compileNow(); },
      code: () => this.code,
      load: (code) => { this.setCode(code); this.compileNow(); },
      tooLarge: (file) => this.onMessage((l) => t(l, 'lab.tooLarge', { file }), 'error'),
    }));
  }
}
