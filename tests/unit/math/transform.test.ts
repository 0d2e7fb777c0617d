import { describe, expect, it } from 'vitest';
import { mat4 } from 'gl-matrix';
import { composeTRS, trsOfScaleTranslate } from '../../../src/math/transform';
import { mat4Identity, transformPoint } from '../../../src/math/mat4';

describe('composeTRS', () => {
  it('is the identity for the identity TRS', () => {
    expect(composeTRS(mat4Identity(), { translate: [0, 0, 0], rotate: [0, 0, 0], scale: [1, 1, 1] })).toEqual(mat4Identity());
  });

  it('scales first, then rotates x, y, z, then translates (as gl-matrix)', () => {
    const trs = { translate: [1, 2, 3] as [number, number, number], rotate: [30, -45, 60] as [number, number, number], scale: [2, 0.5, -1] as [number, number, number] };
    const ours = composeTRS(mat4Identity(), trs);
    const m = mat4.create();
    mat4.translate(m, m, trs.translate);
    mat4.rotateZ(m, m, (60 * Math.PI) / 180);
    mat4.rotateY(m, m, (-45 * Math.PI) / 180);
    mat4.rotateX(m, m, (30 * Math.PI) / 180);
    mat4.scale(m, m, trs.scale);
    for (let i = 0; i < 16; i++) expect(ours[i]).toBeCloseTo(m[i], 6);
    expect(transformPoint([0, 0, 0], ours, [0, 0, 0])).toEqual([1, 2, 3]);
  });

  it('recovers scale and translation from such matrices only', () => {
    expect(trsOfScaleTranslate([2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1])).toEqual({ translate: [0, 0, 5], rotate: [0, 0, 0], scale: [2, 1, 1] });
    expect(trsOfScaleTranslate(composeTRS(mat4Identity(), { translate: [0, 0, 0], rotate: [10, 0, 0], scale: [1, 1, 1] }) as number[])).toBeNull();
  });
});
