// Every demo by id, each loaded only when needed. A definition is its model alone (data and pure
// computation), so Node loads every one as it is; the host loads its panel before the first paint
// and its view, with three.js, later still. Adding a demo: a folder src/demos/<id>/ and one line here.
import type { AnyDemo } from './contract.ts';

type Loader = () => Promise<{ default: AnyDemo }>;

const LOADERS: Readonly<Record<string, Loader>> = {
  'rotate-vector': () => import('./rotate-vector/index.ts'),
  'why-sandwich': () => import('./why-sandwich/index.ts'),
  'double-cover': () => import('./double-cover/index.ts'),
  'matrix-form': () => import('./matrix-form/index.ts'),
  errata: () => import('./errata/index.ts'),
  'axis-angle-matrix': () => import('./axis-angle-matrix/index.ts'),
  'triplet-modulus': () => import('./triplet-modulus/index.ts'),
  'ijk-table': () => import('./ijk-table/index.ts'),
  'hamilton-product': () => import('./hamilton-product/index.ts'),
  'conjugate-norm-inverse': () => import('./conjugate-norm-inverse/index.ts'),
  'gimbal-lock': () => import('./gimbal-lock/index.ts'),
  interpolation: () => import('./interpolation/index.ts'),
  composition: () => import('./composition/index.ts'),
  hypersphere: () => import('./hypersphere/index.ts'),
  'circle-simulation': () => import('./circle-simulation/index.ts'),
  'color-rotation': () => import('./color-rotation/index.ts'),
};

export const DEMO_IDS: readonly string[] = Object.keys(LOADERS);

export function isDemoId(id: string): boolean {
  return Object.prototype.hasOwnProperty.call(LOADERS, id);
}

export async function loadDemo(id: string): Promise<AnyDemo> {
  const loader = isDemoId(id) ? LOADERS[id] : undefined;
  if (!loader) throw new RangeError(`loadDemo: no demo with id ${JSON.stringify(id)}`);
  return (await loader()).default;
}

export async function loadAllDemos(): Promise<AnyDemo[]> {
  return Promise.all(DEMO_IDS.map((id) => loadDemo(id)));
}
