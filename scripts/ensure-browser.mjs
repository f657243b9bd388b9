#!/usr/bin/env node
// Makes sure a Chromium exists for the Playwright tests, installing one if none is found: first
// `npx playwright install chromium` (which brings Playwright's headless shell too), then, as root on
// Debian/Ubuntu, apt-get's chromium-headless-shell (or its chromium, where there is no shell).
import { spawnSync } from 'node:child_process';
import { findChromium } from './browser.mjs';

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

let found = findChromium();
if (found) {
  report(found, 'using');
  process.exit(0);
}

console.log('ensure-browser: no Chromium found; trying to install one.');
if (run('npx', ['--no-install', 'playwright', 'install', 'chromium'])) found = findChromium();

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
const hasApt = spawnSync('sh', ['-c', 'command -v apt-get'], { stdio: 'ignore' }).status === 0;
if (!found && isRoot && hasApt) {
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  const install = (pkg) => run('apt-get', ['install', '-y', '--no-install-recommends', pkg], env);
  if (run('apt-get', ['update'], env) && (install('chromium-headless-shell') || install('chromium'))) found = findChromium();
}

if (found) {
  report(found, 'installed');
  process.exit(0);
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
process.exit(1);
