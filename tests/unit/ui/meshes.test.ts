import { describe, expect, it } from 'vitest';
import { buildMesh, pointOnMesh } from '../../../src/ui/meshes';
import { presetMeshes, presetState } from '../../../src/ui/state';
import { presets, type PresetName } from '../../../src/scene/presets';

const presetNames = Object.keys(presets) as PresetName[];
import { pickMesh } from '../../../src/mesh/pick';

describe('the preset point on its mesh', () => {
  it('the teapot preset\'s point lies on the teapot, where the scene\'s camera sees it, with a unit normal', () => {
    const s = presetState('shinyThree', null, 'de');
    expect(s.mesh).toBe('teapot');
    const mesh = buildMesh('teapot', s.detail);
    const P = s.point.position, N = s.point.normal;
    // off the unit sphere the preset was written for: on the teapot's body, inside it
    expect(Math.hypot(...P)).toBeLessThan(0.95);
    expect(Math.hypot(...N)).toBeCloseTo(1, 12);
    expect(N[2]).toBeGreaterThan(0.5);
    // the first surface on the line from the scene's eye to P is P itself: the vectors' foot is visible
    const eye = s.camera.eye;
    const dir = [P[0] - eye[0], P[1] - eye[1], P[2] - eye[2]];
    const hit = pickMesh(mesh, eye, dir)!;
    expect(hit).not.toBeNull();
    for (let k = 0; k < 3; k++) expect(hit.position[k]).toBeCloseTo(P[k], 6);
  });

  it('gives the teapot preset the same point at every mesh detail, so the preset menu still recognises it', () => {
    const at3 = presetState('shinyThree', null, 'de');
    for (const detail of [1, 2, 4]) {
      const base = { ...presetState('sphere', null, 'de'), detail };
      const s = presetState('shinyThree', base, 'de');
      expect(s.detail).toBe(detail);
      expect(s.point).toEqual(at3.point);
      expect(s.observer).toEqual(at3.observer);
    }
  });

  it('leaves the points of the other presets where the lecture puts them', () => {
    for (const name of presetNames.filter((n) => presetMeshes[n] !== 'teapot')) {
      expect(presetState(name, null, 'de').point).toEqual(presets[name]().points[0]);
    }
  });

  it('misses cleanly: a line past the mesh, or a normal without direction, gives null', () => {
    const mesh = buildMesh('teapot', 2);
    expect(pointOnMesh(mesh, [5, 5, 1], [0, 0, 1])).toBeNull();
    expect(pointOnMesh(mesh, [0, 0, 1], [0, 0, 0])).toBeNull();
    expect(pointOnMesh(mesh, [0, 0, 1], [NaN, 0, 1])).toBeNull();
    expect(pointOnMesh(mesh, [0, 0, 1], [0, 0, Infinity])).toBeNull();
  });
});
