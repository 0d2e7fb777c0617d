import { defineConfig } from 'vite';

// A relative base makes the built site work from any sub-path (GitHub Pages,
// a course server's folder) and from file-system copies.
export default defineConfig({
  base: './',
  server: { port: 5173 },
  build: { target: 'es2022', assetsInlineLimit: 0 },
});
