/**
 * An 8-bit RGBA render target, with a depth buffer when something is drawn
 * into it (not when it only keeps a copy): the reduced-resolution frames, the
 * kept camera inset and the side-by-side comparison use it.
 */
export interface Target {
  fbo: WebGLFramebuffer;
  color: WebGLRenderbuffer;
  depth: WebGLRenderbuffer | null;
  width: number;
  height: number;
}

/** Makes a target and leaves it bound as the framebuffer. */
export function createTarget(gl: WebGL2RenderingContext, width: number, height: number, withDepth: boolean): Target {
  const fbo = gl.createFramebuffer()!, color = gl.createRenderbuffer()!;
  const depth = withDepth ? gl.createRenderbuffer()! : null;
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, width, height);
  if (depth) {
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  if (depth) gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  return { fbo, color, depth, width, height };
}

export function deleteTarget(gl: WebGL2RenderingContext, t: Target): void {
  gl.deleteFramebuffer(t.fbo);
  gl.deleteRenderbuffer(t.color);
  if (t.depth) gl.deleteRenderbuffer(t.depth);
}
