#!/usr/bin/env node
// Runs the TypeScript CLI directly (no build step): tsx compiles it on load.
// Exit status: 0 done, 2 bad input, usage or an I/O error (one line on stderr),
// 1 an internal error (one line; PHONG_LAB_DEBUG=1 adds the stack), and
// quietly 141 when the reader closed standard output early (as `yes | head`).
import { register } from 'tsx/esm/api';

register();
const { run } = await import('../src/cli/main.ts');
const { OutputClosed, WriteError, decodeText, readBounded, writeAll } = await import('../src/cli/io.ts');
const { limits } = await import('../src/scene/types.ts');

const fail = (line, code) => {
  try { process.stderr.write(`phong-lab: ${line}\n`); } catch { /* stderr closed too */ }
  process.exit(code);
};
let code;
try {
  code = run(process.argv.slice(2), {
    // synchronous writes: an error is thrown here (not an unhandled 'error' event later)
    stdout: (text) => writeAll(1, text),
    stderr: (text) => { try { process.stderr.write(text); } catch { /* nothing left to tell */ } },
    readStdin: () => decodeText(readBounded(0, limits.maxFileBytes)),
  });
} catch (e) {
  if (e instanceof OutputClosed) process.exit(141);
  if (e instanceof WriteError) fail(`cannot write the output: ${e.message}`, 2);
  fail(`internal error: ${e instanceof Error ? e.message : String(e)}${process.env.PHONG_LAB_DEBUG ? `\n${e?.stack ?? ''}` : ''}`, 1);
}
process.exitCode = code;
