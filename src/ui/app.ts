/**
 * Wires the page: one store, and views that subscribe to it. Work that
 * follows a change is batched into one animation frame. What the page is
 * made of lives in its own modules: the messages (messages.ts), where the
 * scene is kept (persistence.ts), its files (scene-files.ts), the panels
 * loaded on demand (on-demand.ts), the preset menu and the symbol legend.
 */
import { solveScene, type SolvedPoint } from '../scene/solve';
import type { FileImport } from './file-import';
import { renderEquation, renderLive } from './equation';
import { messages as messageTable, storedLanguage, storeLanguage, t, type Language, type MessageKey } from './i18n';
import { Controls } from './controls';
import type { Lab2D } from './lab2d';
import { renderTable } from './table';
import { enabledIndex, localiseLightNames, presetState, sceneOf, Store, type AppState } from './state';
import { View3D } from './view3d';
import type { Stepper } from './stepper';
import type { NormalLab } from './normal-lab';
import { modelParams, normalModeParams } from './params';
import { renderSettings } from './render-settings';
import { symbolStyles } from './symbols';
import type { ExercisePanel } from './exercise-panel';
import { partSteps, Presenter } from './presenter';
import { encodeState } from './permalink';
import type { ShaderLab } from './shader-lab';
import type { OfflineStatus } from './offline';
import { LazyPanels } from './lazy-panels';
import { Interaction } from './interaction';
import { Messages } from './messages';
import { openScene, Persistence, reportDamagedLink, type Opening } from './persistence';
import { bindSceneFiles } from './scene-files';
import { bindLegend } from './legend';
import { PresetMenu } from './preset-menu';
import { OnDemand } from './on-demand';
import { setTextContent } from './patch';

export interface App {
  store: Store;
  view: View3D;
  /** the 2D lab, once its chunk has loaded (right after the first screen: the lab is below it) */
  lab: Lab2D | null;
  /** the float64 solution for the selected point, as last shown */
  solution: () => SolvedPoint | null;
  /** the implementation stepper: a chunk loaded with the exercise, right after the first screen */
  readonly stepper: Stepper | null;
  /** the normal lab, once its chunk has loaded (with the exercise, right after the first screen) */
  normalLab: NormalLab | null;
  presenter: Presenter;
  /** the shader lab, once its code (CodeMirror and the grader) has loaded: on demand, not with the first screen */
  shaderLab: ShaderLab | null;
  /** scene and OBJ files: null until the first file is opened */
  fileImport: FileImport | null;
  /** loads the shader lab now (it also loads itself when its panel comes near, or when the page is idle) */
  loadShaderLab: () => Promise<ShaderLab>;
  /** the panels drawn on demand; `pending` while one shows older numbers than the state */
  panels: LazyPanels;
  /** whether the student is dragging or typing (what is off screen waits for the end) */
  interaction: Interaction;
  /** the exercise panel, once its chunk has loaded (right after the first screen) */
  exercise: ExercisePanel | null;
  /** the service worker's state (null until its chunk loaded) */
  offline: OfflineStatus | null;
}

export function startApp(doc: Document): App {
  // the symbols' colours and highlight, from their declaration; first in <head>, so the style sheet's own rules come after
  const symbolStyle = doc.createElement('style');
  symbolStyle.textContent = symbolStyles();
  doc.head.prepend(symbolStyle);
  const store = new Store(presetState('sphere', null, storedLanguage()));
  const opening = openScene(doc, store);
  const $ = (id: string) => doc.getElementById(id)!;
  const messages = new Messages($('messages'), () => store.state.lang);
  const show = messages.show;
  reportDamagedLink(opening, store, show);
  // a drag or keys held anywhere: what is off screen waits until it is over
  const interaction = new Interaction(window);
  const { view } = startViews(doc, store, show, interaction);
  const presenter = startPresenter(doc, store);
  // PageDown walks the stepper's eight steps before presenter mode moves on; its numbers follow the selected point like the other panels
  const onDemand = new OnDemand(doc, store, show, (stepper) => {
    presenter.subSteps.implementation = stepper;
    live.addStepper($('stepper'), stepper);
  });
  bindPermalink(doc, store, show);
  const axesSelect = $('axes') as HTMLSelectElement;
  axesSelect.addEventListener('change', () => store.update((d) => { d.render.axes = axesSelect.value as AppState['render']['axes']; }));
  const presetMenu = new PresetMenu($('preset') as HTMLSelectElement, store);
  bindLegend(doc, $('symbol-legend'));
  let shownLang: Language | null = null;
  const applyLanguage = (s: AppState) => {
    if (s.lang === shownLang) return;
    shownLang = s.lang;
    translatePage(doc, s, axesSelect);
    presetMenu.fill(s.lang);
    messages.apply(s.lang);
    onDemand.apply(s.lang);
    presenter.apply(s.lang);
  };
  bindLanguage(doc, store);
  const live = new LiveNumbers(doc, interaction);
  let frame = 0;
  const refresh = () => {
    frame = 0;
    const s = store.state;
    applyLanguage(s);
    live.show(s);
    if (axesSelect.value !== s.render.axes) axesSelect.value = s.render.axes;
    presetMenu.follow(s);
  };
  keepScene(store, opening, messages, interaction);
  store.subscribe(() => {
    // the panels show older numbers from now until the refresh (a test or a print waits for them)
    live.panels.invalidate();
    if (!frame) frame = requestAnimationFrame(refresh);
  });
  refresh();
  const app: App = {
    store, view, lab: null, solution: () => live.solved, presenter, loadShaderLab: onDemand.loadShaderLab, panels: live.panels, interaction,
    get shaderLab() { return onDemand.shaderLab; },
    get exercise() { return onDemand.exercise; },
    get stepper() { return onDemand.stepper; },
    get normalLab() { return onDemand.normalLab; },
    offline: null, fileImport: null,
  };
  bindSceneFiles(doc, store, messages, view, (files) => { app.fileImport = files; });
  // the 2D lab: a chunk of its own, loaded after the first screen (at 1280×720 and on a phone it is below it)
  void import('./lab2d').then(({ Lab2D: Lab }) => {
    const lab = new Lab($('lab2d'), store);
    app.lab = lab;
    live.addLab($('lab2d'), lab);
  }).catch((e: unknown) => show(t(store.state.lang, 'error.unexpected', { detail: e instanceof Error ? e.message.slice(0, 120) : String(e) }), 'error'));
  onDemand.loadShaderLabLater();
  if (opening.target) keepInView(opening.target);
  // offline use: the service worker's registration is a chunk of its own, loaded after the first screen
  void import('./offline').then((m) => { app.offline = m.registerOffline($('messages').parentElement ?? doc.body, () => store.state.lang); }).catch(() => {});
  (window as unknown as { phongLab: App }).phongLab = app;
  return app;
}

