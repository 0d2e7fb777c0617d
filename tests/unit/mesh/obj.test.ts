import { describe, expect, it } from 'vitest';
import { fitToUnitSphere, parseObj } from '../../../src/mesh/obj';

const quad = `# a unit square in the xy plane
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vn 0 0 1
f 1//1 2//1 3//1 4//1
`;

function problems(text: string): string[] {
  const r = parseObj(text);
  return r.ok ? [] : r.problems.map((p) => `line ${p.line}: ${p.message}`);
}

describe('parseObj', () => {
  it('reads positions, normals and a quad, fan-triangulated', () => {
    const r = parseObj(quad);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.triangles).toBe(2);
    expect(r.computedNormals).toBe(false);
    expect(Array.from(r.mesh.indices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(Array.from(r.mesh.normals.slice(0, 3))).toEqual([0, 0, 1]);
  });

  it('computes normals when the file has none, following the winding', () => {
    const r = parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -1\nf 1 2 3\nf 1 4 3\n');
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.computedNormals).toBe(true);
    // vertex 3 (0,1,0) is shared by a face with normal +z and one with normal +x
    const n = Array.from(r.mesh.normals.slice(6, 9));
    expect(n[0]).toBeCloseTo(Math.SQRT1_2, 6);
    expect(n[2]).toBeCloseTo(Math.SQRT1_2, 6);
    expect(Array.from(r.mesh.normals.slice(0, 3)).map((x) => +x.toFixed(6))).toEqual([0.707107, 0, 0.707107]);
  });

  it('accepts every index form, negative indices, and skips other statements', () => {
    const text = 'o thing\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng g1\nusemtl m\ns off\nf 1/1 2/1/1 -1//-1\nl 1 2\n';
    const r = parseObj(text);
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.triangles).toBe(1);
  });

  it('names the line of an out-of-range, zero or malformed index', () => {
    expect(problems('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n')).toEqual(['line 4: face vertex "4": vertex index 4 is out of range (1 to 3, or -1 to -3)']);
    expect(problems('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n')).toEqual(['line 4: face vertex "0": vertex indices start at 1, got 0']);
    expect(problems('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n')).toEqual(['line 4: face vertex "x": vertex index "x" is not a whole number']);
    expect(problems('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//2 2 3\n')[0]).toMatch(/^line 4: face vertex "1\/\/2": normal index 2 is out of range \(no normals defined yet\)/);
    expect(problems('v 0 0 0\nv 1 0 0\nf 1 2\n')).toEqual(['line 3: a face needs at least 3 vertices, got 2']);
  });

  it('rejects NaN and infinite coordinates and non-numbers', () => {
    expect(problems('v 0 nan 0\n')).toEqual(['line 1: "v" has a coordinate that is not finite: "0 nan 0"']);
    expect(problems('v 0 0 1e999\n')).toEqual(['line 1: "v" has a coordinate that is not finite: "0 0 1e999"']);
    expect(problems('v 0 0 inf\n')).toEqual(['line 1: "v" has a coordinate that is not finite: "0 0 inf"']);
    expect(problems('v 0 zero 0\n')).toEqual(['line 1: "v" needs 3 numbers, got "0 zero 0"']);
    // found by the fuzzer: finite in float64, but infinite once stored as float32 for the GPU
    expect(problems('v -3.4028235677973366e+38 0 0\n')).toEqual(['line 1: "v" has a coordinate beyond ±1e+30 (the GPU\'s float32 range): "-3.4028235677973366e+38 0 0"']);
    expect(problems('vn 0 0\n')).toEqual(['line 1: "vn" needs 3 numbers, got 2']);
  });

  it('rejects zero-area faces with their line', () => {
    expect(problems('v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 1 2 3\n')).toEqual([
      'line 6: the face has zero area (its vertices lie on one line or coincide)',
    ]);
  });

  it('recognises files that are not OBJ', () => {
    expect(problems('')[0]).toMatch(/no vertices/);
    expect(problems('{"ambient": [1, 2, 3]}\n')).toEqual(['line 1: unknown statement "{"ambient":"']);
    expect(problems('hello\nworld\nthis\nis\nnot obj\n')[0]).toMatch(/does not look like an OBJ file/);
    expect(problems('v 0 0 0\x00\x01')).toEqual(['line 1: this is a binary file, not a text OBJ file']);
    expect(problems('v 0 0 0\nv 1 0 0\n')).toEqual(['line 3: no faces ("f" lines) found']);
  });

  it('stops at the triangle limit', () => {
    const r = parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\nf 1 2 3\n', 2);
    expect(!r.ok && r.problems[0]).toEqual({ line: 6, message: 'the mesh has more than 2 triangles (the limit)' });
  });

  it('lists at most 20 problems', () => {
    const r = parseObj('v 0 0 x\n'.repeat(100));
    expect(!r.ok && r.problems.length).toBe(20);
  });
});

