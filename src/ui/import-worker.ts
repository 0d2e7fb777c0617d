/**
 * The import worker: reads a scene file or an OBJ mesh and checks it away
 * from the page, so that a 50 MB file never holds up a drag or a click. It
 * answers one request and then has nothing more to do; the page terminates it
 * when the answer is in or when the user cancels.
 */
import { importFailure, readAndCheck, transferables, type ImportKind, type WorkerReply } from './file-read';

const scope = self as unknown as { onmessage: ((e: MessageEvent<{ kind: ImportKind; file: File }>) => void) | null; postMessage(m: WorkerReply, transfer?: Transferable[]): void };

scope.onmessage = (e) => {
  const { kind, file } = e.data;
  readAndCheck(kind, file, (progress) => scope.postMessage({ type: 'progress', progress })).then(
    (answer) => scope.postMessage({ type: 'done', answer }, transferables(answer)),
    (err: unknown) => scope.postMessage({ type: 'failed', failure: importFailure(err) }),
  );
};
