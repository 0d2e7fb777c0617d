/**
 * The exercise: for each of five lights the student enters the diffuse factor
 * max(0, N·L) and the specular factor max(0, R·V)^n; answers are graded with
 * a stated tolerance, and a worked solution is revealed on request.
 */
import { farLight, grade, gradeExtra, solutionSteps, taskFor, tolerance, type ExtraAnswers, type Graded, type GradedExtra, type Task, type TaskId } from '../lesson/exercise';
import { loadProgress, saveProgress, type Progress } from '../lesson/progress';
import { questions, isCorrect, type Question } from '../lesson/quiz';
import { formatNumber, formatSmart, formatVector, t, type Language, type MessageKey, type MessageText } from './i18n';
import './messages-exercise';
import { localiseLightNames, stateFromScene, type Store } from './state';

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else e.setAttribute(k, v);
  }
  if (text !== undefined) e.textContent = text;
  return e;
}

export class ExercisePanel {
  taskId: TaskId = 'lecture';
  private task: Task = taskFor('lecture');
  private answers: Array<{ diffuse: string; specular: string }> = [];
  private graded: Graded[] | null = null;
  private extra: ExtraAnswers = { fatt: '', share: '', total: '' };
  private gradedExtra: GradedExtra | null = null;
  private shownSolutions = new Set<number>();
  private progress: Progress;
  private lang: Language = 'de';

  constructor(private root: HTMLElement, private store: Store, private onMessage: (text: MessageText, kind: 'error' | 'info') => void, private onTaskChange: () => void) {
    const loaded = loadProgress();
    this.progress = loaded.progress;
    this.pendingNotice = loaded.notice;
  }

  /** 'corrupt' or 'unavailable' is reported once the language is known */
  private pendingNotice: 'none' | 'corrupt' | 'unavailable';

  setTask(id: TaskId): void {
    this.taskId = id;
    this.task = taskFor(id);
    this.answers = this.task.scene.lights.map(() => ({ diffuse: '', specular: '' }));
    this.graded = null;
    this.extra = { fatt: '', share: '', total: '' };
    this.gradedExtra = null;
    this.shownSolutions.clear();
    this.render(this.lang);
    this.onTaskChange();
  }

  render(lang: Language): void {
    this.lang = lang;
    if (this.pendingNotice !== 'none') {
      const notice = this.pendingNotice === 'corrupt' ? 'progress.corrupt' : 'progress.unavailable';
      this.onMessage((l) => t(l, notice), 'info');
      this.pendingNotice = 'none';
    }
    if (this.answers.length !== this.task.scene.lights.length) this.answers = this.task.scene.lights.map(() => ({ diffuse: '', specular: '' }));
    const root = this.root;
    root.replaceChildren();

    root.append(this.bar(lang), ...this.given(lang), this.answerTable(lang));
    const { extra, fields } = this.extraFields(lang);
    root.append(extra, ...this.checkButton(lang, fields));
  }

  /** The lecture's task, a new random one, a task number, and "In der Szene zeigen". */
  private bar(lang: Language): HTMLElement {
    const bar = el('div', { class: 'exercise-bar' });
    const lecture = el('button', { type: 'button', 'data-action': 'lecture' }, t(lang, 'exercise.lecture'));
    lecture.addEventListener('click', () => this.setTask('lecture'));
    const fresh = el('button', { type: 'button', 'data-action': 'new' }, t(lang, 'exercise.new'));
    fresh.addEventListener('click', () => this.setTask(1 + Math.floor(Math.random() * 999_999)));
    const seedLabel = el('label', {}, `${t(lang, 'exercise.seed')} `);
    const seed = el('input', { type: 'text', inputmode: 'numeric', class: 'seed', 'data-field': 'seed' }) as HTMLInputElement;
    seed.value = this.taskId === 'lecture' ? '' : String(this.taskId);
    seed.addEventListener('change', () => {
      const text = seed.value.trim();
      if (!/^\d{1,9}$/.test(text)) {
        seed.setAttribute('aria-invalid', 'true');
        const value = text.slice(0, 30);
        this.onMessage((l) => t(l, 'exercise.badSeed', { value }), 'error');
        return;
      }
      this.setTask(Number(text));
    });
    seedLabel.append(seed);
    const show = el('button', { type: 'button', 'data-action': 'show' }, t(lang, 'exercise.show'));
    show.addEventListener('click', () => {
      const state = stateFromScene(this.task.scene, this.store.state, lang, 'plane');
      localiseLightNames(state.lights, lang);
      this.store.replace(state);
      this.store.update((d) => { d.selectedLight = 0; });
    });
    bar.append(lecture, fresh, seedLabel, show);
    return bar;
  }

