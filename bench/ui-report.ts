/**
 * The "Interaction" section of docs/performance.md, written from the numbers
 * `npm run bench:ui` keeps in bench/results/ui.json, so that the section can be
 * written again from a finished run (`--report-only`) without measuring.
 *
 * A block between `<!-- notes -->` and `<!-- /notes -->` in the section as it
 * stands (what a person wrote about the table) is kept as it is.
 */

/** One build in one browser, for one scene and interaction, pooled over the rounds. */
export interface UiCell {
  p50: number; p95: number; longest: number; script: number; p50Range: [number, number];
  /**
   * The 3D view's new images (animation frames in which the renderer drew): the mean and the p95 of the
   * intervals between them, and how many an interaction brought (median over the rounds). What the
   * student watches: a page can run at frame rate while its 3D view falls behind. Absent in older runs;
   * shown only where the median round drew two or more (else the interval is that of a stray round).
   */
  image?: { mean: number; p95: number; count: number };
}
export interface UiFloor { p50: number; p95: number; p50Range: [number, number] }

export interface UiResults {
  date: string;
  rounds: number;
  /** the variants' names: a build name, followed by the browser's suffix (', composited in software') */
  builds: string[];
  /** per scene, per interaction, per variant; and `floor DOM<suffix>` / `floor WebGL<suffix>` */
  summary: Record<string, unknown>;
  /** the command line's options, where the run recorded them */
  options?: { baseline?: string; software?: boolean };
}

export const sceneNames = ['default', 'teapot', 'five lights'] as const;
export const interactionNames = ['orbit drag', 'light drag', 'eye drag', '2D-lab drag', 'slider held (keys)', 'number typed'] as const;
export const softwareSuffix = ', composited in software';
export const heading = '## Interaction (`npm run bench:ui`)';

const notesStart = '<!-- notes -->';
const notesEnd = '<!-- /notes -->';

/** The notes block of an existing section, markers included, or null. */
export function notesOf(section: string | null): string | null {
  if (!section) return null;
  const a = section.indexOf(notesStart);
  const b = section.indexOf(notesEnd, a + notesStart.length);
  return a >= 0 && b > a ? section.slice(a, b + notesEnd.length) : null;
}

const ms = (x: number) => (Number.isFinite(x) ? x.toFixed(0) : '–');
const range = (r: [number, number]) => (Number.isFinite(r[0]) && Number.isFinite(r[1]) ? `${ms(r[0])}–${ms(r[1])}` : '–');

/** The section's Markdown for a run's results, with the notes block of the section it replaces (if any). */
export function uiSection(data: UiResults, oldSection: string | null): string {
  const software = data.options?.software ?? data.builds.some((b) => b.endsWith(softwareSuffix));
  const browsers = software ? ['', softwareSuffix] : [''];
  const buildNames = [...new Set(data.builds.map((b) => (b.endsWith(softwareSuffix) ? b.slice(0, -softwareSuffix.length) : b)))];
  const baseline = data.options?.baseline ?? buildNames.find((b) => b.startsWith('baseline '))?.slice('baseline '.length);
  const interleaved = data.builds.length > 1 ? `, the ${buildNames.length > 1 ? 'builds' : ''}${buildNames.length > 1 && software ? ' and ' : ''}${software ? 'browsers' : ''} interleaved (order alternating per round)` : '';
  const options = `${baseline ? ` --baseline ${baseline}` : ''}${software ? ' --software' : ''} --rounds ${data.rounds}`;
  const out: string[] = [
    heading,
    '',
    `Measured on ${data.date.slice(0, 10)} in headless Chromium (SwiftShader), built site, 1280×720, real input events through Playwright; ${data.rounds} rounds${interleaved}. Frame intervals pooled over the rounds (the page's frames, and the 3D view's new images: the mean and p95 of the interval between two frames in which the renderer drew, with the number of images per interaction; not for a typed number, whose images follow the typing); the longest main-thread task from the Long Tasks API; script time per frame from the DevTools protocol's ScriptDuration. Targets: p50 ≤ 33 ms, p95 ≤ 50 ms, no task over 50 ms, script ≤ 8 ms per frame.`,
    '',
    `Rerun: \`npm run bench:ui\` (this table: \`npm run bench:ui --${options}\`; the section again from the raw numbers without measuring: \`--report-only\`). Raw numbers: \`bench/results/ui.json\`.`,
    '',
  ];
  const notes = notesOf(oldSection);
  if (notes) out.push(notes, '');
  out.push(
    'The floor: what this browser on this machine gives a page that does almost nothing per frame, measured in the same run. Where the floor is above 17 ms, no page can be faster than it here.',
    '',
    '| floor page | frame p50 ms (per-round range) | p95 ms |',
    '|---|---|---|',
  );
  for (const suffix of browsers) {
    for (const what of ['DOM', 'WebGL'] as const) {
      const f = data.summary[`floor ${what}${suffix}`] as UiFloor | undefined;
      if (!f) continue;
      const page = what === 'DOM' ? 'one small element changed per frame' : 'a 560×440 WebGL canvas cleared per frame';
      out.push(`| ${page}${suffix} | ${ms(f.p50)} (${range(f.p50Range)}) | ${ms(f.p95)} |`);
    }
  }
  // one table per browser, the builds side by side
  for (const suffix of browsers) {
    out.push('');
    if (software) out.push(`**${suffix ? 'Composited in software' : "On SwiftShader's GPU path"}**`, '');
    const variants = buildNames.map((b) => `${b}${suffix}`).filter((v) => data.builds.includes(v));
    out.push(
      `| scene | interaction | ${variants.map((v) => `${v.slice(0, v.length - suffix.length)}: frame p50 ms (per-round range) | p95 ms | 3D image every ms, mean / p95 (images) | longest task ms | script ms/frame`).join(' | ')} |`,
      `|---|---|${variants.map(() => '---|---|---|---|---|').join('')}`,
    );
    for (const scene of sceneNames) {
      for (const what of interactionNames) {
        const bucket = (data.summary[scene] as Record<string, Record<string, UiCell | null>> | undefined)?.[what];
        if (!bucket) continue;
        const cells = variants.map((v) => {
          const c = bucket[v];
          const image = c?.image && Number.isFinite(c.image.mean) && c.image.count >= 2 ? `${ms(c.image.mean)} / ${ms(c.image.p95)} (${ms(c.image.count)})` : '–';
          return c ? `${ms(c.p50)} (${range(c.p50Range)}) | ${ms(c.p95)} | ${image} | ${ms(c.longest)} | ${Number.isFinite(c.script) ? c.script.toFixed(1) : '–'}` : '– | – | – | – | –';
        });
        out.push(`| ${scene} | ${what} | ${cells.join(' | ')} |`);
      }
    }
  }
  out.push('');
  return out.join('\n');
}
