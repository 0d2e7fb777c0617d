/** The `--table` output of `phong-lab solve`: an answer key a lecturer can read. */
import type { Solution } from '../scene/solve';
import { formatVector, withDecimalMark, type Language } from '../ui/i18n';
import type { Scene } from '../scene/types';

export type TableLanguage = Language;

const words = {
  de: {
    point: 'Punkt',
    light: 'Licht',
    ambient: 'ambient I_a·k_a',
    diffuse: 'diffus',
    specular: 'spekular',
    sum: 'Summe I',
    display: 'angezeigt (auf [0,1] begrenzt)',
    notes: 'Hinweise',
    none: 'keine Lichtquellen',
    flags: {
      'degenerate-normal': 'Normale ohne Richtung',
      'light-at-point': 'Licht im Punkt',
      'eye-at-point': 'Auge im Punkt',
      'specular-behind-surface': 'Glanz hinter der Fläche',
      overexposed: 'überbelichtet',
    } as Record<string, string>,
  },
  en: {
    point: 'Point',
    light: 'Light',
    ambient: 'ambient I_a·k_a',
    diffuse: 'diffuse',
    specular: 'specular',
    sum: 'sum I',
    display: 'displayed (clamped to [0,1])',
    notes: 'notes',
    none: 'no lights',
    flags: {
      'degenerate-normal': 'normal has no direction',
      'light-at-point': 'light at the point',
      'eye-at-point': 'eye at the point',
      'specular-behind-surface': 'specular behind the surface',
      overexposed: 'overexposed',
    } as Record<string, string>,
  },
};

function num(x: number, lang: TableLanguage): string {
  const text = Math.abs(x) >= 1e6 || (x !== 0 && Math.abs(x) < 1e-4) ? x.toExponential(3) : x.toFixed(4);
  return withDecimalMark(text, lang);
}

function vec(v: readonly number[], lang: TableLanguage): string {
  return formatVector(v, lang, 4, (x: number) => num(x, lang));
}

function pad(rows: string[][]): string {
  const widths = rows[0].map((_, c) => Math.max(...rows.map((r) => [...r[c]].length)));
  return rows.map((r) => r.map((cell, c) => cell + ' '.repeat(widths[c] - [...cell].length)).join('  ').trimEnd()).join('\n');
}

export function formatTable(scene: Scene, solution: Solution, lang: TableLanguage): string {
  const w = words[lang];
  const blocks = solution.points.map((p, i) => {
    const header = `${w.point} ${i + 1}: P = ${vec(p.position, lang)}, N = ${vec(p.N, lang)}, V = ${vec(p.V, lang)}`;
    const lines = [header, `  ${w.ambient} = ${vec(p.ambient, lang)}`];
    if (p.lights.length === 0) lines.push(`  (${w.none})`);
    else {
      const rows = [[w.light, 'd', 'f_att', 'N·L', 'max(0,N·L)', 'R·V', `max(0,R·V)^n`, w.diffuse, w.specular, w.notes]];
      p.lights.forEach((l, j) => {
        const name = scene.lights[j].name;
        rows.push([
          name ? `${j + 1} ${name}` : String(j + 1),
          num(l.d, lang), num(l.fatt, lang), num(l.NdotL, lang), num(l.diffuseFactor, lang),
          num(l.RdotV, lang), num(l.specularFactor, lang), vec(l.diffuse, lang), vec(l.specular, lang),
          l.flags.map((f) => w.flags[f] ?? f).join(', '),
        ]);
      });
      lines.push(...pad(rows).split('\n').map((r) => `  ${r}`));
    }
    lines.push(`  ${w.sum} = ${vec(p.I, lang)}`);
    lines.push(`  ${w.display} = ${vec(p.display, lang)}${p.flags.length ? `  [${p.flags.map((f) => w.flags[f] ?? f).join(', ')}]` : ''}`);
    return lines.join('\n');
  });
  return `n = ${scene.material.n}\n\n${blocks.join('\n\n')}\n`;
}
