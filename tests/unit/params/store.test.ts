// The parameter store: it notifies only on a real change, and ignores keys it does not hold.
import { describe, expect, it } from 'vitest';
import { createStore } from '../../../src/params/store.ts';

describe('store', () => {
  it('notifies only on a real change, with its source', () => {
    const store = createStore({ angle: 90, axis: [1, 0, 0] as readonly number[] as unknown as [number, number, number] });
    const seen: string[] = [];
    store.subscribe((_v, source) => seen.push(source));
    expect(store.set({ angle: 90 })).toBe(false);
    expect(store.set({ axis: [1, 0, 0] })).toBe(false);
    expect(store.set({ angle: 45 }, 'url')).toBe(true);
    expect(seen).toEqual(['url']);
    expect(store.get().angle).toBe(45);
  });
  it('ignores undefined and unknown keys', () => {
    const store = createStore({ angle: 90 });
    expect(store.set({ angle: undefined })).toBe(false);
    expect(store.set({ nope: 1 } as never)).toBe(false);
    expect(store.get()).toEqual({ angle: 90 });
  });
});
