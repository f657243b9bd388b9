// Runs npm scripts side by side and fails if any fails: `node scripts/parallel.mjs typecheck lint test:unit`.
// npm test's checks before the browser tests are each mostly one thread (tsc, ESLint's type-aware rules), so on
// two cores they take about half as long together as one after the other. Each script's output is printed whole
// when it ends, under its name and time, so that two logs never interleave.
import { spawn } from 'node:child_process';

const names = process.argv.slice(2);
if (names.length === 0) {
  console.error('usage: node scripts/parallel.mjs <npm script> [<npm script> …]');
  process.exit(2);
}

/** Runs `npm run <name>`, collecting what it prints; resolves with its exit code. */
function run(name) {
  const started = Date.now();
  return new Promise((resolve) => {
    const child = spawn('npm', ['run', '--silent', name], { stdio: ['ignore', 'pipe', 'pipe'] });
    const output = [];
    child.stdout.on('data', (d) => output.push(d));
    child.stderr.on('data', (d) => output.push(d));
    child.on('error', (err) => output.push(Buffer.from(`${err.message}\n`)));
    child.on('close', (code) => {
      const seconds = ((Date.now() - started) / 1000).toFixed(1);
      const text = Buffer.concat(output).toString().trimEnd();
      console.log(`── npm run ${name}: ${code === 0 ? 'passed' : `failed (exit ${code})`} in ${seconds} s${text ? '\n' + text : ''}`);
      resolve(code ?? 1);
    });
  });
}

const codes = await Promise.all(names.map(run));
const failed = names.filter((_, i) => codes[i] !== 0);
if (failed.length) {
  console.error(`failed: ${failed.join(', ')}`);
  process.exit(1);
}
