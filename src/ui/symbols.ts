/**
 * The lecture's symbols, declared once: the TeX of each, its plain text
 * (legend chips, buttons, screen readers), and the colour token it is drawn
 * in (`--c-<token>` in style.css). The equation typesets them from here, the
 * legend lists them, the controls take their symbol and colour from here, and
 * the colour and highlight rules of every `.sym-<name>` are written from this
 * table (symbolStyles) instead of being listed in the style sheet.
 */

/** The palette's tokens (custom properties `--c-<token>` in style.css). */
export type ColourToken = 'N' | 'L' | 'R' | 'V' | 'H' | 'ambient' | 'diffuse' | 'specular' | 'fatt';

export interface SymbolDeclaration {
  tex: string;
  /** plain text; the TeX where it reads the same */
  text?: string;
  colour: ColourToken;
  /** drawn as a line or arrow too: the stroke takes the colour as well */
  line?: boolean;
  /** a chip in the symbol legend */
  legend?: boolean;
}

export const symbols = {
  N: { tex: 'N', colour: 'N', line: true, legend: true },
  L: { tex: 'L', colour: 'L', line: true, legend: true },
  R: { tex: 'R', colour: 'R', line: true, legend: true },
  V: { tex: 'V', colour: 'V', line: true, legend: true },
  // its stroke is lighter than its text (style.css)
  H: { tex: 'H', colour: 'H' },
  Ia: { tex: 'I_a', colour: 'ambient', legend: true },
  ka: { tex: 'k_a', colour: 'ambient', legend: true },
  kd: { tex: 'k_d', colour: 'diffuse', legend: true },
  ks: { tex: 'k_s', colour: 'specular', legend: true },
  n: { tex: 'n', colour: 'specular', legend: true },
  Id: { tex: 'I_d', colour: 'diffuse', legend: true },
  Is: { tex: 'I_s', colour: 'specular', legend: true },
  fatt: { tex: 'f_{att}', text: 'f_att', colour: 'fatt', line: true, legend: true },
  c1: { tex: 'c_1', text: 'c1', colour: 'fatt', line: true },
  c2: { tex: 'c_2', text: 'c2', colour: 'fatt', line: true },
  c3: { tex: 'c_3', text: 'c3', colour: 'fatt', line: true },
  /** the groups a control row or a plot is coloured by */
  ambient: { tex: '', colour: 'ambient' },
  diffuse: { tex: '', colour: 'diffuse' },
  specular: { tex: '', colour: 'specular' },
  attenuation: { tex: '', colour: 'fatt', line: true },
  light: { tex: '', colour: 'L', line: true },
} as const satisfies Record<string, SymbolDeclaration>;

export type SymbolName = keyof typeof symbols;

const declared = symbols as Record<SymbolName, SymbolDeclaration>;

/** Plain text of a symbol. */
export function symbolText(name: string, table: SymbolTable = symbols): string {
  return table[name].text ?? table[name].tex;
}

/**
 * A symbol in TeX, marked so that it takes its colour and the legend's
 * highlight; `index` becomes the innermost subscript (L_i, I_{d_i}, f_{att_i}).
 */
export function symbolTeX(name: SymbolName, index?: string): string {
  const tex = declared[name].tex;
  let body = tex;
  if (index !== undefined) {
    const sub = /^(.*)_(\{(.*)\}|(.))$/.exec(tex);
    body = sub ? `${sub[1]}_{${sub[3] ?? sub[4]}_{${index}}}` : `${tex}_{${index}}`;
  }
  return `\\htmlClass{sym sym-${name}}{${body}}`;
}

/** A table like `symbols` (the default); tests pass a copy with a symbol added. */
export type SymbolTable = Readonly<Record<string, SymbolDeclaration>>;

/** The symbols of the legend, in its order. */
export function legendSymbols(table: SymbolTable = symbols): string[] {
  return Object.keys(table).filter((k) => table[k].legend);
}

/**
 * The style rules of every symbol: its colour (and stroke, for lines), and
 * while one symbol is highlighted (body.hl-<name>), the others dimmed.
 */
export function symbolStyles(table: SymbolTable = symbols): string {
  const names = Object.keys(table);
  const rules = names.map((k) => {
    const c = `var(--c-${table[k].colour})`;
    return `.sym-${k} { color: ${c};${table[k].line ? ` stroke: ${c};` : ''} }`;
  });
  const highlighted = names.filter((k) => table[k].tex !== '').map((k) => `body.hl-${k} .sym-${k}`).join(', ');
  rules.push("body[class*='hl-'] .sym { opacity: 0.55; }");
  rules.push(`${highlighted} { opacity: 1; background: #fff3c4; stroke-width: 5; font-weight: 800; text-decoration: underline; }`);
  return rules.join('\n');
}
