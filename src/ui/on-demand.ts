/**
 * The panels that are not needed for the first screen, each a chunk of its
 * own: the exercise, the quiz, the normal lab and the implementation stepper (loaded right after the first screen), the
 * numerics lesson (when first opened: it measures on the GPU) and the shader
 * lab (CodeMirror and the grader: when its panel comes near, when a link asks
 * for it, or when the page is idle).
 */
import type { ExercisePanel, QuizPanel } from './exercise-panel';
import { t, type Language, type MessageKey, type MessageText } from './i18n';
import type { MessageKind } from './messages';
import type { NormalLab } from './normal-lab';
import type { PrecisionLesson } from './precision';
import type { ShaderLab } from './shader-lab';
import type { Stepper } from './stepper';
import type { Store } from './state';

type Show = (text: MessageText, kind: MessageKind) => void;

export class OnDemand {
  exercise: ExercisePanel | null = null;
  quiz: QuizPanel | null = null;
  normalLab: NormalLab | null = null;
  precision: PrecisionLesson | null = null;
  shaderLab: ShaderLab | null = null;
  stepper: Stepper | null = null;
  private shaderLabLoading: Promise<ShaderLab> | null = null;
  private readonly $: (id: string) => HTMLElement;

  /** `stepperLoaded` wires the stepper into the page (presenter mode, the live numbers) before the exercise counts as there */
  constructor(doc: Document, private readonly store: Store, private readonly show: Show, private readonly stepperLoaded: (stepper: Stepper) => void) {
    this.$ = (id) => doc.getElementById(id)!;
    this.loadExercise();
    const details = this.$('precision-details') as HTMLDetailsElement;
    details.addEventListener('toggle', () => {
      if (details.open && !this.precision) this.loadPrecision();
    });
    this.loadShaderLabWhenNear();
  }

  private failed(key: MessageKey, e: unknown): void {
    this.show(t(this.store.state.lang, key, { detail: e instanceof Error ? e.message.slice(0, 120) : String(e) }), 'error');
  }

  private loadExercise(): void {
    const store = this.store;
    // both before either is shown: the exercise, once there, tells tests and the page that the panels are in
    void Promise.all([import('./exercise-panel'), import('./normal-lab'), import('./stepper')]).then(([{ ExercisePanel: Exercise, QuizPanel: Quiz }, { NormalLab: Normals }, { Stepper: Steps }]) => {
      const stepper = new Steps(this.$('stepper'), store);
      this.stepper = stepper;
      this.stepperLoaded(stepper);
      const normals = new Normals(this.$('normal-lab'), this.show);
      normals.render(store.state.lang);
      this.normalLab = normals;
      const ex = new Exercise(this.$('exercise'), store, this.show, () => store.update((d) => { d.task = ex.taskId; }));
      ex.taskId = store.state.task;
      ex.setTask(store.state.task);
      ex.render(store.state.lang);
      const q = new Quiz(this.$('quiz'));
      q.render(store.state.lang);
      this.exercise = ex;
      this.quiz = q;
    }).catch((e: unknown) => this.failed('error.unexpected', e));
  }

  private loadPrecision(): void {
    void import('./precision').then(({ PrecisionLesson: Lesson }) => {
      this.precision ??= new Lesson(this.$('precision'), this.store.state.lang);
      this.precision.run();
    }).catch((e: unknown) => this.failed('error.unexpected', e));
  }

  /** Loads the shader lab now (once; a failed load can be tried again). */
  readonly loadShaderLab = (): Promise<ShaderLab> => (this.shaderLabLoading ??= import('./shader-lab').then(({ ShaderLab: Lab }) => {
    const lab = new Lab(this.$('shaderlab'), this.show);
    this.shaderLab = lab;
    // the lab compiles its first code when its panel comes near (ShaderLab's observer)
    lab.render(this.store.state.lang);
    return lab;
  }).catch((e: unknown) => {
    this.shaderLabLoading = null;
    this.failed('shaderlab.loadFailed', e);
    throw e;
  }));

  private loadShaderLabWhenNear(): void {
    if (typeof IntersectionObserver !== 'function') return;
    const near = new IntersectionObserver((records) => {
      if (records.some((r) => r.isIntersecting)) {
        near.disconnect();
        void this.loadShaderLab().catch(() => {});
      }
    }, { rootMargin: '800px' });
    near.observe(this.$('shaderlab'));
  }

  /** Once the first screen is up and the page is idle (a link to the lab, or scrolling near it, loads it sooner). */
  loadShaderLabLater(): void {
    const idle = (window as Window & { requestIdleCallback?: (cb: () => void, o?: { timeout: number }) => number }).requestIdleCallback;
    const later = () => void this.loadShaderLab().catch(() => {});
    // a link to the lab asks for it: loaded and compiled at once, wherever the page is scrolled to
    if (/(^|[?&])stage=/.test(location.search) || location.hash === '#shader-lab') void this.loadShaderLab().then((lab) => lab.compileFirst()).catch(() => {});
    else if (idle) idle(later, { timeout: 2000 });
    else setTimeout(later, 1000);
  }

  /** A language switch: the panels loaded so far follow it. */
  apply(lang: Language): void {
    this.exercise?.render(lang);
    this.precision?.setLanguage(lang);
    this.quiz?.render(lang);
    this.normalLab?.render(lang);
    this.shaderLab?.render(lang);
  }
}
