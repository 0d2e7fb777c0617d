/**
 * Wires the page: one store, and views that subscribe to it. Work that
 * follows a change is batched into one animation frame.
 */
import { solveScene, type SolvedPoint } from '../scene/solve';
import { presets, type PresetName } from '../scene/presets';
import { quoteName } from '../scene/validate';
import type { FileImport } from './file-import';
import { renderEquation, renderLive } from './equation';
import { formatCount, messages, storedLanguage, storeLanguage, t, type Language, type MessageKey, type MessageText } from './i18n';
import { Controls } from './controls';
import { Lab2D } from './lab2d';
import { renderTable } from './table';
import { enabledIndex, presetState, sceneOf, stateFromScene, Store, type AppState } from './state';
import { View3D } from './view3d';
import { Stepper } from './stepper';
import { NormalLab } from './normal-lab';
import { modelParams, normalModeParams } from './params';
import { renderSettings } from './render-settings';
import { legendSymbols, symbolStyles, symbolText } from './symbols';
import type { ExercisePanel, QuizPanel } from './exercise-panel';
import { partSteps, Presenter } from './presenter';
import { decodeState, encodeState } from './permalink';
import type { ShaderLab } from './shader-lab';
import type { PrecisionLesson } from './precision';
import type { OfflineStatus } from './offline';
import { LazyPanels } from './lazy-panels';
import { Interaction } from './interaction';


const sceneKey = 'phong-lab.scene.v1';

export interface App {
  store: Store;
  view: View3D;
  lab: Lab2D;
  /** the float64 solution for the selected point, as last shown */
  solution: () => SolvedPoint | null;
  stepper: Stepper;
  normalLab: NormalLab;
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
  const lang: Language = storedLanguage();
  const store = new Store(presetState('sphere', null, lang));
  // a permalink restores the whole state; a bad one is reported once the page is up
  // no link: the scene from the last visit (kept on every change, so a crash loses nothing)
  let saved: string | null = null;
  try {
    saved = localStorage.getItem(sceneKey);
  } catch {
    saved = null;
  }
  // a fragment naming a part of the page (#shader-lab, #exercise) is navigation, not a scene: the saved scene stays
  const navigation = /^#[A-Za-z][\w-]*$/.test(location.hash) && doc.getElementById(location.hash.slice(1)) !== null;
  const fromLink = (navigation ? null : decodeState(location.hash, null)) ?? (saved ? decodeState(saved, null) : null);
  if (fromLink?.ok) store.replace(fromLink.state);
  // a damaged link shows the default scene, but the scene kept from the last visit stays kept (and can be
  // opened from the message) until the user chooses a whole scene: a preset, a file, the exercise's scene
  const keptScene = fromLink && !fromLink.ok && saved ? decodeState(saved, null) : null;
  const protectKept = keptScene?.ok ? store.replacements : -1;
  const $ = (id: string) => doc.getElementById(id)!;
  const messagesEl = $('messages');

  // a message's words: fixed, or a function of the language, so that a message on screen follows the language switch
  const relabels = new WeakMap<Element, (lang: Language) => void>();
  const words = (text: MessageText, lang: Language) => (typeof text === 'function' ? text(lang) : text);
  // 'notice': a message about the machine (a slow frame rate) that is added below what is shown, never in place of it
  const showMessage = (text: MessageText, kind: 'error' | 'info' | 'notice', action?: { label: MessageText; name: string; run: () => void }) => {
    const box = doc.createElement('div');
    // a notice floats at the bottom of the window: it must not push the page (the 3D view) below the fold
    box.className = kind === 'notice' ? 'message message-info message-notice' : `message message-${kind}`;
    box.setAttribute('role', kind === 'error' ? 'alert' : 'status');
    const pre = doc.createElement('pre');
    const close = doc.createElement('button');
    close.type = 'button';
    close.className = 'message-close';
    close.textContent = '×';
    close.addEventListener('click', () => box.remove());
    box.append(pre);
    let actionButton: HTMLButtonElement | null = null;
    if (action) {
      const b = doc.createElement('button');
      b.type = 'button';
      b.className = 'message-action';
      b.dataset.action = action.name;
      b.addEventListener('click', () => { box.remove(); action.run(); });
      box.append(b);
      actionButton = b;
    }
    box.append(close);
    const label = (lang: Language) => {
      pre.textContent = words(text, lang); // never HTML: messages may quote user input
      close.setAttribute('aria-label', t(lang, 'message.close'));
      if (actionButton && action) actionButton.textContent = words(action.label, lang);
    };
    label(store.state.lang);
    relabels.set(box, label);
    if (kind === 'notice') messagesEl.append(box);
    else messagesEl.replaceChildren(box);
  };

