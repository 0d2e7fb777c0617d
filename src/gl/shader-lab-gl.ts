/**
 * The shader lab's own WebGL2 context: it compiles the student's functions
 * inside the fixed template and renders them into float targets. Being a
 * separate context, a broken or lost one never touches the main view.
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { normalMatrix } from '../math/mat4';
import { uvSphere } from '../mesh/sphere';
import type { LabImages } from '../lesson/shader-grading';
import { cameraLights, labMatrices } from '../lesson/shader-grading';
import type { Stage } from '../lesson/shader-stages';
import labVert from '../../shaders/lab.vert.glsl?raw';
import labFrag from '../../shaders/lab.frag.glsl?raw';

export interface CompileProblem {
  /** line in the student's code (1-based), or null for a link problem */
  line: number | null;
  /** the driver's words */
  message: string;
}

export type CompileResult = { ok: true; program: WebGLProgram } | { ok: false; problems: CompileProblem[] };

export class ShaderLabGL {
  readonly canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  private vao: WebGLVertexArrayObject | null = null;
  private count = 0;
  private targets: { fbo: WebGLFramebuffer; textures: WebGLTexture[]; depth: WebGLRenderbuffer } | null = null;
  lost = false;
  /** float render targets (EXT_color_buffer_float): without them a shader compiles but cannot be graded */
  floatTargets = true;

