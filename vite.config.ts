import { defineConfig, type Plugin } from 'vite';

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
export default defineConfig({
  base: './',
  plugins: [csp()],
  server: { port: 5173 },
  build: { target: 'es2022', assetsInlineLimit: 0 },
});
