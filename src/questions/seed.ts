// A small seeded random number generator, so that a variant is the same for everyone who has its seed (a class sharing
// `seed=` in a link) and different across seeds. mulberry32: 32 bits of state, a full period of 2³², enough for
// drawing a handful of small numbers. The question's id is mixed into the seed, so that one seed gives unrelated
// numbers to different questions.

export interface Rng {
  /** A number in [0, 1). */
  next(): number;
  /** An integer from min to max, both included. */
  int(min: number, max: number): number;
  pick<T>(items: readonly T[]): T;
  /** A new array with the items in a random order. */
  shuffle<T>(items: readonly T[]): T[];
  sign(): 1 | -1;
}

/** FNV-1a over the UTF-16 units of a string: a 32-bit hash. */
export function hashString(s: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) {
    h ^= s.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/** Any seed (a URL's `seed=`, a stored number) as an unsigned 32-bit integer; a non-finite one is 0. */
export function normaliseSeed(seed: number): number {
  return Number.isFinite(seed) ? Math.trunc(seed) >>> 0 : 0;
}

export function rng(seed: number, salt = ''): Rng {
  let state = (normaliseSeed(seed) ^ hashString(salt)) >>> 0;
  const next = (): number => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (min: number, max: number): number => min + Math.floor(next() * (max - min + 1));
  return {
    next,
    int,
    pick: <T>(items: readonly T[]): T => {
      if (items.length === 0) throw new RangeError('rng.pick: no items');
      return items[int(0, items.length - 1)]!;
    },
    shuffle: <T>(items: readonly T[]): T[] => {
      const out = [...items];
      for (let i = out.length - 1; i > 0; i--) {
        const j = int(0, i);
        [out[i], out[j]] = [out[j]!, out[i]!];
      }
      return out;
    },
    sign: () => (next() < 0.5 ? -1 : 1),
  };
}
