// The build's chunk groups (vite.config.ts): every demo belongs to a part of the article, so that its code is
// compressed with its neighbours' (a demo left out would still load, in a chunk of its own, and weigh more).
import { describe, expect, it } from 'vitest';
import { DEMO_IDS } from '../../src/demos/registry.ts';
import { DEMO_PARTS } from '../../vite.config.ts';

describe('vite.config.ts chunk groups', () => {
  it('name a part of the article for every demo, and only for demos', () => {
    expect(Object.keys(DEMO_PARTS).sort()).toEqual([...DEMO_IDS].sort());
  });
});
