/** A small GLSL ES 3.00 highlighter for CodeMirror's StreamLanguage: comments, numbers, types, keywords, built-ins, uniforms. */
import type { StreamParser } from '@codemirror/language';

const types = new Set(['void', 'bool', 'int', 'uint', 'float', 'vec2', 'vec3', 'vec4', 'ivec2', 'ivec3', 'ivec4', 'bvec2', 'bvec3', 'bvec4', 'mat2', 'mat3', 'mat4']);
const keywords = new Set(['if', 'else', 'return', 'const', 'in', 'out', 'inout', 'uniform', 'true', 'false', 'highp', 'mediump', 'lowp', 'precision', 'struct', 'break', 'continue', 'for', 'while', 'do', 'discard']);
const builtins = new Set(['normalize', 'dot', 'cross', 'reflect', 'length', 'distance', 'max', 'min', 'pow', 'exp', 'log', 'exp2', 'log2', 'sqrt', 'inversesqrt', 'abs', 'sign', 'clamp', 'mix', 'step', 'smoothstep', 'transpose', 'inverse', 'determinant', 'sin', 'cos', 'tan', 'floor', 'ceil', 'fract', 'mod']);

export const glsl: StreamParser<{ comment: boolean }> = {
  name: 'glsl',
  startState: () => ({ comment: false }),
  token(stream, state) {
    if (state.comment) {
      if (stream.skipTo('*/')) {
        stream.pos += 2;
        state.comment = false;
      } else stream.skipToEnd();
      return 'comment';
    }
    if (stream.eatSpace()) return null;
    if (stream.match('//')) {
      stream.skipToEnd();
      return 'comment';
    }
    if (stream.match('/*')) {
      state.comment = true;
      return 'comment';
    }
    if (stream.match(/^(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?[uU]?/)) return 'number';
    if (stream.match(/^[A-Za-z_]\w*/)) {
      const w = stream.current();
      if (types.has(w)) return 'typeName';
      if (keywords.has(w)) return 'keyword';
      if (builtins.has(w)) return 'standard';
      return w.startsWith('u_') || w.startsWith('v_') ? 'special' : 'variableName';
    }
    stream.next();
    return null;
  },
  languageData: { commentTokens: { line: '//', block: { open: '/*', close: '*/' } } },
};
