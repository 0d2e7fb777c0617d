/**
 * What the renderer's images are read back for: the float G-buffer that the
 * accuracy checks compare with the float64 reference, and the largest
 * difference between the two methods of a side-by-side comparison. Both
 * draw through the scene's camera into targets of their own, never into
 * the canvas.
 */
import { bindAndClear, createFloatTargets, deleteFloatTargets, floatTargetsAvailable, readFloatTarget } from './float-targets';
import type { GpuInputs } from './mesh-uniforms';
import type { RenderOptions } from './render-options';
import type { Renderer } from './renderer';
import { createTarget, deleteTarget } from './target';

export interface GBuffer {
  width: number;
  height: number;
  /** RGBA float: I in rgb */
  color: Float32Array;
  /**
   * the fragment's position as the shader had it in rgb, 1 in alpha where the mesh covers the pixel:
   * camera coordinates are (position + origin) · positionScale
   */
  position: Float32Array;
  /** the power of two the positions are to be multiplied by (conditioning.ts) */
  positionScale: number;
  /** the point positions are relative to, in scaled camera coordinates (Frame.origin) */
  origin: [number, number, number];
  /** unit normal used for lighting, camera coordinates */
  normal: Float32Array;
  /** the uniforms the lighting received, as the float32 values uploaded (positions divided by `positionScale`) */
  inputs: GpuInputs;
}

/** I, camera-space position and the normal used, in float targets of this size. Needs EXT_color_buffer_float. */
export function renderGBuffer(r: Renderer, width: number, height: number, which: RenderOptions['program']): GBuffer {
  const gl = r.gl;
  if (!floatTargetsAvailable(gl)) throw new Error('EXT_color_buffer_float is not available');
  if (!r.hasMesh) throw new Error('no mesh');
  const targets = createFloatTargets(gl, width, height, 3);
  try {
    bindAndClear(gl, targets);
    const { frame, inputs } = r.drawThroughCamera({ ...r.options, program: which }, true, width / height);
    const [color, position, normal] = [0, 1, 2].map((i) => readFloatTarget(gl, targets, i));
    return { width, height, color, position, normal, positionScale: frame.scale, origin: frame.origin, inputs };
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    deleteFloatTargets(gl, targets);
  }
}

/** The options of a comparison's right half: the other shading or highlight. */
export function comparedOptions(o: RenderOptions): RenderOptions {
  return o.compare === 'gouraud' ? { ...o, shading: 'gouraud', compare: 'none' } : o.compare === 'blinn' ? { ...o, reflectionModel: 'blinn', compare: 'none' } : o;
}

/**
 * The largest difference between the two halves' methods over the whole
 * camera image, in 1/255 of the displayed 8-bit colour: both methods drawn
 * into one 8-bit target (2 MB read back at 1280×720, not float G-buffers);
 * null when it cannot be measured.
 */
export function compareDifference(r: Renderer, width: number, height: number): number | null {
  const o = r.options;
  if (o.compare === 'none' || !r.hasMesh || r.contextGone) return null;
  const gl = r.gl;
  const target = createTarget(gl, width, height, 'depth');
  try {
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) return null;
    const images = [{ ...o, compare: 'none' as const }, comparedOptions(o)].map((method) => {
      gl.viewport(0, 0, width, height);
      const bg = method.background;
      gl.clearColor(bg[0], bg[1], bg[2], 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      r.drawThroughCamera(method, false, width / height);
      const px = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return px;
    });
    let worst = 0;
    for (let i = 0; i < images[0].length; i++) if ((i & 3) !== 3) worst = Math.max(worst, Math.abs(images[0][i] - images[1][i]));
    return worst;
  } catch {
    return null;
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    deleteTarget(gl, target);
    gl.viewport(0, 0, r.canvas.width, r.canvas.height);
  }
}
