/**
 * Deferred per-fragment Phong: the mesh is rasterised once into a G-buffer
 * (P, N, facing and depth in float32 targets, gbuffer.frag), then the
 * lighting runs once per covered pixel over a full-viewport triangle
 * (mesh.frag with DEFERRED). The forward fragment shader gets the same
 * interpolated P and N, so both draw the same pixels; what differs is how
 * often the lighting runs. A rasteriser shades 2×2 quads, and a small
 * triangle covers only part of the quads it touches: on the benchmark's
 * 200k-triangle meshes (a few pixels per triangle) forward shading runs the
 * light loop about three times per visible pixel, and on an open mesh drawn
 * from both sides also for the back faces hidden behind the front. On a
 * software rasteriser (SwiftShader) the lighting pass costs as much on a
 * pixel without mesh as on one with it (neither `discard` nor a branch skips
 * the work), so both passes are confined to the rectangle the mesh's bounding
 * sphere covers on screen (the renderer's meshRect), and the lighting runs
 * over a polyhedron around that sphere (proxy.vert), not the whole rectangle.
 */
import { icoSphere } from '../mesh/sphere';
import type { MeshSphere } from './frame';
import { createFloatTargets, deleteFloatTargets, floatTargetsAvailable, type FloatTargets } from './float-targets';

/** From this many lights on, auto lighting draws deferred (docs/performance.md: it pays from one light on). */
export const deferredMinLights = 1;

/** The largest G-buffer auto lighting allocates: 2^20 pixels, 32 MB in two RGBA32F targets. */
export const deferredMaxPixels = 1 << 20;

export class GBufferTargets {
  private targets: FloatTargets | null = null;
  /** false once EXT_color_buffer_float turned out to be missing, or the targets incomplete */
  private available: boolean | null = null;

  /** Whether this context can draw deferred at all. */
  usable(gl: WebGL2RenderingContext): boolean {
    if (this.available === null) this.available = floatTargetsAvailable(gl);
    return this.available;
  }

  /**
   * Targets at least this large (pixel (x, y) of the frame is pixel (x, y) of the G-buffer, so a larger one
   * serves as well): made on first use, remade when too small or more than four times too large, so that
   * an interaction's reduced frames and its full-quality frame share one G-buffer. Null where they cannot be made.
   */
  ensure(gl: WebGL2RenderingContext, width: number, height: number): FloatTargets | null {
    if (!this.usable(gl)) return null;
    const t = this.targets;
    if (t && (t.width < width || t.height < height || t.width * t.height > 4 * width * height)) this.release(gl);
    if (!this.targets) {
      try {
        this.targets = createFloatTargets(gl, width, height, 2);
      } catch {
        this.available = false;
        return null;
      }
      // RGBA32F is not filterable: texelFetch needs a complete texture, so no mipmaps and no filtering
      for (const t of this.targets.textures) {
        gl.bindTexture(gl.TEXTURE_2D, t);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      }
      gl.bindTexture(gl.TEXTURE_2D, null);
    }
    return this.targets;
  }

  /**
   * Binds the targets and clears them inside the current scissor: no mesh (w = −1) and far depth.
   * N is not cleared: the lighting pass reads it only where this frame's G-buffer pass wrote P.
   */
  bindAndClear(gl: WebGL2RenderingContext, t: FloatTargets): void {
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1]);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, -1]);
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1, 0);
  }

  /** Binds the G-buffer's textures to units 0 (P) and 1 (N) for the lighting pass. */
  bindTextures(gl: WebGL2RenderingContext, t: FloatTargets): void {
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, t.textures[1]);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, t.textures[0]);
  }

  /** Unbinds the textures, so that the next G-buffer pass does not draw into textures being sampled. */
  unbindTextures(gl: WebGL2RenderingContext): void {
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  release(gl: WebGL2RenderingContext): void {
    if (this.targets) deleteFloatTargets(gl, this.targets);
    this.targets = null;
  }

  /** After a context loss: the objects are gone with the context, and the extension must be enabled again. */
  forget(): void {
    this.targets = null;
    this.available = null;
  }
}

/**
 * The unit sphere's 80-face geodesic polyhedron (an icosahedron divided once), scaled so that every
 * face plane lies at least `margin` from the centre: a convex polyhedron that holds the unit sphere,
 * with room for float32's rounding. Faces are wound counter-clockwise seen from outside.
 */
