/**
 * Reading and writing for the CLI against a hostile operating system: reads
 * are bounded in bytes (so /dev/zero, `yes |` or an endless FIFO stop at the
 * limit instead of filling memory), every system error becomes one line in
 * plain words, and a closed output pipe is told apart from a real write error.
 */
import { closeSync, fstatSync, openSync, readSync, writeSync } from 'node:fs';

/** A problem with the input that the user can fix: one line, no stack trace. */
export class ReadError extends Error {}

/** The reader closed standard output early (`| head`): stop quietly. */
export class OutputClosed extends Error {}

/** Writing failed for another reason (a full disk, an I/O error). */
export class WriteError extends Error {}

const reasons: Record<string, string> = {
  ENOENT: 'no such file',
  EACCES: 'permission denied',
  EPERM: 'operation not permitted',
  EISDIR: 'is a directory, not a scene file',
  ENOTDIR: 'a part of the path is not a directory',
  ENXIO: 'is a socket or a device without a reader side, not a file',
  EIO: 'input/output error while reading',
  ELOOP: 'too many symbolic links',
  ENAMETOOLONG: 'the file name is too long',
  EMFILE: 'too many open files',
  ENFILE: 'too many open files in the system',
  ENOSPC: 'no space left on the device',
  EDQUOT: 'disk quota exceeded',
  EROFS: 'read-only file system',
  EINVAL: 'cannot be read (invalid argument)',
  EBADF: 'is not open',
};

/** A system error code in words (unknown codes are named as they are). */
export function osReason(code: string | undefined): string {
  return (code && reasons[code]) ?? `cannot be read (${code ?? 'unknown error'})`;
}

const codeOf = (e: unknown) => (e as NodeJS.ErrnoException | null)?.code;

/** Sleeps briefly without a busy loop (for non-blocking descriptors that are not ready yet). */
function pause(ms: number): void {
  Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, ms);
}

/**
 * Reads a descriptor to its end, but never more than `limit` bytes: one byte
 * more and it stops with "too large". Waits for a slow writer (a pipe or FIFO
 * that is not ready) without spinning.
 */
export function readBounded(fd: number, limit: number): Buffer {
  const chunks: Buffer[] = [];
  let total = 0;
  const chunk = Buffer.allocUnsafe(1 << 16);
  for (;;) {
    let n: number;
    try {
      n = readSync(fd, chunk, 0, chunk.length, null);
    } catch (e) {
      const code = codeOf(e);
      if (code === 'EAGAIN' || code === 'EWOULDBLOCK') { pause(5); continue; }
      if (code === 'EOF') break;
      throw new ReadError(osReason(code));
    }
    if (n === 0) break;
    total += n;
    if (total > limit) throw new ReadError(`is too large (over ${limit / 1024 / 1024} MB; stopped reading there)`);
    chunks.push(Buffer.from(chunk.subarray(0, n)));
  }
  return Buffer.concat(chunks, total);
}

/** Reads a file by name, bounded like readBounded; directories and errors are ReadErrors. */
export function readFileBounded(path: string, limit: number): Buffer {
  let fd: number;
  try {
    fd = openSync(path, 'r');
  } catch (e) {
    throw new ReadError(osReason(codeOf(e)));
  }
  try {
    const st = fstatSync(fd);
    if (st.isDirectory()) throw new ReadError(reasons.EISDIR);
    // a regular file says its size at once; devices, FIFOs and /proc files are read up to the limit
    if (st.isFile() && st.size > limit) throw new ReadError(`is too large (${(st.size / 1024 / 1024).toFixed(1)} MB; at most ${limit / 1024 / 1024} MB)`);
    return readBounded(fd, limit);
  } finally {
    closeSync(fd);
  }
}

/** UTF-8 text, a byte-order mark dropped (the same for files and standard input). */
export function decodeText(bytes: Uint8Array): string {
  return new TextDecoder('utf-8', { fatal: false, ignoreBOM: false }).decode(bytes);
}

/** Writes all of the text to a descriptor; a closed pipe is OutputClosed, anything else a WriteError. */
export function writeAll(fd: number, text: string): void {
  const bytes = Buffer.from(text, 'utf8');
  let offset = 0;
  while (offset < bytes.length) {
    try {
      offset += writeSync(fd, bytes, offset, bytes.length - offset);
    } catch (e) {
      const code = codeOf(e);
      if (code === 'EAGAIN' || code === 'EWOULDBLOCK') { pause(5); continue; }
      if (code === 'EPIPE') throw new OutputClosed('output closed');
      throw new WriteError(code === 'ENOSPC' ? 'no space left on the device' : osReason(code).replace('while reading', 'while writing'));
    }
  }
}
