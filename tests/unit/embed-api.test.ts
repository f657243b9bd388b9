// The embed page's API, its pure parts and its queue: parentOrigin read (lists, null, the mistakes an instructor
// makes), every malformed request refused with a message, and requests before ready answered after it, in order.
import { afterEach, describe, expect, test } from 'vitest';
import { embedderOrigin, openEmbedApi, QUEUE_LIMIT, readParentOrigin, readRequest, unknownParams, type ParentOrigins } from '../../src/pages/embed-api.ts';
import type { MountedDemo } from '../../src/ui/demo-api.ts';

const read = (value: string, embedder: string | null = null): ParentOrigins => readParentOrigin(new URLSearchParams({ parentOrigin: value }), embedder);

describe('parentOrigin', () => {
  test('absent: any origin, nothing to say', () => {
    expect(readParentOrigin(new URLSearchParams())).toEqual({ allowed: null, embedder: null, problems: [], notes: [] });
  });
  test('an origin, a list, null', () => {
    expect(read('https://courses.example.edu').allowed).toEqual(['https://courses.example.edu']);
    const list = read('https://a.example, http://127.0.0.1:8080 ,null');
    expect(list.allowed).toEqual(['https://a.example', 'http://127.0.0.1:8080', 'null']);
    expect(list.problems).toEqual([]);
  });
  test('malformed, a file, a path: refused, each said; with nothing left, no page may drive the demo', () => {
    const bad = read('abc');
    expect(bad.allowed).toEqual([]);
    expect(bad.problems[0]).toMatch(/^parentOrigin “abc” is not an origin/);
    expect(bad.problems.at(-1)).toMatch(/no page may drive this demo/);
    expect(read('file:///home/me/course.html').problems[0]).toMatch(/parentOrigin=null/);
    const path = read('https://courses.example.edu/week6.html');
    expect(path.allowed).toEqual([]);
    expect(path.problems[0]).toMatch(/has a path.*https:\/\/courses\.example\.edu\b/);
    expect(read('').problems[0]).toMatch(/empty/);
    // In a list, the good ones stay.
    const mixed = read('abc,https://b.example');
    expect(mixed.allowed).toEqual(['https://b.example']);
    expect(mixed.problems).toHaveLength(1);
  });
  test('a trailing slash and a value encoded twice: read as the origin, with a note', () => {
    const slash = read('https://courses.example.edu/');
    expect(slash).toMatchObject({ allowed: ['https://courses.example.edu'], problems: [] });
    expect(slash.notes[0]).toMatch(/read as https:\/\/courses\.example\.edu/);
    const twice = read(encodeURIComponent('https://courses.example.edu'));
    expect(twice).toMatchObject({ allowed: ['https://courses.example.edu'], problems: [] });
    expect(twice.notes[0]).toMatch(/URL-encoded twice/);
  });
  test('a page around the frame that parentOrigin does not name is said', () => {
    expect(read('https://a.example', 'https://a.example').problems).toEqual([]);
    expect(read('https://a.example', 'https://b.example').problems[0]).toMatch(/in a page from https:\/\/b\.example.*parentOrigin=https:\/\/b\.example/);
    expect(read('https://a.example', null).problems).toEqual([]);
  });
  test('the page around the frame: ancestorOrigins, else the referrer; a withheld origin is unknown', () => {
    expect(embedderOrigin(['https://a.example'], 'https://b.example/page')).toBe('https://a.example');
    expect(embedderOrigin(undefined, 'https://b.example/page')).toBe('https://b.example');
    expect(embedderOrigin([], '')).toBeNull();
    expect(embedderOrigin(['file://'], '')).toBe('null');
    expect(embedderOrigin(['null'], '')).toBeNull();
  });
});

test('an unknown address parameter gets a notice naming what the page takes', () => {
  const notices = unknownParams(new URLSearchParams('demo=x&angel=45&angle=3'), ['demo', 'angle'], 'rotate-vector');
  expect(notices).toEqual(['Ignored angel=“45” from the link: rotate-vector has no parameter angel (it takes demo, angle).']);
});

describe('requests', () => {
  const T = 'quaternion-explainer:';
  test('valid ones are read as before', () => {
    expect(readRequest({ type: `${T}get` })).toEqual({ kind: 'get' });
    expect(readRequest({ type: `${T}get`, id: 'a' })).toEqual({ kind: 'get', id: 'a' });
    expect(readRequest({ type: `${T}set`, id: 2, params: { angle: 4 } })).toEqual({ kind: 'set', id: 2, params: { angle: 4 } });
  });
  test('not the protocol, or the frame’s own messages: ignored', () => {
    for (const m of ['quaternion-explainer:get', null, 42, [], { type: 5 }, { type: 'other:get' }, { type: `${T}ready` }, { type: `${T}error`, id: 1 }]) {
      expect(readRequest(m)).toEqual({ kind: 'ignore' });
    }
  });
  test('every malformed request is refused with a message, and keeps its id where it is one', () => {
    const cases: [unknown, RegExp, boolean][] = [
      [{ type: `${T}set`, id: 1 }, /set needs params/, true],
      [{ type: `${T}set`, id: 1, params: 'angle=10' }, /not a string/, true],
      [{ type: `${T}set`, id: 1, params: [1, 2] }, /not an array/, true],
      [{ type: `${T}set`, id: 1, params: null }, /not null/, true],
      [{ type: `${T}explode`, id: 1 }, /“explode” is not a request/, true],
      [{ type: `${T}get`, id: { n: 1 } }, /id must be a string or a finite number, not an object/, false],
      [{ type: `${T}get`, id: Number.NaN }, /not the number NaN/, false],
      [{ type: `${T}get`, id: null }, /not null/, false],
      [{ type: `${T}get`, id: true }, /not a boolean/, false],
    ];
    for (const [m, message, keepsId] of cases) {
      const r = readRequest(m);
      expect(r.kind).toBe('refuse');
      expect('message' in r && r.message).toMatch(message);
      expect('id' in r).toBe(keepsId);
    }
  });
});

