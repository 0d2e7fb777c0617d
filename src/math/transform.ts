/**
 * Model matrices from translate, rotate and scale, in float64:
 * M = T · Rz · Ry · Rx · S (scale first, then rotate about x, y, z, then move).
 */
import type { Mat4 } from './mat4';

export interface TRS {
  translate: [number, number, number];
  /** degrees about x, y, z */
  rotate: [number, number, number];
  scale: [number, number, number];
}

export const identityTRS: Readonly<TRS> = { translate: [0, 0, 0], rotate: [0, 0, 0], scale: [1, 1, 1] };

export function composeTRS(out: Mat4, trs: TRS): Mat4 {
  const [ax, ay, az] = trs.rotate.map((d) => (d * Math.PI) / 180);
  const cx = Math.cos(ax), sx = Math.sin(ax), cy = Math.cos(ay), sy = Math.sin(ay), cz = Math.cos(az), sz = Math.sin(az);
  // R = Rz · Ry · Rx, row r column c
  const r = [
    [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
    [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
    [-sy, cy * sx, cy * cx],
  ];
  const [kx, ky, kz] = trs.scale;
  for (let c = 0; c < 3; c++) {
    const k = c === 0 ? kx : c === 1 ? ky : kz;
    for (let row = 0; row < 3; row++) out[c * 4 + row] = r[row][c] * k + 0; // + 0 turns −0 into 0
    out[c * 4 + 3] = 0;
  }
  out[12] = trs.translate[0];
  out[13] = trs.translate[1];
  out[14] = trs.translate[2];
  out[15] = 1;
  return out;
}

/** The TRS of a matrix made of scale and translation only (no rotation), else null. */
export function trsOfScaleTranslate(m: readonly number[]): TRS | null {
  const offDiagonal = [1, 2, 3, 4, 6, 7, 8, 9, 11];
  if (offDiagonal.some((i) => m[i] !== 0) || m[15] !== 1) return null;
  return { translate: [m[12], m[13], m[14]], rotate: [0, 0, 0], scale: [m[0], m[5], m[10]] };
}