export function circumscribedPolyhedron(margin = 1.01): { positions: Float64Array; indices: Uint16Array } {
  const ico = icoSphere(1);
  const p = Float64Array.from(ico.positions), idx = Uint16Array.from(ico.indices);
  let inradius = Infinity;
  for (let f = 0; f < idx.length; f += 3) {
    const [a, b, c] = [idx[f], idx[f + 1], idx[f + 2]].map((i) => [p[3 * i], p[3 * i + 1], p[3 * i + 2]]);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const len = Math.hypot(n[0], n[1], n[2]);
    let d = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / len;
    if (d < 0) {
      // wound the other way: turn it round, so that front faces face outward
      [idx[f + 1], idx[f + 2]] = [idx[f + 2], idx[f + 1]];
      d = -d;
    }
    inradius = Math.min(inradius, d);
  }
  const k = margin / inradius;
  for (let i = 0; i < p.length; i++) p[i] *= k;
  return { positions: p, indices: idx };
}

const unitPolyhedron = circumscribedPolyhedron();

/**
 * The lighting pass's geometry for one mesh: the polyhedron around its bounding sphere, in the mesh's
 * object coordinates (the mesh's Model·View moves it as it moves the mesh, so a non-uniform scaling
 * turns both into the same ellipsoid), and one triangle over the whole viewport for where the
 * polyhedron reaches the eye's plane.
 */
export class LightingProxy {
  /** the polyhedron's vertices, object coordinates, for the renderer's w > 0 test */
  readonly positions: Float64Array;
  private vao: WebGLVertexArrayObject | null = null;
  private buffers: WebGLBuffer[] = [];
  private screen: { vao: WebGLVertexArrayObject; buffer: WebGLBuffer } | null = null;

  constructor(sphere: MeshSphere) {
    const { positions } = unitPolyhedron;
    this.positions = new Float64Array(positions.length);
    for (let i = 0; i < positions.length; i++) this.positions[i] = sphere.center[i % 3] + sphere.radius * positions[i];
  }

  /**
   * Whether every vertex lies in front of the eye under this model-view and projection (column-major,
   * as uploaded): w > 0, so that clipping cannot cut the polyhedron open.
   */
  inFront(modelView: ArrayLike<number>, projection: ArrayLike<number>): boolean {
    const mv = modelView, pr = projection, p = this.positions;
    for (let i = 0; i < p.length; i += 3) {
      let w = 0;
      for (let k = 0; k < 4; k++) {
        const e = k < 3 ? mv[k] * p[i] + mv[4 + k] * p[i + 1] + mv[8 + k] * p[i + 2] + mv[12 + k] : mv[3] * p[i] + mv[7] * p[i + 1] + mv[11] * p[i + 2] + mv[15];
        w += pr[3 + 4 * k] * e;
      }
      if (!(w > 0)) return false;
    }
    return true;
  }

  /** Draws the polyhedron (the caller culls its back faces). */
  drawPolyhedron(gl: WebGL2RenderingContext): void {
    if (!this.vao) {
      this.vao = gl.createVertexArray()!;
      gl.bindVertexArray(this.vao);
      const vb = gl.createBuffer()!, ib = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, vb);
      gl.bufferData(gl.ARRAY_BUFFER, Float32Array.from(this.positions), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, unitPolyhedron.indices, gl.STATIC_DRAW);
      this.buffers = [vb, ib];
    } else gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, unitPolyhedron.indices.length, gl.UNSIGNED_SHORT, 0);
    gl.bindVertexArray(null);
  }

  /** Draws one triangle over the viewport (the caller sets identity matrices and no culling). */
  drawViewport(gl: WebGL2RenderingContext): void {
    if (!this.screen) {
      const vao = gl.createVertexArray()!;
      gl.bindVertexArray(vao);
      const buffer = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
      this.screen = { vao, buffer };
    } else gl.bindVertexArray(this.screen.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
  }

  release(gl: WebGL2RenderingContext): void {
    if (this.vao) gl.deleteVertexArray(this.vao);
    for (const b of this.buffers) gl.deleteBuffer(b);
    if (this.screen) {
      gl.deleteVertexArray(this.screen.vao);
      gl.deleteBuffer(this.screen.buffer);
    }
    this.forget();
  }

  /** After a context loss: the objects are gone with the context. */
  forget(): void {
    this.vao = null;
    this.buffers = [];
    this.screen = null;
  }
}
