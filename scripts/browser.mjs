// Finds a Chromium for the browser tests, and says which flags it needs here; and the other engines
// of the smoke suite (tests/engines): Firefox, WebKitGTK's WebDriver and MiniBrowser, and Xvfb.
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

/** The Debian packages of the smoke suite's engines (ensure-browser.mjs installs the missing ones as root). */
export const ENGINE_PACKAGES = { firefox: 'firefox-esr', webkitDriver: 'webkit2gtk-driver', miniBrowser: 'webkit2gtk-driver', xvfb: 'xvfb' };

/** WebKitGTK's MiniBrowser, in the library's folder (libwebkit2gtk-4.1, which webkit2gtk-driver brings, or 6.0). */
function miniBrowsers() {
  return ['/usr/lib', '/usr/lib64', '/usr/libexec'].flatMap((lib) => {
    if (!existsSync(lib)) return [];
    const arch = readdirSync(lib).filter((d) => /-linux-gnu$/.test(d));
    return ['', ...arch].flatMap((a) => ['webkit2gtk-4.1', 'webkitgtk-6.0', 'webkit2gtk-4.0'].map((v) => join(lib, a, v, 'MiniBrowser')));
  });
}

/**
 * Where each engine of the smoke suite is, or null: { firefox, webkitDriver, miniBrowser, xvfb }. $FIREFOX_PATH,
 * $WEBKIT_DRIVER_PATH and $MINIBROWSER_PATH come first.
 */
export function findEngines() {
  const first = (paths) => paths.find((p) => p && existsSync(p)) ?? null;
  return {
    firefox: first([process.env.FIREFOX_PATH, '/usr/bin/firefox-esr', '/usr/bin/firefox', '/usr/lib/firefox-esr/firefox-esr', '/usr/lib/firefox/firefox']),
    webkitDriver: first([process.env.WEBKIT_DRIVER_PATH, '/usr/bin/WebKitWebDriver', '/usr/libexec/webkit2gtk-4.1/WebKitWebDriver']),
    miniBrowser: first([process.env.MINIBROWSER_PATH, ...miniBrowsers()]),
    xvfb: first(['/usr/bin/Xvfb', '/usr/X11R6/bin/Xvfb']),
  };
}
