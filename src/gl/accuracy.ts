/**
 * The GPU image against the float64 reference: every covered pixel of a
 * G-buffer is lit again with `src/math` from the camera-space position and
 * normal the shader used, and the difference is measured in units of 1/255.
 */
import { createPointShading, shade, type CameraLight, type LightingOptions } from '../math/lighting';
import { lookAt, mat4Identity, transformPoint } from '../math/mat4';
import type { GBuffer, RenderOptions, RenderScene } from './renderer';
import { viewedLights } from './renderer';

export interface AccuracyReport {
  /** interior pixels compared (covered, with all 8 neighbours covered) */
  pixels: number;
  /** largest |GPU − reference| over channels and interior pixels, in 1/255 */
  max255: number;
  mean255: number;
  /** pixels of the whole image (not only the interior) with a NaN or infinite channel */
  nonFinite: number;
  worst: { x: number; y: number; gpu: number[]; reference: number[] } | null;
  /** with an 8-bit image of the same view: max |canvas − round(255·clamp(reference))| over interior pixels */
  max8?: number;
}

/** The reference colour of one pixel, the chosen terms only. */
export function referenceSetup(scene: RenderScene, options: RenderOptions) {
  const view = lookAt(mat4Identity(), scene.camera.eye, scene.camera.target, scene.camera.up);
  const lights: CameraLight[] = viewedLights(scene, options).map((l) => ({
    position: transformPoint([0, 0, 0], view, l.position),
    Id: l.Id,
    Is: l.Is,
    attenuation: l.attenuation,
  }));
  const lighting: LightingOptions = { ...scene.options, highlight: options.reflectionModel === 'blinn' ? 'blinn' : 'phong', renormalize: options.renormalize };
  const terms = options.terms;
  const useAmbient = terms === 'full' || terms === 'ambient';
  const useDiffuse = terms !== 'ambient' && terms !== 'specular';
  const useSpecular = terms !== 'ambient' && terms !== 'diffuse';
  const shading = createPointShading(lights.length);
  return { lights, lighting, useAmbient, useDiffuse, useSpecular, shading };
}

export function compareWithReference(g: GBuffer, scene: RenderScene, options: RenderOptions, canvas8?: Uint8Array): AccuracyReport {
  const { lights, lighting, useAmbient, useDiffuse, useSpecular, shading } = referenceSetup(scene, options);
  const { width, height, color, position, normal } = g;
  const k = g.positionScale;
  const covered = (x: number, y: number) => x >= 0 && y >= 0 && x < width && y < height && position[(y * width + x) * 4 + 3] === 1;
  let pixels = 0, sum = 0, max = 0, nonFinite = 0, max8 = 0;
  let worst: AccuracyReport['worst'] = null;
  const P = [0, 0, 0] as [number, number, number];
  const N = [0, 0, 0] as [number, number, number];
  for (let i = 0; i < width * height * 4; i += 4) {
    if (!Number.isFinite(color[i]) || !Number.isFinite(color[i + 1]) || !Number.isFinite(color[i + 2])) nonFinite++;
  }
  for (let y = 1; y < height - 1; y++) {
    for (let x = 1; x < width - 1; x++) {
      let interior = true;
      for (let dy = -1; dy <= 1 && interior; dy++) for (let dx = -1; dx <= 1; dx++) if (!covered(x + dx, y + dy)) { interior = false; break; }
      if (!interior) continue;
      const i = (y * width + x) * 4;
      P[0] = position[i] * k; P[1] = position[i + 1] * k; P[2] = position[i + 2] * k;
      N[0] = normal[i]; N[1] = normal[i + 1]; N[2] = normal[i + 2];
      shade(shading, P, N, scene.ambient, scene.material, lights, lighting);
      const ref = [0, 0, 0];
      for (let c = 0; c < 3; c++) {
        let v = useAmbient ? shading.ambient[c] : 0;
        for (const t of shading.lights) v += (useDiffuse ? t.diffuse[c] : 0) + (useSpecular ? t.specular[c] : 0);
        ref[c] = v;
      }
      pixels++;
      if (canvas8) {
        for (let c = 0; c < 3; c++) {
          const expected = Math.round(255 * Math.min(1, Math.max(0, ref[c])));
          max8 = Math.max(max8, Math.abs(canvas8[i + c] - expected));
        }
      }
      for (let c = 0; c < 3; c++) {
        const e = Math.abs(color[i + c] - ref[c]) * 255;
        const err = Number.isFinite(e) ? e : Infinity;
        sum += err;
        if (err > max || worst === null) {
          if (err > max) max = err;
          if (err >= max) worst = { x, y, gpu: [color[i], color[i + 1], color[i + 2]], reference: ref };
        }
      }
    }
  }
  const report: AccuracyReport = { pixels, max255: max, mean255: pixels ? sum / (pixels * 3) : 0, nonFinite, worst };
  if (canvas8) report.max8 = max8;
  return report;
}
