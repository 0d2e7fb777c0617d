/**
 * `phong-lab sheet`: printable exercise sheets. One A4 page per task (the
 * scene's data and what to compute, with boxes for the answers), then an
 * answer key computed by the same float64 solver as `phong-lab solve` and the
 * app's grading. The words are the app's (src/ui/i18n.ts), so the sheet and
 * the exercise panel say the same; the task numbers are the app's too
 * ("Aufgabe Nr." opens the same task).
 */
import { extraAnswers, farLight, taskFor, tolerance, type TaskId } from '../lesson/exercise';
import { solveScene } from '../scene/solve';
import { formatNumber, formatVector, t, type Language } from '../ui/i18n';
import '../ui/messages-exercise';

/** At most this many tasks in one sheet (a course has a few hundred students at most). */
export const maxSheetTasks = 500;

/** Parses "1-30", "lecture,1,5-7": the task ids in the order given, or a message naming the bad part. */
export function parseSeeds(text: string): { ok: true; ids: TaskId[] } | { ok: false; error: string } {
  const ids: TaskId[] = [];
  for (const raw of text.split(',')) {
    const part = raw.trim();
    const m = /^(\d{1,9})(?:-(\d{1,9}))?$/.exec(part);
    if (part === 'lecture') ids.push('lecture');
    else if (!m) return { ok: false, error: `${JSON.stringify(part)} is not a task number, a range a-b or "lecture"` };
    else {
      const a = Number(m[1]), b = m[2] === undefined ? a : Number(m[2]);
      if (b < a) return { ok: false, error: `${JSON.stringify(part)}: the range ends before it starts` };
      if (ids.length + (b - a + 1) > maxSheetTasks) return { ok: false, error: `more than ${maxSheetTasks} tasks` };
      for (let s = a; s <= b; s++) ids.push(s);
    }
  }
  return ids.length ? { ok: true, ids } : { ok: false, error: 'no task given' };
}

/** The answers of one task, as the answer key prints them (three places, the app's tolerance is ±0.005). */
export interface SheetAnswers {
  id: TaskId;
  lights: Array<{ diffuse: number; specular: number }>;
  far: number;
  fatt: number;
  share: number;
  total: number;
}

export function sheetAnswers(id: TaskId): SheetAnswers {
  const task = taskFor(id);
  const point = solveScene(task.scene).points[0];
  const x = extraAnswers(task, point);
  return {
    id,
    lights: point.lights.map((l) => ({ diffuse: l.diffuseFactor, specular: l.specularFactor })),
    far: farLight(task), fatt: x.fatt, share: x.share, total: x.total,
  };
}

const escape = (s: string) => s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

const css = `
@page { size: A4; margin: 16mm 15mm; }
* { box-sizing: border-box; }
body { font: 11pt/1.4 "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #000; margin: 0; }
.task, .key { break-after: page; page-break-after: always; }
.task:last-child, .key:last-child { break-after: auto; page-break-after: auto; }
h1 { font-size: 16pt; margin: 0 0 0.3em; }
h2 { font-size: 12pt; margin: 1em 0 0.3em; }
.name { display: flex; gap: 2em; margin: 0.4em 0 0.8em; }
.name span { flex: 1; border-bottom: 1px solid #000; padding-bottom: 0.2em; }
.equation { font-size: 12pt; padding: 0.4em 0.6em; border: 1px solid #999; margin: 0.6em 0; }
table { border-collapse: collapse; width: 100%; margin: 0.4em 0; }
th, td { border: 1px solid #555; padding: 0.3em 0.45em; text-align: left; vertical-align: top; }
td.box { height: 2.2em; min-width: 6em; }
td.num { font-variant-numeric: tabular-nums; text-align: right; }
.key-task { break-inside: avoid; margin-bottom: 1em; }
.note { font-size: 9.5pt; color: #333; }
.work { border: 1px solid #999; height: 78mm; margin-top: 0.8em; padding: 0.3em 0.5em; color: #555; font-size: 9.5pt; }
`;

