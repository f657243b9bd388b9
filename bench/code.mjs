// Responsibility: `npm run bench:code` — why one row of the benchmark is short of its target. Runs the Hamilton
// product rows of bench/bench.ts with V8 printing the machine code it compiles for the two "out" loops (ours and
// three.js's), finds each loop in it, and counts what one iteration executes: instructions, the checks that can
// deoptimise (by V8's reason), and the floating-point arithmetic, which is the same for both.
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const LOOPS = { hamiltonOutOurs: 'ours (arrays)', hamiltonOutThree: 'three.js (object fields)' };

const run = spawnSync(
  process.execPath,
  ['--expose-gc', '--print-opt-code', '--print-opt-code-filter=hamiltonOut*', fileURLToPath(new URL('./run.mjs', import.meta.url))],
  { env: { ...process.env, BENCH_FILTER: 'hamilton product' }, encoding: 'utf8', maxBuffer: 256 * 1024 * 1024 },
);
if (run.status !== 0) {
  process.stderr.write(run.stderr);
  throw new Error(`the benchmark exited with ${run.status}`);
}

/** Every optimised code object V8 printed, by function name; the last one compiled wins (OSR code comes first). */
function codeObjects(text) {
  const byName = new Map();
  for (const chunk of text.split('--- Optimized code ---').slice(1)) {
    const name = /^name = (\S+)/m.exec(chunk)?.[1];
    if (name === undefined || !(name in LOOPS) || !/^kind = TURBOFAN/m.test(chunk)) continue;
    const lines = chunk.split('\n');
    const instructions = [];
    const deoptReason = new Map();
    let lastCall = -1;
    for (const line of lines) {
      const m = /^0x[0-9a-f]+\s+([0-9a-f]+)\s+[0-9a-f]+\s+(.*)$/.exec(line);
      if (m) {
        const offset = parseInt(m[1], 16);
        const text = m[2];
        instructions.push({ offset, text });
        lastCall = text.includes('deopt position') ? offset : -1;
        continue;
      }
      const reason = /deopt reason '([^']+)'/.exec(line)?.[1];
      if (reason !== undefined && lastCall >= 0) deoptReason.set(lastCall, reason);
    }
    byName.set(name, { instructions, deoptReason });
  }
  return byName;
}

const target = (text) => {
  const m = /^j[a-z]+ 0x[0-9a-f]+\s+<\+0x([0-9a-f]+)>/.exec(text);
  return m ? parseInt(m[1], 16) : undefined;
};

/** One iteration of the code's only loop: from the target of its backward conditional jump to that jump. */
function loopCounts({ instructions, deoptReason }) {
  const back = instructions.find((i) => !i.text.startsWith('jmp') && (target(i.text) ?? Infinity) < i.offset);
  if (back === undefined) throw new Error('no loop found in the printed code');
  const start = target(back.text);
  const body = instructions.filter((i) => i.offset >= start && i.offset <= back.offset);
  const reasons = new Map();
  let checks = 0;
  for (const i of body) {
    const reason = deoptReason.get(target(i.text) ?? -1);
    if (reason === undefined) continue;
    checks++;
    reasons.set(reason, (reasons.get(reason) ?? 0) + 1);
  }
  const arithmetic = body.filter((i) => /^v?(mul|add|sub|div)sd\b/.test(i.text)).length;
  return { instructions: body.length, checks, reasons, arithmetic };
}

const code = codeObjects(run.stdout);
const counts = {};
console.log(`# The Hamilton product with \`out\`: one iteration of bench.ts's loop as V8 ${process.versions.v8} compiled it`);
console.log('');
console.log('| loop | instructions | checks that can deoptimise (V8\'s reason) | float arithmetic |');
console.log('|---|---:|---|---:|');
for (const [name, label] of Object.entries(LOOPS)) {
  const found = code.get(name);
  if (found === undefined) throw new Error(`V8 printed no optimised code for ${name}`);
  const c = (counts[name] = loopCounts(found));
  const why = [...c.reasons].sort((a, b) => b[1] - a[1]).map(([r, n]) => `${n} ${r}`).join(', ');
  console.log(`| ${label} | ${c.instructions} | ${c.checks}: ${why} | ${c.arithmetic} |`);
}
const ours = counts.hamiltonOutOurs;
const three = counts.hamiltonOutThree;
const more = [...new Set([...ours.reasons.keys(), ...three.reasons.keys()])]
  .map((r) => [r, (ours.reasons.get(r) ?? 0) - (three.reasons.get(r) ?? 0)])
  .filter(([, n]) => n !== 0)
  .map(([r, n]) => `${n > 0 ? '+' : ''}${n} ${r}`);
console.log('');
console.log(`ours: ${(ours.instructions / three.instructions).toFixed(2)}× the instructions of three.js's loop for the same ${ours.arithmetic} float operations;`);
console.log(`checks against three.js's: ${more.join(', ') || 'the same'}.`);
console.log('Reading or writing an array element costs a bounds check against the array\'s length (after loading the length and');
console.log('the elements pointer); an object field is reached through its map alone, which both loops check alike.');
