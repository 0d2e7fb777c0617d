import { describe, expect, it } from 'vitest';
import { logToValue, valueToLog } from '../../../src/ui/params';

describe('the logarithmic slider (n from 0 to its maximum)', () => {
  it('maps the ends to 0 and the maximum, and rises in between', () => {
    expect(logToValue(0, 1000)).toBe(0);
    expect(logToValue(-0.5, 1000)).toBe(0);
    expect(logToValue(1, 1000)).toBe(1000);
    let last = -1;
    for (let t = 0; t <= 1; t += 1 / 64) {
      const v = logToValue(t, 1000);
      expect(v).toBeGreaterThanOrEqual(last);
      last = v;
    }
    // log-spaced: the middle of the slider is √1001 − 1 ≈ 31, not 500
    expect(logToValue(0.5, 1000)).toBe(31);
  });

  it('gives every whole value back from its slider position', () => {
    for (const max of [10, 1000, 1e6]) {
      for (const v of [0, 1, 2, 7, 32, Math.floor(max / 3), max]) expect(logToValue(valueToLog(v, max), max)).toBe(v);
    }
    expect(valueToLog(0, 1000)).toBe(0);
    expect(valueToLog(-3, 1000)).toBe(0);
    expect(valueToLog(1000, 1000)).toBeCloseTo(1, 15);
  });
});
