/**
 * Opening a scene file or an OBJ mesh: checked for size before anything is
 * read, then read and checked in a worker (src/ui/import-worker.ts), with a
 * progress bar and a cancel button while it takes longer than a moment. The
 * current scene stays on screen, untouched, until the new one is accepted; a
 * cancelled or refused file changes nothing.
 *
 * Where no worker can be started (a copy of the site opened from the file
 * system), the page reads the file itself: still in pieces with progress,
 * but the check then runs on the page.
 */
import type { ObjResult } from '../mesh/obj';
import { limits, type Scene } from '../scene/types';
import { formatProblem, quoteName, type SceneProblem } from '../scene/validate';
import { importFailure, readAndCheck, type ImportAnswer, type ImportFailure, type ImportKind, type ImportProgress, type WorkerReply } from './file-read';
import { formatNumber, t, type Language, type MessageText } from './i18n';

/** OBJ files above this size are refused before reading (a 2·10⁶-triangle mesh is about 100 MB). */
export const maxObjBytes = 200 * 1024 * 1024;

/** The progress bar appears when a file takes longer than this (ms): small files load without a flicker. */
const progressDelay = 150;

export interface ImportHost {
  /** the element the progress box is shown in (the page's message area) */
  messages: HTMLElement;
  lang(): Language;
  showMessage(text: MessageText, kind: 'error' | 'info'): void;
  /** keeps a box's words in the current language (the app relabels its messages on a switch) */
  relabel(box: Element, label: (lang: Language) => void): void;
  /** `points`: how many points the file held (the scene has the first) */
  acceptScene(scene: Scene, fileName: string, points: number): void;
  acceptMesh(result: ObjResult, fileName: string): void;
}

type Outcome = { type: 'answer'; answer: ImportAnswer } | { type: 'failed'; failure: ImportFailure } | { type: 'cancelled' };

interface Job {
  outcome: Promise<Outcome>;
  /** who reads the file: the worker, or the page where no worker could start */
  reader: 'worker' | 'page';
  cancel(): void;
}

/** Reads in a worker; falls back to the page when a worker cannot be started or does not load. */
function startJob(kind: ImportKind, file: File, onProgress: (p: ImportProgress) => void): Job {
  let settle: (o: Outcome) => void = () => {};
  const outcome = new Promise<Outcome>((resolve) => { settle = resolve; });
  let cancelled = false;
  let worker: Worker | null = null;
  const job: Job = {
    outcome,
    reader: 'worker',
    cancel() {
      cancelled = true;
      worker?.terminate();
      settle({ type: 'cancelled' });
    },
  };
  const inPage = () => {
    worker = null;
    job.reader = 'page';
    readAndCheck(kind, file, (p) => { if (!cancelled) onProgress(p); }).then(
      (answer) => settle(cancelled ? { type: 'cancelled' } : { type: 'answer', answer }),
      (e: unknown) => settle(cancelled ? { type: 'cancelled' } : { type: 'failed', failure: importFailure(e) }),
    );
  };
  try {
    worker = new Worker(new URL('./import-worker.ts', import.meta.url), { type: 'module' });
  } catch {
    worker = null;
  }
  if (worker) {
    let heard = false;
    const w = worker;
    w.onmessage = (e: MessageEvent<WorkerReply>) => {
      heard = true;
      const reply = e.data;
      if (reply.type === 'progress') onProgress(reply.progress);
      else {
        w.terminate();
        settle(reply.type === 'done' ? { type: 'answer', answer: reply.answer } : { type: 'failed', failure: reply.failure });
      }
    };
    // a worker script that cannot load (blocked, missing) reports an error before any reply: read in the page
    w.onerror = (e) => {
      e.preventDefault();
      w.terminate();
      if (!heard && !cancelled) inPage();
      else settle({ type: 'failed', failure: { during: 'checking', reason: e.message || 'the reader stopped' } });
    };
    w.postMessage({ kind, file });
  } else inPage();
  return job;
}

