// Every demo by id, each loaded only when needed. A definition is its model alone (data and pure
// computation), so Node loads every one as it is; the host loads its panel before the first paint
// and its view, with three.js, later still. Adding a demo: a folder src/demos/<id>/ and one line here.
import type { AnyDemo } from './contract.ts';

// Each loader takes the definition alone from its module (`.then((m) => m.default)`), so the bundler need not build
// the module's whole namespace, every export named once more in the chunk, as a bare import() would make it
// (measured: 0.8 KB gzipped over the demos' chunks).
type Loader = () => Promise<AnyDemo>;

const LOADERS: Readonly<Record<string, Loader>> = {
  'rotate-vector': () => import('./rotate-vector/index.ts').then((m) => m.default),
  'why-sandwich': () => import('./why-sandwich/index.ts').then((m) => m.default),
  'double-cover': () => import('./double-cover/index.ts').then((m) => m.default),
  'matrix-form': () => import('./matrix-form/index.ts').then((m) => m.default),
  errata: () => import('./errata/index.ts').then((m) => m.default),
  'axis-angle-matrix': () => import('./axis-angle-matrix/index.ts').then((m) => m.default),
  'triplet-modulus': () => import('./triplet-modulus/index.ts').then((m) => m.default),
  'ijk-table': () => import('./ijk-table/index.ts').then((m) => m.default),
  'hamilton-product': () => import('./hamilton-product/index.ts').then((m) => m.default),
  'conjugate-norm-inverse': () => import('./conjugate-norm-inverse/index.ts').then((m) => m.default),
  'gimbal-lock': () => import('./gimbal-lock/index.ts').then((m) => m.default),
  interpolation: () => import('./interpolation/index.ts').then((m) => m.default),
  composition: () => import('./composition/index.ts').then((m) => m.default),
  hypersphere: () => import('./hypersphere/index.ts').then((m) => m.default),
  'circle-simulation': () => import('./circle-simulation/index.ts').then((m) => m.default),
  'color-rotation': () => import('./color-rotation/index.ts').then((m) => m.default),
};

export const DEMO_IDS: readonly string[] = Object.keys(LOADERS);

export function isDemoId(id: string): boolean {
  return Object.prototype.hasOwnProperty.call(LOADERS, id);
}

export async function loadDemo(id: string): Promise<AnyDemo> {
  const loader = isDemoId(id) ? LOADERS[id] : undefined;
  if (!loader) throw new RangeError(`loadDemo: no demo with id ${JSON.stringify(id)}`);
  return loader();
}

export async function loadAllDemos(): Promise<AnyDemo[]> {
  return Promise.all(DEMO_IDS.map((id) => loadDemo(id)));
}
