/**
 * Offline use: registers the service worker that precaches the built site
 * (configured in vite.config.ts). When a newer build is on the server, it
 * waits; a banner says so and reloads into it only when the user asks, so a
 * lecture is never reloaded under a student's hands and nobody keeps a stale
 * copy without knowing. In the dev server the registration is a no-op.
 */
import { registerSW } from 'virtual:pwa-register';
import { t, type Language, type MessageKey } from './i18n';

export interface OfflineStatus {
  /** the whole site is cached: the next visit works without network */
  ready: boolean;
  /** a newer version waits for the user's reload */
  updateWaiting: boolean;
}

export function registerOffline(host: HTMLElement, lang: () => Language): OfflineStatus {
  const status: OfflineStatus = { ready: false, updateWaiting: false };
  const button = (key: MessageKey, action: () => void) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.i18n = key;
    b.textContent = t(lang(), key);
    b.addEventListener('click', action);
    return b;
  };
  const update = registerSW({
    onNeedRefresh() {
      status.updateWaiting = true;
      const banner = document.createElement('div');
      banner.className = 'update-banner';
      banner.setAttribute('role', 'status');
      const text = document.createElement('span');
      text.dataset.i18n = 'offline.update';
      text.textContent = t(lang(), 'offline.update');
      // the state is in the URL and in localStorage: the reload keeps the scene
      const reload = button('offline.reload', () => {
        const controlled = navigator.serviceWorker?.controller != null;
        void update(true).then(() => {
          // a controlled page reloads when the new worker takes over ('controlling'); a page that the
          // first visit left uncontrolled never gets that event, so it reloads itself, as does a page
          // whose worker does not take over within 3 s
          if (!controlled) location.reload();
          else setTimeout(() => location.reload(), 3000);
        });
      });
      reload.dataset.action = 'update-reload';
      banner.append(text, reload, button('offline.later', () => banner.remove()));
      host.querySelector('.update-banner')?.remove();
      host.append(banner);
    },
    onOfflineReady() {
      status.ready = true;
    },
  });
  return status;
}
