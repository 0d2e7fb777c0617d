/**
 * Float render targets (RGBA32F colour attachments with a depth buffer) and
 * their read-back: the 3D view's G-buffer (I, P and N for the float64
 * comparison) and the shader lab's images use the same code. Needs
 * EXT_color_buffer_float, which belongs to the context: after a context
 * restore it has to be enabled again (`floatTargetsAvailable`).
 */
export interface FloatTargets {
  fbo: WebGLFramebuffer;
  textures: WebGLTexture[];
  depth: WebGLRenderbuffer;
  width: number;
  height: number;
}

/** Enables EXT_color_buffer_float on this context; false where it cannot be. */
export function floatTargetsAvailable(gl: WebGL2RenderingContext): boolean {
  return gl.getExtension('EXT_color_buffer_float') !== null;
}

/** Makes `count` float colour targets and a depth buffer, leaves them bound for drawing, and checks completeness. */
export function createFloatTargets(gl: WebGL2RenderingContext, width: number, height: number, count: number): FloatTargets {
  const fbo = gl.createFramebuffer()!;
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  const textures: WebGLTexture[] = [];
  for (let i = 0; i < count; i++) {
    const t = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t, 0);
    textures.push(t);
  }
  const depth = gl.createRenderbuffer()!;
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  const targets = { fbo, textures, depth, width, height };
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    deleteFloatTargets(gl, targets);
    throw new Error(`float targets incomplete: 0x${status.toString(16)}`);
  }
  return targets;
}

/** Binds the targets for drawing into all of them and clears colour (to 0) and depth. */
export function bindAndClear(gl: WebGL2RenderingContext, t: FloatTargets): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
  gl.drawBuffers(t.textures.map((_, i) => gl.COLOR_ATTACHMENT0 + i));
  gl.viewport(0, 0, t.width, t.height);
  for (let i = 0; i < t.textures.length; i++) gl.clearBufferfv(gl.COLOR, i, [0, 0, 0, 0]);
  gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1, 0);
}

/** Reads target i back as RGBA float, bottom row first. */
export function readFloatTarget(gl: WebGL2RenderingContext, t: FloatTargets, i: number): Float32Array {
  const out = new Float32Array(t.width * t.height * 4);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, t.fbo);
  gl.readBuffer(gl.COLOR_ATTACHMENT0 + i);
  gl.readPixels(0, 0, t.width, t.height, gl.RGBA, gl.FLOAT, out);
  return out;
}

export function deleteFloatTargets(gl: WebGL2RenderingContext, t: FloatTargets): void {
  for (const tex of t.textures) gl.deleteTexture(tex);
  gl.deleteRenderbuffer(t.depth);
  gl.deleteFramebuffer(t.fbo);
}
