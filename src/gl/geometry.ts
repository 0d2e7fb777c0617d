/**
 * Vertex arrays for a mesh. Attribute slots are fixed (0 position,
 * 1 normal, 2 face centre) so one vertex array serves every program variant.
 */
import type { Mesh } from '../mesh/types';

export interface Geometry {
  vao: WebGLVertexArrayObject;
  buffers: WebGLBuffer[];
  count: number;
  indexed: boolean;
  mode: number;
}

function buffer(gl: WebGL2RenderingContext, target: number, data: ArrayBufferView): WebGLBuffer {
  const b = gl.createBuffer()!;
  gl.bindBuffer(target, b);
  gl.bufferData(target, data, gl.STATIC_DRAW);
  return b;
}

function attribute(gl: WebGL2RenderingContext, slot: number, data: Float32Array, size = 3): WebGLBuffer {
  const b = buffer(gl, gl.ARRAY_BUFFER, data);
  gl.enableVertexAttribArray(slot);
  gl.vertexAttribPointer(slot, size, gl.FLOAT, false, 0, 0);
  return b;
}

/** Indexed triangles with per-vertex normals: Gouraud and per-fragment Phong. */
export function smoothGeometry(gl: WebGL2RenderingContext, mesh: Mesh): Geometry {
  const vao = gl.createVertexArray()!;
  gl.bindVertexArray(vao);
  const buffers = [attribute(gl, 0, mesh.positions), attribute(gl, 1, mesh.normals), buffer(gl, gl.ELEMENT_ARRAY_BUFFER, mesh.indices)];
  gl.bindVertexArray(null);
  return { vao, buffers, count: mesh.indices.length, indexed: true, mode: gl.TRIANGLES };
}

/**
 * Flat shading: every triangle gets its own three vertices carrying the
 * face normal (from the winding) and the face centre, where it is lit once.
 */
export function flatMeshData(mesh: Mesh): { positions: Float32Array; normals: Float32Array; centers: Float32Array } {
  const n = mesh.indices.length;
  const positions = new Float32Array(n * 3);
  const normals = new Float32Array(n * 3);
  const centers = new Float32Array(n * 3);
  const p = mesh.positions, vn = mesh.normals;
  for (let t = 0; t < n; t += 3) {
    const a = mesh.indices[t] * 3, b = mesh.indices[t + 1] * 3, c = mesh.indices[t + 2] * 3;
    const e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
    const e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
    let nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
    // a zero-area face has no winding normal: fall back to the mean vertex normal
    if (nx === 0 && ny === 0 && nz === 0) {
      nx = vn[a] + vn[b] + vn[c];
      ny = vn[a + 1] + vn[b + 1] + vn[c + 1];
      nz = vn[a + 2] + vn[b + 2] + vn[c + 2];
    }
    const cx = (p[a] + p[b] + p[c]) / 3, cy = (p[a + 1] + p[b + 1] + p[c + 1]) / 3, cz = (p[a + 2] + p[b + 2] + p[c + 2]) / 3;
    for (const [k, v] of [[0, a], [1, b], [2, c]] as const) {
      const o = (t + k) * 3;
      positions[o] = p[v]; positions[o + 1] = p[v + 1]; positions[o + 2] = p[v + 2];
      normals[o] = nx; normals[o + 1] = ny; normals[o + 2] = nz;
      centers[o] = cx; centers[o + 1] = cy; centers[o + 2] = cz;
    }
  }
  return { positions, normals, centers };
}

export function flatGeometry(gl: WebGL2RenderingContext, mesh: Mesh): Geometry {
  const data = flatMeshData(mesh);
  const vao = gl.createVertexArray()!;
  gl.bindVertexArray(vao);
  const buffers = [attribute(gl, 0, data.positions), attribute(gl, 1, data.normals), attribute(gl, 2, data.centers)];
  gl.bindVertexArray(null);
  return { vao, buffers, count: mesh.indices.length, indexed: false, mode: gl.TRIANGLES };
}

/** The normals hedgehog: a line from each vertex along its normal (a_normal.w-like flag in slot 2). */
export function hedgehogGeometry(gl: WebGL2RenderingContext, mesh: Mesh): Geometry {
  const count = mesh.positions.length / 3;
  const positions = new Float32Array(count * 6);
  const normals = new Float32Array(count * 6);
  const ends = new Float32Array(count * 2);
  for (let i = 0; i < count; i++) {
    for (let k = 0; k < 2; k++) {
      positions.set(mesh.positions.subarray(i * 3, i * 3 + 3), (i * 2 + k) * 3);
      normals.set(mesh.normals.subarray(i * 3, i * 3 + 3), (i * 2 + k) * 3);
      ends[i * 2 + k] = k;
    }
  }
  const vao = gl.createVertexArray()!;
  gl.bindVertexArray(vao);
  const buffers = [attribute(gl, 0, positions), attribute(gl, 1, normals), attribute(gl, 2, ends, 1)];
  gl.bindVertexArray(null);
  return { vao, buffers, count: count * 2, indexed: false, mode: gl.LINES };
}

export function deleteGeometry(gl: WebGL2RenderingContext, g: Geometry | null | undefined): void {
  if (!g) return;
  for (const b of g.buffers) gl.deleteBuffer(b);
  gl.deleteVertexArray(g.vao);
}

/** Draws `g`, or its first `count` vertices or indices (the variants' warm-up draws one triangle). */
export function drawGeometry(gl: WebGL2RenderingContext, g: Geometry, count = g.count): void {
  gl.bindVertexArray(g.vao);
  if (g.indexed) gl.drawElements(g.mode, count, gl.UNSIGNED_INT, 0);
  else gl.drawArrays(g.mode, 0, count);
  gl.bindVertexArray(null);
}

/**
 * The vertex arrays of the mesh on screen, made when first drawn: smooth
 * (Gouraud and Phong), flat, and the hedgehog's lines. Replacing the mesh
 * releases them; a lost context forgets them (they went with it).
 */
export class MeshBuffers {
  private smooth: Geometry | null = null;
  private flat: Geometry | null = null;
  private hedgehog: Geometry | null = null;

  constructor(readonly mesh: Mesh) {}

  forShading(gl: WebGL2RenderingContext, shading: 'flat' | 'gouraud' | 'phong'): Geometry {
    if (shading === 'flat') return (this.flat ??= flatGeometry(gl, this.mesh));
    return (this.smooth ??= smoothGeometry(gl, this.mesh));
  }

  /** The vertex array of a shading where it is made already (the variants' warm-up draws with it), else null. */
  made(shading: 'flat' | 'gouraud' | 'phong'): Geometry | null {
    return shading === 'flat' ? this.flat : this.smooth;
  }

  lines(gl: WebGL2RenderingContext): Geometry {
    return (this.hedgehog ??= hedgehogGeometry(gl, this.mesh));
  }

  release(gl: WebGL2RenderingContext): void {
    for (const g of [this.smooth, this.flat, this.hedgehog]) deleteGeometry(gl, g);
    this.forget();
  }

  forget(): void {
    this.smooth = this.flat = this.hedgehog = null;
  }
}
