// Responsibility: side-by-side throughput of our quaternion module vs three.js and gl-matrix in one process (run via bench/run.mjs).

import os from 'node:os';
import * as THREE from 'three';
import { mat3 as glMat3, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import * as Q from '../src/math/index.ts';
import type { Quat, Vec3 } from '../src/math/index.ts';

const POOL = 1024;
const MASK = POOL - 1;
const BATCH = 1_000_000;
const ROUNDS = 15;
const SAMPLE_MS = 40;
const WARMUP_MS = 300;

function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const rand = rng(12345);
const randQuat = (): Quat => Q.normalize([rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1]);
const randVec = (): Vec3 => [rand() * 20 - 10, rand() * 20 - 10, rand() * 20 - 10];

const oursA: Quat[] = Array.from({ length: POOL }, randQuat);
const oursB: Quat[] = Array.from({ length: POOL }, randQuat);
const oursV: Vec3[] = Array.from({ length: POOL }, randVec);
const ts: number[] = Array.from({ length: POOL }, () => rand());

const threeQ = (q: Quat): THREE.Quaternion => new THREE.Quaternion(q[1], q[2], q[3], q[0]);
const threeA = oursA.map(threeQ);
const threeB = oursB.map(threeQ);
const threeV = oursV.map((v) => new THREE.Vector3(v[0], v[1], v[2]));

const glQ = (q: Quat): glQuat => glQuat.fromValues(q[1], q[2], q[3], q[0]);
const glA = oursA.map(glQ);
const glB = oursB.map(glQ);
const glV = oursV.map((v) => glVec3.fromValues(v[0], v[1], v[2]));

const ring: unknown[] = new Array<unknown>(POOL).fill(null);

type Loop = (n: number) => number;
interface Row {
  op: string;
  variant: 'fresh' | 'out';
  ours: Loop;
  three: Loop;
  gl: Loop;
  /** ops per loop iteration unit: 1 for scalar ops */
  minN?: number;
}

// ---------------------------------------------------------------- Hamilton product
const oQ: number[] = [0.1, 0.1, 0.1, 0.1];
const tQ = new THREE.Quaternion();
const gQ = glQuat.create();

const rows: Row[] = [];

rows.push({
  op: 'Hamilton product',
  variant: 'fresh',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = Q.multiply(oursA[i & MASK] as Quat, oursB[(i + 7) & MASK] as Quat);
      ring[i & MASK] = r;
      s += r[0];
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = new THREE.Quaternion().multiplyQuaternions(threeA[i & MASK] as THREE.Quaternion, threeB[(i + 7) & MASK] as THREE.Quaternion);
      ring[i & MASK] = r;
      s += r.w;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = glQuat.multiply(glQuat.create(), glA[i & MASK] as glQuat, glB[(i + 7) & MASK] as glQuat);
      ring[i & MASK] = r;
      s += r[3];
    }
    return s;
  },
});
// Named, so that bench/code.mjs can ask V8 for their machine code (the one row short of its target).
function hamiltonOutOurs(n: number): number {
  let s = 0;
  for (let i = 0; i < n; i++) {
    Q.multiply(oursA[i & MASK] as Quat, oursB[(i + 7) & MASK] as Quat, oQ);
    s += oQ[0] as number;
  }
  return s;
}
function hamiltonOutThree(n: number): number {
  let s = 0;
  for (let i = 0; i < n; i++) {
    tQ.multiplyQuaternions(threeA[i & MASK] as THREE.Quaternion, threeB[(i + 7) & MASK] as THREE.Quaternion);
    s += tQ.w;
  }
  return s;
}
rows.push({
  op: 'Hamilton product',
  variant: 'out',
  ours: hamiltonOutOurs,
  three: hamiltonOutThree,
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      glQuat.multiply(gQ, glA[i & MASK] as glQuat, glB[(i + 7) & MASK] as glQuat);
      s += gQ[3];
    }
    return s;
  },
});

// ---------------------------------------------------------------- rotate one vector
const oV: number[] = [0.1, 0.1, 0.1];
const tV = new THREE.Vector3();
const gV = glVec3.create();

rows.push({
  op: 'rotate one vector',
  variant: 'fresh',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = Q.rotateVector(oursA[i & MASK] as Quat, oursV[(i + 3) & MASK] as Vec3);
      ring[i & MASK] = r;
      s += r[0];
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = (threeV[(i + 3) & MASK] as THREE.Vector3).clone().applyQuaternion(threeA[i & MASK] as THREE.Quaternion);
      ring[i & MASK] = r;
      s += r.x;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = glVec3.transformQuat(glVec3.create(), glV[(i + 3) & MASK] as glVec3, glA[i & MASK] as glQuat);
      ring[i & MASK] = r;
      s += r[0];
    }
    return s;
  },
});
rows.push({
  op: 'rotate one vector',
  variant: 'out',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      Q.rotateVector(oursA[i & MASK] as Quat, oursV[(i + 3) & MASK] as Vec3, oV);
      s += oV[0] as number;
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      tV.copy(threeV[(i + 3) & MASK] as THREE.Vector3).applyQuaternion(threeA[i & MASK] as THREE.Quaternion);
      s += tV.x;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      glVec3.transformQuat(gV, glV[(i + 3) & MASK] as glVec3, glA[i & MASK] as glQuat);
      s += gV[0];
    }
    return s;
  },
});

