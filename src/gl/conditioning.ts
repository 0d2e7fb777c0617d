/**
 * Fitting a float64 scene into the GPU's float32 without changing the image.
 *
 * The solver accepts coordinates up to ±1e150; float32 ends near 3.4e38 and
 * loses its normal numbers below 1.2e-38. Two exact-enough transformations
 * bring every scene into range:
 *
 * 1. Camera space is divided by a power of two s (exact in binary floating
 *    point), so that the mesh's camera-space extent is near 1. Directions
 *    (N, L, V, R) do not change; distances shrink by s, so the attenuation
 *    polynomial c1 + c2·d + c3·d² becomes c1 + (c2·s)·d' + (c3·s²)·d'².
 *    Scenes whose extent lies in [2^-16, 2^16] keep s = 1 and are uploaded
 *    exactly as before.
 * 2. A light farther than 2^20 extents from the mesh is moved towards the
 *    mesh along the same line to 2^20 extents. Across the mesh its direction
 *    then changes by less than 2^-20 rad, and its distance varies by less
 *    than 2^-20 relatively, so f_att is taken as the float64 value at the
 *    mesh's centre: it is uploaded as (1/f_att, 0, 0).
 *
 * Every value uploaded is clamped to ±FLT_MAX, so no uniform is infinite and
 * no product 0·∞ can make a NaN in the shader. What remains out of range
 * (for example an exact normal matrix beyond float32 with re-normalisation
 * switched off) is reported by `fitsFloat32`.
 */
import { attenuation } from '../math/attenuation';

type XYZ = [number, number, number];

/** the largest finite float32 */
export const FLT_MAX = 3.4028234663852886e38;
/** extents in [2^-16, 2^16] are drawn unscaled */
const unscaledRange = 2 ** 16;
/** lights farther than this many extents from the mesh are brought closer */
export const farLight = 2 ** 20;

/** The power of two s by which camera space is divided: 1 unless the extent is far from 1. */
export function cameraScale(extent: number): number {
  if (!(extent > 0) || !Number.isFinite(extent)) return 1;
  if (extent >= 1 / unscaledRange && extent <= unscaledRange) return 1;
  return 2 ** Math.round(Math.log2(extent));
}

/** x clamped to the finite float32 range (NaN becomes 0). */
export function clampFloat32(x: number): number {
  if (!(x === x)) return 0;
  return Math.max(-FLT_MAX, Math.min(FLT_MAX, x));
}

export interface GpuLight {
  /** camera coordinates divided by s */
  position: XYZ;
  /** c1, c2, c3 for distances divided by s */
  attenuation: XYZ;
  /** whether the light was moved closer (and its f_att frozen) */
  moved: boolean;
}

/**
 * One light for the GPU. `position` and `center` (the mesh's bounding-sphere
 * centre) are float64 camera coordinates, `extent` the mesh's camera-space
 * extent, `s` = cameraScale(extent). Writes into and returns `out`.
 */
export function gpuLight(out: GpuLight, position: readonly number[], c: readonly number[], center: readonly number[], extent: number, s: number): GpuLight {
  const dx = position[0] - center[0], dy = position[1] - center[1], dz = position[2] - center[2];
  // |p − center| without overflow for coordinates up to 1e150 (squares stay below 1e300)
  const D = Math.hypot(dx, dy, dz);
  const limit = farLight * Math.max(extent, Number.MIN_VALUE);
  if (D > limit && Number.isFinite(D)) {
    const k = limit / D;
    out.position[0] = clampFloat32((center[0] + dx * k) / s);
    out.position[1] = clampFloat32((center[1] + dy * k) / s);
    out.position[2] = clampFloat32((center[2] + dz * k) / s);
    const f = attenuation(c[0], c[1], c[2], D);
    out.attenuation[0] = f > 0 ? clampFloat32(1 / f) : FLT_MAX;
    out.attenuation[1] = 0;
    out.attenuation[2] = 0;
    out.moved = true;
  } else {
    out.position[0] = clampFloat32(position[0] / s);
    out.position[1] = clampFloat32(position[1] / s);
    out.position[2] = clampFloat32(position[2] / s);
    out.attenuation[0] = clampFloat32(c[0]);
    out.attenuation[1] = clampFloat32(c[1] * s);
    out.attenuation[2] = clampFloat32(c[2] * s * s);
    out.moved = false;
  }
  return out;
}

/** Whether every value is finite once rounded to float32. */
export function fitsFloat32(values: ArrayLike<number>): boolean {
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(Math.fround(values[i]))) return false;
  return true;
}
