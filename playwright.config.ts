// Browser tests on the built site (dist/), in the system's Chromium (scripts/browser.mjs finds it;
// npm run test:e2e installs one first if there is none), headless, with software WebGL.
import { defineConfig } from '@playwright/test';
import { CHROMIUM_FLAGS, findChromium } from './scripts/browser.mjs';

// E2E_PORT and E2E_DIST let several runs share a machine (each with its own build: QE_OUT_DIR).
const PORT = Number(process.env.E2E_PORT ?? 4317);
const DIST = process.env.E2E_DIST ?? 'dist';

const chromium = findChromium();

export default defineConfig({
  testDir: 'tests/e2e',
  outputDir: process.env.E2E_OUT ?? 'test-results',
  timeout: 90_000,
  expect: { timeout: 20_000 },
  fullyParallel: true,
  workers: process.env.CI ? 2 : 2,
  retries: 0,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    browserName: 'chromium',
    headless: true,
    viewport: { width: 1280, height: 900 },
    launchOptions: {
      executablePath: chromium?.path,
      // The page's own pixels rastered on the CPU, not through the software GPU, which draws only the WebGL view
      // and the compositing then: the browser tests' CPU about 15% less, side by side (docs/performance.md).
      args: [...CHROMIUM_FLAGS, '--disable-gpu-rasterization'],
    },
    // A failed test keeps a trace (actions, console, network) to read; DOM snapshots and screenshots of the 1.5 MB
    // article made the whole run a third slower (docs/performance.md), this costs about 4%.
    trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false, sources: true },
    screenshot: 'off',
  },
  // The built site three ways, each served by `vite preview` (vite.config.ts: gzip, nosniff, a 404 for a
  // missing file): plainly (PORT), under a course site's sub-folder (PORT + 5, `--base`), and with a
  // strict Content-Security-Policy (PORT + 6, `--mode csp`); tests/e2e/fixtures/servers.ts knows these offsets.
  // --bypass-lock: Vite refuses a second preview server of the same project, and these are three. Vite's
  // own script, not npx, which took 2 s longer to start on this machine (4.3 s against 2.0 s, under load).
  webServer: [
    { args: '', port: PORT },
    { args: '--base /courses/math101/quaternions/', port: PORT + 5 },
    { args: '--mode csp', port: PORT + 6 },
  ].map(({ args, port }) => ({
    command: `node node_modules/vite/bin/vite.js preview --port ${port} --strictPort --bypass-lock ${args}`,
    env: { QE_OUT_DIR: DIST },
    url: `http://127.0.0.1:${port}/${args.includes('base') ? 'courses/math101/quaternions/' : ''}index.html`,
    reuseExistingServer: false,
    timeout: 30_000,
  })),
});
