// Demo ijk-table (paper §2.1, eq. 4): the multiplication table of 1, i, j, k. Every cell can be
// chosen; the product is drawn on the i, j, k axes as the right-hand rule (curl the fingers from the
// left factor to the right one, the thumb gives the product), with the cycle i → j → k → i.
import { multiply, type Quat, type Vec3 } from '../../math/index.ts';
import { param, type ParamsOf } from '../../params/schema.ts';
import { defineDemo, type Readout } from '../contract.ts';

export const UNITS = ['1', 'i', 'j', 'k'] as const;
export type Unit = (typeof UNITS)[number];
const OPTIONS = UNITS.map((u) => ({ value: u, label: u }));
const BASIS: readonly Quat[] = [
  [1, 0, 0, 0],
  [0, 1, 0, 0],
  [0, 0, 1, 0],
  [0, 0, 0, 1],
];

const params = [
  param.choice({ name: 'row', label: 'Left factor (row)', default: 'i', options: OPTIONS, help: 'The unit on the left of the product.' }),
  param.choice({ name: 'col', label: 'Right factor (column)', default: 'j', options: OPTIONS, help: 'The unit on the right of the product.' }),
] as const;

export type IjkTableParams = ParamsOf<typeof params>;

/** The product of two units as sign and unit index, from the Hamilton product of src/math. */
export function unitProduct(a: number, b: number): { sign: 1 | -1; unit: number } {
  const r = multiply(BASIS[a]!, BASIS[b]!);
  const unit = r.findIndex((x) => x !== 0);
  return { sign: r[unit]! > 0 ? 1 : -1, unit };
}

/** "k", "−k", "−1", "1". */
export function unitText(sign: number, unit: number): string {
  return `${sign < 0 ? '−' : ''}${UNITS[unit]}`;
}

/** The product written as the reader would: "ij", "i²", "1j". */
export function productName(a: number, b: number): string {
  if (a === b && a > 0) return `${UNITS[a]}²`;
  if (a === 0 || b === 0) return `${UNITS[a]}·${UNITS[b]}`;
  return `${UNITS[a]}${UNITS[b]}`;
}

export function compute(p: IjkTableParams) {
  const a = UNITS.indexOf(p.row);
  const b = UNITS.indexOf(p.col);
  const ab = unitProduct(a, b);
  const ba = unitProduct(b, a);
  const vector: Vec3 = [ab.unit === 1 ? ab.sign : 0, ab.unit === 2 ? ab.sign : 0, ab.unit === 3 ? ab.sign : 0];
  let cycle: 'forward' | 'backward' | 'square' | 'identity';
  if (a === 0 || b === 0) cycle = 'identity';
  else if (a === b) cycle = 'square';
  else cycle = (b - a + 3) % 3 === 1 ? 'forward' : 'backward';
  return {
    product: unitText(ab.sign, ab.unit),
    reversed: unitText(ba.sign, ba.unit),
    sign: ab.sign,
    unit: ab.unit,
    vector,
    commute: ab.sign === ba.sign && ab.unit === ba.unit,
    cycle,
  };
}
export type IjkTableOutputs = ReturnType<typeof compute>;

/** Where each mixed product comes from, starting from i² = j² = k² = ijk = −1 (TeX). */
const WHY: Readonly<Record<string, readonly string[]>> = {
  ij: ['ijk = -1 \\Rightarrow (ijk)\\,k = -k', '\\Rightarrow ij\\,k^2 = -k \\Rightarrow ij = k'],
  jk: ['ijk = -1 \\Rightarrow i\\,(ijk) = -i', '\\Rightarrow i^2\\,jk = -i \\Rightarrow jk = i'],
  ik: ['ik = i\\,(ij) = i^2 j = -j'],
  ki: ['ki = (ij)(jk) = i\\,j^2 k', '= -ik = j'],
  ji: ['(ij)(ji) = i\\,j^2\\,i = -i^2 = 1', '\\Rightarrow ji = k^{-1} = -k'],
  kj: ['(jk)(kj) = j\\,k^2\\,j = -j^2 = 1', '\\Rightarrow kj = i^{-1} = -i'],
};

function tex(s: string): string {
  return s.replace(/−/g, '-').replace(/²/g, '^2').replace(/·/g, '\\cdot ');
}

export default defineDemo({
  id: 'ijk-table',
  title: 'The multiplication table of 1, i, j, k (eq. 4)',
  summary:
    'Hamilton’s table of the four units, every cell clickable: the product drawn on the i, j, k axes as the right-hand rule (ij = k while ji = −k), with the cycle i → j → k → i that gives the sign of every product of two different units among i, j, k.',
  paperRef: '§2.1, eq. 4',
  params,
  presets: [
    { label: 'ij = k', params: { row: 'i', col: 'j' } },
    { label: 'ji = −k', params: { row: 'j', col: 'i' } },
    { label: 'jk = i', params: { row: 'j', col: 'k' } },
    { label: 'ki = j', params: { row: 'k', col: 'i' } },
    { label: 'k² = −1', params: { row: 'k', col: 'k' } },
  ],
  compute,
  readouts(p, o) {
    const a = UNITS.indexOf(p.row);
    const b = UNITS.indexOf(p.col);
    const name = productName(a, b);
    const rows: Readout[] = [
      { label: 'Product', tex: `${tex(name)} = ${tex(o.product)}` },
      { label: 'Reversed', tex: `${tex(productName(b, a))} = ${tex(o.reversed)}` },
      {
        label: 'Order',
        text: o.commute
          ? 'The same both ways: these two commute.'
          : `Opposite signs: ${productName(a, b)} = −${productName(b, a)}. The order of the factors matters.`,
      },
    ];
    const A = UNITS[a];
    const B = UNITS[b];
    if (o.cycle === 'forward' || o.cycle === 'backward') {
      rows.push({
        label: 'Cycle',
        text: `${A} → ${B} goes ${o.cycle === 'forward' ? 'with' : 'against'} the cycle i → j → k → i, so the product is ${o.cycle === 'forward' ? 'plus' : 'minus'} the third unit: ${o.product}.`,
      });
      rows.push({ label: 'Right-hand rule', text: `Curl the fingers of your right hand from ${A} to ${B}: the thumb points along ${o.product}.` });
      const why = WHY[`${A}${B}`]!;
      rows.push({ label: 'Where it comes from', tex: `\\begin{aligned} ${why.map((l) => `&${l}`).join(' \\\\ ')} \\end{aligned}`, display: true });
    } else if (o.cycle === 'square') {
      rows.push({ label: 'Rule', text: `${A}² = −1 is one of Hamilton’s rules, i² = j² = k² = ijk = −1: the product is a real number, with no direction.` });
    } else {
      rows.push({ label: 'Rule', text: '1 is the unit of multiplication: 1 times anything, or anything times 1, leaves it unchanged.' });
    }
    return rows;
  },
  describe(p, o) {
    const a = UNITS.indexOf(p.row);
    const b = UNITS.indexOf(p.col);
    const order = o.commute ? `, the same as ${productName(b, a)}` : `, while ${productName(b, a)} = ${o.reversed}`;
    return `${p.row} times ${p.col}: ${productName(a, b)} = ${o.product}${order}.`;
  },
  loadPanel: () => import('./panel.ts').then((m) => m.createPanel),
  loadView: () => import('./view.ts').then((m) => m.createView),
});
