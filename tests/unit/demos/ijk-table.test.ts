// ijk-table: every cell of eq. 4 against the table written out by hand, the cycle rule, and the words.
import fc from 'fast-check';
import { Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import demo, { compute, productName, UNITS, type IjkTableParams } from '../../../src/demos/ijk-table/index.ts';

// Eq. 4, row × column, written out by hand.
const TABLE: Record<string, string> = {
  '11': '1', '1i': 'i', '1j': 'j', '1k': 'k',
  i1: 'i', ii: '−1', ij: 'k', ik: '−j',
  j1: 'j', ji: '−k', jj: '−1', jk: 'i',
  k1: 'k', ki: 'j', kj: '−i', kk: '−1',
};

const at = (row: string, col: string): IjkTableParams => ({ row, col }) as IjkTableParams;

describe('ijk-table compute', () => {
  it('every one of the sixteen products is the one of eq. 4', () => {
    for (const row of UNITS) for (const col of UNITS) expect(compute(at(row, col)).product, `${row}${col}`).toBe(TABLE[`${row}${col}`]);
  });

  it('ij = k points along +k, ji = −k along −k; squares and 1 have no direction', () => {
    expect(compute(at('i', 'j')).vector).toEqual([0, 0, 1]);
    expect(compute(at('j', 'i')).vector).toEqual([0, 0, -1]);
    expect(compute(at('k', 'i')).vector).toEqual([0, 1, 0]);
    expect(compute(at('i', 'i')).vector).toEqual([0, 0, 0]);
    expect(compute(at('i', 'i')).unit).toBe(0);
  });

  it('goes with the cycle i → j → k → i for +, against it for −', () => {
    expect(compute(at('i', 'j')).cycle).toBe('forward');
    expect(compute(at('j', 'k')).cycle).toBe('forward');
    expect(compute(at('k', 'i')).cycle).toBe('forward');
    expect(compute(at('j', 'i')).cycle).toBe('backward');
    expect(compute(at('i', 'k')).cycle).toBe('backward');
    expect(compute(at('k', 'k')).cycle).toBe('square');
    expect(compute(at('1', 'k')).cycle).toBe('identity');
    expect(compute(at('i', 'j')).commute).toBe(false);
    expect(compute(at('1', 'j')).commute).toBe(true);
  });

  it('says the product and its reverse', () => {
    expect(demo.describe(at('i', 'j'), compute(at('i', 'j')))).toBe('i times j: ij = k, while ji = −k.');
    expect(demo.describe(at('k', 'k'), compute(at('k', 'k')))).toBe('k times k: k² = −1, the same as k².');
    expect(demo.describe(at('1', 'j'), compute(at('1', 'j')))).toBe('1 times j: 1·j = j, the same as j·1.');
  });
});

// Issue 16: every sentence of every cell, against the definition worked by three.js.
describe('ijk-table: every sentence of every cell (issue 16)', () => {
  const basis = [new Quaternion(0, 0, 0, 1), new Quaternion(1, 0, 0, 0), new Quaternion(0, 1, 0, 0), new Quaternion(0, 0, 1, 0)];
  const threeText = (q: Quaternion): string => {
    const parts: [number, string][] = [[q.w, '1'], [q.x, 'i'], [q.y, 'j'], [q.z, 'k']];
    const [v, name] = parts.find(([x]) => x !== 0)!;
    return `${v < 0 ? '−' : ''}${name}`;
  };
  const text = (p: IjkTableParams, label: string): string | undefined => {
    const r = demo.readouts(p, compute(p)).find((x) => x.label === label);
    return r ? ('text' in r ? r.text : r.tex) : undefined;
  };

  it('the summary says which signs the cycle gives (it said "every sign", but not those of i² or 1·k)', () => {
    expect(demo.summary).not.toMatch(/gives every sign/);
    expect(demo.summary).toContain('the cycle i → j → k → i that gives the sign of every product of two different units among i, j, k.');
  });

  it('over all sixteen cells: the product, "commute", the cycle, the right-hand rule and the derivation', () => {
    fc.assert(
      fc.property(fc.constantFrom(...UNITS), fc.constantFrom(...UNITS), (row, col) => {
        const p = at(row, col);
        const o = compute(p);
        const a = UNITS.indexOf(row);
        const b = UNITS.indexOf(col);
        const ab = basis[a]!.clone().multiply(basis[b]!);
        const ba = basis[b]!.clone().multiply(basis[a]!);
        expect(o.product).toBe(threeText(ab));
        expect(o.reversed).toBe(threeText(ba));
        // "commute" is ab = ba; otherwise ab = −ba.
        const commute = ab.equals(ba);
        expect(o.commute).toBe(commute);
        expect(text(p, 'Order')!.startsWith(commute ? 'The same both ways' : 'Opposite signs')).toBe(true);
        if (!commute) expect(ab.clone().set(-ba.x, -ba.y, -ba.z, -ba.w).equals(ab)).toBe(true);
        if (a > 0 && b > 0 && a !== b) {
          // The right-hand rule: the product is the cross product of the two axes.
          const cross = new Vector3().crossVectors(new Vector3(basis[a]!.x, basis[a]!.y, basis[a]!.z), new Vector3(basis[b]!.x, basis[b]!.y, basis[b]!.z));
          expect(new Vector3(...o.vector).equals(cross)).toBe(true);
          expect(text(p, 'Right-hand rule')).toBe(`Curl the fingers of your right hand from ${row} to ${col}: the thumb points along ${o.product}.`);
          // With the cycle i → j → k → i: plus the third unit; against it: minus.
          const forward = (b - a + 3) % 3 === 1;
          expect(o.product.startsWith('−')).toBe(!forward);
          expect(text(p, 'Cycle')).toContain(forward ? 'goes with the cycle' : 'goes against the cycle');
          // The derivation ends in the product.
          expect(text(p, 'Where it comes from')!.replace(/\s/g, '')).toMatch(new RegExp(`${o.product.replace('−', '-')}\\\\end\\{aligned\\}$`));
        } else if (a > 0 && a === b) {
          expect(o.product).toBe('−1');
          expect(text(p, 'Rule')).toBe(`${row}² = −1 is one of Hamilton’s rules, i² = j² = k² = ijk = −1: the product is a real number, with no direction.`);
        } else {
          // 1 times x, or x times 1: x itself.
          expect(o.product).toBe(a === 0 ? col : row);
          expect(text(p, 'Rule')).toBe('1 is the unit of multiplication: 1 times anything, or anything times 1, leaves it unchanged.');
        }
        expect(demo.describe(p, o)).toBe(`${row} times ${col}: ${productName(a, b)} = ${o.product}${commute ? `, the same as ${productName(b, a)}` : `, while ${productName(b, a)} = ${o.reversed}`}.`);
      }),
      { numRuns: 64 },
    );
  });

  it('each line of each derivation is an identity of the Hamilton product', () => {
    // Evaluate both sides of every "=" and "⇒" step in i, j, k with three.js.
    const unit: Record<string, Quaternion> = { i: basis[1]!, j: basis[2]!, k: basis[3]! };
    const value = (expr: string): Quaternion => {
      const e = expr.replace(/\\,|\s/g, '').replace(/\\Rightarrow/g, '');
      let sign = 1;
      let s = e;
      if (s.startsWith('-')) {
        sign = -1;
        s = s.slice(1);
      }
      if (s === '1') return new Quaternion(0, 0, 0, sign);
      const q = new Quaternion(0, 0, 0, 1);
      const tokens = s.match(/\([^)]*\)|[ijk](\^(2|\{-1\}))?/g) ?? [];
      expect(tokens.join('')).toBe(s);
      for (const t of tokens) {
        let f: Quaternion;
        if (t.startsWith('(')) f = value(t.slice(1, -1));
        else {
          f = unit[t[0]!]!.clone();
          if (t.endsWith('^2')) f.multiply(unit[t[0]!]!);
          if (t.endsWith('^{-1}')) f.invert();
        }
        q.multiply(f);
      }
      return new Quaternion(q.x * sign, q.y * sign, q.z * sign, q.w * sign);
    };
    for (const row of ['i', 'j', 'k'] as const) {
      for (const col of ['i', 'j', 'k'] as const) {
        if (row === col) continue;
        const tex = text(at(row, col), 'Where it comes from')!;
        const lines = tex.replace('\\begin{aligned}', '').replace('\\end{aligned}', '').split('\\\\').map((l) => l.replace('&', ''));
        for (const line of lines) {
          // Each statement "A = B" (possibly after "⇒") must be true.
          for (const statement of line.split('\\Rightarrow')) {
            const sides = statement.split('=').map((x) => x.trim()).filter((x) => x !== '');
            if (sides.length < 2) continue;
            const first = value(sides[0]!);
            for (const side of sides.slice(1)) expect(value(side).equals(first), `${row}${col}: ${statement}`).toBe(true);
          }
        }
      }
    }
  });
});
