import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat4 } from 'gl-matrix';
import {
  lookAt, lookAtProblem, mat3TransformVec3, mat4Identity, mat4Invert, mat4Multiply, mat4Transpose,
  normalMatrix, normalMatrixDirection, transformDirection, transformPoint, type Mat4,
} from '../../../src/math/mat4';
import { dot, normalize, subtract, vec3 } from '../../../src/math/vec3';

const diag = (x: number, y: number, z: number): Mat4 => [x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1];

describe("the lecture's normal-transformation example", () => {
  // T = diag(2, 1, 1, 1), V1 = (1,0,0,1), V2 = (0,1,0,1), N = (1,1,0,0)
  const T = diag(2, 1, 1);
  const V1 = transformPoint(vec3(), T, [1, 0, 0]);
  const V2 = transformPoint(vec3(), T, [0, 1, 0]);
  const edge = subtract(vec3(), V2, V1);

  it("moves the vertices to V1' = (2,0,0), V2' = (0,1,0)", () => {
    expect(V1).toEqual([2, 0, 0]);
    expect(V2).toEqual([0, 1, 0]);
  });

  it('T·N = (2,1,0) is not perpendicular to the plane any more', () => {
    const TN = transformDirection(vec3(), T, [1, 1, 0]);
    expect(TN).toEqual([2, 1, 0]);
    expect(dot(TN, edge)).toBe(-3);
  });

  it('(T^T)^-1·N = (0.5,1,0) is', () => {
    const M = new Array<number>(9);
    expect(normalMatrix(M, T)).toBe(2);
    const N2 = mat3TransformVec3(vec3(), M, [1, 1, 0]);
    expect(N2).toEqual([0.5, 1, 0]);
    expect(dot(N2, edge)).toBe(0);
  });

  it('the transpose-then-invert steps agree with the cofactor form', () => {
    const inv = mat4Invert(mat4Identity(), mat4Transpose(mat4Identity(), T))!;
    expect(transformDirection(vec3(), inv, [1, 1, 0])).toEqual([0.5, 1, 0]);
  });
});

describe('normal matrices', () => {
  it('flag a singular matrix by a zero determinant and give zeros', () => {
    const M = new Array<number>(9).fill(7);
    expect(normalMatrix(M, diag(1, 0, 1))).toBe(0);
    expect(M.every((x) => x === 0)).toBe(true);
    expect(normalMatrixDirection(M, diag(1, 0, 1))).toBe(0);
    expect(normalMatrixDirection(M, new Array<number>(16).fill(0))).toBe(0);
  });

  it('keep the outward direction for a mirroring matrix', () => {
    // mirror x: the normal (1,0,0) of the face x = 1 must become (−1,0,0), which
    // is the outward normal of the mirrored face x = −1 (and T·N gives that too)
    const M = new Array<number>(9);
    expect(normalMatrixDirection(M, diag(-1, 1, 1))).toBeLessThan(0);
    const N = mat3TransformVec3(vec3(), M, [1, 0, 0]);
    normalize(N, N);
    expect(N).toEqual([-1, 0, 0]);
    const M2 = new Array<number>(9);
    normalMatrix(M2, diag(-2, 1, 1));
    expect(mat3TransformVec3(vec3(), M2, [1, 0, 0])).toEqual([-0.5, 0, 0]);
  });

  it('stay finite for tiny and huge scales', () => {
    for (const s of [1e-120, 1e-15, 1e15, 1e120]) {
      const M = new Array<number>(9);
      normalMatrixDirection(M, diag(s, 1, 1));
      const N = mat3TransformVec3(vec3(), M, [1, 1, 0]);
      normalize(N, N);
      const expected = vec3();
      normalize(expected, [1 / s, 1, 0]);
      expect(N[0]).toBeCloseTo(expected[0], 14);
      expect(N[1]).toBeCloseTo(expected[1], 14);
    }
  });

  it('keep the normals of extreme but invertible models: diag(1e150, 1e-150, 1), rotated before or after', () => {
    // rotation about z by 30°: R, and R^-T = R
    const c = Math.cos(Math.PI / 6), s = Math.sin(Math.PI / 6);
    const R = [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    const D = diag(1e150, 1e-150, 1);
    const Dinv = [1e-150, 1e150, 1];
    const n = [0.3, 0.5, 0.8];
    const rot = (v: number[]) => [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]];
    const unit = (v: number[]) => { const l = Math.hypot(...v); return v.map((x) => x / l); };
    // (T^T)^-1 n for T = D, R·D and D·R, worked out by hand
    const cases: Array<[string, Mat4, number[]]> = [
      ['D', D, unit(n.map((x, i) => x * Dinv[i]))],
      ['R·D', mat4Multiply(mat4Identity(), R, D), unit(rot(n.map((x, i) => x * Dinv[i])))],
      ['D·R', mat4Multiply(mat4Identity(), D, R), unit(rot(n).map((x, i) => x * Dinv[i]))],
    ];
    for (const [name, T, expected] of cases) {
      const M = new Array<number>(9);
      const det = normalMatrixDirection(M, T);
      expect(det, name).not.toBe(0);
      expect(det, name).toBeGreaterThan(0);
      expect(M.every((x) => Number.isFinite(x) && Math.abs(x) <= 1), name).toBe(true);
      const N = unit(Array.from(mat3TransformVec3(vec3(), M, n as unknown as Parameters<typeof mat3TransformVec3>[2])));
      for (let i = 0; i < 3; i++) expect(N[i], `${name}[${i}]`).toBeCloseTo(expected[i], 12);
    }
  });

  it('normalMatrixDirection is a positive multiple of (T^T)^-1 (property)', () => {
    const entry = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 100);
    fc.assert(
      fc.property(fc.array(entry, { minLength: 9, maxLength: 9 }), (a) => {
        const T = [a[0], a[1], a[2], 0, a[3], a[4], a[5], 0, a[6], a[7], a[8], 0, 1, 2, 3, 1];
        const exact = new Array<number>(9);
        const det = normalMatrix(exact, T);
        fc.pre(Math.abs(det) > 1e-3);
        const dir = new Array<number>(9);
        normalMatrixDirection(dir, T);
        let k = 0;
        for (let i = 1; i < 9; i++) if (Math.abs(exact[i]) > Math.abs(exact[k])) k = i;
        const ratio = dir[k] / exact[k];
        expect(ratio).toBeGreaterThan(0);
        for (let i = 0; i < 9; i++) expect(Math.abs(dir[i] - ratio * exact[i])).toBeLessThan(1e-9 * Math.max(1, Math.abs(dir[i])));
      }),
      { seed: 3, numRuns: 1000 },
    );
  });
});

