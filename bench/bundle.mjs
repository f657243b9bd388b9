// Responsibility: bundles bench/bench.ts (TypeScript, importing src/math, three, gl-matrix) into one ES module for
// Node 20 with Vite's JS API, and returns the module's URL (for bench/run.mjs and bench/code.mjs).
import { build } from 'vite';
import { fileURLToPath, pathToFileURL } from 'node:url';
import path from 'node:path';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

export async function bundleBench() {
  const outDir = path.join(root, 'node_modules/.cache/bench');
  await build({
    root,
    configFile: false,
    logLevel: 'warn',
    mode: 'production',
    publicDir: false,
    ssr: { noExternal: true, target: 'node' },
    build: {
      ssr: path.join(root, 'bench/bench.ts'),
      outDir,
      emptyOutDir: true,
      minify: false,
      target: 'node20',
      sourcemap: false,
      rolldownOptions: { output: { format: 'es', entryFileNames: 'bench.mjs' } },
    },
  });
  return pathToFileURL(path.join(outDir, 'bench.mjs')).href;
}
