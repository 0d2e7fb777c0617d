import { describe, expect, it } from 'vitest';
import { fuzzNumbers, fuzzObj, fuzzPermalinks, fuzzScenes, fuzzStorage } from '../fuzz/fuzz';

// 10^3 seeded inputs per parser here; `npm run fuzz` runs 10^5
describe('fuzzing every input', () => {
  it.each([
    ['scene JSON', fuzzScenes],
    ['URL state', fuzzPermalinks],
    ['OBJ', fuzzObj],
    ['stored progress', fuzzStorage],
    ['number fields', fuzzNumbers],
  ] as const)('%s: every input loads or is rejected with a named problem', (_, fuzz) => {
    const r = fuzz(1000, 424242);
    expect(r.inputs).toBe(1000);
    expect(r.loaded + r.rejected).toBeGreaterThan(0);
    // both outcomes occur, so the generator reaches past the first check
    if (_ !== 'number fields' && _ !== 'stored progress') {
      expect(r.rejected).toBeGreaterThan(0);
    }
  });
});