  constructor(readonly size = 160) {
    this.canvas = document.createElement('canvas');
    this.canvas.width = size;
    this.canvas.height = size;
    const gl = this.canvas.getContext('webgl2');
    if (!gl) throw new Error('WebGL2 is not available');
    this.gl = gl;
    this.floatTargets = gl.getExtension('EXT_color_buffer_float') !== null;
    this.canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      this.lost = true;
    });
    this.canvas.addEventListener('webglcontextrestored', () => {
      this.lost = false;
      this.vao = null;
      this.targets = null;
      // extensions belong to the context: a restored one has none enabled, and its float targets
      // would be incomplete (a correct shader graded as wrong with a maximum error of 0)
      this.floatTargets = gl.getExtension('EXT_color_buffer_float') !== null;
    });
  }

  /** Compiles the student's code in the template; problems carry the student's line numbers. */
  compile(studentCode: string, stage: Stage): CompileResult {
    const gl = this.gl;
    const lights = stage.terms.diffuse || stage.terms.specular ? stage.scene.lights.length : 0;
    const header = `#define LIGHTS ${lights}\n#define VERTEX_SIDE ${stage.vertexSide ? 1 : 0}\n`;
    const frag = labFrag.replace(/^(#version[^\n]*\n)/, `$1${header}`).replace('STUDENT_CODE', studentCode);
    const compileOne = (type: number, src: string) => {
      const sh = gl.createShader(type)!;
      gl.shaderSource(sh, src);
      gl.compileShader(sh);
      return sh;
    };
    const vs = compileOne(gl.VERTEX_SHADER, labVert);
    const fs = compileOne(gl.FRAGMENT_SHADER, frag);
    const problems: CompileProblem[] = [];
    if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(fs) ?? '';
      for (const line of log.split('\n')) {
        const m = /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/.exec(line.trim());
        if (m && line.startsWith('ERROR')) problems.push({ line: Number(m[1]), message: m[2] });
      }
      if (problems.length === 0) problems.push({ line: null, message: log.trim() || 'compile failed' });
    }
    if (problems.length) {
      gl.deleteShader(vs);
      gl.deleteShader(fs);
      return { ok: false, problems };
    }
    const program = gl.createProgram()!;
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.bindAttribLocation(program, 0, 'a_position');
    gl.bindAttribLocation(program, 1, 'a_normal');
    gl.linkProgram(program);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(program) ?? 'link failed';
      gl.deleteProgram(program);
      return { ok: false, problems: [{ line: null, message: log.trim() }] };
    }
    return { ok: true, program };
  }

  /** Renders a program into the float targets and reads them back. */
  render(program: WebGLProgram, stage: Stage): LabImages {
    const gl = this.gl;
    const n = this.size;
    if (!this.vao) {
      // coarse on purpose: interpolated normals then fall visibly short of unit length,
      // so forgetting to normalise them shows
      const mesh = uvSphere(20, 10);
      this.vao = gl.createVertexArray()!;
      gl.bindVertexArray(this.vao);
      for (const [slot, data] of [[0, mesh.positions], [1, mesh.normals]] as const) {
        const b = gl.createBuffer()!;
        gl.bindBuffer(gl.ARRAY_BUFFER, b);
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
        gl.enableVertexAttribArray(slot);
        gl.vertexAttribPointer(slot, 3, gl.FLOAT, false, 0, 0);
      }
      const ib = gl.createBuffer()!;
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
      gl.bindVertexArray(null);
      this.count = mesh.indices.length;
    }
    if (!this.targets) {
      const fbo = gl.createFramebuffer()!;
      gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      const textures = [0, 1, 2, 3].map((i) => {
        const t = gl.createTexture()!;
        gl.bindTexture(gl.TEXTURE_2D, t);
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, n, n);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t, 0);
        return t;
      });
      const depth = gl.createRenderbuffer()!;
      gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, n, n);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
      this.targets = { fbo, textures, depth };
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.targets.fbo);
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1, gl.COLOR_ATTACHMENT2, gl.COLOR_ATTACHMENT3]);
    gl.viewport(0, 0, n, n);
    for (let i = 0; i < 4; i++) gl.clearBufferfv(gl.COLOR, i, [0, 0, 0, 0]);
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1, 0);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.useProgram(program);
    const { view, modelView } = labMatrices(stage);
    const u = (name: string) => gl.getUniformLocation(program, name);
    const projection = glMat4.perspective(new Float32Array(16), (40 * Math.PI) / 180, 1, 0.5, 10) as Float32Array;
    gl.uniformMatrix4fv(u('u_projection'), false, projection);
    gl.uniformMatrix4fv(u('u_modelView'), false, Float32Array.from(modelView));
    gl.uniformMatrix4fv(u('u_view'), false, Float32Array.from(view));
    const nm = new Array<number>(9).fill(0);
    normalMatrix(nm, modelView);
    gl.uniformMatrix3fv(u('u_normalMatrixTrue'), false, Float32Array.from(nm));
    const s = stage.scene;
    gl.uniform3fv(u('u_Ia'), s.ambient);
    gl.uniform3fv(u('u_ka'), s.ka);
    gl.uniform3fv(u('u_kd'), s.kd);
    gl.uniform3fv(u('u_ks'), s.ks);
    gl.uniform1f(u('u_n'), s.n);
    const pad = (rows: number[][]) => Float32Array.from([...rows.flat(), ...new Array(Math.max(0, 9 - rows.length * 3)).fill(0)]);
    const cam = cameraLights(stage).map((l) => [...l.position]);
    gl.uniform3fv(u('u_lightPosition[0]'), pad(stage.vertexSide ? [] : cam));
    gl.uniform3fv(u('u_lightWorld[0]'), pad(s.lights.map((l) => l.position)));
    gl.uniform3fv(u('u_Id[0]'), pad(s.lights.map((l) => l.Id)));
    gl.uniform3fv(u('u_Is[0]'), pad(s.lights.map((l) => l.Is)));
    gl.uniform3fv(u('u_attenuation[0]'), pad(s.lights.map((l) => l.attenuation)));
    gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, this.count, gl.UNSIGNED_INT, 0);
    gl.bindVertexArray(null);
    const read = (i: number) => {
      const out = new Float32Array(n * n * 4);
      gl.readBuffer(gl.COLOR_ATTACHMENT0 + i);
      gl.readPixels(0, 0, n, n, gl.RGBA, gl.FLOAT, out);
      return out;
    };
    const images = { width: n, height: n, color: read(0), position: read(1), normal: read(2), object: read(3) };
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return images;
  }
}