const percent = (fraction: number) => Math.floor(fraction * 100);

export class FileImport {
  private current: { job: Job; box: HTMLElement } | null = null;
  /** who read the last file that was read to its end (tests read it) */
  lastReader: Job['reader'] | null = null;

  constructor(private readonly host: ImportHost) {}

  /** Opens a file; a file still being read is cancelled first (silently: the user chose the new one). */
  async open(kind: ImportKind, file: File): Promise<void> {
    this.stop();
    const name = quoteName(file.name);
    const host = this.host;
    const size = file.size;
    const limit = kind === 'scene' ? limits.maxFileBytes : maxObjBytes;
    if (size > limit) {
      host.showMessage((l) => t(l, 'import.tooLarge', { file: name, size: megabytes(size, l), limit: megabytes(limit, l) }), 'error');
      return;
    }
    const { box, update } = this.progressBox(name);
    // shown once, unless the file is done or replaced by then
    const timer = setTimeout(() => { if (this.current?.box === box) host.messages.replaceChildren(box); }, progressDelay);
    const job = startJob(kind, file, update);
    this.current = { job, box };
    const outcome = await job.outcome;
    clearTimeout(timer);
    if (this.current?.job !== job) return; // replaced by a newer file
    this.current = null;
    box.remove();
    if (outcome.type !== 'cancelled') this.lastReader = job.reader;
    if (outcome.type === 'cancelled') {
      host.showMessage((l) => t(l, 'import.cancelled', { file: name }), 'info');
    } else if (outcome.type === 'failed') {
      const { during, reason } = outcome.failure;
      host.showMessage((l) => t(l, during === 'reading' ? 'import.unreadable' : 'import.failed', { file: name, reason }), 'error');
    } else if (outcome.answer.kind === 'obj') {
      host.acceptMesh(outcome.answer.result, file.name);
    } else {
      const { result, points } = outcome.answer;
      if (result.ok) host.acceptScene(result.scene, file.name, points);
      else host.showMessage((l) => refusal(l, name, result.problems), 'error');
    }
  }

  /** Stops the file being read, if any, without a message. */
  stop(): void {
    const current = this.current;
    if (!current) return;
    this.current = null;
    current.box.remove();
    current.job.cancel();
  }

  /** The progress box: what is being done, a bar, and the cancel button. `update` takes each report. */
  private progressBox(name: string): { box: HTMLElement; update(p: ImportProgress): void } {
    const doc = this.host.messages.ownerDocument;
    const box = doc.createElement('div');
    // not message-info: that is the class of a finished import's message
    box.className = 'message message-progress';
    box.setAttribute('role', 'status');
    const text = doc.createElement('pre');
    const bar = doc.createElement('progress');
    bar.max = 1;
    bar.value = 0;
    const cancel = doc.createElement('button');
    cancel.type = 'button';
    cancel.className = 'message-action';
    cancel.dataset.action = 'cancel-import';
    cancel.addEventListener('click', () => this.current?.box === box && this.current.job.cancel());
    box.append(text, bar, cancel);
    let phase: ImportProgress['phase'] = 'reading';
    const label = (l: Language) => {
      text.textContent = t(l, phase === 'checking' ? 'import.checking' : 'import.reading', { file: name, percent: percent(bar.value) });
      bar.setAttribute('aria-label', text.textContent);
      cancel.textContent = t(l, 'import.cancel');
    };
    label(this.host.lang());
    this.host.relabel(box, label);
    return {
      box,
      update: (p) => {
        phase = p.phase;
        box.dataset.phase = p.phase;
        bar.value = p.fraction;
        label(this.host.lang());
      },
    };
  }
}

function megabytes(bytes: number, l: Language): string {
  return formatNumber(bytes / (1024 * 1024), l, 1);
}

function refusal(l: Language, name: string, problems: SceneProblem[]): string {
  return `${t(l, 'scene.importFailed', { file: name })}\n${problems.map((p) => `${name}: ${formatProblem(p)}`).join('\n')}`;
}