describe('mat4', () => {
  it('multiply and invert agree with gl-matrix', () => {
    const a = mat4.fromValues(2, 0.5, 0, 0, -1, 3, 0.25, 0, 0, 1, 1, 0, 4, -2, 7, 1);
    const b = mat4.fromValues(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1);
    const ours = mat4Multiply(mat4Identity(), Array.from(a), Array.from(b));
    const theirs = mat4.multiply(mat4.create(), a, b);
    for (let i = 0; i < 16; i++) expect(ours[i]).toBeCloseTo(theirs[i], 5);
    const inv = mat4Invert(mat4Identity(), ours)!;
    const id = mat4Multiply(mat4Identity(), inv, ours);
    for (let i = 0; i < 16; i++) expect(id[i]).toBeCloseTo(i % 5 === 0 ? 1 : 0, 12);
    expect(mat4Invert(mat4Identity(), diag(1, 0, 1))).toBeNull();
  });

  it('multiply works in place', () => {
    const a = diag(2, 3, 4);
    mat4Multiply(a, a, a);
    expect(a).toEqual(diag(4, 9, 16));
  });

  it('lookAt matches gl-matrix and puts the eye at the origin looking down −z', () => {
    const eye = [3, 2, 5] as [number, number, number];
    const target = [0, 1, 0] as [number, number, number];
    const up = [0, 1, 0] as [number, number, number];
    const ours = lookAt(mat4Identity(), eye, target, up);
    const theirs = mat4.lookAt(mat4.create(), eye, target, up);
    for (let i = 0; i < 16; i++) expect(ours[i]).toBeCloseTo(theirs[i], 5);
    const e = transformPoint(vec3(), ours, eye);
    for (const x of e) expect(Math.abs(x)).toBeLessThan(1e-15);
    const t = transformPoint(vec3(), ours, target);
    expect(t[0]).toBeCloseTo(0, 15);
    expect(t[1]).toBeCloseTo(0, 15);
    expect(t[2]).toBeLessThan(0);
  });

  it('lookAtProblem names degenerate cameras, and lookAt then gives the identity', () => {
    expect(lookAtProblem([1, 1, 1], [1, 1, 1], [0, 1, 0])).toBe('eye-equals-target');
    expect(lookAtProblem([0, 0, 5], [0, 0, 0], [0, 0, 0])).toBe('up-zero');
    expect(lookAtProblem([0, 0, 5], [0, 0, 0], [0, 0, -3])).toBe('up-parallel');
    expect(lookAtProblem([0, 0, 5], [0, 0, 0], [0, 1, 0])).toBeNull();
    expect(lookAt(new Array<number>(16).fill(3), [1, 1, 1], [1, 1, 1], [0, 1, 0])).toEqual(mat4Identity());
  });
});

describe('objectNormalFromWorld', () => {
  it('undoes the normal matrix: (M^T)^-1 · (M^T · N) points along N', async () => {
    const { objectNormalFromWorld } = await import('../../../src/math/mat4');
    const M = [2, 0.5, 0, 0, -1, 3, 0.25, 0, 0, 1, -1, 0, 4, -2, 7, 1];
    const N = [0.3, -0.5, 0.8];
    const n = objectNormalFromWorld(vec3(), M, N as [number, number, number]);
    const nm = new Array<number>(9);
    normalMatrix(nm, M);
    const back = mat3TransformVec3(vec3(), nm, n);
    for (let i = 0; i < 3; i++) expect(back[i]).toBeCloseTo(N[i], 12);
  });
});
