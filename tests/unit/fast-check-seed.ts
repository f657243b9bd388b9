import fc from 'fast-check';

// Every property test draws its cases from one fixed seed, so that `npm test` passes or fails the
// same way on every machine and every run: a gate that fails one run in fifty teaches nobody to
// trust it. To look further, run `FC_SEED=random npm run test:unit` (or a number): a failure
// prints its seed and counterexample, which then belong in the test as an edge case.
const wanted = process.env.FC_SEED;
const seed = wanted === 'random' ? Date.now() ^ (Math.random() * 0x100000000) : Number(wanted ?? 20261217);
fc.configureGlobal({ seed: Number.isFinite(seed) ? seed : 20261217 });