/** The scene kept in the link and in localStorage, and the error boundary, which keeps it before it says what failed. */
/**
 * The part of the page a link names (#shader-lab, #exercise) is scrolled to, and kept there while the
 * panels around it are built and loaded (they change the page's height): until the user scrolls, types
 * or clicks, or for five seconds. The browser's own jump to the fragment is lost: the page writes its
 * state into the hash before the panels are up.
 */
function keepInView(target: HTMLElement): void {
  const align = () => target.scrollIntoView();
  align();
  if (typeof ResizeObserver !== 'function') return;
  const resized = new ResizeObserver(align);
  resized.observe(document.body);
  const events = ['wheel', 'keydown', 'pointerdown', 'touchstart'] as const;
  const stop = () => {
    resized.disconnect();
    clearTimeout(timer);
    for (const e of events) removeEventListener(e, stop, true);
  };
  for (const e of events) addEventListener(e, stop, { capture: true, passive: true });
  const timer = window.setTimeout(stop, 5000);
}

function keepScene(store: Store, opening: Opening, messages: Messages, interaction: Interaction): void {
  const persistence = new Persistence(store, opening, interaction);
  const boundary = (detail: string) => {
    try {
      persistence.keep();
    } catch {
      // keeping the scene must not fail the boundary itself
    }
    messages.showBoundary(detail);
  };
  window.addEventListener('error', (e) => boundary(e.message || String(e.error)));
  window.addEventListener('unhandledrejection', (e) => boundary(String(e.reason)));
}

/** The views that follow the state: the 3D view and the controls (the 2D lab comes after the first screen). */
function startViews(doc: Document, store: Store, show: Messages['show'], interaction: Interaction): { view: View3D } {
  const $ = (id: string) => doc.getElementById(id)!;
  const view = new View3D($('view3d'), store, show);
  if (view.renderer) {
    view.renderer.schedule.whenQuiet = (fn) => interaction.whenOver(fn);
    // progressive refinement: cheaper frames while input keeps coming, one full frame when it pauses
    view.renderer.refinement.interacting = () => interaction.recent;
  }
  new Controls($('controls'), store, show);
  new Controls($('model-controls'), store, show, [{ title: 'stepper.model', params: modelParams }]);
  new Controls($('normal-controls'), store, show, [{ title: 'normals.mode', params: normalModeParams }]);
  return { view };
}

/** The language toggle (remembered). The equation follows its column's width by itself (renderEquation). */
function bindLanguage(doc: Document, store: Store): void {
  doc.getElementById('lang-toggle')!.addEventListener('click', () => {
    const next = store.state.lang === 'de' ? 'en' : 'de';
    storeLanguage(next);
    store.update((d) => {
      d.lang = next;
      localiseLightNames(d.lights, next);
    });
  });
}

/**
 * The selected point's numbers: computed once per frame, for the equation, table, lab and stepper;
 * each panel is drawn when it is on screen, the others when seen or when the interaction pauses.
 */
class LiveNumbers {
  solved: SolvedPoint | null = null;
  /**
   * The state those numbers belong to: a panel drawn later (off screen, after the pause) draws this pair,
   * never newer state with older numbers (a light added since would have no row of numbers).
   */
  private solvedFor: AppState | null = null;
  readonly panels: LazyPanels;

