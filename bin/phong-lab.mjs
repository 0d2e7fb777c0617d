#!/usr/bin/env node
// Runs the TypeScript CLI directly (no build step): tsx compiles it on load.
import { readFileSync } from 'node:fs';
import { register } from 'tsx/esm/api';

register();
const { run } = await import('../src/cli/main.ts');
const code = run(process.argv.slice(2), {
  stdout: (text) => process.stdout.write(text),
  stderr: (text) => process.stderr.write(text),
  readStdin: () => readFileSync(0, 'utf8'),
});
process.exitCode = code;
