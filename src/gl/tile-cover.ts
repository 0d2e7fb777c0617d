/**
 * The deferred lighting pass's outline from the mesh itself: the mesh's triangles grouped into
 * small clusters, each cluster's bounding box projected on the CPU, and the screen tiles those
 * rectangles touch lit, as rectangles that do not overlap (each pixel is lit once). A convex shape
 * around the whole mesh (deferred.ts) lights every pixel between the teapot's spout and its body
 * (its bounding box covers 2.6 times the pixels the teapot covers in the benchmark's view); the
 * tiles of its clusters about 1.3 times. SwiftShader shades a pixel of the lighting pass without
 * mesh as fully as one with it, so that share of the pass is saved.
 *
 * Conservative by construction: every triangle lies in its cluster's box, a box's image under an
 * affine Model·View lies in the hull of its 8 corners, and their perspective image in the hull of the
 * corners' images while every corner is in front of the eye (w > 0). Where one is not, `cover`
 * returns null and the renderer uses the convex shape as before. The boxes are widened for float32's
 * rounding on the GPU, and each rectangle by a pixel.
 *
 * Each rectangle also carries the lights whose term is exactly zero on all of its pixels (`skip`,
 * a bit per light of the program): where every cluster whose rectangle touches a tile faces away
 * from a light (max(0, N·L) = 0 for every normal of its normal cone and every direction to the
 * light from its bounding sphere) and reflects it away from the eye (R·V ≤ 0, so that
 * max(0, R·V)^n = 0), the lighting pass leaves that light out for the tile's pixels. A term that is
 * exactly 0 adds nothing to I, so the pixels stay those of one pass, bit for bit; what is saved is
 * the light loop's work on the dark side of each light. The bounds are angles: N within θ of the
 * cone's axis a, L within φ_L = asin(r/|l − c|) of the direction to the light from the sphere's
 * centre c, V within φ_V of the direction to the eye, and the reflection R of L about N within
 * 2θ + φ_L of the axis' reflection R₀ (a reflection about a line turned by θ turns by 2θ).
 */

/** What `cover` gives: the vertices written and the pixels their rectangles cover. */
export interface TileCoverResult {
  /** number of vertices (x, y, z) written into the output array, a multiple of 6 (two triangles per rectangle) */
  vertices: number;
  /** pixels covered (for choosing against the convex shape) */
  pixels: number;
  /** whether some rectangle skips a light */
  skips?: boolean;
  /** the pixels times the lights not skipped on them (with light skipping; else undefined) */
  litPixels?: number;
}

/**
 * What the light skipping needs of a frame, in the lighting's coordinates (the frame's camera
 * coordinates relative to its origin, as the shader gets them): null in `cover` turns it off.
 * Given only where the mesh's back faces are culled: a cluster whose triangles all face away is
 * then left out (it draws no pixel), and a pixel's normal is its front face's, never flipped.
 */
export interface LightSkipInputs {
  /** the eye (−origin) */
  eye: readonly number[];
  /** each light's position as uploaded, in the program's order (at most 16: one bit each) */
  lights: ReadonlyArray<readonly number[]>;
  /** Model·View as uploaded (column-major 4×4) and the normal matrix (column-major 3×3) */
  modelView: ArrayLike<number>;
  normalMatrix: ArrayLike<number>;
  /**
   * where the specular factor is 0: 'reflection' for Phong's max(0, R·V)^n with n > 0 (0 where
   * R·V ≤ 0), 'gate' where the gated mode sets it to 0 with the diffuse factor, 'never' otherwise
   * (n = 0 gives 1 everywhere; Blinn's half vector is not bounded here)
   */
  specularZero: 'reflection' | 'gate' | 'never';
}

export interface PixelRect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** Tile edge in pixels. */
export const tileSize = 8;

/** At most this many clusters: 8 corners each are projected per frame. */
export const maxClusters = 2048;

/**
 * Groups the triangles into clusters of at most `perCluster` by splitting at the median centroid
 * along the widest axis (a bounding-volume hierarchy's leaves), and returns their bounding boxes,
 * 6 numbers each (min x, y, z, max x, y, z), computed from float32-rounded positions (what the GPU
 * gets) and widened by `pad` on every side. With `normals`, also each cluster's normal cone in
 * `cones`: 4 numbers (the unit axis and the half-angle θ in radians; π where the normals do not fit
 * in a cone narrower than a half-space, so that nothing can be skipped). Zero normals are left out
 * (the shader lights a zero normal with the ambient term alone). And in `faceCones` the cone of the
 * triangles' own normals, by their winding ((p1 − p0) × (p2 − p0)), which decides what culling drops.
 */
