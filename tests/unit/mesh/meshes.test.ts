import { describe, expect, it } from 'vitest';
import { icoSphere, uvSphere } from '../../../src/mesh/sphere';
import { cube, plane, torus } from '../../../src/mesh/shapes';
import { flatMeshData } from '../../../src/gl/geometry';
import type { Mesh } from '../../../src/mesh/types';

const meshes: Record<string, () => Mesh> = {
  'uv sphere': () => uvSphere(24, 12),
  icosphere: () => icoSphere(2),
  torus: () => torus(1, 0.4, 24, 12),
  cube: () => cube(1),
  plane: () => plane(1, 4),
};

describe.each(Object.entries(meshes))('%s', (_, make) => {
  const mesh = make();

  it('has valid indices and finite data', () => {
    const n = mesh.positions.length / 3;
    expect(mesh.normals.length).toBe(mesh.positions.length);
    expect(mesh.indices.length % 3).toBe(0);
    for (const i of mesh.indices) expect(i).toBeLessThan(n);
    for (const x of mesh.positions) expect(Number.isFinite(x)).toBe(true);
  });

  it('winds every triangle counter-clockwise seen from the side its normals point to', () => {
    const p = mesh.positions, nrm = mesh.normals;
    for (let t = 0; t < mesh.indices.length; t += 3) {
      const [a, b, c] = [mesh.indices[t] * 3, mesh.indices[t + 1] * 3, mesh.indices[t + 2] * 3];
      const e1 = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
      const e2 = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
      const g = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const len = Math.hypot(g[0], g[1], g[2]);
      expect(len).toBeGreaterThan(0); // no zero-area triangles
      const vn = [nrm[a] + nrm[b] + nrm[c], nrm[a + 1] + nrm[b + 1] + nrm[c + 1], nrm[a + 2] + nrm[b + 2] + nrm[c + 2]];
      expect(g[0] * vn[0] + g[1] * vn[1] + g[2] * vn[2]).toBeGreaterThan(0);
    }
  });

  it('flat data carries the face normal and centre on all three vertices', () => {
    const f = flatMeshData(mesh);
    expect(f.positions.length).toBe(mesh.indices.length * 3);
    for (let v = 0; v < f.normals.length; v += 9) {
      for (let k = 0; k < 3; k++) {
        expect(f.normals[v + 3 + k]).toBe(f.normals[v + k]);
        expect(f.centers[v + 6 + k]).toBe(f.centers[v + k]);
        expect(f.centers[v + k]).toBeCloseTo((f.positions[v + k] + f.positions[v + 3 + k] + f.positions[v + 6 + k]) / 3, 6);
      }
    }
  });
});

describe('spheres', () => {
  it('have unit normals equal to the position direction', () => {
    for (const m of [uvSphere(16, 8, 2), icoSphere(1, 2)]) {
      for (let i = 0; i < m.positions.length; i += 3) {
        expect(Math.hypot(m.normals[i], m.normals[i + 1], m.normals[i + 2])).toBeCloseTo(1, 6);
        expect(m.positions[i] / 2).toBeCloseTo(m.normals[i], 6);
      }
    }
  });
});

describe('teapot', () => {
  it('tessellates all 32 patches with unit normals, consistent winding and outward normals', async () => {
    const { teapot } = await import('../../../src/mesh/teapot');
    const m = teapot(6);
    expect(m.positions.length / 3).toBe(32 * 49);
    for (let i = 0; i < m.normals.length; i += 3) expect(Math.hypot(m.normals[i], m.normals[i + 1], m.normals[i + 2])).toBeCloseTo(1, 5);
    const p = m.positions, nrm = m.normals;
    for (let t = 0; t < m.indices.length; t += 3) {
      const [a, b, c] = [m.indices[t] * 3, m.indices[t + 1] * 3, m.indices[t + 2] * 3];
      const e1 = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
      const e2 = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
      const g = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const vn = [0, 1, 2].map((k) => nrm[a + k] + nrm[b + k] + nrm[c + k]);
      expect(g[0] * vn[0] + g[1] * vn[1] + g[2] * vn[2]).toBeGreaterThan(0);
    }
    // the lid's top points up, the body's widest ring points away from the axis
    let top = 0;
    for (let i = 1; i < p.length; i += 3) if (p[i] > p[top * 3 + 1]) top = (i - 1) / 3;
    expect(nrm[top * 3 + 1]).toBeGreaterThan(0.9);
    let widest = 0;
    for (let i = 0; i < 12 * 49 * 3; i += 3) if (Math.hypot(p[i], p[i + 2]) > Math.hypot(p[widest * 3], p[widest * 3 + 2])) widest = i / 3;
    const radial = (nrm[widest * 3] * p[widest * 3] + nrm[widest * 3 + 2] * p[widest * 3 + 2]) / Math.hypot(p[widest * 3], p[widest * 3 + 2]);
    expect(radial).toBeGreaterThan(0.9);
  });
});

describe('isClosed', () => {
  it('knows closed meshes (seams included) from open ones', async () => {
    const { isClosed } = await import('../../../src/mesh/types');
    expect(isClosed(uvSphere(16, 8))).toBe(true);
    expect(isClosed(icoSphere(1))).toBe(true);
    expect(isClosed(torus(1, 0.4, 12, 6))).toBe(true);
    expect(isClosed(cube(1))).toBe(true);
    expect(isClosed(plane(1, 4))).toBe(false);
  });
});