/** The sheet: every task on its own page, then the answer key (tasks, key or both). */
export function exerciseSheet(ids: readonly TaskId[], lang: Language, part: 'both' | 'tasks' | 'key' = 'both'): string {
  const f = (x: number, d = 3) => formatNumber(x, lang, d);
  const v = (a: readonly number[], d = 2) => formatVector(a, lang, d);
  const title = (id: TaskId) => id === 'lecture' ? t(lang, 'exercise.lecture') : `${t(lang, 'exercise.seed')} ${id}`;
  const pages: string[] = [];
  if (part !== 'key') for (const id of ids) {
    const task = taskFor(id);
    const s = task.scene, m = s.material, far = farLight(task);
    const rows = s.lights.map((l, i) => `<tr data-light="${i}"><th scope="row">${i + 1}</th><td>${escape(v(l.position))}</td><td>${escape(v(l.attenuation))}</td><td class="box"></td><td class="box"></td></tr>`).join('');
    const farNo = String(far + 1);
    pages.push(`<section class="task" data-task="${escape(String(id))}">
<h1>${escape(t(lang, 'sheet.taskHeading'))} · ${escape(title(id))}</h1>
<p class="name"><span>${escape(t(lang, 'sheet.name'))}</span><span>${escape(t(lang, 'sheet.date'))}</span></p>
<div class="equation">I = I<sub>a</sub>·k<sub>a</sub> + Σ<sub>i</sub> f<sub>att,i</sub> · ( I<sub>d,i</sub>·k<sub>d</sub>·max(0, N·L<sub>i</sub>) + I<sub>s,i</sub>·k<sub>s</sub>·max(0, R<sub>i</sub>·V)<sup>n</sup> ), &nbsp; R<sub>i</sub> = 2N(N·L<sub>i</sub>) − L<sub>i</sub></div>
<p>${escape(t(lang, 'exercise.given', { P: v(s.points[0].position, 0), N: v(s.points[0].normal, 0), eye: v(s.camera.eye), n: f(m.n, 0), tol: f(tolerance, 3) }))}</p>
<p>${escape(t(lang, 'exercise.material', { Ia: f(s.ambient[0], 2), ka: f(m.ka[0], 2), kd: f(m.kd[0], 2), ks: f(m.ks[0], 2), Il: f(s.lights[0]?.Id[0] ?? 0, 2) }))}</p>
<table><thead><tr><th scope="col">${escape(t(lang, 'exercise.light'))}</th><th scope="col">${escape(t(lang, 'exercise.position'))}</th><th scope="col">${escape(t(lang, 'exercise.attenuation'))}</th><th scope="col">${escape(t(lang, 'exercise.diffuse'))}</th><th scope="col">${escape(t(lang, 'exercise.specular'))}</th></tr></thead><tbody>${rows}</tbody></table>
${far >= 0 ? `<h2>${escape(t(lang, 'exercise.extraHeading'))}</h2>
<table><tbody>
<tr><th scope="row">${escape(t(lang, 'exercise.fattLabel', { light: farNo }))}</th><td class="box"></td></tr>
<tr><th scope="row">${escape(t(lang, 'exercise.shareLabel', { light: farNo }))}</th><td class="box"></td></tr>
<tr><th scope="row">${escape(t(lang, 'exercise.totalLabel'))}</th><td class="box"></td></tr>
</tbody></table>` : ''}
<div class="work">${escape(t(lang, 'sheet.work'))}</div>
<p class="note">${escape(t(lang, 'sheet.app', { task: title(id) }))}</p>
</section>`);
  }
  if (part !== 'tasks') {
    const keys = ids.map((id) => {
      const a = sheetAnswers(id);
      const rows = a.lights.map((l, i) => `<tr data-light="${i}"><th scope="row">${i + 1}</th><td class="num" data-answer="diffuse" data-value="${l.diffuse}">${f(l.diffuse)}</td><td class="num" data-answer="specular" data-value="${l.specular}">${f(l.specular)}</td></tr>`).join('');
      const extra = a.far >= 0 ? `<p class="extra">${escape(t(lang, 'sheet.keyExtra', { light: String(a.far + 1) }))} <span data-answer="fatt" data-value="${a.fatt}">f_att = ${f(a.fatt)}</span>; <span data-answer="share" data-value="${a.share}">${escape(t(lang, 'sheet.share'))} ${f(a.share)}</span>; <span data-answer="total" data-value="${a.total}">I = ${f(a.total)}</span></p>` : '';
      return `<div class="key-task" data-task="${escape(String(id))}"><h2>${escape(title(id))}</h2><table><thead><tr><th scope="col">${escape(t(lang, 'exercise.light'))}</th><th scope="col">${escape(t(lang, 'exercise.diffuse'))}</th><th scope="col">${escape(t(lang, 'exercise.specular'))}</th></tr></thead><tbody>${rows}</tbody></table>${extra}</div>`;
    });
    // three tasks per page of the key
    for (let i = 0; i < keys.length; i += 3) {
      pages.push(`<section class="key"><h1>${escape(t(lang, 'sheet.keyHeading'))}</h1>${keys.slice(i, i + 3).join('\n')}</section>`);
    }
  }
  return `<!doctype html>
<html lang="${lang}">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'">
<title>${escape(t(lang, 'sheet.title'))}</title>
<style>${css}</style>
</head>
<body>
${pages.join('\n')}
</body>
</html>
`;
}
