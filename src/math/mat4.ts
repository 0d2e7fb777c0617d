/**
 * Float64 4×4 and 3×3 matrices, column-major as in gl-matrix and WebGL:
 * element (row r, column c) of a 4×4 matrix is m[c * 4 + r].
 * Functions write into `out` and return it; `out` may alias an input.
 */
import { cross, dot, normalize, subtract, type ReadonlyVec3, type Vec3 } from './vec3';

export type Mat4 = number[] | Float64Array;
export type ReadonlyMat4 = readonly number[] | Readonly<Float64Array>;
export type Mat3 = number[] | Float64Array;
export type ReadonlyMat3 = readonly number[] | Readonly<Float64Array>;

export function mat4Identity(out: Mat4 = new Array<number>(16)): Mat4 {
  for (let i = 0; i < 16; i++) out[i] = i % 5 === 0 ? 1 : 0;
  return out;
}

/** out = a · b */
export function mat4Multiply(out: Mat4, a: ReadonlyMat4, b: ReadonlyMat4): Mat4 {
  const r = tmp16;
  for (let c = 0; c < 4; c++) {
    const b0 = b[c * 4], b1 = b[c * 4 + 1], b2 = b[c * 4 + 2], b3 = b[c * 4 + 3];
    for (let row = 0; row < 4; row++) {
      r[c * 4 + row] = a[row] * b0 + a[4 + row] * b1 + a[8 + row] * b2 + a[12 + row] * b3;
    }
  }
  for (let i = 0; i < 16; i++) out[i] = r[i];
  return out;
}
const tmp16 = new Float64Array(16);

export function mat4Transpose(out: Mat4, a: ReadonlyMat4): Mat4 {
  const r = tmp16;
  for (let c = 0; c < 4; c++) for (let row = 0; row < 4; row++) r[row * 4 + c] = a[c * 4 + row];
  for (let i = 0; i < 16; i++) out[i] = r[i];
  return out;
}

