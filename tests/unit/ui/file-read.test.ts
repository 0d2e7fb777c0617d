import { describe, expect, it } from 'vitest';
import { failureReason, importFailure, readAndCheck, readText, transferables, type ImportProgress } from '../../../src/ui/file-read';
import { parseObj } from '../../../src/mesh/obj';

const scene = (points: number) => ({
  ambient: [0.1, 0.1, 0.1],
  material: { ka: [1, 1, 1], kd: [0.5, 0.5, 0.5], ks: [0.5, 0.5, 0.5], n: 9 },
  lights: [{ position: [1, 2, 3], Id: [1, 1, 1], Is: [1, 1, 1] }],
  camera: { eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0] },
  points: Array.from({ length: points }, (_, i) => ({ position: [i, 0, 1], normal: [0, 0, 1] })),
});

describe('readText', () => {
  it('joins the pieces of a stream without breaking characters that span two pieces', async () => {
    // 'ü' and '€' are two and three bytes; the stream cuts the bytes where it likes
    const text = 'Grüße, 5 €\n'.repeat(20_000);
    const seen: number[] = [];
    const out = await readText(new Blob([text]), (n) => seen.push(n));
    expect(out).toBe(text);
    expect(seen.at(-1)).toBe(new TextEncoder().encode(text).length);
    for (let i = 1; i < seen.length; i++) expect(seen[i]).toBeGreaterThan(seen[i - 1]);
  });

  it('drops a byte-order mark, as Blob.text() does', async () => {
    const blob = new Blob([new Uint8Array([0xef, 0xbb, 0xbf]), '{"a": 1}']);
    expect(await readText(blob, () => {})).toBe(await blob.text());
    expect(await readText(blob, () => {})).toBe('{"a": 1}');
  });
});

describe('readAndCheck', () => {
  it('reads a scene, reports from 0 on, and hands over the first of its points with their count', async () => {
    const progress: ImportProgress[] = [];
    const answer = await readAndCheck('scene', new Blob([JSON.stringify(scene(500))]), (p) => progress.push(p));
    expect(progress[0]).toEqual({ phase: 'reading', fraction: 0 });
    for (const p of progress) expect(p.fraction).toBeGreaterThanOrEqual(0), expect(p.fraction).toBeLessThanOrEqual(1);
    expect(answer.kind).toBe('scene');
    if (answer.kind !== 'scene' || !answer.result.ok) throw new Error('expected a scene');
    expect(answer.points).toBe(500);
    expect(answer.result.scene.points).toEqual([{ position: [0, 0, 1], normal: [0, 0, 1] }]);
    expect(answer.result.scene.material.n).toBe(9);
    expect(transferables(answer)).toEqual([]);
  });

  it('refuses a bad scene with the same problems as the reader itself', async () => {
    const answer = await readAndCheck('scene', new Blob(['\ufeff{"n": 1, "n": 2}']), () => {});
    if (answer.kind !== 'scene' || answer.result.ok) throw new Error('expected a refusal');
    expect(answer.result.problems).toEqual([{ path: 'n', message: 'is given twice (only one value is allowed)' }]);
    expect(answer.points).toBe(0);
  });

  it('reads an OBJ mesh, knows whether it is closed, and names its buffers for the hand-over', async () => {
    const tetra = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
    const closed = await readAndCheck('obj', new Blob([tetra]), () => {});
    if (closed.kind !== 'obj' || !closed.result.ok) throw new Error('expected a mesh');
    expect(closed.result.mesh.closed).toBe(true);
    expect(closed.result.triangles).toBe(4);
    const buffers = transferables(closed);
    expect(buffers).toHaveLength(3);
    expect(new Set(buffers).size).toBe(3);
    const open = await readAndCheck('obj', new Blob(['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n']), () => {});
    if (open.kind !== 'obj' || !open.result.ok) throw new Error('expected a mesh');
    expect(open.result.mesh.closed).toBe(false);
  });

  it('passes a read error on (a stream that fails, as a file removed after it was chosen)', async () => {
    const failing = { size: 10, stream: () => new ReadableStream({ pull: (c) => c.error(new DOMException('the file changed', 'NotReadableError')) }) } as unknown as Blob;
    const e = await readAndCheck('scene', failing, () => {}).catch((err: unknown) => err);
    expect(importFailure(e)).toEqual({ during: 'reading', reason: 'NotReadableError: the file changed' });
    expect(importFailure(new RangeError('Invalid array length'))).toEqual({ during: 'checking', reason: 'RangeError: Invalid array length' });
    expect(failureReason('plain')).toBe('plain');
  });
});

describe('parseObj progress', () => {
  it('is told how far it has read, every 65 536 lines, in increasing fractions below 1', () => {
    const lines = 200_000;
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' + 'f 1 2 3\n'.repeat(lines);
    const seen: number[] = [];
    const r = parseObj(text, undefined, (f) => seen.push(f));
    expect(r.ok).toBe(true);
    expect(seen).toHaveLength(Math.floor((lines + 3) / 65_536));
    for (let i = 0; i < seen.length; i++) {
      expect(seen[i]).toBeGreaterThan(i === 0 ? 0 : seen[i - 1]);
      expect(seen[i]).toBeLessThan(1);
    }
  });
});
