/**
 * Programs compiled from a source pair and a define set, cached by that
 * set. With KHR_parallel_shader_compile the status is polled instead of
 * blocking, so a new variant can compile while another program draws.
 */
import { buildSource, definesKey, type Defines } from './shader-source';

export interface Program {
  /** `name|defines`: the cache's key */
  key: string;
  /** the source pair's name ('mesh') and the define set, of which the key is made */
  name: string;
  defines: Defines;
  program: WebGLProgram;
  /** false until compiled and linked (and, with the extension, reported complete) */
  ready: boolean;
  /** a link or compile error, in the driver's words */
  error?: string;
  uniforms: Map<string, WebGLUniformLocation>;
  attributes: Map<string, number>;
  /** names of the active uniforms (array uniforms without "[0]") */
  activeUniforms: string[];
  shaders: WebGLShader[];
}

const COMPLETION_STATUS_KHR = 0x91b1;

export class ProgramCache {
  private programs = new Map<string, Program>();
  /** KHR_parallel_shader_compile: programs compile without blocking the page */
  readonly parallel: boolean;
  /** how many programs were compiled since creation (for tests and benches) */
  compiled = 0;
  /** at most this many programs are kept; the least recently used specialised ones go first */
  maxPrograms = 24;
  /** the key of the program the last frame drew with: never evicted (a warm-up of its neighbours must not push it out) */
  inUse: string | null = null;
  /** told of every program the cache deletes, evicted or cleared */
  onDelete: ((p: Program) => void) | null = null;

  constructor(private gl: WebGL2RenderingContext) {
    this.parallel = gl.getExtension('KHR_parallel_shader_compile') !== null;
  }

  /** The program for this source pair and define set, starting its compile if new. */
  get(name: string, vertex: string, fragment: string, defines: Defines): Program {
    const key = `${name}|${definesKey(defines)}`;
    let p = this.programs.get(key);
    if (p) {
      // most recently used last
      this.programs.delete(key);
      this.programs.set(key, p);
    } else {
      p = this.compile(key, name, vertex, fragment, defines);
      this.programs.set(key, p);
      this.evict();
    }
    if (!p.ready && !p.error) this.poll(p);
    return p;
  }

  /** Deletes the least recently used programs beyond maxPrograms (the generic ones stay). */
  private evict(): void {
    if (this.programs.size <= this.maxPrograms) return;
    for (const [key, p] of this.programs) {
      if (this.programs.size <= this.maxPrograms) break;
      if (p.name !== 'mesh' || 'GENERIC' in p.defines || key === this.inUse) continue;
      this.delete(p);
    }
  }

  has(name: string, defines: Defines): boolean {
    return this.programs.has(`${name}|${definesKey(defines)}`);
  }

  /** Checks whether a pending program finished; never blocks when the extension is there. */
  poll(p: Program): boolean {
    if (p.ready || p.error) return p.ready;
    const gl = this.gl;
    if (this.parallel && !gl.getProgramParameter(p.program, COMPLETION_STATUS_KHR)) return false;
    if (!gl.getProgramParameter(p.program, gl.LINK_STATUS)) {
      const logs = [gl.getProgramInfoLog(p.program) ?? '', ...p.shaders.map((s) => gl.getShaderInfoLog(s) ?? '')];
      p.error = logs.filter((l) => l.trim()).join('\n') || 'link failed';
      return false;
    }
    const count = gl.getProgramParameter(p.program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < count; i++) {
      const info = gl.getActiveUniform(p.program, i)!;
      const base = info.name.replace(/\[0\]$/, '');
      p.activeUniforms.push(base);
      const loc = gl.getUniformLocation(p.program, info.name);
      if (loc) p.uniforms.set(base, loc);
    }
    const attribs = gl.getProgramParameter(p.program, gl.ACTIVE_ATTRIBUTES) as number;
    for (let i = 0; i < attribs; i++) {
      const info = gl.getActiveAttrib(p.program, i)!;
      p.attributes.set(info.name, gl.getAttribLocation(p.program, info.name));
    }
    p.ready = true;
    return true;
  }

  /** Deletes every program (their GL objects), e.g. after the context was lost. */
  clear(deleteObjects = true): void {
    if (deleteObjects) {
      for (const p of this.programs.values()) {
        for (const s of p.shaders) this.gl.deleteShader(s);
        this.gl.deleteProgram(p.program);
      }
    }
    const deleted = [...this.programs.values()];
    this.programs.clear();
    for (const p of deleted) this.onDelete?.(p);
  }

  delete(p: Program): void {
    for (const s of p.shaders) this.gl.deleteShader(s);
    this.gl.deleteProgram(p.program);
    this.programs.delete(p.key);
    this.onDelete?.(p);
  }

  get size(): number {
    return this.programs.size;
  }

  private compile(key: string, name: string, vertex: string, fragment: string, defines: Defines): Program {
    const gl = this.gl;
    const program = gl.createProgram()!;
    const shaders = [
      [gl.VERTEX_SHADER, buildSource(vertex, defines)],
      [gl.FRAGMENT_SHADER, buildSource(fragment, defines)],
    ].map(([type, source]) => {
      const s = gl.createShader(type as number)!;
      gl.shaderSource(s, source as string);
      gl.compileShader(s);
      gl.attachShader(program, s);
      return s;
    });
    // fixed attribute slots, so one vertex array object serves every variant
    gl.bindAttribLocation(program, 0, 'a_position');
    gl.bindAttribLocation(program, 1, 'a_normal');
    gl.bindAttribLocation(program, 2, 'a_center');
    gl.linkProgram(program);
    this.compiled++;
    return { key, name, defines, program, ready: false, uniforms: new Map(), attributes: new Map(), activeUniforms: [], shaders };
  }
}