export function clusterBoxes(positions: ArrayLike<number>, indices: ArrayLike<number>, perCluster: number, pad: number): Float64Array;
export function clusterBoxes(positions: ArrayLike<number>, indices: ArrayLike<number>, perCluster: number, pad: number, normals: ArrayLike<number>, cones: number[], faceCones: number[]): Float64Array;
export function clusterBoxes(positions: ArrayLike<number>, indices: ArrayLike<number>, perCluster: number, pad: number, normals?: ArrayLike<number>, cones?: number[], faceCones?: number[]): Float64Array {
  const n = Math.floor(indices.length / 3);
  const per = Math.max(1, Math.floor(perCluster));
  const order = new Uint32Array(n);
  const centroid = new Float64Array(3 * n);
  for (let t = 0; t < n; t++) {
    order[t] = t;
    for (let k = 0; k < 3; k++) {
      centroid[3 * t + k] = positions[3 * indices[3 * t] + k] + positions[3 * indices[3 * t + 1] + k] + positions[3 * indices[3 * t + 2] + k];
    }
  }
  const out: number[] = [];
  // an explicit stack of [lo, hi) ranges: no recursion depth to worry about for large meshes
  const stack: number[] = n > 0 ? [0, n] : [];
  while (stack.length) {
    const hi = stack.pop()!, lo = stack.pop()!;
    if (hi - lo <= per) {
      const box = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
      for (let i = lo; i < hi; i++) {
        for (let v = 0; v < 3; v++) {
          const q = 3 * indices[3 * order[i] + v];
          for (let k = 0; k < 3; k++) {
            const x = Math.fround(positions[q + k]);
            if (x < box[k]) box[k] = x;
            if (x > box[3 + k]) box[3 + k] = x;
          }
        }
      }
      if (!box.every(Number.isFinite)) continue; // a triangle with a non-finite vertex is not drawn either
      for (let k = 0; k < 3; k++) {
        box[k] -= pad;
        box[3 + k] += pad;
      }
      out.push(...box);
      if (normals && cones && faceCones) {
        cones.push(...normalCone(normals, indices, order, lo, hi));
        faceCones.push(...faceCone(positions, indices, order, lo, hi));
      }
      continue;
    }
    let axis = 0, widest = -1;
    for (let k = 0; k < 3; k++) {
      let min = Infinity, max = -Infinity;
      for (let i = lo; i < hi; i++) {
        const c = centroid[3 * order[i] + k];
        if (c < min) min = c;
        if (c > max) max = c;
      }
      if (max - min > widest) {
        widest = max - min;
        axis = k;
      }
    }
    const mid = (lo + hi) >>> 1;
    selectNth(order, centroid, axis, lo, hi - 1, mid);
    stack.push(lo, mid, mid, hi);
  }
  return Float64Array.from(out);
}

/** The cone around unit vectors: [axis x, y, z, θ], θ = π where they do not fit in a cone narrower than a half-space. */
function coneOf(units: number[]): number[] {
  const sum = [0, 0, 0];
  for (let i = 0; i < units.length; i += 3) for (let k = 0; k < 3; k++) sum[k] += units[i + k];
  const len = Math.hypot(sum[0], sum[1], sum[2]);
  if (!(len > 0)) return [0, 0, 1, Math.PI];
  const a = [sum[0] / len, sum[1] / len, sum[2] / len];
  let minCos = 1;
  for (let i = 0; i < units.length; i += 3) minCos = Math.min(minCos, a[0] * units[i] + a[1] * units[i + 1] + a[2] * units[i + 2]);
  const theta = Math.acos(Math.max(-1, Math.min(1, minCos)));
  return [a[0], a[1], a[2], theta < Math.PI / 2 - 0.01 ? theta : Math.PI];
}

/** Appends x, y, z / |(x, y, z)| to `out` where that is a finite direction. */
function pushUnit(out: number[], x: number, y: number, z: number): void {
  const len = Math.hypot(x, y, z);
  if (len > 0 && Number.isFinite(len)) out.push(x / len, y / len, z / len);
}