// ---------------------------------------------------------------- quaternion → 3×3 matrix
const oM: number[] = [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1];
const tM4 = new THREE.Matrix4();
const gM = glMat3.create();

rows.push({
  op: 'quaternion → 3×3 matrix',
  variant: 'fresh',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = Q.toMatrix3(oursA[i & MASK] as Quat);
      ring[i & MASK] = r;
      s += r[1];
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = new THREE.Matrix4().makeRotationFromQuaternion(threeA[i & MASK] as THREE.Quaternion);
      ring[i & MASK] = r;
      s += r.elements[1];
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = glMat3.fromQuat(glMat3.create(), glA[i & MASK] as glQuat);
      ring[i & MASK] = r;
      s += r[1];
    }
    return s;
  },
});
rows.push({
  op: 'quaternion → 3×3 matrix',
  variant: 'out',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      Q.toMatrix3(oursA[i & MASK] as Quat, oM);
      s += oM[1] as number;
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      tM4.makeRotationFromQuaternion(threeA[i & MASK] as THREE.Quaternion);
      s += tM4.elements[1];
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      glMat3.fromQuat(gM, glA[i & MASK] as glQuat);
      s += gM[1];
    }
    return s;
  },
});

// ---------------------------------------------------------------- slerp
rows.push({
  op: 'slerp',
  variant: 'fresh',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = Q.slerp(oursA[i & MASK] as Quat, oursB[(i + 5) & MASK] as Quat, ts[(i + 11) & MASK] as number);
      ring[i & MASK] = r;
      s += r[0];
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = new THREE.Quaternion().slerpQuaternions(threeA[i & MASK] as THREE.Quaternion, threeB[(i + 5) & MASK] as THREE.Quaternion, ts[(i + 11) & MASK] as number);
      ring[i & MASK] = r;
      s += r.w;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = glQuat.slerp(glQuat.create(), glA[i & MASK] as glQuat, glB[(i + 5) & MASK] as glQuat, ts[(i + 11) & MASK] as number);
      ring[i & MASK] = r;
      s += r[3];
    }
    return s;
  },
});
rows.push({
  op: 'slerp',
  variant: 'out',
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      Q.slerp(oursA[i & MASK] as Quat, oursB[(i + 5) & MASK] as Quat, ts[(i + 11) & MASK] as number, oQ);
      s += oQ[0] as number;
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      tQ.slerpQuaternions(threeA[i & MASK] as THREE.Quaternion, threeB[(i + 5) & MASK] as THREE.Quaternion, ts[(i + 11) & MASK] as number);
      s += tQ.w;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      glQuat.slerp(gQ, glA[i & MASK] as glQuat, glB[(i + 5) & MASK] as glQuat, ts[(i + 11) & MASK] as number);
      s += gQ[3];
    }
    return s;
  },
});

// ---------------------------------------------------------------- rotateVectors over 1,000,000 vectors (Float32Array)
const src = new Float32Array(BATCH * 3);
for (let i = 0; i < src.length; i++) src[i] = rand() * 20 - 10;
const oursBuf = src.slice();
const threeAttr = new THREE.BufferAttribute(src.slice(), 3);
const glBuf = src.slice();
const tM3 = new THREE.Matrix3();
const gM3 = glMat3.create();
const batchRing: unknown[] = [null, null];

rows.push({
  op: 'rotateVectors, 1M vectors (Float32Array)',
  variant: 'fresh',
  minN: 1,
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const r = Q.rotateVectors(oursA[i & MASK] as Quat, src);
      batchRing[i & 1] = r;
      s += r[i % r.length] as number;
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const attr = new THREE.BufferAttribute(src.slice(), 3);
      tM4.makeRotationFromQuaternion(threeA[i & MASK] as THREE.Quaternion);
      attr.applyMatrix3(tM3.setFromMatrix4(tM4));
      batchRing[i & 1] = attr;
      s += attr.array[i % attr.array.length] as number;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      const d = src.slice();
      glMat3.fromQuat(gM3, glA[i & MASK] as glQuat);
      glVec3.forEach(d, 0, 0, 0, glVec3.transformMat3, gM3);
      batchRing[i & 1] = d;
      s += d[i % d.length] as number;
    }
    return s;
  },
});
rows.push({
  op: 'rotateVectors, 1M vectors (Float32Array)',
  variant: 'out',
  minN: 1,
  ours: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      Q.rotateVectors(oursA[i & MASK] as Quat, oursBuf, oursBuf);
      s += oursBuf[i % oursBuf.length] as number;
    }
    return s;
  },
  three: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      tM4.makeRotationFromQuaternion(threeA[i & MASK] as THREE.Quaternion);
      threeAttr.applyMatrix3(tM3.setFromMatrix4(tM4));
      s += threeAttr.array[i % threeAttr.array.length] as number;
    }
    return s;
  },
  gl: (n) => {
    let s = 0;
    for (let i = 0; i < n; i++) {
      glMat3.fromQuat(gM3, glA[i & MASK] as glQuat);
      glVec3.forEach(glBuf, 0, 0, 0, glVec3.transformMat3, gM3);
      s += glBuf[i % glBuf.length] as number;
    }
    return s;
  },
});

