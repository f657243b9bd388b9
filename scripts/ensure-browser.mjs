#!/usr/bin/env node
// Makes sure a Chromium exists for the Playwright tests, installing one if none is found: first
// `npx playwright install chromium` (which brings Playwright's headless shell too), then, as root on
// Debian/Ubuntu, apt-get's chromium-headless-shell (or its chromium, where there is no shell).
// Then the smoke suite's other engines (tests/engines): Firefox, WebKitGTK's WebDriver and Xvfb, from
// Debian's packages as root where apt-get is; without them that suite skips the engine and says why,
// so their absence never fails this script.
import { spawnSync } from 'node:child_process';
import { ENGINE_PACKAGES, findChromium, findEngines } from './browser.mjs';

function run(cmd, args, env = process.env) {
  console.log(`ensure-browser: running ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', env, timeout: 15 * 60 * 1000 });
  return r.status === 0;
}

function report(found, what) {
  console.log(`ensure-browser: ${what} ${found.shell ? 'Chromium headless shell' : 'Chromium'} at ${found.path} (from ${found.source}).`);
  if (!found.shell) {
    console.log(
      'ensure-browser: the tests run faster in a headless shell (measured: the whole browser spends 80% more CPU a page);\n' +
        '  Debian/Ubuntu: apt-get install chromium-headless-shell, elsewhere: npx playwright install chromium-headless-shell.',
    );
  }
}

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
const hasApt = spawnSync('sh', ['-c', 'command -v apt-get'], { stdio: 'ignore' }).status === 0;
const aptEnv = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
let aptUpdated = false;

/** apt-get install of `packages` (after one apt-get update), as root on Debian/Ubuntu only. */
function aptInstall(...packages) {
  if (!isRoot || !hasApt) return false;
  aptUpdated ||= run('apt-get', ['update'], aptEnv);
  return aptUpdated && run('apt-get', ['install', '-y', '--no-install-recommends', ...packages], aptEnv);
}

function ensureChromium() {
  let found = findChromium();
  if (found) {
    report(found, 'using');
    return true;
  }
  console.log('ensure-browser: no Chromium found; trying to install one.');
  if (run('npx', ['--no-install', 'playwright', 'install', 'chromium'])) found = findChromium();
  if (!found && (aptInstall('chromium-headless-shell') || aptInstall('chromium'))) found = findChromium();
  if (found) {
    report(found, 'installed');
    return true;
  }
  console.error(
    [
      'ensure-browser: could not find or install Chromium.',
      '  Install one yourself, then run the tests again:',
      '    Debian/Ubuntu (as root): apt-get update && apt-get install -y chromium-headless-shell (or chromium)',
      '    elsewhere: npx playwright install chromium',
      '  or point CHROMIUM_PATH at an existing Chromium, Chrome or headless shell binary.',
    ].join('\n'),
  );
  return false;
}

/** The engines missing, by name. */
function missingEngines() {
  return Object.entries(findEngines())
    .filter(([, path]) => !path)
    .map(([name]) => name);
}

/** The Debian packages that bring those engines. */
function packagesOf(names) {
  return [...new Set(names.map((name) => ENGINE_PACKAGES[name]))];
}

function ensureEngines() {
  let missing = missingEngines();
  if (missing.length && isRoot && hasApt) {
    console.log(`ensure-browser: the engine smoke suite lacks ${missing.join(', ')}; trying apt-get install ${packagesOf(missing).join(' ')}.`);
    if (aptInstall(...packagesOf(missing))) missing = missingEngines();
  }
  const engines = findEngines();
  for (const [name, path] of Object.entries(engines)) if (path) console.log(`ensure-browser: using ${name} at ${path}.`);
  if (missing.length) {
    console.log(
      `ensure-browser: still missing ${missing.join(', ')}: the engine smoke suite (tests/engines) will skip what needs ${missing.length > 1 ? 'them' : 'it'}.\n` +
        `  Debian/Ubuntu (as root): apt-get install -y ${packagesOf(missing).join(' ')}`,
    );
  }
}

const chromium = ensureChromium();
ensureEngines();
process.exit(chromium ? 0 : 1);