/** out = m · (p, 1), dropping w (m is affine). */
export function transformPoint(out: Vec3, m: ReadonlyMat4, p: ReadonlyVec3): Vec3 {
  const x = p[0], y = p[1], z = p[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z + m[12];
  out[1] = m[1] * x + m[5] * y + m[9] * z + m[13];
  out[2] = m[2] * x + m[6] * y + m[10] * z + m[14];
  return out;
}

/** out = m · (v, 0): a direction, ignoring translation. */
export function transformDirection(out: Vec3, m: ReadonlyMat4, v: ReadonlyVec3): Vec3 {
  const x = v[0], y = v[1], z = v[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/**
 * out = M^T · v for the upper 3×3 of M. Two readings: the object-space
 * normal that M's normal matrix (M^T)^-1 turns back into a multiple of the
 * world normal v (objectNormalFromWorld), and for a rigid M (View) the
 * inverse of M on directions.
 */
export function transformDirectionTransposed(out: Vec3, m: ReadonlyMat4, v: ReadonlyVec3): Vec3 {
  const x = v[0], y = v[1], z = v[2];
  out[0] = m[0] * x + m[1] * y + m[2] * z;
  out[1] = m[4] * x + m[5] * y + m[6] * z;
  out[2] = m[8] * x + m[9] * y + m[10] * z;
  return out;
}

/** The object-space normal that M's normal matrix (M^T)^-1 turns back into a multiple of the world normal v: M^T · v. */
export const objectNormalFromWorld = transformDirectionTransposed;

/** out = m · v for a column-major 3×3 matrix. */
export function mat3TransformVec3(out: Vec3, m: ReadonlyMat3, v: ReadonlyVec3): Vec3 {
  const x = v[0], y = v[1], z = v[2];
  out[0] = m[0] * x + m[3] * y + m[6] * z;
  out[1] = m[1] * x + m[4] * y + m[7] * z;
  out[2] = m[2] * x + m[5] * y + m[8] * z;
  return out;
}

/**
 * Why a camera cannot be built from (eye, target, up), or null when it can:
 * eye = target gives no view direction, and an up vector that is zero or
 * parallel to the view direction gives no "right" axis.
 */
export function lookAtProblem(eye: ReadonlyVec3, target: ReadonlyVec3, up: ReadonlyVec3): 'eye-equals-target' | 'up-zero' | 'up-parallel' | null {
  const z: Vec3 = [0, 0, 0];
  const x: Vec3 = [0, 0, 0];
  const u: Vec3 = [0, 0, 0];
  if (!(normalize(z, subtract(z, eye, target)) > 0)) return 'eye-equals-target';
  if (!(normalize(u, up) > 0)) return 'up-zero';
  // |cross| = sin of the angle between two unit vectors
  if (Math.hypot(...cross(x, u, z)) < 1e-9) return 'up-parallel';
  return null;
}

/**
 * The view matrix of a camera at `eye` looking at `target`, as gl-matrix's
 * mat4.lookAt: camera coordinates have the eye at the origin, looking down −z,
 * y up. For a degenerate camera (see lookAtProblem) out becomes the identity.
 */
export function lookAt(out: Mat4, eye: ReadonlyVec3, target: ReadonlyVec3, up: ReadonlyVec3): Mat4 {
  const z: Vec3 = [0, 0, 0];
  const x: Vec3 = [0, 0, 0];
  const y: Vec3 = [0, 0, 0];
  if (lookAtProblem(eye, target, up) !== null) return mat4Identity(out);
  normalize(z, subtract(z, eye, target));
  normalize(x, cross(x, up, z));
  cross(y, z, x);
  out[0] = x[0]; out[1] = y[0]; out[2] = z[0]; out[3] = 0;
  out[4] = x[1]; out[5] = y[1]; out[6] = z[1]; out[7] = 0;
  out[8] = x[2]; out[9] = y[2]; out[10] = z[2]; out[11] = 0;
  out[12] = -dot(x, eye); out[13] = -dot(y, eye); out[14] = -dot(z, eye); out[15] = 1;
  return out;
}

/** Upper-left 3×3 of a 4×4 matrix (column-major). */
export function mat3FromMat4(out: Mat3, m: ReadonlyMat4): Mat3 {
  out[0] = m[0]; out[1] = m[1]; out[2] = m[2];
  out[3] = m[4]; out[4] = m[5]; out[5] = m[6];
  out[6] = m[8]; out[7] = m[9]; out[8] = m[10];
  return out;
}

export function mat3Determinant(a: ReadonlyMat3): number {
  return (
    a[0] * (a[4] * a[8] - a[7] * a[5]) -
    a[3] * (a[1] * a[8] - a[7] * a[2]) +
    a[6] * (a[1] * a[5] - a[4] * a[2])
  );
}

/** Cofactor matrix of a 3×3 (column-major): C_rc = (−1)^(r+c) · minor_rc. out may alias a. */
export function mat3Cofactor(out: Mat3, a: ReadonlyMat3): Mat3 {
  const a00 = a[0], a10 = a[1], a20 = a[2];
  const a01 = a[3], a11 = a[4], a21 = a[5];
  const a02 = a[6], a12 = a[7], a22 = a[8];
  out[0] = a11 * a22 - a12 * a21; // C00
  out[1] = a02 * a21 - a01 * a22; // C10
  out[2] = a01 * a12 - a02 * a11; // C20
  out[3] = a12 * a20 - a10 * a22; // C01
  out[4] = a00 * a22 - a02 * a20; // C11
  out[5] = a02 * a10 - a00 * a12; // C21
  out[6] = a10 * a21 - a11 * a20; // C02
  out[7] = a01 * a20 - a00 * a21; // C12
  out[8] = a00 * a11 - a01 * a10; // C22
  return out;
}

const tmp9 = new Float64Array(9);

/**
 * The normal matrix (T^T)^-1 of the upper 3×3 of T (usually Model·View),
 * exactly as the lecture defines it. Returns the determinant of that 3×3;
 * when it is 0 (singular: no inverse) or not finite, out is all zeros.
 */
export function normalMatrix(out: Mat3, T: ReadonlyMat4): number {
  const a = mat3FromMat4(tmp9, T);
  const det = mat3Determinant(a);
  if (det === 0 || !Number.isFinite(det)) {
    for (let i = 0; i < 9; i++) out[i] = 0;
    return Number.isFinite(det) ? 0 : NaN;
  }
  // (A^T)^-1 = cof(A) / det(A)
  mat3Cofactor(out, a);
  for (let i = 0; i < 9; i++) out[i] /= det;
  return det;
}

/**
 * (T^T)^-1 with its length, for normals that are not normalised afterwards
 * (the pitfall). Where det(T) under- or overflows float64 only the direction
 * can be had: then a positive multiple, as normalMatrixDirection. Returns
 * false when T has no inverse at all (out is then 0).
 */
export function normalMatrixWithLength(out: Mat3, T: ReadonlyMat4): boolean {
  const det = normalMatrix(out, T);
  if (det !== 0 && Number.isFinite(det)) return true;
  const d = normalMatrixDirection(out, T);
  return d !== 0 && Number.isFinite(d);
}

/** The power of two nearest above |x| (exact to divide by), or 0 for 0. */
function pow2Above(x: number): number {
  if (x === 0) return 0;
  return 2 ** Math.ceil(Math.log2(x));
}

const rowScale = new Float64Array(3);
const colScale = new Float64Array(3);

/**
 * A positive multiple of the normal matrix (T^T)^-1, safe for lighting.
 * The 3×3 A of T is equilibrated first, A = D_r · B · D_c, with D_r and D_c
 * diagonal powers of two that bring every row and column of B to about 1;
 * then (A^T)^-1 = D_r^-1 · (B^T)^-1 · D_c^-1, and (B^T)^-1 is cof(B)/det(B).
 * So a model like diag(1e150, 1e-150, 1) (determinant 1) or a rotation of it
 * keeps its normals, where one common scale would underflow det to 0. The
 * result is divided by its largest entry (no entry above 1, so float32 can
 * take it) and signed by det (mirroring T keeps outward normals outward).
 * Returns det(B): 0 means T is singular (flag `degenerate-normal`).
 */
export function normalMatrixDirection(out: Mat3, T: ReadonlyMat4): number {
  const a = mat3FromMat4(tmp9, T);
  const zero = (det: number) => {
    for (let i = 0; i < 9; i++) out[i] = 0;
    return det;
  };
  if (!a.every(Number.isFinite)) return zero(NaN);
  // rows (r) then columns (c) of the column-major a[c * 3 + r]
  for (let r = 0; r < 3; r++) {
    rowScale[r] = pow2Above(Math.max(Math.abs(a[r]), Math.abs(a[3 + r]), Math.abs(a[6 + r])));
    if (rowScale[r] === 0) return zero(0);
    for (let c = 0; c < 3; c++) a[c * 3 + r] /= rowScale[r];
  }
  for (let c = 0; c < 3; c++) {
    colScale[c] = pow2Above(Math.max(Math.abs(a[c * 3]), Math.abs(a[c * 3 + 1]), Math.abs(a[c * 3 + 2])));
    if (colScale[c] === 0) return zero(0);
    for (let r = 0; r < 3; r++) a[c * 3 + r] /= colScale[c];
  }
  const det = mat3Determinant(a);
  if (det === 0 || !Number.isFinite(det)) return zero(det === 0 ? 0 : NaN);
  mat3Cofactor(out, a);
  // D_r^-1 · cof(B) · D_c^-1: entry (r, c) divided by rowScale[r], then by colScale[c] (two exact
  // divisions by powers of two; their product could over- or underflow)
  let m = 0;
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) {
      out[c * 3 + r] = out[c * 3 + r] / rowScale[r] / colScale[c];
      m = Math.max(m, Math.abs(out[c * 3 + r]));
    }
  }
  if (!(m > 0) || !Number.isFinite(m)) return zero(0);
  const k = (det < 0 ? -1 : 1) / m;
  for (let i = 0; i < 9; i++) out[i] *= k;
  return det;
}

/** General 4×4 inverse; returns null (out untouched) when the matrix is singular. */
export function mat4Invert(out: Mat4, a: ReadonlyMat4): Mat4 | null {
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  const b00 = a00 * a11 - a01 * a10;
  const b01 = a00 * a12 - a02 * a10;
  const b02 = a00 * a13 - a03 * a10;
  const b03 = a01 * a12 - a02 * a11;
  const b04 = a01 * a13 - a03 * a11;
  const b05 = a02 * a13 - a03 * a12;
  const b06 = a20 * a31 - a21 * a30;
  const b07 = a20 * a32 - a22 * a30;
  const b08 = a20 * a33 - a23 * a30;
  const b09 = a21 * a32 - a22 * a31;
  const b10 = a21 * a33 - a23 * a31;
  const b11 = a22 * a33 - a23 * a32;
  const det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (det === 0 || !Number.isFinite(det)) return null;
  const inv = 1 / det;
  out[0] = (a11 * b11 - a12 * b10 + a13 * b09) * inv;
  out[1] = (a02 * b10 - a01 * b11 - a03 * b09) * inv;
  out[2] = (a31 * b05 - a32 * b04 + a33 * b03) * inv;
  out[3] = (a22 * b04 - a21 * b05 - a23 * b03) * inv;
  out[4] = (a12 * b08 - a10 * b11 - a13 * b07) * inv;
  out[5] = (a00 * b11 - a02 * b08 + a03 * b07) * inv;
  out[6] = (a32 * b02 - a30 * b05 - a33 * b01) * inv;
  out[7] = (a20 * b05 - a22 * b02 + a23 * b01) * inv;
  out[8] = (a10 * b10 - a11 * b08 + a13 * b06) * inv;
  out[9] = (a01 * b08 - a00 * b10 - a03 * b06) * inv;
  out[10] = (a30 * b04 - a31 * b02 + a33 * b00) * inv;
  out[11] = (a21 * b02 - a20 * b04 - a23 * b00) * inv;
  out[12] = (a11 * b07 - a10 * b09 - a12 * b06) * inv;
  out[13] = (a00 * b09 - a01 * b07 + a02 * b06) * inv;
  out[14] = (a31 * b01 - a30 * b03 - a32 * b00) * inv;
  out[15] = (a20 * b03 - a21 * b01 + a22 * b00) * inv;
  return out;
}
