import { describe, expect, it } from 'vitest';
import { partSteps, presenterSteps } from '../../../src/ui/presenter';

describe('partSteps', () => {
  const panel = () => ({ dataset: {} as Record<string, string> }) as unknown as HTMLElement;

  it('walks its parts forward and back and stops at both ends', () => {
    const p = panel();
    const steps = partSteps(p, 3);
    expect(p.dataset.presenterPart).toBe('0');
    expect(steps.retreat()).toBe(false);
    expect([steps.advance(), steps.advance(), steps.advance()]).toEqual([true, true, false]);
    expect(p.dataset.presenterPart).toBe('2');
    expect(steps.part!()).toBe(2);
    expect([steps.retreat(), steps.retreat(), steps.retreat()]).toEqual([true, true, false]);
    expect(p.dataset.presenterPart).toBe('0');
  });

  it('is entered at its first part from before and at its last from after', () => {
    const p = panel();
    const steps = partSteps(p, 4);
    steps.enter!('end');
    expect(p.dataset.presenterPart).toBe('3');
    expect(steps.advance()).toBe(false);
    steps.enter!('start');
    expect(steps.part!()).toBe(0);
  });
});

describe('presenterSteps', () => {
  it('keeps the lecture\'s order and ends with the shader lab', () => {
    expect(presenterSteps.map((s) => s.id)).toEqual(['equation', 'coefficients', 'discussion', 'reflection', 'examples', 'implementation', 'normals', 'shaderLab']);
    for (const s of presenterSteps) if (s.parts) expect(s.parts.length).toBeGreaterThan(1);
  });
});
