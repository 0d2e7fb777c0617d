import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    // bench/'s own tests sit beside it: tests/ never imports bench/ (tests/unit/layers.test.ts)
    include: ['tests/unit/**/*.test.ts', 'bench/**/*.test.ts'],
    environment: 'node',
    // property tests over 1000 seeds and 200k-vertex meshes take 1–3 s alone and over 5 s (vitest's default)
    // on a loaded machine; a slow machine is no failure (timings are for bench/, not for tests)
    testTimeout: 30_000,
  },
});
