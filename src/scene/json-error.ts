/**
 * Where is a JSON text broken? JavaScript engines word JSON.parse errors
 * differently and not all of them give a position, so this small scanner
 * (iterative, so deep nesting cannot overflow the stack) finds the first
 * error itself and says what was expected there, with line and column.
 * Only used after JSON.parse has failed.
 */
export interface JsonErrorLocation {
  line: number;
  column: number;
  reason: string;
}

const whitespace = new Set([' ', '\t', '\n', '\r']);

/**
 * Where a text stops being JSON: line, column and why. One function on purpose:
 * it is one iterative state machine over the text (no recursion, so 10⁵ levels
 * of nesting are fine), and its states share the position and the stack.
 */
export function locateJsonError(text: string): JsonErrorLocation | null {
  let i = 0;
  const stack: Array<'{' | '['> = [];
  // what may come next: a value, a key, or (after a value) a comma / closing bracket
  let expect: 'value' | 'key' | 'after' | 'firstValue' | 'firstKey' = 'value';

  const at = (pos: number, reason: string): JsonErrorLocation => {
    const before = text.slice(0, pos);
    const line = before.split('\n').length;
    return { line, column: pos - before.lastIndexOf('\n'), reason };
  };
  const found = (pos: number): string => (pos >= text.length ? 'the end of the text' : `"${text[pos]}"`);

  const skip = () => {
    while (i < text.length && whitespace.has(text[i])) i++;
  };

  const scanString = (): JsonErrorLocation | null => {
    const start = i;
    i++;
    while (i < text.length) {
      const c = text[i];
      if (c === '"') {
        i++;
        return null;
      }
      if (c === '\\') {
        const e = text[i + 1];
        if (e === 'u') {
          if (!/^[0-9a-fA-F]{4}$/.test(text.slice(i + 2, i + 6))) return at(i, 'bad \\u escape in a string');
          i += 6;
        } else if (e !== undefined && '"\\/bfnrt'.includes(e)) i += 2;
        else return at(i, 'bad escape in a string');
        continue;
      }
      if (c < ' ') return at(i, 'control character (e.g. a line break) inside a string');
      i++;
    }
    return at(start, 'string is not closed');
  };

  const scanNumber = (): JsonErrorLocation | null => {
    const m = /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?/.exec(text.slice(i, i + 400));
    if (!m || m[0] === '-' || m[0] === '') return at(i, `expected a number, found ${found(i)}`);
    i += m[0].length;
    return null;
  };

  for (;;) {
    skip();
    if (expect === 'value' || expect === 'firstValue') {
      if (expect === 'firstValue' && text[i] === ']') {
        stack.pop();
        i++;
        expect = 'after';
        continue;
      }
      const c = text[i];
      if (c === '{') {
        stack.push('{');
        i++;
        expect = 'firstKey';
        continue;
      }
      if (c === '[') {
        stack.push('[');
        i++;
        expect = 'firstValue';
        continue;
      }
      let problem: JsonErrorLocation | null = null;
      if (c === '"') problem = scanString();
      else if (c === '-' || (c >= '0' && c <= '9')) problem = scanNumber();
      else if (text.startsWith('true', i)) i += 4;
      else if (text.startsWith('false', i)) i += 5;
      else if (text.startsWith('null', i)) i += 4;
      else if (c === ']' || c === '}') return at(i, `expected a value, found ${found(i)} (a trailing comma?)`);
      else if (c === "'") return at(i, "strings need double quotes (\"), not '");
      else return at(i, `expected a value, found ${found(i)}`);
      if (problem) return problem;
      expect = 'after';
      continue;
    }
    if (expect === 'key' || expect === 'firstKey') {
      if (expect === 'firstKey' && text[i] === '}') {
        stack.pop();
        i++;
        expect = 'after';
        continue;
      }
      if (text[i] !== '"') {
        return at(i, text[i] === '}' ? 'expected a key, found "}" (a trailing comma?)' : `expected a key in double quotes, found ${found(i)}`);
      }
      const problem = scanString();
      if (problem) return problem;
      skip();
      if (text[i] !== ':') return at(i, `expected ":" after the key, found ${found(i)}`);
      i++;
      expect = 'value';
      continue;
    }
    // after a value
    const top = stack[stack.length - 1];
    if (top === undefined) {
      if (i < text.length) return at(i, `unexpected ${found(i)} after the end of the JSON value`);
      return null;
    }
    const c = text[i];
    if (c === ',') {
      i++;
      expect = top === '{' ? 'key' : 'value';
    } else if ((c === '}' && top === '{') || (c === ']' && top === '[')) {
      stack.pop();
      i++;
    } else {
      return at(i, `expected "," or "${top === '{' ? '}' : ']'}", found ${found(i)}`);
    }
  }
}
