import { describe, expect, it } from 'vitest';
import { locateJsonError } from '../../../src/scene/json-error';

describe('locateJsonError', () => {
  it('finds nothing wrong in valid JSON', () => {
    for (const ok of ['{}', '[]', ' {"a": [1, -2.5e3, true, false, null, "x\\n\\u00e4"], "b": {}} ', '0', '"s"']) {
      expect(locateJsonError(ok)).toBeNull();
      expect(() => JSON.parse(ok)).not.toThrow();
    }
  });

  it.each([
    ['{\n  "a": [1, 2,]\n}', 2, 14, 'trailing comma'],
    ['{"a" 1}', 1, 6, 'expected ":"'],
    ["{'a': 1}", 1, 2, 'expected a key'],
    ['{"a": 1,}', 1, 9, 'trailing comma'],
    ['{"a": 1 "b": 2}', 1, 9, 'expected "," or "}"'],
    ['[1, 2', 1, 6, 'the end of the text'],
    ['{"a": "open}', 1, 7, 'not closed'],
    ['{"a": 01}', 1, 8, 'expected "," or "}"'],
    ['{"a": tru}', 1, 7, 'expected a value'],
    ['{} x', 1, 4, 'after the end'],
    ['[' .repeat(100000), 1, 100001, 'the end of the text'],
  ])('%j is broken at line %i, column %i (%s)', (text, line, column, reason) => {
    expect(() => JSON.parse(text)).toThrow();
    const where = locateJsonError(text)!;
    expect(where).not.toBeNull();
    expect(where.line).toBe(line);
    expect(where.column).toBe(column);
    expect(where.reason).toContain(reason);
  });
});