describe('the bridge', () => {
  const saved = (globalThis as { window?: unknown }).window;
  afterEach(() => {
    (globalThis as { window?: unknown }).window = saved;
  });

  /** A window of its own, a host page recording what it is sent, and a demo that echoes set. */
  function setUp(parent: ParentOrigins = readParentOrigin(new URLSearchParams())) {
    const own = new EventTarget();
    (globalThis as { window?: unknown }).window = own;
    const sent: { message: Record<string, unknown>; origin: string }[] = [];
    const host = { postMessage: (message: Record<string, unknown>, origin: string) => sent.push({ message, origin }) };
    const bridge = openEmbedApi(parent, host as unknown as Window);
    const deliver = (data: unknown, origin = 'https://host.example'): void => {
      own.dispatchEvent(Object.assign(new Event('message'), { data, origin, source: host }));
    };
    let params: Record<string, unknown> = { angle: 90 };
    const demo = {
      id: 'rotate-vector',
      params: () => params,
      outputs: () => ({ w: new Float64Array([0, 0, 1]) }),
      set: (raw: Record<string, unknown>) => (typeof raw.angle === 'number' ? ((params = { ...params, ...raw }), { ok: true }) : { ok: false, errors: { angle: 'is not a number' } }),
      subscribe: () => () => undefined,
    } as unknown as MountedDemo;
    return { bridge, sent, deliver, demo };
  }

  test('requests before ready wait and are answered after it, in order', () => {
    const { bridge, sent, deliver, demo } = setUp();
    deliver({ type: 'quaternion-explainer:set', id: 1, params: { angle: 45 } });
    deliver({ type: 'quaternion-explainer:get', id: 2 });
    deliver({ type: 'quaternion-explainer:set', id: 3 });
    expect(sent).toEqual([]);
    bridge.attach({ demo, notices: ['Ignored angle=“abc” from the link: it is not a number.'] });
    expect(sent.map((s) => [s.message.type, s.message.id])).toEqual([
      ['quaternion-explainer:ready', undefined],
      ['quaternion-explainer:state', 1],
      ['quaternion-explainer:state', 2],
      ['quaternion-explainer:error', 3],
    ]);
    expect(sent[0]!.message.notices).toEqual(['Ignored angle=“abc” from the link: it is not a number.']);
    expect(sent[2]!.message.params).toEqual({ angle: 45 });
    expect(sent[2]!.message.outputs).toEqual({ w: [0, 0, 1] });
    expect(sent.slice(1).every((s) => s.origin === 'https://host.example')).toBe(true);
  });

  test(`beyond ${QUEUE_LIMIT} waiting, a request is refused at once`, () => {
    const { bridge, sent, deliver, demo } = setUp();
    for (let i = 0; i <= QUEUE_LIMIT; i++) deliver({ type: 'quaternion-explainer:get', id: i });
    expect(sent).toHaveLength(1);
    expect(sent[0]!.message).toMatchObject({ type: 'quaternion-explainer:error', id: QUEUE_LIMIT, errors: {} });
    bridge.attach({ demo });
    expect(sent).toHaveLength(2 + QUEUE_LIMIT);
  });

  test('a page with no demo refuses what waits and what comes', () => {
    const { bridge, sent, deliver } = setUp();
    deliver({ type: 'quaternion-explainer:get', id: 'a' });
    bridge.refuse('This page shows no demo.');
    deliver({ type: 'quaternion-explainer:get', id: 'b' });
    expect(sent.map((s) => [s.message.type, s.message.id, s.message.message])).toEqual([
      ['quaternion-explainer:error', 'a', 'This page shows no demo.'],
      ['quaternion-explainer:error', 'b', 'This page shows no demo.'],
    ]);
  });

  test('with a list of origins, each may drive the demo; another origin is not heard', () => {
    const parent = readParentOrigin(new URLSearchParams({ parentOrigin: 'https://a.example,https://b.example' }), 'https://b.example');
    const { bridge, sent, deliver, demo } = setUp(parent);
    bridge.attach({ demo });
    deliver({ type: 'quaternion-explainer:get', id: 1 }, 'https://a.example');
    deliver({ type: 'quaternion-explainer:get', id: 2 }, 'https://b.example');
    deliver({ type: 'quaternion-explainer:get', id: 3 }, 'https://c.example');
    // ready goes to the page around the frame only; each reply to its asker.
    expect(sent.map((s) => [s.message.type, s.message.id, s.origin])).toEqual([
      ['quaternion-explainer:ready', undefined, 'https://b.example'],
      ['quaternion-explainer:state', 1, 'https://a.example'],
      ['quaternion-explainer:state', 2, 'https://b.example'],
    ]);
  });
});