  /** The task's title and its given numbers. */
  private given(lang: Language): HTMLElement[] {
    const f = (x: number, d = 3) => formatNumber(x, lang, d);
    const v = (a: readonly number[], d = 3) => formatVector(a, lang, d);
    const s = this.task.scene;
    const title = el('p', { class: 'exercise-task', 'data-task': String(this.taskId) }, this.taskId === 'lecture' ? t(lang, 'exercise.lectureTitle') : t(lang, 'exercise.randomTitle', { seed: String(this.taskId) }));
    const given = el('p', { class: 'exercise-given' }, t(lang, 'exercise.given', {
      P: v(s.points[0].position, 0), N: v(s.points[0].normal, 0), eye: v(s.camera.eye, 2), n: f(s.material.n, 0), tol: f(tolerance, 3),
    }));
    const m = s.material, l0 = s.lights[0];
    const material = el('p', { class: 'exercise-given exercise-material' }, t(lang, 'exercise.material', {
      Ia: f(s.ambient[0], 2), ka: f(m.ka[0], 2), kd: f(m.kd[0], 2), ks: f(m.ks[0], 2), Il: f(l0?.Id[0] ?? 0, 2),
    }));
    return [title, given, material];
  }

  /** A row per light: position, c1–c3, the two answers, the grade with hints, and the solution on request. */
  private answerTable(lang: Language): HTMLElement {
    const v = (a: readonly number[], d = 3) => formatVector(a, lang, d);
    const s = this.task.scene;
    const table = el('table', { class: 'exercise-table' });
    const head = el('tr');
    for (const key of ['exercise.light', 'exercise.position', 'exercise.attenuation', 'exercise.diffuse', 'exercise.specular', 'exercise.result'] as const) head.append(el('th', { scope: 'col' }, t(lang, key)));
    const thead = el('thead');
    thead.append(head);
    const body = el('tbody');
    s.lights.forEach((l, i) => {
      const tr = el('tr', { 'data-light': String(i) });
      tr.append(el('th', { scope: 'row' }, String(i + 1)), el('td', {}, v(l.position, 2)), el('td', {}, v(l.attenuation, 2)));
      for (const kind of ['diffuse', 'specular'] as const) {
        const td = el('td');
        const input = el('input', { type: 'text', inputmode: 'decimal', class: 'answer', 'data-answer': kind, 'aria-label': `${t(lang, kind === 'diffuse' ? 'exercise.diffuse' : 'exercise.specular')}, ${t(lang, 'exercise.light')} ${i + 1}` }) as HTMLInputElement;
        input.value = this.answers[i][kind];
        input.addEventListener('input', () => { this.answers[i][kind] = input.value; });
        td.append(input);
        tr.append(td);
      }
      const result = el('td', { class: 'result' });
      const g = this.graded?.[i];
      if (g) {
        const mark = (ok: boolean, key: MessageKey) => el('span', { class: ok ? 'ok' : 'wrong' }, `${ok ? '✓' : '✗'} ${t(lang, key)}`);
        result.append(mark(g.diffuseOk, 'exercise.diffuseShort'), ' ', mark(g.specularOk, 'exercise.specularShort'));
        for (const h of g.hints) result.append(el('div', { class: 'hint', 'data-hint': h }, t(lang, h as MessageKey)));
      }
      const solve = el('button', { type: 'button', class: 'solution-button', 'data-action': 'solution' }, t(lang, this.shownSolutions.has(i) ? 'exercise.hideSolution' : 'exercise.solution'));
      solve.addEventListener('click', () => {
        if (this.shownSolutions.has(i)) this.shownSolutions.delete(i);
        else this.shownSolutions.add(i);
        this.render(lang);
      });
      result.append(solve);
      tr.append(result);
      body.append(tr);
      if (this.shownSolutions.has(i)) body.append(this.solutionRow(i, lang));
    });
    table.append(thead, body);
    const wrap = el('div', { class: 'table-wrap' });
    wrap.append(table);
    return wrap;
  }