describe('fitToUnitSphere', () => {
  it('centres and scales to radius 1', () => {
    const r = parseObj(quad);
    if (!r.ok) throw new Error('quad');
    const m = fitToUnitSphere(r.mesh);
    expect(Array.from(m.positions.slice(0, 3)).map((x) => +x.toFixed(6))).toEqual([-0.707107, -0.707107, 0]);
  });
});

describe('one polygon with very many corners', () => {
  it('a convex face of 200 000 vertices is fan-triangulated without recursion or argument spreading', () => {
    const n = 200_000;
    const lines: string[] = [];
    for (let i = 0; i < n; i++) lines.push(`v ${Math.cos((2 * Math.PI * i) / n)} ${Math.sin((2 * Math.PI * i) / n)} 0`);
    const face = ['f'];
    for (let i = 1; i <= n; i++) face.push(String(i));
    lines.push(face.join(' '));
    const r = parseObj(lines.join('\n'));
    expect(r.ok).toBe(true);
    if (r.ok) {
      expect(r.triangles).toBe(n - 2);
      const fitted = fitToUnitSphere(r.mesh);
      expect(fitted.positions.every(Number.isFinite)).toBe(true);
    }
  });
});

describe('coordinates beyond float32, conditioned in float64', () => {
  // a tetrahedron-like pair of faces, written at different scales and offsets
  const shape = (k: number, offset: number) => {
    const v = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, -1]].map((p) => `v ${p.map((x) => offset + x * k).join(' ')}`);
    return `${v.join('\n')}\nf 1 2 3\nf 1 4 3\n`;
  };
  const unit = parseObj(shape(1, 0));
  if (!unit.ok) throw new Error('shape');

  for (const [name, k, offset] of [['tiny (1e-50)', 1e-50, 0], ['huge (1e25)', 1e25, 0], ['1e8 away from the origin', 1, 1e8], ['1e-45 in size, 1e-40 away', 1e-45, 1e-40]] as const) {
    it(`${name}: the same shape and normals as at scale 1, and the fit reported`, () => {
      const r = parseObj(shape(k, offset));
      expect(r.ok, JSON.stringify(r)).toBe(true);
      if (!r.ok) return;
      for (let i = 0; i < unit.mesh.positions.length; i++) expect(r.mesh.positions[i]).toBeCloseTo(unit.mesh.positions[i], 6);
      for (let i = 0; i < unit.mesh.normals.length; i++) expect(r.mesh.normals[i]).toBeCloseTo(unit.mesh.normals[i], 6);
      // p_file = center + p / scale
      expect(Math.abs(r.fit.center[0] + r.mesh.positions[3] / r.fit.scale - (offset + k)) / (Math.abs(offset) + k)).toBeLessThan(1e-6);
    });
  }

  it('the mesh comes with its bounding sphere at the origin, radius 1', () => {
    const r = parseObj(shape(3, 7));
    if (!r.ok) throw new Error('shape');
    let far = 0;
    for (let i = 0; i < r.mesh.positions.length; i += 3) far = Math.max(far, Math.hypot(r.mesh.positions[i], r.mesh.positions[i + 1], r.mesh.positions[i + 2]));
    expect(far).toBeCloseTo(1, 6);
  });
});
