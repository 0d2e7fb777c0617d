import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { defaultRenderOptions } from '../../../src/gl/render-options';
import { modeParams, normalModeParams, settingParam, type Param } from '../../../src/ui/params';
import { decodeState, encodeState } from '../../../src/ui/permalink';
import { allowedValues, defaultRenderSettings, renderSettings, type RenderSettingTable } from '../../../src/ui/render-settings';
import { presetState } from '../../../src/ui/state';
import { legendSymbols, symbolStyles, symbolTeX, symbols } from '../../../src/ui/symbols';

const controls: Param[] = [...modeParams, ...normalModeParams];

describe('render settings, declared once', () => {
  it("the state's defaults are the declaration's, and the renderer's where it has the setting", () => {
    const s = presetState('sphere', null, 'de');
    expect(s.render).toEqual(defaultRenderSettings());
    for (const [k, v] of Object.entries(s.render)) {
      if (k in defaultRenderOptions) expect(v, k).toBe((defaultRenderOptions as unknown as Record<string, unknown>)[k]);
    }
  });

  it('every declared setting but the axes (a menu of the stepper) has a control that offers exactly its values', () => {
    for (const key of Object.keys(renderSettings)) {
      if (key === 'axes') continue;
      // the control that writes this setting: set each allowed value and read it back from the state
      const control = controls.find((p) => {
        const s = presetState('sphere', null, 'de');
        const other = allowedValues(key).find((v) => v !== (s.render as unknown as Record<string, unknown>)[key]);
        if (p.kind === 'choice') p.set(s, String(other));
        else if (p.kind === 'bool') p.set(s, other as boolean, 0);
        else return false;
        return (s.render as unknown as Record<string, unknown>)[key] === other;
      });
      expect(control, key).toBeDefined();
      if (control?.kind === 'choice') expect(control.choices.map((c) => c.value)).toEqual(allowedValues(key));
      else expect(control?.kind).toBe('bool');
    }
  });

  it('a setting added to a copy of the declaration gets a control, a default, and a link that keeps it, with no other edit', () => {
    const table: RenderSettingTable = {
      ...renderSettings,
      wireframe: { choices: [{ value: 'off', label: { de: 'aus', en: 'off' } }, { value: 'edges', label: { de: 'Kanten', en: 'edges' } }], default: 'off' },
      silhouette: { default: false, addedLater: true },
    };
    const s = presetState('sphere', null, 'en');
    s.render = defaultRenderSettings(table);
    const r = s.render as unknown as Record<string, unknown>;
    expect(r.wireframe).toBe('off');
    expect(r.silhouette).toBe(false);
    // its control writes the state
    const control = settingParam('wireframe', 'wireframe', 'wireframe', { de: 'Drahtgitter', en: 'Wireframe' }, table);
    expect(control.kind === 'choice' && control.choices.map((c) => c.value)).toEqual(['off', 'edges']);
    if (control.kind === 'choice') control.set(s, 'edges');
    const toggle = settingParam('silhouette', 'silhouette', 'silhouette', { de: 'Umriss', en: 'Silhouette' }, table);
    if (toggle.kind === 'bool') toggle.set(s, true, 0);
    expect([r.wireframe, r.silhouette]).toEqual(['edges', true]);
    // the link keeps it
    const back = decodeState(encodeState(s), null, table);
    expect(back?.ok && back.state).toEqual(s);
    // a value outside its choices is refused by name
    r.wireframe = 'dots';
    const bad = decodeState(encodeState(s), null, table);
    expect(bad && !bad.ok && bad.problem).toEqual({ key: 'link.renderChoice', vars: { key: 'wireframe', allowed: 'off, edges' } });
    // a link made before the settings existed: the one added later gets its default, the other is missing
    const old = presetState('sphere', null, 'en');
    const withOld = decodeState(encodeState(old), null, { ...renderSettings, silhouette: table.silhouette });
    expect(withOld?.ok && (withOld.state.render as unknown as Record<string, unknown>).silhouette).toBe(false);
    const missing = decodeState(encodeState(old), null, table);
    expect(missing && !missing.ok && missing.problem.key).toBe('link.renderChoice');
    // and the app's own table does not know them
    r.wireframe = 'edges';
    const unknown = decodeState(encodeState(s), null);
    expect(unknown && !unknown.ok && unknown.problem.key).toBe('link.renderUnknown');
  });
});

describe('symbols, declared once', () => {
  it('are typeset with the subscript where the lecture puts it', () => {
    expect(symbolTeX('Id', 'i')).toBe('\\htmlClass{sym sym-Id}{I_{d_{i}}}');
    expect(symbolTeX('fatt', '2')).toBe('\\htmlClass{sym sym-fatt}{f_{att_{2}}}');
    expect(symbolTeX('L', 'i')).toBe('\\htmlClass{sym sym-L}{L_{i}}');
    expect(symbolTeX('ks')).toBe('\\htmlClass{sym sym-ks}{k_s}');
  });

  it("every colour token exists in the style sheet, which lists no symbol's colour itself", () => {
    const css = readFileSync('src/style.css', 'utf8');
    for (const d of Object.values(symbols)) expect(css, d.colour).toMatch(new RegExp(`--c-${d.colour}:`));
    // a rule whose selectors include a bare .sym-<name> must not set its colour (the stroke of a line may differ by place)
    for (const [, selectors, body] of css.matchAll(/([^{}]+)\{([^}]*)\}/g)) {
      const bare = selectors.split(',').map((x) => x.trim()).filter((x) => /^\.sym-\w+$/.test(x) && x.slice(5) in symbols);
      if (bare.length) expect(body, bare.join(', ')).not.toMatch(/(^|[;\s])color\s*:/);
    }
  });

  it('a symbol added to a copy of the table is in the legend and gets its colour and highlight', () => {
    const table = { ...symbols, kappa: { tex: '\\kappa', text: 'κ', colour: 'specular', legend: true } } as const;
    expect(legendSymbols(table)).toEqual([...legendSymbols(), 'kappa']);
    const css = symbolStyles(table);
    expect(css).toContain('.sym-kappa { color: var(--c-specular); }');
    expect(css).toMatch(/body\.hl-kappa \.sym-kappa[^{]*\{ opacity: 1/);
    expect(symbolStyles()).not.toContain('kappa');
  });
});