  if (fromLink && !fromLink.ok) {
    const problem = fromLink.problem;
    if (keptScene?.ok) {
      const state = keptScene.state;
      showMessage((l) => `${t(l, 'permalink.bad', { reason: t(l, problem.key, problem.vars) })}\n${t(l, 'permalink.keptStays')}`, 'error', { label: (l) => t(l, 'permalink.openKept'), name: 'open-kept', run: () => store.replace(state) });
    } else showMessage((l) => t(l, 'permalink.bad', { reason: t(l, problem.key, problem.vars) }), 'error');
  }
  // a drag or keys held anywhere: what is off screen waits until it is over
  const interaction = new Interaction(window);
  const view = new View3D($('view3d'), store, showMessage);
  if (view.renderer) {
    view.renderer.whenQuiet = (fn) => interaction.whenOver(fn);
    // progressive refinement: cheaper frames while input keeps coming, one full frame when it pauses
    view.renderer.interacting = () => interaction.recent;
  }
  const lab = new Lab2D($('lab2d'), store);
  new Controls($('controls'), store, showMessage);
  new Controls($('model-controls'), store, showMessage, [{ title: 'stepper.model', params: modelParams }]);
  new Controls($('normal-controls'), store, showMessage, [{ title: 'normals.mode', params: normalModeParams }]);
  const stepper = new Stepper($('stepper'), store);
  const normalLab = new NormalLab($('normal-lab'), showMessage);
  // the exercise and the quizzes lie below the fold: a chunk of their own, loaded right after the first screen
  let exercise: ExercisePanel | null = null;
  let quiz: QuizPanel | null = null;
  void import('./exercise-panel').then(({ ExercisePanel: Exercise, QuizPanel: Quiz }) => {
    const ex = new Exercise($('exercise'), store, showMessage, () => store.update((d) => { d.task = ex.taskId; }));
    ex.taskId = store.state.task;
    ex.setTask(store.state.task);
    ex.render(store.state.lang);
    const q = new Quiz($('quiz'));
    q.render(store.state.lang);
    exercise = ex;
    quiz = q;
    app.exercise = ex;
  }).catch((e: unknown) => showMessage(t(store.state.lang, 'error.unexpected', { detail: e instanceof Error ? e.message.slice(0, 120) : String(e) }), 'error'));
  // the numerics lesson measures on the GPU when first opened: a chunk of its own, and no context before that
  let precision: PrecisionLesson | null = null;
  const precisionDetails = $('precision-details') as HTMLDetailsElement;
  precisionDetails.addEventListener('toggle', () => {
    if (!precisionDetails.open || precision) return;
    void import('./precision').then(({ PrecisionLesson: Lesson }) => {
      precision ??= new Lesson($('precision'), store.state.lang);
      precision.run();
    }).catch((e: unknown) => showMessage(t(store.state.lang, 'error.unexpected', { detail: e instanceof Error ? e.message.slice(0, 120) : String(e) }), 'error'));
  });
  // the shader lab is a chunk of its own: CodeMirror and the grader are not needed for the first screen
  let shaderLab: ShaderLab | null = null;
  let shaderLabLoading: Promise<ShaderLab> | null = null;
  const loadShaderLab = (): Promise<ShaderLab> => (shaderLabLoading ??= import('./shader-lab').then(({ ShaderLab: Lab }) => {
    const lab = new Lab($('shaderlab'), showMessage);
    shaderLab = lab;
    app.shaderLab = lab;
    lab.render(store.state.lang);
    requestAnimationFrame(() => lab.compileNow());
    return lab;
  }).catch((e: unknown) => {
    shaderLabLoading = null;
    showMessage(t(store.state.lang, 'shaderlab.loadFailed', { detail: e instanceof Error ? e.message.slice(0, 120) : String(e) }), 'error');
    throw e;
  }));
  if (typeof IntersectionObserver === 'function') {
    const near = new IntersectionObserver((records) => {
      if (records.some((r) => r.isIntersecting)) {
        near.disconnect();
        void loadShaderLab().catch(() => {});
      }
    }, { rootMargin: '800px' });
    near.observe($('shaderlab'));
  }
  const presenter = new Presenter(doc, () => renderEquation($('equation'), store.state.lang));
  $('presenter-toggle').addEventListener('click', () => presenter.toggle());
  // PageDown walks the stepper's eight steps before presenter mode moves on
  presenter.subSteps.implementation = stepper;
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
  $('permalink').addEventListener('click', async () => {
    const url = `${location.origin}${location.pathname}${location.search}${encodeState(store.state)}`;
    history.replaceState(null, '', url);
    try {
      await navigator.clipboard.writeText(url);
      showMessage((l) => t(l, 'permalink.copied'), 'info');
    } catch {
      showMessage(url, 'info');
    }
  });
  const axesSelect = $('axes') as HTMLSelectElement;
  axesSelect.addEventListener('change', () => store.update((d) => { d.render.axes = axesSelect.value as AppState['render']['axes']; }));

