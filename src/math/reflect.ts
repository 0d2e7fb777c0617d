import { dot, type ReadonlyVec3, type Vec3 } from './vec3';

/**
 * R = 2·N·(N·L) − L, the lecture's reflection formula
 * (R = N·cosθ + S with S = N·cosθ − L). N and L are unit vectors,
 * L points from the surface towards the light. out may alias N or L.
 */
export function reflectLecture(out: Vec3, N: ReadonlyVec3, L: ReadonlyVec3): Vec3 {
  const twoNdotL = 2 * dot(N, L);
  const nx = N[0], ny = N[1], nz = N[2];
  out[0] = twoNdotL * nx - L[0];
  out[1] = twoNdotL * ny - L[1];
  out[2] = twoNdotL * nz - L[2];
  return out;
}

/**
 * GLSL's reflect(I, N) = I − 2·(N·I)·N, with I the incident direction
 * (pointing towards the surface). The lecture calls it with I = −L.
 * out may alias I or N.
 */
export function reflectGLSL(out: Vec3, I: ReadonlyVec3, N: ReadonlyVec3): Vec3 {
  const twoNdotI = 2 * dot(N, I);
  const nx = N[0], ny = N[1], nz = N[2];
  out[0] = I[0] - twoNdotI * nx;
  out[1] = I[1] - twoNdotI * ny;
  out[2] = I[2] - twoNdotI * nz;
  return out;
}

/** R via GLSL: reflect(−L, N), written without a temporary. out may alias N or L. */
export function reflectGLSLFromL(out: Vec3, N: ReadonlyVec3, L: ReadonlyVec3): Vec3 {
  // I = −L, so N·I = −N·L and R = −L + 2·(N·L)·N
  const minusTwoNdotI = 2 * dot(N, L);
  const nx = N[0], ny = N[1], nz = N[2];
  out[0] = -L[0] + minusTwoNdotI * nx;
  out[1] = -L[1] + minusTwoNdotI * ny;
  out[2] = -L[2] + minusTwoNdotI * nz;
  return out;
}
