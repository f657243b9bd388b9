// Finds a Chromium for the browser tests, and says which flags it needs here.
// Order: $CHROMIUM_PATH, Playwright's own cache, then the usual system names; a headless shell
// (Chromium without its browser UI, which Playwright itself uses for headless runs) before a full
// Chromium. Measured here (six page loads, 2 cores): the full Chromium spends 32 s of CPU, 8 of them
// in the address bar's popup page that it preloads for every window; the shell 18 s.
import { existsSync, readdirSync } from 'node:fs';
import { homedir } from 'node:os';
import { join } from 'node:path';

/** Flags headless Chromium needs as root on a closed network, with software WebGL. */
export const CHROMIUM_FLAGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--ignore-gpu-blocklist',
];

const SYSTEM_SHELLS = ['/usr/lib/chromium/chromium-headless-shell', '/usr/bin/chromium-headless-shell'];

const SYSTEM_NAMES = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/lib/chromium/chromium',
  '/snap/bin/chromium',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/opt/google/chrome/chrome',
  '/Applications/Chromium.app/Contents/MacOS/Chromium',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
];

/** Playwright's downloads of one kind ('chromium' or 'chromium_headless_shell'), newest first. */
function playwrightCache(kind) {
  const root = process.env.PLAYWRIGHT_BROWSERS_PATH || join(homedir(), '.cache', 'ms-playwright');
  if (!existsSync(root)) return [];
  const files =
    kind === 'chromium'
      ? [['chrome-linux64', 'chrome'], ['chrome-linux', 'chrome'], ['chrome-mac', 'Chromium.app', 'Contents', 'MacOS', 'Chromium']]
      : [['chrome-headless-shell-linux64', 'chrome-headless-shell'], ['chrome-linux', 'headless_shell'], ['chrome-headless-shell-mac-x64', 'chrome-headless-shell'], ['chrome-headless-shell-mac-arm64', 'chrome-headless-shell']];
  return readdirSync(root)
    .filter((d) => new RegExp(`^${kind}-\\d+$`).test(d))
    .sort((a, b) => Number(b.split('-').pop()) - Number(a.split('-').pop()))
    .flatMap((d) => files.map((f) => join(root, d, ...f)));
}

/**
 * The first Chromium found, as { path, source, shell }, or null: a headless shell first unless
 * `full` is asked for (Lighthouse measures the browser readers use).
 */
export function findChromium({ full = false } = {}) {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) {
    if (existsSync(fromEnv)) return { path: fromEnv, source: 'CHROMIUM_PATH', shell: /headless.shell/.test(fromEnv) };
    throw new Error(`CHROMIUM_PATH is set to ${fromEnv}, but no file is there.`);
  }
  const candidates = [
    ...(full ? [] : [...playwrightCache('chromium_headless_shell').map((p) => [p, "Playwright's cache", true]), ...SYSTEM_SHELLS.map((p) => [p, 'the system', true])]),
    ...playwrightCache('chromium').map((p) => [p, "Playwright's cache", false]),
    ...SYSTEM_NAMES.map((p) => [p, 'the system', false]),
  ];
  for (const [path, source, shell] of candidates) if (existsSync(path)) return { path, source, shell };
  return null;
}
