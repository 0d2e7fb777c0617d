/**
 * An 8-bit RGBA render target, with a depth buffer when something is drawn
 * into it (not when it only keeps a copy): the reduced-resolution frames, the
 * kept camera inset (KeptImage) and the side-by-side comparison use it.
 */
export interface Target {
  fbo: WebGLFramebuffer;
  color: WebGLRenderbuffer;
  depth: WebGLRenderbuffer | null;
  width: number;
  height: number;
}

/**
 * What a target holds: RGBA8 alone (a kept copy), RGBA8 with a 24-bit depth buffer (read-backs), or
 * `canvas`: the formats of the canvas's own framebuffer, which the renderer asks for with
 * `{ alpha: false, antialias: false }` and the default depth buffer and which ANGLE gives as RGB8
 * with a 24-bit depth and 8-bit stencil buffer. A driver that builds its rasteriser for each
 * combination of program and formats at the first draw (SwiftShader) reuses the canvas's build
 * only for these: the reduced-resolution frames and the variants' warm-up draw into them.
 */
export type TargetKind = 'copy' | 'depth' | 'canvas';

/** Makes a target and leaves it bound as the framebuffer. */
export function createTarget(gl: WebGL2RenderingContext, width: number, height: number, kind: TargetKind): Target {
  const fbo = gl.createFramebuffer()!, color = gl.createRenderbuffer()!;
  const depth = kind === 'copy' ? null : gl.createRenderbuffer()!;
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  gl.renderbufferStorage(gl.RENDERBUFFER, kind === 'canvas' ? gl.RGB8 : gl.RGBA8, width, height);
  if (depth) {
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, kind === 'canvas' ? gl.DEPTH24_STENCIL8 : gl.DEPTH_COMPONENT24, width, height);
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  if (depth) gl.framebufferRenderbuffer(gl.FRAMEBUFFER, kind === 'canvas' ? gl.DEPTH_STENCIL_ATTACHMENT : gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  return { fbo, color, depth, width, height };
}

export function deleteTarget(gl: WebGL2RenderingContext, t: Target): void {
  gl.deleteFramebuffer(t.fbo);
  gl.deleteRenderbuffer(t.color);
  if (t.depth) gl.deleteRenderbuffer(t.depth);
}

/**
 * A rectangle of the drawn image kept under a key, to be copied back
 * instead of drawn again while the key stays the same (the camera inset
 * during an orbit drag: only the observer moves, the camera's image does not).
 */
export class KeptImage {
  private kept: (Target & { key: string }) | null = null;
  /** frames whose rectangle came from the copy (tests) */
  reuses = 0;
  /** frames whose rectangle was the copy of an earlier frame's (tests) */
  staleReuses = 0;

  /** Copies the kept rectangle into `into` at `rect` when it was kept under `key`; false when it was not. */
  restore(gl: WebGL2RenderingContext, key: string, rect: Rect, into: WebGLFramebuffer | null): boolean {
    const k = this.kept;
    if (!key || !k || k.key !== key) return false;
    copyInto(gl, k, rect, into);
    this.reuses++;
    return true;
  }

  /**
   * Copies the kept rectangle into `into` at `rect` whatever it was kept under, where its size is the same:
   * an image one frame old, for a frame during an interaction (the next one draws it anew). False when none fits.
   */
  restoreStale(gl: WebGL2RenderingContext, rect: Rect, into: WebGLFramebuffer | null): boolean {
    const k = this.kept;
    if (!k || k.width !== rect.width || k.height !== rect.height) return false;
    copyInto(gl, k, rect, into);
    this.staleReuses++;
    return true;
  }

  /** Whether a copy is kept under `key`. */
  holds(key: string): boolean {
    return !!key && this.kept?.key === key;
  }

  /** Keeps `rect` of the canvas under `key`. */
  keep(gl: WebGL2RenderingContext, key: string, rect: Rect): void {
    if (this.kept && (this.kept.width !== rect.width || this.kept.height !== rect.height)) this.release(gl);
    this.kept ??= { ...createTarget(gl, rect.width, rect.height, 'copy'), key: '' };
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, this.kept.fbo);
    gl.blitFramebuffer(rect.x, rect.y, rect.x + rect.width, rect.y + rect.height, 0, 0, rect.width, rect.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.kept.key = key;
  }

  release(gl: WebGL2RenderingContext): void {
    if (this.kept) deleteTarget(gl, this.kept);
    this.kept = null;
  }

  /** After a context loss: the copy went with the context. */
  forget(): void {
    this.kept = null;
  }
}

/** Copies a kept image into `into` at `rect`, and leaves `into` bound. */
function copyInto(gl: WebGL2RenderingContext, kept: Target, rect: Rect, into: WebGLFramebuffer | null): void {
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, kept.fbo);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, into);
  gl.blitFramebuffer(0, 0, rect.width, rect.height, rect.x, rect.y, rect.x + rect.width, rect.y + rect.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
  gl.bindFramebuffer(gl.FRAMEBUFFER, into);
}

export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}