  /** The worked solution of light i, step by step with the numbers. */
  private solutionRow(i: number, lang: Language): HTMLElement {
    const f = (x: number, d = 3) => formatNumber(x, lang, d);
    const v = (a: readonly number[], d = 3) => formatVector(a, lang, d);
    const st = solutionSteps(this.task, i);
    const row = el('tr', { class: 'solution-row', 'data-solution': String(i) });
    const cell = el('td', { colspan: '6' });
    const ol = el('ol', { class: 'solution' });
    const steps: Array<[string, string, number | number[]]> = [
      ['L', t(lang, 'solution.L', { L: v(st.L, 4), d: f(st.d, 4) }), st.L],
      ['NdotL', t(lang, 'solution.NdotL', { value: f(st.NdotL, 4), factor: f(st.diffuseFactor, 4) }), st.diffuseFactor],
      ['R', t(lang, 'solution.R', { R: v(st.R, 4) }), st.R],
      ['V', t(lang, 'solution.V', { V: v(st.V, 4) }), st.V],
      ['RdotV', t(lang, 'solution.RdotV', { value: f(st.RdotV, 4), n: f(st.n, 0), factor: formatSmart(st.specularFactor, lang, 4) }), st.specularFactor],
      ['fatt', t(lang, 'solution.fatt', { value: f(st.fatt, 4) }), st.fatt],
    ];
    for (const [key, text, value] of steps) ol.append(el('li', { 'data-step': key, 'data-value': JSON.stringify(value) }, text));
    cell.append(ol);
    row.append(cell);
    return row;
  }

  /** The far light's f_att and share, and the whole I: the parts of the equation the factors leave out. */
  private extraFields(lang: Language): { extra: HTMLElement; fields: Array<[keyof ExtraAnswers, string]> } {
    const far = farLight(this.task);
    const extra = el('fieldset', { class: 'exercise-extra' });
    extra.append(el('legend', {}, t(lang, 'exercise.extraHeading')));
    const fields: Array<[keyof ExtraAnswers, string]> = [
      ...(far >= 0 ? [['fatt', t(lang, 'exercise.fattLabel', { light: String(far + 1) })], ['share', t(lang, 'exercise.shareLabel', { light: String(far + 1) })]] as Array<[keyof ExtraAnswers, string]> : []),
      ['total', t(lang, 'exercise.totalLabel')],
    ];
    for (const [key, label] of fields) {
      const row = el('div', { class: 'extra-row', 'data-extra': key });
      const id = `exercise-extra-${key}`;
      const lab = el('label', { for: id }, label);
      const input = el('input', { id, type: 'text', inputmode: 'decimal', class: 'answer', 'data-answer': key }) as HTMLInputElement;
      input.value = this.extra[key];
      input.addEventListener('input', () => { this.extra[key] = input.value; });
      row.append(lab, input);
      const g = this.gradedExtra?.[key];
      if (g) {
        row.append(el('span', { class: g.ok ? 'ok' : 'wrong' }, g.ok ? '✓' : '✗'));
        if (g.hint) row.append(el('div', { class: 'hint', 'data-hint': g.hint }, t(lang, g.hint as MessageKey)));
      }
      extra.append(row);
    }
    return { extra, fields };
  }

