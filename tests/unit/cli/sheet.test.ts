import { describe, expect, it } from 'vitest';
import { exerciseSheet, maxSheetTasks, parseSeeds, sheetAnswers } from '../../../src/cli/sheet';
import { run } from '../../../src/cli/main';
import { messages } from '../../../src/ui/i18n';

const cli = (args: string[]) => {
  let out = '', err = '';
  const code = run(args, { stdout: (t) => (out += t), stderr: (t) => (err += t), readStdin: () => '' });
  return { code, out, err };
};

describe('parseSeeds', () => {
  it('reads numbers, ranges and "lecture" in the order given', () => {
    expect(parseSeeds('1-3')).toEqual({ ok: true, ids: [1, 2, 3] });
    expect(parseSeeds('lecture, 7,2-3')).toEqual({ ok: true, ids: ['lecture', 7, 2, 3] });
    expect(parseSeeds('0')).toEqual({ ok: true, ids: [0] });
  });
  it('names what is wrong', () => {
    for (const [text, part] of [['3-1', 'ends before'], ['x', '"x"'], ['1,,2', '""'], ['-4', '"-4"'], ['1.5', '"1.5"'], ['', '""']] as const) {
      const r = parseSeeds(text);
      expect(r.ok, text).toBe(false);
      if (!r.ok) expect(r.error, text).toContain(part);
    }
    const many = parseSeeds(`1-${maxSheetTasks + 1}`);
    expect(many.ok).toBe(false);
    if (!many.ok) expect(many.error).toContain(String(maxSheetTasks));
  });
});

describe('exerciseSheet', () => {
  it('has one task section per id and the key in pages of three, each with the solver\'s numbers', () => {
    const html = exerciseSheet([1, 2, 3, 4], 'de');
    expect(html.match(/<section class="task"/g)).toHaveLength(4);
    expect(html.match(/<section class="key"/g)).toHaveLength(2);
    for (const id of [1, 2, 3, 4]) {
      const a = sheetAnswers(id);
      const key = html.slice(html.indexOf(`<div class="key-task" data-task="${id}"`));
      expect(key).toContain(`data-value="${a.lights[0].diffuse}"`);
      expect(key).toContain(`data-value="${a.total}"`);
    }
  });
  it('gives the parts apart, and the answers are not on the task pages', () => {
    const tasks = exerciseSheet([5], 'de', 'tasks');
    expect(tasks).not.toContain('class="key"');
    expect(tasks).not.toContain('data-value');
    expect(exerciseSheet([5], 'de', 'key')).not.toContain('class="task"');
  });
  it('is written in the chosen language: no German word of the sheet in the English one', () => {
    const en = exerciseSheet(['lecture', 9], 'en');
    expect(en).toContain('lang="en"');
    for (const key of ['sheet.keyHeading', 'sheet.work', 'exercise.extraHeading', 'exercise.light', 'sheet.taskHeading'] as const) {
      expect(en).not.toContain(messages.de[key]!);
      expect(en).toContain(messages.en[key]!.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`));
    }
    expect(en).toMatch(/0\.\d{3}/);
    expect(exerciseSheet([9], 'de')).toMatch(/0,\d{3}/);
  });
});

describe('phong-lab sheet', () => {
  it('writes the sheet and refuses bad options with status 2 and a message', () => {
    const ok = cli(['sheet', '--seeds', '1-2', '--lang', 'en']);
    expect(ok.code).toBe(0);
    expect(ok.out.match(/<section class="task"/g)).toHaveLength(2);
    expect(cli(['sheet', '--seeds=3', '--part=key']).out).not.toContain('class="task"');
    for (const [args, message] of [[['sheet', '--seeds', '5-2'], '--seeds'], [['sheet', '--lang', 'fr'], '--lang'], [['sheet', '--part', 'all'], '--part'], [['sheet', '--seeds'], '--seeds'], [['sheet', 'x.html'], 'unknown argument']] as const) {
      const r = cli([...args]);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.err, args.join(' ')).toContain(message);
      expect(r.out).toBe('');
    }
  });
});
