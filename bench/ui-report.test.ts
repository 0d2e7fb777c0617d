import { describe, expect, it } from 'vitest';
import { heading, notesOf, uiSection, type UiResults } from './ui-report';

const cell = (p50: number) => ({ p50, p95: p50 * 2, longest: 40, script: 2.5, p50Range: [p50 - 1, p50 + 1] as [number, number], image: { mean: p50 + 10, p95: p50 * 3, count: 38 } });

function results(software: boolean): UiResults {
  const builds = software ? ['current', 'current, composited in software', 'baseline abc123', 'baseline abc123, composited in software'] : ['current', 'baseline abc123'];
  const summary: Record<string, unknown> = {
    default: { 'orbit drag': Object.fromEntries(builds.map((b, i) => [b, cell(20 + i)])) },
    'floor DOM': { p50: 17, p95: 33, p50Range: [17, 17] },
  };
  if (software) summary['floor DOM, composited in software'] = { p50: 16, p95: 20, p50Range: [16, 17] };
  return { date: '2026-12-18T10:00:00.000Z', rounds: 3, builds, summary };
}

describe('bench:ui report', () => {
  it('keeps the notes block of the section it replaces, and only that', () => {
    const old = `${heading}\n\nMeasured long ago.\n\n<!-- notes -->\nWhat the table says: hand-written.\n<!-- /notes -->\n\n| old | table |\n`;
    const section = uiSection(results(false), old);
    expect(section).toContain('<!-- notes -->\nWhat the table says: hand-written.\n<!-- /notes -->');
    expect(section).not.toContain('Measured long ago');
    expect(section).not.toContain('| old | table |');
    expect(uiSection(results(false), `${heading}\n\nno notes here\n`)).not.toContain('notes -->');
    expect(notesOf(`${heading}\n<!-- notes -->unterminated`)).toBeNull();
  });

  it('puts the builds side by side and each browser in a table of its own', () => {
    const one = uiSection(results(false), null);
    expect(one).toContain('`npm run bench:ui -- --baseline abc123 --rounds 3`');
    expect(one).toContain('| default | orbit drag | 20 (19–21) | 40 | 30 / 60 (38) | 40 | 2.5 | 21 (20–22) | 42 | 31 / 63 (38) | 40 | 2.5 |');
    expect(one).not.toContain('composited in software');
    const two = uiSection(results(true), null);
    expect(two).toContain('--baseline abc123 --software --rounds 3');
    expect(two).toContain("**On SwiftShader's GPU path**");
    expect(two).toContain('**Composited in software**');
    // GPU path: current (20) beside baseline (22); in software: current (21) beside baseline (23)
    expect(two).toContain('| default | orbit drag | 20 (19–21) | 40 | 30 / 60 (38) | 40 | 2.5 | 22 (21–23) | 44 | 32 / 66 (38) | 40 | 2.5 |');
    expect(two).toContain('| default | orbit drag | 21 (20–22) | 42 | 31 / 63 (38) | 40 | 2.5 | 23 (22–24) | 46 | 33 / 69 (38) | 40 | 2.5 |');
    expect(two).toContain('| one small element changed per frame, composited in software | 16 (16–17) | 20 |');
  });

  it('writes a dash, not NaN, where a build measured nothing', () => {
    const r = results(false);
    // a run from before the 3D view's images were counted has no \`image\`
    (r.summary.default as Record<string, Record<string, unknown>>)['orbit drag'].current = { p50: NaN, p95: NaN, longest: 0, script: NaN, p50Range: [NaN, NaN] };
    (r.summary.default as Record<string, Record<string, unknown>>)['orbit drag']['baseline abc123'] = null;
    const s = uiSection(r, null);
    expect(s).not.toContain('NaN');
    expect(s).toContain('| default | orbit drag | – (–) | – | – | 0 | – | – | – | – | – | – |');
  });

  it('gives no interval between images where a typical round drew fewer than two (a 2D-lab drag, the view off screen)', () => {
    const r = results(false);
    // one round drew the view twice, 3.35 s apart; the median round none
    (r.summary.default as Record<string, Record<string, unknown>>)['orbit drag'].current = { ...cell(20), image: { mean: 3350, p95: 3350, count: 0 } };
    const s = uiSection(r, null);
    expect(s).not.toContain('3350');
    expect(s).toContain('| default | orbit drag | 20 (19–21) | 40 | – | 40 | 2.5 | 21 (20–22) | 42 | 31 / 63 (38) | 40 | 2.5 |');
  });
});