  /** The check button and the summary of what is right. */
  private checkButton(lang: Language, fields: Array<[keyof ExtraAnswers, string]>): HTMLElement[] {
    const summaryText = () => {
      if (!this.graded) return '';
      const right = this.graded.filter((g) => g.diffuseOk && g.specularOk).length;
      const extraRight = this.gradedExtra ? fields.filter(([k]) => this.gradedExtra![k].ok).length : 0;
      return `${t(lang, 'exercise.summary', { right: String(right), total: String(this.graded.length) })} ${t(lang, 'exercise.extraSummary', { right: String(extraRight), total: String(fields.length) })}`;
    };
    const check = el('button', { type: 'button', class: 'check-button', 'data-action': 'check' }, t(lang, 'exercise.check'));
    check.addEventListener('click', () => {
      this.graded = grade(this.task, this.answers);
      this.gradedExtra = gradeExtra(this.task, this.extra);
      this.progress.exercises[String(this.taskId)] = this.graded.map((g) => [g.diffuseOk, g.specularOk]);
      saveProgress(this.progress);
      this.render(lang);
      const summary = this.root.querySelector('.exercise-summary');
      if (summary) summary.textContent = summaryText();
    });
    const summary = el('p', { class: 'exercise-summary', role: 'status' });
    summary.textContent = summaryText();
    return [check, summary];
  }
}

export class QuizPanel {
  private chosen = new Map<string, Set<string>>();
  private revealed = new Set<string>();
  private progress: Progress;
  private lang: Language = 'de';

  constructor(private root: HTMLElement) {
    this.progress = loadProgress().progress;
  }

  render(lang: Language): void {
    this.lang = lang;
    this.root.replaceChildren();
    for (const q of questions) this.root.append(this.question(q, lang));
  }

  private question(q: Question, lang: Language): HTMLElement {
    const fs = el('fieldset', { class: 'quiz', 'data-question': q.id });
    fs.append(el('legend', {}, q.prompt[lang]));
    const chosen = this.chosen.get(q.id) ?? new Set<string>();
    this.chosen.set(q.id, chosen);
    const revealed = this.revealed.has(q.id);
    for (const c of q.choices) {
      const label = el('label', { class: 'choice' });
      const input = el('input', { type: q.multiple ? 'checkbox' : 'radio', name: `quiz-${q.id}`, value: c.id }) as HTMLInputElement;
      input.checked = chosen.has(c.id);
      input.disabled = revealed;
      input.addEventListener('change', () => {
        if (!q.multiple) chosen.clear();
        if (input.checked) chosen.add(c.id);
        else chosen.delete(c.id);
      });
      label.append(input, ` ${c.label[lang]}`);
      if (revealed) {
        label.classList.add(c.correct ? 'is-right' : 'is-wrong');
        label.append(el('span', { class: 'verdict' }, c.correct ? ` ✓ ${t(lang, 'quiz.right')}` : ` ✗ ${t(lang, 'quiz.wrong')}`));
      }
      fs.append(label);
    }
    if (revealed) {
      const ok = isCorrect(q, [...chosen]);
      fs.append(el('p', { class: `quiz-result ${ok ? 'ok' : 'wrong'}`, 'data-result': ok ? 'right' : 'wrong' }, ok ? t(lang, 'quiz.youRight') : t(lang, 'quiz.youWrong')));
      fs.append(el('p', { class: 'quiz-explanation' }, q.explanation[lang]));
    }
    const button = el('button', { type: 'button', 'data-action': revealed ? 'again' : 'reveal' }, t(lang, revealed ? 'quiz.again' : 'quiz.reveal'));
    button.addEventListener('click', () => {
      if (revealed) {
        this.revealed.delete(q.id);
        chosen.clear();
      } else {
        this.revealed.add(q.id);
        this.progress.quizzes[q.id] = isCorrect(q, [...chosen]);
        saveProgress(this.progress);
      }
      this.render(this.lang);
      (this.root.querySelector(`[data-question="${q.id}"] button`) as HTMLElement | null)?.focus();
    });
    fs.append(button);
    return fs;
  }
}