/** The cone of the unit vertex normals of the triangles order[lo..hi) (an interpolated normal is a positive mix of its triangle's: inside the cone while θ < 90°). */
function normalCone(normals: ArrayLike<number>, indices: ArrayLike<number>, order: Uint32Array, lo: number, hi: number): number[] {
  const units: number[] = [];
  for (let i = lo; i < hi; i++) {
    for (let v = 0; v < 3; v++) {
      const q = 3 * indices[3 * order[i] + v];
      pushUnit(units, Math.fround(normals[q]), Math.fround(normals[q + 1]), Math.fround(normals[q + 2]));
    }
  }
  return coneOf(units);
}

/** The cone of the winding normals of the triangles order[lo..hi) (a triangle without area has none, and draws nothing). */
function faceCone(positions: ArrayLike<number>, indices: ArrayLike<number>, order: Uint32Array, lo: number, hi: number): number[] {
  const units: number[] = [];
  const p = (v: number, k: number) => Math.fround(positions[3 * v + k]);
  for (let i = lo; i < hi; i++) {
    const t = 3 * order[i], a = indices[t], b = indices[t + 1], c = indices[t + 2];
    const u = [p(b, 0) - p(a, 0), p(b, 1) - p(a, 1), p(b, 2) - p(a, 2)], w = [p(c, 0) - p(a, 0), p(c, 1) - p(a, 1), p(c, 2) - p(a, 2)];
    pushUnit(units, u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
  }
  return coneOf(units);
}

/** Reorders order[lo..hi] so that order[k] holds the element of rank k by centroid[3·i + axis] (quickselect). */
function selectNth(order: Uint32Array, key: Float64Array, axis: number, lo: number, hi: number, k: number): void {
  while (hi > lo) {
    const pivot = key[3 * order[(lo + hi) >>> 1] + axis];
    let i = lo, j = hi;
    while (i <= j) {
      while (key[3 * order[i] + axis] < pivot) i++;
      while (key[3 * order[j] + axis] > pivot) j--;
      if (i <= j) {
        const s = order[i];
        order[i] = order[j];
        order[j] = s;
        i++;
        j--;
      }
    }
    if (k <= j) hi = j;
    else if (k >= i) lo = i;
    else return;
  }
}

/** Numbers per vertex in `cover`'s output: x, y, z (0) in normalised device coordinates and the skipped lights' bits. */
export const tileVertexSize = 4;

/** How far the angle bounds are widened (radians) for float32's rounding of N, L, V and the matrices on the GPU. */
const angleMargin = 2e-3;

/** Whether the columns of this 3×3 part (column stride `stride`) are orthogonal and of one length, to 10⁻⁵: a rotation times a scale (angles are kept). */
function similarity(m: ArrayLike<number>, stride: number): number | null {
  const col = (c: number) => [m[stride * c], m[stride * c + 1], m[stride * c + 2]];
  const [a, b, c] = [col(0), col(1), col(2)];
  const dot = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const la = dot(a, a), lb = dot(b, b), lc = dot(c, c);
  const scale2 = (la + lb + lc) / 3;
  if (!(scale2 > 0) || !Number.isFinite(scale2)) return null;
  const tol = 1e-5 * scale2;
  if (Math.abs(la - scale2) > tol || Math.abs(lb - scale2) > tol || Math.abs(lc - scale2) > tol) return null;
  if (Math.abs(dot(a, b)) > tol || Math.abs(dot(b, c)) > tol || Math.abs(dot(a, c)) > tol) return null;
  return Math.sqrt(scale2);
}

/**
 * The point a projection (column-major 4×4) looks from: where its rows x, y and w vanish together
 * (Cramer's rule), or null where they do not meet in one finite point.
 */
export function projectionCentre(m: ArrayLike<number>): number[] | null {
  // rows 0, 1, 3: a·p + t = 0 for p = (x, y, z)
  const a = [0, 1, 3].map((r) => [m[r], m[4 + r], m[8 + r]]), t = [0, 1, 3].map((r) => -m[12 + r]);
  const det3 = (c0: number[], c1: number[], c2: number[]) =>
    c0[0] * (c1[1] * c2[2] - c1[2] * c2[1]) - c1[0] * (c0[1] * c2[2] - c0[2] * c2[1]) + c2[0] * (c0[1] * c1[2] - c0[2] * c1[1]);
  const col = (k: number) => a.map((row) => row[k]);
  const d = det3(col(0), col(1), col(2));
  if (!(Math.abs(d) > 0) || !Number.isFinite(d)) return null;
  const out = [det3(t, col(1), col(2)) / d, det3(col(0), t, col(2)) / d, det3(col(0), col(1), t) / d];
  return out.every(Number.isFinite) ? out : null;
}

function popCount(x: number): number {
  let n = 0;
  for (let v = x; v; v &= v - 1) n++;
  return n;
}

const angleBetween = (u: number[], v: number[]) => {
  const lu = Math.hypot(u[0], u[1], u[2]), lv = Math.hypot(v[0], v[1], v[2]);
  return Math.acos(Math.max(-1, Math.min(1, (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv))));
};

/**
 * The lights whose term is exactly 0 for every point of a cluster (its box's bounding sphere,
 * centre c and radius r in the lighting's coordinates) with a normal in its cone (unit axis a and
 * half-angle θ, in the same coordinates): a bit per light. Also 0 where nothing is known.
 */
export function skippedLights(c: number[], r: number, a: number[], theta: number, inputs: LightSkipInputs): number {
  if (!(theta < Math.PI / 2)) return 0;
  const toEye = [inputs.eye[0] - c[0], inputs.eye[1] - c[1], inputs.eye[2] - c[2]];
  const eyeDistance = Math.hypot(toEye[0], toEye[1], toEye[2]);
  if (!(eyeDistance > r)) return 0;
  const phiV = Math.asin(r / eyeDistance);
  const th = theta + angleMargin;
  let bits = 0;
  const n = Math.min(16, inputs.lights.length);
  for (let i = 0; i < n; i++) {
    const l = inputs.lights[i];
    const toLight = [l[0] - c[0], l[1] - c[1], l[2] - c[2]];
    const d = Math.hypot(toLight[0], toLight[1], toLight[2]);
    if (!(d > r) || !Number.isFinite(d)) continue;
    const phiL = Math.asin(r / d);
    // max(0, N·L) = 0: N and L more than 90° apart for every N in the cone and L from the sphere
    const diffuseZero = angleBetween(a, toLight) - th - phiL >= Math.PI / 2 + angleMargin;
    if (!diffuseZero) continue;
    let specularZero = inputs.specularZero === 'gate';
    if (inputs.specularZero === 'reflection') {
      const lu = toLight.map((x) => x / d);
      const al = a[0] * lu[0] + a[1] * lu[1] + a[2] * lu[2];
      const R0 = [2 * al * a[0] - lu[0], 2 * al * a[1] - lu[1], 2 * al * a[2] - lu[2]];
      specularZero = angleBetween(R0, toEye) - 2 * th - phiL - phiV >= Math.PI / 2 + angleMargin;
    }
    if (specularZero) bits |= 1 << i;
  }
  return bits;
}

/** Whether every triangle of a cluster (bounding sphere c, r; winding normals within θ of the unit axis a) faces away from the eye. */
export function backFacing(c: number[], r: number, a: number[], theta: number, eye: readonly number[]): boolean {
  if (!(theta < Math.PI / 2)) return false;
  const toEye = [eye[0] - c[0], eye[1] - c[1], eye[2] - c[2]];
  const d = Math.hypot(toEye[0], toEye[1], toEye[2]);
  if (!(d > r)) return false;
  return angleBetween(a, toEye) - theta - Math.asin(r / d) >= Math.PI / 2 + angleMargin;
}

/** The clusters of one mesh, and the tiles they cover in a frame. */
export class TileCover {
  readonly boxes: Float64Array;
  /** per cluster, its normal cone in object coordinates: axis x, y, z and θ (empty without normals) */
  readonly cones: Float64Array;
  /** per cluster, the cone of its triangles' winding normals, the same way */
  readonly faceCones: Float64Array;
  private mask = new Uint8Array(0);
  private skip = new Uint32Array(0);

  /**
   * @param radius the mesh's bounding radius and `centre` its centre, in object coordinates: the boxes
   * are widened by 0.5 % of the radius and by 10⁻⁵ of the distance from the origin (float32's rounding
   * of the model-view product on the GPU is relative to the coordinates' size).
   */
  constructor(positions: ArrayLike<number>, indices: ArrayLike<number>, radius: number, centre: readonly number[], normals?: ArrayLike<number>) {
    const triangles = Math.floor(indices.length / 3);
    const far = Math.hypot(centre[0], centre[1], centre[2]) + radius;
    const per = Math.max(4, Math.ceil(triangles / maxClusters)), pad = 0.005 * radius + 1e-5 * far;
    const cones: number[] = [], faceCones: number[] = [];
    this.boxes = normals ? clusterBoxes(positions, indices, per, pad, normals, cones, faceCones) : clusterBoxes(positions, indices, per, pad);
    this.cones = Float64Array.from(cones);
    this.faceCones = Float64Array.from(faceCones);
  }

  /**
   * Writes into `out` two triangles (x, y, z in normalised device coordinates, z = 0, and the bits
   * of the lights skipped there: tileVertexSize numbers a vertex) for each rectangle of tiles that a
   * cluster's box can cover under this model-view and projection (column-major), in the viewport
   * `view` (pixels), inside `clip` (pixels, the scissor box). With `lights`, a tile skips the lights
   * that every cluster touching it skips (skippedLights); without, none.
   * Null where a box corner is not in front of the eye, where a value is not finite, or where `out`
   * is too small (it needs at most 6·tileVertexSize numbers per tile).
   */
  cover(modelView: ArrayLike<number>, projection: ArrayLike<number>, view: PixelRect, clip: PixelRect, out: Float32Array, lights: LightSkipInputs | null = null): TileCoverResult | null {
    const T = tileSize;
    const x0 = Math.max(view.x, clip.x), y0 = Math.max(view.y, clip.y);
    const x1 = Math.min(view.x + view.width, clip.x + clip.width), y1 = Math.min(view.y + view.height, clip.y + clip.height);
    if (!(x1 > x0 && y1 > y0)) return { vertices: 0, pixels: 0 };
    // the tile grid starts at the clip box's corner (whole pixels), so its edges are pixel edges
    const cols = Math.ceil((x1 - x0) / T), rows = Math.ceil((y1 - y0) / T);
    if (this.mask.length < cols * rows) {
      this.mask = new Uint8Array(cols * rows);
      this.skip = new Uint32Array(cols * rows);
    }
    const mask = this.mask, skip = this.skip;
    mask.fill(0, 0, cols * rows);
    skip.fill(0xffff, 0, cols * rows);
    // clip = P·MV·p, precomputed as one matrix
    const m = new Float64Array(16);
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 4; r++) {
        let s = 0;
        for (let k = 0; k < 4; k++) s += projection[4 * k + r] * modelView[4 * c + k];
        m[4 * c + r] = s;
      }
    }
    // the light skipping's matrices: angles are bounded only where both keep them
    const mvScale = lights && this.cones.length ? similarity(lights.modelView, 4) : null;
    const nm = lights?.normalMatrix;
    // culling decides by the eye of this view (an observer's, where one looks on): the centre of the projection
    const viewEye = lights ? projectionCentre(projection) : null;
    const useSkip = !!lights && mvScale !== null && similarity(nm!, 3) !== null && viewEye !== null;
    const b = this.boxes, cones = this.cones;
    const sx = view.width / 2, sy = view.height / 2, ox = view.x + sx, oy = view.y + sy;
    const centre = [0, 0, 0], axis = [0, 0, 0];
    for (let i = 0, cluster = 0; i < b.length; i += 6, cluster++) {
      let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
      for (let corner = 0; corner < 8; corner++) {
        const px = corner & 1 ? b[i + 3] : b[i], py = corner & 2 ? b[i + 4] : b[i + 1], pz = corner & 4 ? b[i + 5] : b[i + 2];
        const w = m[3] * px + m[7] * py + m[11] * pz + m[15];
        if (!(w > 0)) return null;
        const x = ox + sx * ((m[0] * px + m[4] * py + m[8] * pz + m[12]) / w);
        const y = oy + sy * ((m[1] * px + m[5] * py + m[9] * pz + m[13]) / w);
        if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
        if (x < minX) minX = x;
        if (x > maxX) maxX = x;
        if (y < minY) minY = y;
        if (y > maxY) maxY = y;
      }
      let bits = 0;
      if (useSkip) {
        const mv = lights!.modelView;
        const cx = (b[i] + b[i + 3]) / 2, cy = (b[i + 1] + b[i + 4]) / 2, cz = (b[i + 2] + b[i + 5]) / 2;
        const radius = mvScale! * 0.5 * Math.hypot(b[i + 3] - b[i], b[i + 4] - b[i + 1], b[i + 5] - b[i + 2]);
        for (let k = 0; k < 3; k++) centre[k] = mv[k] * cx + mv[4 + k] * cy + mv[8 + k] * cz + mv[12 + k];
        // every triangle faces away from the eye: culled, no pixel of it is drawn (a similarity keeps the
        // winding normal's direction, and the renderer's front face turns with a mirroring model)
        const q = 4 * cluster, f = this.faceCones;
        for (let k = 0; k < 3; k++) axis[k] = mv[k] * f[q] + mv[4 + k] * f[q + 1] + mv[8 + k] * f[q + 2];
        if (backFacing(centre, radius, axis, f[q + 3], viewEye!)) continue;
        for (let k = 0; k < 3; k++) axis[k] = nm![k] * cones[q] + nm![3 + k] * cones[q + 1] + nm![6 + k] * cones[q + 2];
        bits = skippedLights(centre, radius, axis, cones[q + 3], lights!);
      }
      // a pixel is covered where its centre is: widened by a pixel, whole tiles
      const c0 = Math.max(0, Math.floor((minX - 1 - x0) / T)), c1 = Math.min(cols - 1, Math.floor((maxX + 1 - x0) / T));
      const r0 = Math.max(0, Math.floor((minY - 1 - y0) / T)), r1 = Math.min(rows - 1, Math.floor((maxY + 1 - y0) / T));
      for (let r = r0; r <= r1; r++) {
        mask.fill(1, r * cols + c0, r * cols + c1 + 1);
        if (bits !== 0xffff) for (let c = r * cols + c0; c <= r * cols + c1; c++) skip[c] &= bits;
      }
    }
    // runs of tiles with the same skipped lights per row, and rows with the same runs as the row below merged into one rectangle
    let vertices = 0, pixels = 0, skips = false, litPixels = 0;
    const lightCount = Math.min(16, lights?.lights.length ?? 0);
    const V = tileVertexSize;
    const toNdcX = (px: number) => ((px - view.x) / view.width) * 2 - 1;
    const toNdcY = (py: number) => ((py - view.y) / view.height) * 2 - 1;
    const emit = (c0: number, c1: number, r0: number, r1: number, bits: number): boolean => {
      if ((vertices + 6) * V > out.length) return false;
      const left = x0 + c0 * T, right = Math.min(x1, x0 + c1 * T), bottom = y0 + r0 * T, top = Math.min(y1, y0 + r1 * T);
      const area = (right - left) * (top - bottom);
      pixels += area;
      if (bits) skips = true;
      litPixels += area * (lightCount - popCount(bits));
      const l = toNdcX(left), rr = toNdcX(right), bt = toNdcY(bottom), tp = toNdcY(top);
      out.set([l, bt, 0, bits, rr, bt, 0, bits, rr, tp, 0, bits, l, bt, 0, bits, rr, tp, 0, bits, l, tp, 0, bits], vertices * V);
      vertices += 6;
      return true;
    };
    const at = (r: number, c: number) => (mask[r * cols + c] ? skip[r * cols + c] : -1);
    const sameRow = (a: number, bRow: number) => {
      for (let c = 0; c < cols; c++) if (at(a, c) !== at(bRow, c)) return false;
      return true;
    };
    for (let r = 0; r < rows; ) {
      let r1 = r + 1;
      while (r1 < rows && sameRow(r, r1)) r1++;
      for (let c = 0; c < cols; ) {
        const here = at(r, c);
        if (here < 0) {
          c++;
          continue;
        }
        let c1 = c + 1;
        while (c1 < cols && at(r, c1) === here) c1++;
        if (!emit(c, c1, r, r1, here)) return null;
        c = c1;
      }
      r = r1;
    }
    return useSkip ? { vertices, pixels, skips, litPixels } : { vertices, pixels, skips };
  }
}
