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
 * rounding on the GPU, and each rectangle by a pixel. The renderer cuts the rectangles to the convex
 * shape's outline as well (`clipTiles`): both hold every pixel of the mesh, so their intersection does.
 */

/** What `cover` and `clipTiles` give: the vertices written and the pixels they cover. */
export interface TileCoverResult {
  /** number of vertices (x, y, z) written into the output array: triangles, two per rectangle from `cover` */
  vertices: number;
  /** pixels covered (the renderer's statistics and the tests) */
  pixels: number;
  /** the convex outline the rectangles were cut to (LightingProxy.plan) */
  clippedBy?: 'box' | 'hull';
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
export const maxClusters = 1024;

/**
 * Groups the triangles into clusters of at most `perCluster` by splitting at the median centroid
 * along the widest axis (a bounding-volume hierarchy's leaves), and returns their bounding boxes,
 * 6 numbers each (min x, y, z, max x, y, z), computed from float32-rounded positions (what the GPU
 * gets) and widened by `pad` on every side.
 */
export function clusterBoxes(positions: ArrayLike<number>, indices: ArrayLike<number>, perCluster: number, pad: number): Float64Array {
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
          const x = Math.fround(positions[q]), y = Math.fround(positions[q + 1]), z = Math.fround(positions[q + 2]);
          // a vertex that is not finite is left out (the GPU draws no triangle of it), not its cluster's other triangles
          if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) continue;
          if (x < box[0]) box[0] = x;
          if (x > box[3]) box[3] = x;
          if (y < box[1]) box[1] = y;
          if (y > box[4]) box[4] = y;
          if (z < box[2]) box[2] = z;
          if (z > box[5]) box[5] = z;
        }
      }
      if (!box.every(Number.isFinite)) continue; // no finite vertex at all
      for (let k = 0; k < 3; k++) {
        box[k] -= pad;
        box[3 + k] += pad;
      }
      out.push(...box);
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

/** Numbers per vertex in `cover`'s output: x, y, z (0) in normalised device coordinates. */
export const tileVertexSize = 3;

/** The clusters of one mesh, and the tiles they cover in a frame. */
export class TileCover {
  readonly boxes: Float64Array;
  private mask = new Uint8Array(0);

  /**
   * @param radius the mesh's bounding radius and `centre` its centre, in object coordinates: the boxes
   * are widened by 0.5 % of the radius and by 10⁻⁵ of the distance from the origin (float32's rounding
   * of the model-view product on the GPU is relative to the coordinates' size).
   */
  constructor(positions: ArrayLike<number>, indices: ArrayLike<number>, radius: number, centre: readonly number[]) {
    const triangles = Math.floor(indices.length / 3);
    const far = Math.hypot(centre[0], centre[1], centre[2]) + radius;
    this.boxes = clusterBoxes(positions, indices, Math.max(4, Math.ceil(triangles / maxClusters)), 0.005 * radius + 1e-5 * far);
  }

  /**
   * Writes into `out` two triangles (x, y, z in normalised device coordinates, z = 0: tileVertexSize
   * numbers a vertex) for each rectangle of tiles that a cluster's box can cover under this model-view
   * and projection (column-major), in the viewport `view` (pixels), inside `clip` (pixels, the scissor
   * box). Null where a box corner is not in front of the eye, where a value is not finite, or where
   * `out` is too small (it needs at most 6·tileVertexSize numbers per tile).
   */
  cover(modelView: ArrayLike<number>, projection: ArrayLike<number>, view: PixelRect, clip: PixelRect, out: Float32Array): TileCoverResult | null {
    const T = tileSize;
    const x0 = Math.max(view.x, clip.x), y0 = Math.max(view.y, clip.y);
    const x1 = Math.min(view.x + view.width, clip.x + clip.width), y1 = Math.min(view.y + view.height, clip.y + clip.height);
    if (!(x1 > x0 && y1 > y0)) return { vertices: 0, pixels: 0 };
    // the tile grid starts at the clip box's corner (whole pixels), so its edges are pixel edges
    const cols = Math.ceil((x1 - x0) / T), rows = Math.ceil((y1 - y0) / T);
    if (this.mask.length < cols * rows) this.mask = new Uint8Array(cols * rows);
    const mask = this.mask;
    mask.fill(0, 0, cols * rows);
    // clip = P·MV·p, precomputed as one matrix
    const m = new Float64Array(16);
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 4; r++) {
        let s = 0;
        for (let k = 0; k < 4; k++) s += projection[4 * k + r] * modelView[4 * c + k];
        m[4 * c + r] = s;
      }
    }
    const b = this.boxes;
    const sx = view.width / 2, sy = view.height / 2, ox = view.x + sx, oy = view.y + sy;
    for (let i = 0; i < b.length; i += 6) {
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
      // a pixel is covered where its centre is: widened by a pixel, whole tiles
      const c0 = Math.max(0, Math.floor((minX - 1 - x0) / T)), c1 = Math.min(cols - 1, Math.floor((maxX + 1 - x0) / T));
      const r0 = Math.max(0, Math.floor((minY - 1 - y0) / T)), r1 = Math.min(rows - 1, Math.floor((maxY + 1 - y0) / T));
      for (let r = r0; r <= r1; r++) mask.fill(1, r * cols + c0, r * cols + c1 + 1);
    }
    // runs of tiles per row, and rows with the same runs as the row below merged into one rectangle
    let vertices = 0, pixels = 0;
    const V = tileVertexSize;
    const toNdcX = (px: number) => ((px - view.x) / view.width) * 2 - 1;
    const toNdcY = (py: number) => ((py - view.y) / view.height) * 2 - 1;
    const emit = (c0: number, c1: number, r0: number, r1: number): boolean => {
      if ((vertices + 6) * V > out.length) return false;
      const left = x0 + c0 * T, right = Math.min(x1, x0 + c1 * T), bottom = y0 + r0 * T, top = Math.min(y1, y0 + r1 * T);
      pixels += (right - left) * (top - bottom);
      const l = toNdcX(left), rr = toNdcX(right), bt = toNdcY(bottom), tp = toNdcY(top);
      out.set([l, bt, 0, rr, bt, 0, rr, tp, 0, l, bt, 0, rr, tp, 0, l, tp, 0], vertices * V);
      vertices += 6;
      return true;
    };
    const sameRuns = (a: number, bRow: number) => {
      for (let c = 0; c < cols; c++) if (mask[a * cols + c] !== mask[bRow * cols + c]) return false;
      return true;
    };
    for (let r = 0; r < rows; ) {
      let r1 = r + 1;
      while (r1 < rows && sameRuns(r, r1)) r1++;
      for (let c = 0; c < cols; ) {
        if (!mask[r * cols + c]) {
          c++;
          continue;
        }
        let c1 = c + 1;
        while (c1 < cols && mask[r * cols + c1]) c1++;
        if (!emit(c, c1, r, r1)) return null;
        c = c1;
      }
      r = r1;
    }
    return { vertices, pixels };
  }
}

