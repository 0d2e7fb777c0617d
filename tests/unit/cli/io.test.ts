import { afterAll, describe, expect, it } from 'vitest';
import { spawn, spawnSync, execFileSync } from 'node:child_process';
import { chmodSync, mkdtempSync, writeFileSync, readFileSync, symlinkSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';

// The CLI against the operating system: every fault is one line on stderr with
// status 2 (no stack trace), reads stop at the size limit, a closed output pipe
// ends quietly. The real binary runs in a child process.
const bin = resolve('bin/phong-lab.mjs');
const dir = mkdtempSync(join(tmpdir(), 'phong-lab-os-'));
const example = readFileSync('examples/reflection.json', 'utf8');
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function sh(command: string) {
  const r = spawnSync('bash', ['-c', command], { encoding: 'utf8', env: { ...process.env, BIN: bin, DIR: dir }, maxBuffer: 8 * 1024 * 1024, timeout: 60_000 });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

/** one line, naming the input and the reason, no stack trace */
function oneLine(err: string, name: string, reason: RegExp) {
  const lines = err.trim().split('\n');
  expect(lines, err).toHaveLength(1);
  expect(lines[0]).toContain(name);
  expect(lines[0]).toMatch(reason);
  expect(err).not.toMatch(/\n\s+at |Error:/);
}

// each case starts node (with tsx) a few times: seconds, more on a busy machine
describe('phong-lab solve against the operating system', { timeout: 60_000 }, () => {
  it('names a missing file, a directory as FILE and a directory on standard input', () => {
    let r = sh('node "$BIN" solve "$DIR/nothing.json"');
    expect(r.code).toBe(2);
    oneLine(r.err, 'nothing.json', /no such file/);
    r = sh('node "$BIN" solve "$DIR"');
    expect(r.code).toBe(2);
    oneLine(r.err, dir, /is a directory/);
    r = sh('node "$BIN" solve - < "$DIR"');
    expect(r.code).toBe(2);
    oneLine(r.err, 'stdin', /is a directory/);
  });

  it('names a file it may not read (permission denied)', () => {
    const p = join(dir, 'secret.json');
    writeFileSync(p, example);
    chmodSync(p, 0o000);
    // root reads anything: then the child runs without the capabilities that override file modes
    // (setpriv is in util-linux, part of every Debian system)
    const drop = process.getuid?.() === 0 ? 'setpriv --bounding-set=-dac_override,-dac_read_search ' : '';
    const r = sh(`${drop}node "$BIN" solve "${p}"`);
    expect(r.code, r.err).toBe(2);
    oneLine(r.err, 'secret.json', /permission denied/);
  });

  it('names a Unix socket and /proc/self/mem (an I/O error)', async () => {
    const socket = join(dir, 'scene.sock');
    const server = createServer().listen(socket);
    await new Promise((res) => server.once('listening', res));
    try {
      const r = await new Promise<{ code: number | null; err: string }>((res) => {
        const child = spawn('node', [bin, 'solve', socket]);
        let err = '';
        child.stderr.on('data', (d) => (err += d));
        child.on('close', (code) => res({ code, err }));
      });
      expect(r.code).toBe(2);
      oneLine(r.err, 'scene.sock', /socket/);
    } finally {
      server.close();
    }
    const r = sh('node "$BIN" solve /proc/self/mem');
    expect(r.code).toBe(2);
    oneLine(r.err, '/proc/self/mem', /input\/output error/);
  });

  it('stops endless input at the size limit in bounded memory: /dev/zero (directly and by symlink), < /dev/zero, yes |, /dev/urandom', async () => {
    symlinkSync('/dev/zero', join(dir, 'zero.json'));
    const cases: Array<[string, string]> = [
      ['exec node "$BIN" solve /dev/zero', '/dev/zero'],
      ['exec node "$BIN" solve "$DIR/zero.json"', 'zero.json'],
      ['exec node "$BIN" solve - < /dev/zero', 'stdin'],
      ['exec node "$BIN" solve - < <(yes)', 'stdin'],
      ['exec node "$BIN" solve - < <(cat /dev/urandom)', 'stdin'],
    ];
    for (const [command, name] of cases) {
      // `exec`: the child is node itself, so its peak resident memory (VmHWM) can be sampled while it runs
      const r = await new Promise<{ code: number | null; err: string; peakMB: number }>((res) => {
        const child = spawn('bash', ['-c', command], { env: { ...process.env, BIN: bin, DIR: dir } });
        let err = '', peak = 0;
        const sample = setInterval(() => {
          try {
            const m = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${child.pid}/status`, 'utf8'));
            if (m) peak = Math.max(peak, Number(m[1]) / 1024);
          } catch { /* exited */ }
        }, 10);
        child.stderr.on('data', (d) => (err += d));
        child.on('close', (code) => { clearInterval(sample); res({ code, err, peakMB: peak }); });
      });
      expect(r.code, command).toBe(2);
      oneLine(r.err, name, /too large \(over 50 MB/);
      // the limit is 50 MB: a reader that kept going would grow to gigabytes
      expect(r.peakMB, command).toBeGreaterThan(0);
      expect(r.peakMB, command).toBeLessThan(400);
    }
  }, 60_000);

  it('waits for a slow writer on a FIFO and reads what it sends', () => {
    const fifo = join(dir, 'scene.fifo');
    execFileSync('mkfifo', [fifo]);
    const half = Math.floor(example.length / 2);
    writeFileSync(join(dir, 'a'), example.slice(0, half));
    writeFileSync(join(dir, 'b'), example.slice(half));
    const r = sh(`(sleep 0.3; cat "$DIR/a"; sleep 0.3; cat "$DIR/b") > "${fifo}" & node "$BIN" solve "${fifo}"`);
    expect(r.code, r.err).toBe(0);
    expect(JSON.parse(r.out).points).toHaveLength(1);
  });

  it('reports a full disk on standard output in one line, and ends quietly when the reader closes the pipe', () => {
    let r = sh('node "$BIN" solve examples/reflection.json > /dev/full');
    expect(r.code).toBe(2);
    oneLine(r.err, 'output', /no space left/);
    // head closes the pipe after 100 bytes of a large sheet: no message, the status of a closed pipe
    r = sh('set -o pipefail; node "$BIN" sheet --seeds 1-200 | head -c 100 > /dev/null');
    expect(r.err).toBe('');
    expect(r.code).toBe(141);
  });

  it('treats a byte-order mark alike in a file and on standard input', () => {
    const p = join(dir, 'bom.json');
    writeFileSync(p, `\ufeff${example}`);
    const a = sh(`node "$BIN" solve "${p}"`), b = sh(`node "$BIN" solve - < "${p}"`), plain = sh('node "$BIN" solve examples/reflection.json');
    expect(a.code, a.err).toBe(0);
    expect(b.code, b.err).toBe(0);
    expect(a.out).toBe(plain.out);
    expect(b.out).toBe(plain.out);
  });

  it('echoes no control character: keys and file names with newlines and escape sequences are quoted', () => {
    const name = join(dir, 'evil\n\u001b[31mname.json');
    writeFileSync(name, JSON.stringify({ ...JSON.parse(example), 'bad\nkey\u001b[2J': 1 }));
    const r = spawnSync('node', [bin, 'solve', name], { encoding: 'utf8' });
    expect(r.status).toBe(2);
    expect(r.stderr).not.toContain('\u001b');
    const lines = r.stderr.trim().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toContain('evil\\n\\x1b[31mname.json');
    expect(lines[0]).toContain('["bad\\nkey\\x1b[2J"]: unknown key');
  });
});
