import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

/**
 * The built site's Content Security Policy: scripts only from the site
 * itself, no eval. style-src needs 'unsafe-inline' because KaTeX positions
 * its glyphs with style attributes and CodeMirror injects its theme as style
 * elements; neither can run code. See docs/reliability.md.
 */
export const contentSecurityPolicy = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

function csp(): Plugin {
  return {
    name: 'phong-lab-csp',
    apply: 'build',
    transformIndexHtml(html) {
      return html.replace('<meta charset="utf-8" />', `<meta charset="utf-8" />\n    <meta http-equiv="Content-Security-Policy" content="${contentSecurityPolicy}" />`);
    },
  };
}

// A relative base makes the built site work from any sub-path (GitHub Pages,
// a course server's folder) and from file-system copies.
//
// Offline after the first visit (lecture-hall Wi-Fi fails): a Workbox service
// worker precaches the whole build; a new build waits until the user chooses
// to reload (src/ui/offline.ts shows the prompt), so no page is silently stale
// and none is reloaded under a student's hands.
const offline = VitePWA({
  registerType: 'prompt',
  injectRegister: false, // registered by src/ui/offline.ts, a chunk of its own
  includeAssets: ['icon.svg'],
  manifest: {
    name: 'Phong Lab – die Beleuchtungsgleichung',
    short_name: 'Phong Lab',
    description: 'Interaktives Labor zur Phong-Beleuchtungsgleichung',
    lang: 'de',
    start_url: './',
    scope: './',
    display: 'standalone',
    background_color: '#ffffff',
    theme_color: '#1b2330',
    icons: [{ src: 'icon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' }],
  },
  workbox: {
    // Chromium and every current browser take the woff2 fonts; the woff/ttf fallbacks stay on the server
    globPatterns: ['**/*.{js,css,html,woff2,svg,webmanifest}'],
    // any navigation (links with ?stage=…, sub-paths) is answered by the precached page
    navigateFallback: 'index.html',
    cleanupOutdatedCaches: true,
    maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
  },
});

export default defineConfig({
  base: './',
  plugins: [csp(), offline],
  server: { port: 5173 },
  build: { target: 'es2022', assetsInlineLimit: 0 },
  // the import worker (src/ui/import-worker.ts) loads the OBJ reader on demand: module workers split chunks
  worker: { format: 'es' },
});