/** The convex hull of these points, counter-clockwise (Andrew's monotone chain); fewer than 3 distinct points give what there is. */
export function convexHull(points: ReadonlyArray<readonly [number, number]>): [number, number][] {
  const pts = points.filter(([x, y]) => Number.isFinite(x) && Number.isFinite(y)).map(([x, y]) => [x, y] as [number, number]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (pts.length < 3) return pts;
  const cross = (o: number[], a: number[], b: number[]) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower: [number, number][] = [], upper: [number, number][] = [];
  for (const q of pts) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  for (let i = pts.length - 1; i >= 0; i--) {
    const q = pts[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

/** The area of a polygon (shoelace), in its own units squared. */
export function polygonArea(polygon: ReadonlyArray<readonly [number, number]>): number {
  let a = 0;
  for (let i = 0; i < polygon.length; i++) {
    const [x0, y0] = polygon[i], [x1, y1] = polygon[(i + 1) % polygon.length];
    a += x0 * y1 - x1 * y0;
  }
  return Math.abs(a) / 2;
}

/**
 * Cuts each rectangle of `rects` (as `cover` writes them: 6 vertices of tileVertexSize numbers) to the
 * convex polygon `polygon` (normalised device coordinates, counter-clockwise; Sutherland–Hodgman), and
 * writes the pieces into `out` as triangle fans. `out` must
 * hold (rectangles) · (polygon corners + 2) · 3 vertices. The pixels are the pieces' area in the viewport.
 */
export function clipTiles(rects: Float32Array, vertices: number, polygon: ReadonlyArray<readonly [number, number]>, view: PixelRect, out: Float32Array): TileCoverResult {
  const V = tileVertexSize;
  let written = 0, area = 0;
  let piece: number[][] = [], next: number[][] = [];
  for (let v = 0; v < vertices; v += 6) {
    const o = v * V;
    // the rectangle's corners: vertices 0, 1, 2 and 5 (counter-clockwise)
    piece = [[rects[o], rects[o + 1]], [rects[o + V], rects[o + V + 1]], [rects[o + 2 * V], rects[o + 2 * V + 1]], [rects[o + 5 * V], rects[o + 5 * V + 1]]];
    for (let e = 0; e < polygon.length && piece.length; e++) {
      const [ax, ay] = polygon[e], [bx, by] = polygon[(e + 1) % polygon.length];
      const side = (p: number[]) => (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax);
      next = [];
      for (let i = 0; i < piece.length; i++) {
        const p = piece[i], q = piece[(i + 1) % piece.length];
        const sp = side(p), sq = side(q);
        if (sp >= 0) next.push(p);
        if ((sp >= 0) !== (sq >= 0)) {
          const t = sp / (sp - sq);
          next.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
      }
      piece = next;
    }
    if (piece.length < 3) continue;
    for (let i = 1; i + 1 < piece.length; i++) {
      for (const p of [piece[0], piece[i], piece[i + 1]]) {
        out[written * V] = p[0];
        out[written * V + 1] = p[1];
        out[written * V + 2] = 0;
        written++;
      }
    }
    area += polygonArea(piece as [number, number][]);
  }
  return { vertices: written, pixels: (area * view.width * view.height) / 4 };
}
