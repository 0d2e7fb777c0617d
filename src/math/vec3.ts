/**
 * Float64 3-vectors for the reference evaluator.
 *
 * gl-matrix's `vec3.create()` returns a Float32Array, which would round the
 * reference to single precision; these functions work on plain number
 * tuples (or Float64Array views) and follow gl-matrix's conventions: the
 * result is written into `out`, which is also returned, nothing is
 * allocated, and `out` may alias any input.
 */

export type Vec3 = [number, number, number] | Float64Array;
export type ReadonlyVec3 = readonly [number, number, number] | Readonly<Float64Array>;

export function vec3(x = 0, y = 0, z = 0): [number, number, number] {
  return [x, y, z];
}

export function set(out: Vec3, x: number, y: number, z: number): Vec3 {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

export function copy(out: Vec3, a: ReadonlyVec3): Vec3 {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

export function add(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

export function subtract(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

export function scale(out: Vec3, a: ReadonlyVec3, s: number): Vec3 {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}

/** out = a + b·s */
export function scaleAndAdd(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3, s: number): Vec3 {
  out[0] = a[0] + b[0] * s;
  out[1] = a[1] + b[1] * s;
  out[2] = a[2] + b[2] * s;
  return out;
}

export function negate(out: Vec3, a: ReadonlyVec3): Vec3 {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
  return out;
}

/** Componentwise product, the lecture's "Komponentenprodukt" (e.g. I_a·k_a). */
export function multiply(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  out[0] = a[0] * b[0];
  out[1] = a[1] * b[1];
  out[2] = a[2] * b[2];
  return out;
}

/** Scalar product x1·x2 + y1·y2 + z1·z2, the lecture's "Skalarprodukt" (N·L, R·V). */
export function dot(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}

function maxAbs(a: ReadonlyVec3): number {
  return Math.max(Math.abs(a[0]), Math.abs(a[1]), Math.abs(a[2]));
}

/**
 * Euclidean length without overflow or underflow: the components are scaled
 * by the largest magnitude before squaring, so lengths from the smallest
 * subnormal up to Number.MAX_VALUE come out right to rounding.
 * Returns NaN when a component is not finite.
 */
export function length(a: ReadonlyVec3): number {
  const m = maxAbs(a);
  if (m === 0) return 0;
  if (!Number.isFinite(m)) return Number.isNaN(m) ? NaN : Infinity;
  const x = a[0] / m, y = a[1] / m, z = a[2] / m;
  return m * Math.sqrt(x * x + y * y + z * z);
}

/**
 * Writes a / |a| into out and returns |a|. A zero or non-finite vector has no
 * direction: out becomes (0, 0, 0) and the result is 0 (zero vector) or NaN
 * (non-finite input), so callers can flag it; nothing NaN reaches out.
 */
export function normalize(out: Vec3, a: ReadonlyVec3): number {
  const m = maxAbs(a);
  if (m === 0 || !Number.isFinite(m)) {
    const len = m === 0 ? 0 : NaN;
    set(out, 0, 0, 0);
    return len;
  }
  const x = a[0] / m, y = a[1] / m, z = a[2] / m;
  const r = Math.sqrt(x * x + y * y + z * z);
  out[0] = x / r;
  out[1] = y / r;
  out[2] = z / r;
  return m * r;
}

/**
 * Unit direction from `from` to `to`, written into out; returns the distance
 * d = |to − from|. Works where the difference itself would overflow
 * (coordinates near ±1.8e308) by halving both points first.
 */
export function direction(out: Vec3, from: ReadonlyVec3, to: ReadonlyVec3): number {
  const dx = to[0] - from[0], dy = to[1] - from[1], dz = to[2] - from[2];
  if (Number.isFinite(dx) && Number.isFinite(dy) && Number.isFinite(dz)) {
    set(out, dx, dy, dz);
    return normalize(out, out);
  }
  set(out, to[0] / 2 - from[0] / 2, to[1] / 2 - from[1] / 2, to[2] / 2 - from[2] / 2);
  return 2 * normalize(out, out);
}

export function isFiniteVec3(a: ReadonlyVec3): boolean {
  return Number.isFinite(a[0]) && Number.isFinite(a[1]) && Number.isFinite(a[2]);
}
