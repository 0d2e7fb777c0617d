/**
 * The scene's files: *Szene laden* and *OBJ-Datei laden* (read in a worker
 * by file-import.ts, loaded on first use) and *Szene speichern*, in the
 * format of `phong-lab solve`.
 */
import { quoteName } from '../scene/validate';
import type { FileImport } from './file-import';
import { formatCount, t } from './i18n';
import type { Messages } from './messages';
import { sceneOf, stateFromScene, type Store } from './state';
import type { View3D } from './view3d';

export function bindSceneFiles(doc: Document, store: Store, messages: Messages, view: View3D, opened: (files: FileImport) => void): void {
  const $ = (id: string) => doc.getElementById(id) as HTMLInputElement;
  let importer: Promise<FileImport> | null = null;
  const load = () => (importer ??= import('./file-import').then(({ FileImport: Import }) => new Import({
    messages: messages.element,
    lang: () => store.state.lang,
    showMessage: (text, kind) => messages.show(text, kind),
    relabel: (box, label) => messages.relabel(box, label),
    acceptScene: (scene, fileName, points) => {
      store.replace(stateFromScene(scene, store.state, store.state.lang));
      const name = quoteName(fileName);
      messages.show((l) => `${t(l, 'scene.imported', { file: name })}${points > 1 ? ` ${t(l, 'scene.firstPoint', { count: formatCount(points, l) })}` : ''}`, 'info');
    },
    acceptMesh: (result, fileName) => view.showObj(result, fileName),
  })));
  const openFile = async (kind: 'scene' | 'obj', input: HTMLInputElement) => {
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    const files = await load();
    opened(files);
    await files.open(kind, file);
  };
  const sceneInput = $('scene-import');
  sceneInput.addEventListener('change', () => void openFile('scene', sceneInput));
  const objInput = $('obj-import');
  objInput.addEventListener('change', () => void openFile('obj', objInput));
  $('scene-export').addEventListener('click', () => {
    const blob = new Blob([`${JSON.stringify(sceneOf(store.state), null, 2)}\n`], { type: 'application/json' });
    const a = doc.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'phong-lab-scene.json';
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  });
}
