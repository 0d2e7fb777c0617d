/**
 * The shader lab's own WebGL2 context: it compiles the student's functions
 * inside the fixed template and renders them into float targets. Being a
 * separate context, a broken or lost one never touches the main view.
 * Its vertex array and float targets are made by the renderer's code
 * (geometry.ts, float-targets.ts); its compile is its own, because it maps
 * the driver's messages to the student's lines and must not wait for the
 * renderer's parallel compile.
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { uvSphere } from '../mesh/sphere';
import { bindAndClear, createFloatTargets, floatTargetsAvailable, readFloatTarget, type FloatTargets } from './float-targets';
import { drawGeometry, smoothGeometry, type Geometry } from './geometry';
import labVert from '../../shaders/lab.vert.glsl?raw';
import labFrag from '../../shaders/lab.frag.glsl?raw';

export interface CompileProblem {
  /** line in the student's code (1-based), or null for a link problem */
  line: number | null;
  /** the driver's words */
  message: string;
}

export type CompileResult = { ok: true; program: WebGLProgram } | { ok: false; problems: CompileProblem[] };

type RGB = ArrayLike<number>;

/**
 * What one lab frame draws, as plain data: the lesson works it out from its
 * stage (labFrame in src/lesson/shader-grading.ts), so this GL code knows
 * matrices, lights and a material, not stages.
 */
export interface LabFrame {
  /** lights in the template: 0 for a stage without diffuse and specular terms */
  lightCount: number;
  /** the stage computes its lights' positions in the vertex shader (from the world positions) */
  vertexSide: boolean;
  view: ArrayLike<number>;
  modelView: ArrayLike<number>;
  /** (T^T)^-1 of modelView's 3×3, column-major */
  normalMatrix: ArrayLike<number>;
  Ia: RGB;
  ka: RGB;
  kd: RGB;
  ks: RGB;
  n: number;
  /** at most 3: the template's arrays hold three */
  lights: ReadonlyArray<{ world: RGB; camera: RGB; Id: RGB; Is: RGB; attenuation: RGB }>;
}

/** The lab's float targets as read back: the student's I, camera-space P, the interpolated N and the object normal (RGBA each). */
export interface LabImages {
  width: number;
  height: number;
  color: Float32Array;
  position: Float32Array;
  normal: Float32Array;
  object: Float32Array;
}

export class ShaderLabGL {
  readonly canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  private sphere: Geometry | null = null;
  private targets: FloatTargets | null = null;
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
    this.floatTargets = floatTargetsAvailable(gl);
    this.canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      this.lost = true;
    });
    this.canvas.addEventListener('webglcontextrestored', () => {
      this.lost = false;
      this.sphere = null;
      this.targets = null;
      // extensions belong to the context: a restored one has none enabled, and its float targets
      // would be incomplete (a correct shader graded as wrong with a maximum error of 0)
      this.floatTargets = floatTargetsAvailable(gl);
    });
  }

  /** Compiles the student's code in the template; problems carry the student's line numbers. */
  compile(studentCode: string, frame: Pick<LabFrame, 'lightCount' | 'vertexSide'>): CompileResult {
    const gl = this.gl;
    const header = `#define LIGHTS ${frame.lightCount}\n#define VERTEX_SIDE ${frame.vertexSide ? 1 : 0}\n`;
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
  render(program: WebGLProgram, frame: LabFrame): LabImages {
    const gl = this.gl;
    const n = this.size;
    // coarse on purpose: interpolated normals then fall visibly short of unit length,
    // so forgetting to normalise them shows
    this.sphere ??= smoothGeometry(gl, uvSphere(20, 10));
    this.targets ??= createFloatTargets(gl, n, n, 4);
    bindAndClear(gl, this.targets);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.useProgram(program);
    const { view, modelView } = frame;
    const u = (name: string) => gl.getUniformLocation(program, name);
    const projection = glMat4.perspective(new Float32Array(16), (40 * Math.PI) / 180, 1, 0.5, 10) as Float32Array;
    gl.uniformMatrix4fv(u('u_projection'), false, projection);
    gl.uniformMatrix4fv(u('u_modelView'), false, Float32Array.from(modelView));
    gl.uniformMatrix4fv(u('u_view'), false, Float32Array.from(view));
    gl.uniformMatrix3fv(u('u_normalMatrixTrue'), false, Float32Array.from(frame.normalMatrix));
    gl.uniform3fv(u('u_Ia'), Float32Array.from(frame.Ia));
    gl.uniform3fv(u('u_ka'), Float32Array.from(frame.ka));
    gl.uniform3fv(u('u_kd'), Float32Array.from(frame.kd));
    gl.uniform3fv(u('u_ks'), Float32Array.from(frame.ks));
    gl.uniform1f(u('u_n'), frame.n);
    const pad = (rows: ReadonlyArray<RGB>) => Float32Array.from([...rows.flatMap((r) => Array.from(r)), ...new Array(Math.max(0, 9 - rows.length * 3)).fill(0)]);
    const lights = frame.lights;
    gl.uniform3fv(u('u_lightPosition[0]'), pad(frame.vertexSide ? [] : lights.map((l) => l.camera)));
    gl.uniform3fv(u('u_lightWorld[0]'), pad(lights.map((l) => l.world)));
    gl.uniform3fv(u('u_Id[0]'), pad(lights.map((l) => l.Id)));
    gl.uniform3fv(u('u_Is[0]'), pad(lights.map((l) => l.Is)));
    gl.uniform3fv(u('u_attenuation[0]'), pad(lights.map((l) => l.attenuation)));
    drawGeometry(gl, this.sphere);
    const [color, position, normal, object] = [0, 1, 2, 3].map((i) => readFloatTarget(gl, this.targets!, i));
    const images = { width: n, height: n, color, position, normal, object };
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return images;
  }
}