// ---------------------------------------------------------------- measurement
let checksum = 0;
const collect = (globalThis as { gc?: () => void }).gc ?? (() => undefined);

/** Process CPU time in ms (user + system): unlike wall time it does not count time other processes hold the cores. */
function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

function time(loop: Loop, n: number): number {
  const t0 = cpuMs();
  checksum += loop(n);
  return cpuMs() - t0;
}

/** Iterations for one sample of about SAMPLE_MS, after warming the loop up for WARMUP_MS. */
function calibrate(loop: Loop, minN: number): number {
  let n = minN;
  const start = performance.now();
  while (performance.now() - start < WARMUP_MS) time(loop, n);
  for (;;) {
    const ms = time(loop, n);
    if (ms >= SAMPLE_MS / 4) return Math.max(minN, Math.ceil((n * SAMPLE_MS) / ms));
    n *= 4;
  }
}

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? (s[m] as number) : ((s[m - 1] as number) + (s[m] as number)) / 2;
}

interface RowResult {
  ops: [number, number, number];
  /** Median over rounds of ours/three and ours/gl-matrix measured in the same round (adjacent in time). */
  ratios: [number, number];
}

function measureRow(row: Row): RowResult {
  const loops = [row.ours, row.three, row.gl];
  const ns = loops.map((l) => calibrate(l, row.minN ?? 1000));
  const samples: number[][] = [[], [], []];
  const vsThree: number[] = [];
  const vsGl: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    const round = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      const c = (k + r) % 3;
      collect();
      const n = ns[c] as number;
      const ms = time(loops[c] as Loop, n);
      round[c] = (n * 1000) / ms;
      (samples[c] as number[]).push(round[c]);
    }
    vsThree.push((round[0] as number) / (round[1] as number));
    vsGl.push((round[0] as number) / (round[2] as number));
  }
  return {
    ops: [median(samples[0] as number[]), median(samples[1] as number[]), median(samples[2] as number[])],
    ratios: [median(vsThree), median(vsGl)],
  };
}

const fmtOps = (x: number): string => {
  if (x >= 1e6) return `${(x / 1e6).toFixed(2)} M`;
  if (x >= 1e3) return `${(x / 1e3).toFixed(1)} k`;
  return x.toFixed(1);
};

export function main(): void {
  const cpus = os.cpus();
  console.log(`# Quaternion math benchmark`);
  console.log('');
  console.log(`machine: ${cpus[0]?.model ?? 'unknown CPU'}, ${cpus.length} cores, ${os.platform()} ${os.arch()}, node ${process.version}, load average ${os.loadavg().map((l) => l.toFixed(2)).join(' ')}`);
  console.log(`three.js r${THREE.REVISION}, gl-matrix 3.4.4 (default Float32Array storage); median of ${ROUNDS} alternating rounds of ~${SAMPLE_MS} ms`);
  console.log('of process CPU time per contender (CPU time, not wall time, so that other load on the machine counts less);');
  console.log('ops/s columns are medians, ratio columns the median of the per-round ratios (contenders measured back to back).');
  console.log('');
  console.log('fresh = every call yields a newly allocated result that is kept alive (1024-slot ring, so escape analysis cannot remove it):');
  console.log('  ours = the returned number[]; three.js = new Quaternion()/Matrix4() + op, vector.clone().applyQuaternion(q); gl-matrix = xxx.create() + op.');
  console.log('out   = every call writes into one preallocated result: ours = out argument (number[]); three.js = reused target');
  console.log('  (v.copy(src).applyQuaternion(q) where three only works in place); gl-matrix = reused out.');
  console.log('quaternion → 3×3: three.js has no quaternion → Matrix3, so it is Matrix4.makeRotationFromQuaternion.');
  console.log('batch: one op = one pass over 1,000,000 packed xyz vectors; fresh = new destination buffer per pass (three.js: new');
  console.log('  BufferAttribute over src.slice() + applyMatrix3, gl-matrix: src.slice() + vec3.forEach(transformMat3)), out = in place.');
  console.log('');
  console.log('| operation | variant | ours ops/s | three.js ops/s | gl-matrix ops/s | ours/three | ours/gl-matrix |');
  console.log('|---|---|---:|---:|---:|---:|---:|');
  const filter = process.env['BENCH_FILTER'];
  for (const row of rows) {
    if (filter !== undefined && !row.op.toLowerCase().includes(filter.toLowerCase())) continue;
    const { ops: [o, t, g], ratios: [rt, rg] } = measureRow(row);
    console.log(`| ${row.op} | ${row.variant} | ${fmtOps(o)} | ${fmtOps(t)} | ${fmtOps(g)} | ${rt.toFixed(2)} | ${rg.toFixed(2)} |`);
  }
  console.log('');
  console.log(`checksum (guards against dead-code elimination): ${checksum.toPrecision(12)}`);
}
