/**
 * What the 3D view draws over the lit mesh: the normals hedgehog (a line
 * along each vertex normal, by the same normal matrix as the lighting) and
 * the light gizmos (a round point in the light's colour at its place on
 * screen).
 */
import type { SceneLight } from '../scene/types';
import { drawGeometry, type Geometry } from './geometry';
import { gizmoPosition, type Frame } from './frame';
import type { ProgramCache } from './program';
import hedgehogVert from '../../shaders/hedgehog.vert.glsl?raw';
import gizmoVert from '../../shaders/gizmo.vert.glsl?raw';
import solidFrag from '../../shaders/solid.frag.glsl?raw';

const identity4 = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/** The hedgehog's lines are 12 % of the mesh's radius long (in object units scaled as Model·View scales). */
export function drawHedgehog(gl: WebGL2RenderingContext, programs: ProgramCache, frame: Frame, lines: () => Geometry, meshRadius: number): void {
  const p = programs.get('hedgehog', hedgehogVert, solidFrag, {});
  if (!programs.poll(p)) return;
  const at = (name: string) => p.uniforms.get(name) ?? null;
  gl.useProgram(p.program);
  gl.uniformMatrix4fv(at('u_modelView'), false, frame.modelView);
  gl.uniformMatrix4fv(at('u_projection'), false, frame.projection);
  gl.uniformMatrix3fv(at('u_normalMatrix'), false, frame.normalMatrix);
  const scale = Math.hypot(frame.modelView[0], frame.modelView[1], frame.modelView[2]);
  gl.uniform1f(at('u_length'), meshRadius * scale * 0.12);
  gl.uniform3f(at('u_color'), 0.1, 0.9, 1.0);
  gl.uniform1i(at('u_round'), 0);
  drawGeometry(gl, lines());
}

/** One gizmo per light, `sizePx` pixels of the target across, placed in float64 (gizmoPosition). */
export function drawGizmos(gl: WebGL2RenderingContext, programs: ProgramCache, frame: Frame, lights: readonly SceneLight[], sizePx: number): void {
  const p = programs.get('gizmo', gizmoVert, solidFrag, {});
  if (!programs.poll(p)) return;
  const at = (name: string) => p.uniforms.get(name) ?? null;
  gl.useProgram(p.program);
  gl.uniformMatrix4fv(at('u_projection'), false, identity4);
  gl.uniform1f(at('u_size'), sizePx);
  gl.uniform1i(at('u_round'), 1);
  gl.disable(gl.DEPTH_TEST);
  for (const l of lights) {
    const pos = gizmoPosition(frame, l);
    if (!pos) continue;
    gl.uniform3f(at('u_lightPosition'), pos[0], pos[1], pos[2]);
    const m = Math.max(l.Id[0], l.Id[1], l.Id[2], 1e-6);
    gl.uniform3f(at('u_color'), Math.min(1, l.Id[0] / m), Math.min(1, l.Id[1] / m), Math.min(1, l.Id[2] / m));
    gl.drawArrays(gl.POINTS, 0, 1);
  }
  gl.enable(gl.DEPTH_TEST);
}
