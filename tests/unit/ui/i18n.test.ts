import { describe, expect, it } from 'vitest';
import { formatVector, messages } from '../../../src/ui/i18n';
// the messages the later chunks bring: with them the table is complete
import { exerciseMessages } from '../../../src/ui/messages-exercise';
import { shaderLabMessages } from '../../../src/ui/messages-shader-lab';
import { lightParams, modeParams, modelParams, normalModeParams, pointParams, sceneParams } from '../../../src/ui/params';
import { renderSettings } from '../../../src/ui/render-settings';
import { questions } from '../../../src/lesson/quiz';
import { stages } from '../../../src/lesson/shader-stages';

/** Every { de, en } object inside a declaration, with its path. */
function texts(value: unknown, path: string, out: Array<[string, Record<string, unknown>]> = []): Array<[string, Record<string, unknown>]> {
  if (typeof value !== 'object' || value === null) return out;
  const o = value as Record<string, unknown>;
  if ('de' in o || 'en' in o) out.push([path, o]);
  else for (const [k, v] of Object.entries(o)) texts(v, `${path}.${k}`, out);
  return out;
}

describe('both languages', () => {
  it('every message has words in German and in English, with the same placeholders', () => {
    const placeholders = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    expect(Object.keys(messages.en).sort()).toEqual(Object.keys(messages.de).sort());
    for (const key of Object.keys(messages.de) as Array<keyof typeof messages.de>) {
      expect(messages.de[key]?.trim(), key).not.toBe('');
      expect(messages.en[key]?.trim(), key).not.toBe('');
      expect(placeholders(messages.en[key] ?? ''), key).toEqual(placeholders(messages.de[key] ?? ''));
    }
  });

  it('a chunk\'s messages are its own: no key in two tables, every key of a chunk in the table once loaded', () => {
    const parts = [exerciseMessages, shaderLabMessages];
    const seen = new Set<string>();
    for (const part of parts) {
      expect(Object.keys(part.en).sort()).toEqual(Object.keys(part.de).sort());
      for (const [key, text] of Object.entries(part.de)) {
        expect(seen.has(key), key).toBe(false);
        seen.add(key);
        expect(messages.de[key as keyof typeof messages.de]).toBe(text);
      }
    }
  });

  it('every label a declaration carries itself is given in both languages', () => {
    const declarations = { sceneParams, lightParams, pointParams, modeParams, modelParams, normalModeParams, renderSettings, questions, stages };
    const found = texts(declarations, '');
    expect(found.length).toBeGreaterThan(100);
    for (const [path, t] of found) {
      expect(Object.keys(t).sort(), path).toEqual(['de', 'en']);
      expect(typeof t.de === 'string' && t.de.trim() !== '', path).toBe(true);
      expect(typeof t.en === 'string' && t.en.trim() !== '', path).toBe(true);
    }
  });

  it('vectors read "(a; b; c)" with decimal commas in German and "(a, b, c)" in English', () => {
    expect(formatVector([0.25, 1, -0.5], 'de')).toBe('(0,250; 1,000; -0,500)');
    expect(formatVector([0.25, 1, -0.5], 'en')).toBe('(0.250, 1.000, -0.500)');
    expect(formatVector([1 / 3], 'en', 2)).toBe('(0.33)');
  });
});
