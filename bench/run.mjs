// Responsibility: builds the benchmark (bench/bundle.mjs) and runs it: `npm run bench` prints the table.
import { bundleBench } from './bundle.mjs';

const url = await bundleBench();
if (typeof globalThis.gc !== 'function') {
  console.warn('note: run with node --expose-gc (npm run bench does) so the heap is collected between samples');
}
const mod = await import(url);
mod.main();
