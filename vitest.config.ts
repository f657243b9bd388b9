import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/unit/fast-check-seed.ts'],
    // The unit tests are pure functions over the math and the demos' parameters: no test changes a
    // module's state, so the files share one module graph a worker (measured on 2 cores: 25 s → 5 s,
    // most of it was loading the same modules again for each of the 32 files).
    isolate: false,
    maxWorkers: 2,
  },
});