  // presets
  const presetSelect = $('preset') as HTMLSelectElement;
  const presetNames = Object.keys(presets) as PresetName[];
  // the menu names the preset the scene is (or "own scene" once anything differs from every preset)
  // (light names apart: they follow the language)
  const presetKey = (st: AppState) => {
    const scene = sceneOf(st);
    return JSON.stringify([{ ...scene, lights: scene.lights.map(({ name: _name, ...l }) => l) }, st.mesh]);
  };
  const presetKeys = new Map(presetNames.map((name) => [presetKey(presetState(name, null, 'de')), name] as const));
  const matchingPreset = (st: AppState): string => presetKeys.get(presetKey(st)) ?? 'own';
  const fillPresets = (l: Language) => {
    presetSelect.replaceChildren(...[...presetNames, 'own'].map((name) => {
      const o = doc.createElement('option');
      o.value = name;
      o.textContent = t(l, `preset.${name}` as MessageKey);
      if (name === 'own') o.disabled = true;
      return o;
    }));
    presetSelect.value = matchingPreset(store.state);
  };
  presetSelect.addEventListener('change', () => store.replace(presetState(presetSelect.value as PresetName, store.state, store.state.lang)));

  // scene import / export: the format of `phong-lab solve`; files are read in a worker (src/ui/file-import.ts, loaded on first use)
  let importer: Promise<FileImport> | null = null;
  const openFile = async (kind: 'scene' | 'obj', input: HTMLInputElement) => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    importer ??= import('./file-import').then(({ FileImport: Import }) => new Import({
      messages: messagesEl,
      lang: () => store.state.lang,
      showMessage: (text, kind) => showMessage(text, kind),
      relabel: (box, label) => relabels.set(box, label),
      acceptScene: (scene, fileName, points) => {
        store.replace(stateFromScene(scene, store.state, store.state.lang));
        const name = quoteName(fileName);
        showMessage((l) => `${t(l, 'scene.imported', { file: name })}${points > 1 ? ` ${t(l, 'scene.firstPoint', { count: formatCount(points, l) })}` : ''}`, 'info');
      },
      acceptMesh: (result, fileName) => view.showObj(result, fileName),
    }));
    const files = await importer;
    app.fileImport = files;
    await files.open(kind, file);
  };
  const importInput = $('scene-import') as HTMLInputElement;
  importInput.addEventListener('change', () => void openFile('scene', importInput));
  $('scene-export').addEventListener('click', () => {
    const scene = sceneOf(store.state);
    const blob = new Blob([`${JSON.stringify(scene, null, 2)}\n`], { type: 'application/json' });
    const a = doc.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'phong-lab-scene.json';
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  });
  const objInput = $('obj-import') as HTMLInputElement;
  objInput.addEventListener('change', () => void openFile('obj', objInput));

  // symbol legend: focusable chips that highlight a symbol everywhere
  const legend = $('symbol-legend');
  const highlight = (name: string | null) => {
    for (const c of [...doc.body.classList]) if (c.startsWith('hl-') && c !== `hl-${name}`) doc.body.classList.remove(c);
    if (name) doc.body.classList.add(`hl-${name}`);
  };
  legend.replaceChildren(...legendSymbols().map((name) => {
    const b = doc.createElement('button');
    b.type = 'button';
    b.className = `sym-chip sym sym-${name}`;
    b.textContent = symbolText(name);
    b.addEventListener('mouseenter', () => highlight(name));
    b.addEventListener('mouseleave', () => highlight(null));
    b.addEventListener('focus', () => highlight(name));
    b.addEventListener('blur', () => highlight(null));
    return b;
  }));
  doc.addEventListener('mouseover', (e) => {
    const target = (e.target as Element | null)?.closest?.('.sym');
    if (!target || target.classList.contains('sym-chip')) return;
    const name = [...target.classList].find((c) => c.startsWith('sym-'))?.slice(4);
    if (name) highlight(name);
  });
  doc.addEventListener('mouseout', (e) => {
    if ((e.target as Element | null)?.closest?.('.sym') && !(e.target as Element).classList.contains('sym-chip')) highlight(null);
  });

  // language
  let shownLang: Language | null = null;
  const applyLanguage = (s: AppState) => {
    if (s.lang === shownLang) return;
    shownLang = s.lang;
    doc.documentElement.lang = s.lang;
    for (const el of doc.querySelectorAll<HTMLElement>('[data-i18n]')) {
      const key = el.dataset.i18n as MessageKey;
      if (key in messages[s.lang]) el.textContent = t(s.lang, key);
    }
    for (const el of doc.querySelectorAll<HTMLElement>('[data-i18n-label]')) el.setAttribute('aria-label', t(s.lang, el.dataset.i18nLabel as MessageKey));
    const toggle = $('lang-toggle');
    toggle.textContent = t(s.lang, 'lang.toggle');
    toggle.setAttribute('aria-label', t(s.lang, 'lang.toggleLabel'));
    renderEquation($('equation'), s.lang);
    $('equation-legend').replaceChildren(...(['legend.products', 'legend.symbols', 'legend.hint'] as const).map((k) => {
      const p = doc.createElement('p');
      p.textContent = t(s.lang, k);
      return p;
    }));
    fillPresets(s.lang);
    axesSelect.replaceChildren(...renderSettings.axes.choices.map((a) => {
      const o = doc.createElement('option');
      o.value = a.value;
      o.textContent = a.label[s.lang];
      return o;
    }));
    axesSelect.value = s.render.axes;
    for (const box of messagesEl.children) relabels.get(box)?.(s.lang);
    normalLab.render(s.lang);
    exercise?.render(s.lang);
    precision?.setLanguage(s.lang);
    quiz?.render(s.lang);
    shaderLab?.render(s.lang);
    presenter.apply(s.lang);
  };
  matchMedia('(max-width: 700px)').addEventListener('change', () => renderEquation($('equation'), store.state.lang));
  $('lang-toggle').addEventListener('click', () => {
    const next = store.state.lang === 'de' ? 'en' : 'de';
    storeLanguage(next);
    store.update((d) => { d.lang = next; });
  });

  // the selected point's numbers: computed once per frame, for the equation, table and lab;
  // each panel is drawn when it is on screen, the others when seen or when the interaction pauses
  let solved: SolvedPoint | null = null;
  // the state those numbers belong to: a panel drawn later (off screen, after the pause) draws this pair,
  // never newer state with older numbers (a light added since would have no row of numbers)
  let solvedFor: AppState = store.state;
  let frame = 0;
  const panels = new LazyPanels(150, (fn) => interaction.whenOver(fn));
  panels.add({
    element: $('live-equation'),
    render: () => {
      const s = solvedFor;
      if (!solved) return;
      const k = enabledIndex(s, s.selectedLight);
      const live = $('live-equation');
      $('live-heading').textContent = t(s.lang, 'equation.live', { light: k >= 0 ? s.selectedLight + 1 : '–' });
      renderLive(live, s, solved, k, s.selectedLight + 1);
      if (solved.lights.length === 0) {
        const p = doc.createElement('p');
        p.textContent = t(s.lang, 'equation.noLight');
        live.append(p);
      }
    },
  });
  panels.add({ element: $('table'), render: () => { if (solved) renderTable($('table'), solvedFor, solved); } });
  panels.add({ element: $('lab2d'), render: () => lab.render(solvedFor, solved) });
  panels.add({ element: $('stepper'), render: () => stepper.render(solvedFor) });
  const refresh = () => {
    frame = 0;
    const s = store.state;
    applyLanguage(s);
    // the numbers of the picture: Blinn-Phong's N·H and the normals × M pitfall follow the mode
    solved = solveScene(sceneOf(s), { highlight: s.render.reflectionModel, normals: s.render.normalMatrix, renormalize: s.render.renormalize }).points[0];
    solvedFor = s;
    panels.refresh();
    if (axesSelect.value !== s.render.axes) axesSelect.value = s.render.axes;
    const preset = matchingPreset(s);
    if (presetSelect.value !== preset) presetSelect.value = preset;
  };
  // the URL and localStorage follow the state (debounced; replaceState adds no history entries)
  let urlTimer = 0;
  const keep = () => {
    const hash = encodeState(store.state);
    history.replaceState(null, '', hash);
    // after a damaged link, the kept scene is not overwritten by edits of the default it showed
    if (store.replacements === protectKept) return;
    try {
      localStorage.setItem(sceneKey, hash);
    } catch {
      // private mode: the URL still holds the scene
    }
  };
  // the error boundary: an unexpected exception keeps the scene and offers a reload
  const boundary = (detail: string) => {
    clearTimeout(urlTimer);
    try {
      keep();
    } catch {
      // keeping the scene must not fail the boundary itself
    }
    const l = store.state.lang;
    const box = doc.createElement('div');
    box.className = 'message message-error error-boundary';
    box.setAttribute('role', 'alert');
    const p = doc.createElement('p');
    p.textContent = t(l, 'error.unexpected', { detail: detail.slice(0, 200) });
    const reload = doc.createElement('button');
    reload.type = 'button';
    reload.textContent = t(l, 'error.reload');
    reload.addEventListener('click', () => location.reload());
    box.append(p, reload);
    messagesEl.replaceChildren(box);
  };
  window.addEventListener('error', (e) => boundary(e.message || String(e.error)));
  window.addEventListener('unhandledrejection', (e) => boundary(String(e.reason)));
  store.subscribe(() => {
    if (!frame) frame = requestAnimationFrame(refresh);
    clearTimeout(urlTimer);
    urlTimer = window.setTimeout(keep, 300);
  });
  refresh();
  const app: App = { store, view, lab, solution: () => solved, stepper, normalLab, presenter, shaderLab, loadShaderLab, panels, interaction, exercise: null, offline: null, fileImport: null };
  // once the first screen is up and the page is idle, the shader lab loads too (a link to it, or scrolling near it, loads it sooner)
  const idle = (window as Window & { requestIdleCallback?: (cb: () => void, o?: { timeout: number }) => number }).requestIdleCallback;
  const later = () => void loadShaderLab().catch(() => {});
  if (/(^|[?&])stage=/.test(location.search) || location.hash === '#shader-lab') later();
  else if (idle) idle(later, { timeout: 2000 });
  else setTimeout(later, 1000);
  // offline use: the service worker's registration is a chunk of its own, loaded after the first screen
  void import('./offline').then((m) => { app.offline = m.registerOffline($('messages').parentElement ?? doc.body, () => store.state.lang); }).catch(() => {});
  (window as unknown as { phongLab: App }).phongLab = app;
  return app;
}