  constructor(doc: Document, interaction: Interaction) {
    const $ = (id: string) => doc.getElementById(id)!;
    this.panels = new LazyPanels(150, (fn) => interaction.whenOver(fn), () => interaction.active);
    // the numbers of the equation and the table: ten times a second while the student drags or holds a key
    const live = $('live-equation');
    this.panels.add({
      element: live,
      interactionMs: 100,
      render: () => {
        const s = this.solvedFor, solved = this.solved;
        if (!s || !solved) return;
        const k = enabledIndex(s, s.selectedLight);
        setTextContent($('live-heading'), t(s.lang, 'equation.live', { light: k >= 0 ? s.selectedLight + 1 : '–' }));
        renderLive(live, s, solved, k, s.selectedLight + 1);
        if (solved.lights.length === 0) {
          const p = doc.createElement('p');
          p.textContent = t(s.lang, 'equation.noLight');
          live.append(p);
        }
      },
    });
    this.panels.add({ element: $('table'), interactionMs: 100, render: () => { if (this.solved && this.solvedFor) renderTable($('table'), this.solvedFor, this.solved); } });
  }

  /** The 2D lab, once its chunk is there: drawn now if it is on screen. */
  addLab(element: HTMLElement, lab: Lab2D): void {
    this.panels.add({ element, render: () => { if (this.solvedFor) lab.render(this.solvedFor, this.solved); } });
    this.panels.flush();
  }

  /** The stepper, once its chunk is there: a panel like the others, drawn now if it is on screen. */
  addStepper(element: HTMLElement, stepper: Stepper): void {
    this.panels.add({ element, render: () => { if (this.solvedFor) stepper.render(this.solvedFor); } });
    this.panels.flush();
  }

  /** The numbers of the picture: Blinn-Phong's N·H and the normals × M pitfall follow the mode. */
  show(s: AppState): void {
    this.solved = solveScene(sceneOf(s), { highlight: s.render.reflectionModel, normals: s.render.normalMatrix, renormalize: s.render.renormalize }).points[0];
    this.solvedFor = s;
    this.panels.refresh();
  }
}

/** The page's fixed texts, the equation and its legend, and the axes menu in the state's language. */
function translatePage(doc: Document, s: AppState, axesSelect: HTMLSelectElement): void {
  doc.documentElement.lang = s.lang;
  for (const el of doc.querySelectorAll<HTMLElement>('[data-i18n]')) {
    const key = el.dataset.i18n as MessageKey;
    if (key in messageTable[s.lang]) el.textContent = t(s.lang, key);
  }
  for (const el of doc.querySelectorAll<HTMLElement>('[data-i18n-label]')) el.setAttribute('aria-label', t(s.lang, el.dataset.i18nLabel as MessageKey));
  const toggle = doc.getElementById('lang-toggle')!;
  toggle.textContent = t(s.lang, 'lang.toggle');
  toggle.setAttribute('aria-label', t(s.lang, 'lang.toggleLabel'));
  renderEquation(doc.getElementById('equation')!, s.lang);
  doc.getElementById('equation-legend')!.replaceChildren(...(['legend.products', 'legend.symbols', 'legend.hint'] as const).map((k) => {
    const p = doc.createElement('p');
    p.textContent = t(s.lang, k);
    return p;
  }));
  axesSelect.replaceChildren(...renderSettings.axes.choices.map((a) => {
    const o = doc.createElement('option');
    o.value = a.value;
    o.textContent = a.label[s.lang];
    return o;
  }));
  axesSelect.value = s.render.axes;
}

/** Presenter mode, with the steps and parts that PageDown walks inside the panels. */
function startPresenter(doc: Document, store: Store): Presenter {
  const $ = (id: string) => doc.getElementById(id)!;
  const presenter = new Presenter(doc, () => renderEquation($('equation'), store.state.lang));
  $('presenter-toggle').addEventListener('click', () => presenter.toggle());
  // and the parts of the equation (the formula, then its terms with the numbers) and of the normal transformation (figure, T·N, (T^T)^-1·N)
  presenter.subSteps.equation = partSteps($('equation-panel'), 4);
  presenter.subSteps.normals = partSteps($('normals'), 3);
  // the shader lab: the code, then the images against the reference
  presenter.subSteps.shaderLab = partSteps($('shader-lab'), 2);
  // two questions at a time; the 2D lab, then both ways to R; the exercise's data, its table, then f_att and I
  presenter.subSteps.coefficients = partSteps($('quiz-panel'), 4);
  presenter.subSteps.reflection = partSteps($('lab-panel'), 2);
  presenter.subSteps.examples = partSteps($('exercise-panel'), 3);
  presenter.permalink = () => `${location.href.split('#')[0]}${encodeState(store.state)}`;
  return presenter;
}

/** The permalink button: the link of the whole state, in the address bar and on the clipboard. */
function bindPermalink(doc: Document, store: Store, show: Messages['show']): void {
  doc.getElementById('permalink')!.addEventListener('click', async () => {
    const url = `${location.origin}${location.pathname}${location.search}${encodeState(store.state)}`;
    history.replaceState(null, '', url);
    try {
      await navigator.clipboard.writeText(url);
      show((l) => t(l, 'permalink.copied'), 'info');
    } catch {
      show(url, 'info');
    }
  });
}
