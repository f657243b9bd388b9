// The cross-engine smoke suite (npm run test:engines, and last in npm test): the built site in Firefox and
// in WebKitGTK (Safari's engine), one project each, run side by side in two workers. tests/engines/smoke.spec.ts
// says what it checks; an engine that is not installed, or cannot start, is skipped with the reason.
import { defineConfig } from '@playwright/test';

export default defineConfig({
  testDir: '.',
  testMatch: 'smoke.spec.ts',
  outputDir: `${process.env.E2E_OUT ?? '../../test-results'}-engines`,
  globalSetup: './setup.ts',
  timeout: 180_000,
  fullyParallel: false,
  workers: 2,
  retries: 0,
  reporter: [['list']],
  projects: [{ name: 'firefox' }, { name: 'webkit' }],
});
