import { describe, expect, it } from 'vitest';
import { attenuation } from '../../../src/math/attenuation';
import { cameraLights, gradeImages, passTolerance255, type LabImages } from '../../../src/lesson/shader-grading';
import { stages } from '../../../src/lesson/shader-stages';

const stage = stages.find((s) => s.id === 'diffuse')!;

/** A sphere of radius 1 at (0, 0, −4) in camera coordinates, seen head on: P, N and the object normal per pixel. */
function sphereImages(n: number): LabImages {
  const size = n * n * 4;
  const img: LabImages = { width: n, height: n, color: new Float32Array(size), position: new Float32Array(size), normal: new Float32Array(size), object: new Float32Array(size) };
  for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) {
    const u = ((x + 0.5) / n) * 2 - 1, v = ((y + 0.5) / n) * 2 - 1;
    if (u * u + v * v > 0.9) continue;
    const N = [u, v, Math.sqrt(1 - u * u - v * v)];
    const o = (y * n + x) * 4;
    img.position.set([N[0], N[1], N[2] - 4, 1], o);
    img.normal.set([...N, 1], o);
    img.object.set([...N, 1], o);
  }
  return img;
}

/** The diffuse stage as a student writes it with L reversed (normalize(P − p_L)), in float64. */
function reversedL(img: LabImages): void {
  const s = stage.scene;
  const lights = cameraLights(stage);
  for (let p = 0; p < img.width * img.height; p++) {
    if (img.position[p * 4 + 3] !== 1) continue;
    const P = [0, 1, 2].map((c) => img.position[p * 4 + c]), N = [0, 1, 2].map((c) => img.normal[p * 4 + c]);
    for (let c = 0; c < 3; c++) img.color[p * 4 + c] = s.ambient[c] * s.ka[c];
    for (const l of lights) {
      const toL = [0, 1, 2].map((c) => P[c] - l.position[c]);
      const d = Math.hypot(...toL);
      const NdotL = (N[0] * toL[0] + N[1] * toL[1] + N[2] * toL[2]) / d;
      const f = attenuation(l.attenuation[0], l.attenuation[1], l.attenuation[2], d);
      for (let c = 0; c < 3; c++) img.color[p * 4 + c] += f * l.Id[c] * s.kd[c] * Math.max(0, NdotL);
    }
  }
}

describe('gradeImages: the shader lab grades against the float64 equation at the GPU\'s own P and N', () => {
  it('passes the reference itself, over the interior pixels only', () => {
    const img = sphereImages(24);
    const reference = gradeImages(img, stage).reference;
    for (let p = 0; p < 24 * 24; p++) for (let c = 0; c < 3; c++) img.color[p * 4 + c] = reference[p * 3 + c];
    const g = gradeImages(img, stage);
    expect(g.passed).toBe(true);
    expect(g.max255).toBeLessThan(1e-3);
    expect(g.within).toBe(1);
    expect(g.hints).toEqual([]);
    // the border of the disc (pixels with an uncovered neighbour) is not graded
    let covered = 0;
    for (let p = 0; p < 24 * 24; p++) if (img.position[p * 4 + 3] === 1) covered++;
    expect(g.pixels).toBeGreaterThan(0);
    expect(g.pixels).toBeLessThan(covered);
  });

  it('fails a pixel off by 2/255 and says how far; a NaN pixel is counted and named', () => {
    const img = sphereImages(24);
    const reference = gradeImages(img, stage).reference;
    for (let p = 0; p < 24 * 24; p++) for (let c = 0; c < 3; c++) img.color[p * 4 + c] = reference[p * 3 + c];
    const centre = (12 * 24 + 12) * 4;
    img.color[centre] += 2 / 255;
    const off = gradeImages(img, stage);
    expect(off.passed).toBe(false);
    expect(off.max255).toBeCloseTo(2, 3);
    expect(off.max255).toBeGreaterThan(passTolerance255);
    img.color[centre] = NaN;
    const nan = gradeImages(img, stage);
    expect(nan.nonFinite).toBe(1);
    expect(nan.hints).toContain('lab.hint.nan');
  });

  it('recognises the mistake: L pointing from the light to the point', () => {
    const img = sphereImages(32);
    reversedL(img);
    const g = gradeImages(img, stage);
    expect(g.passed).toBe(false);
    expect(g.hints).toEqual(['lab.hint.reversedL']);
  });
});
