// The SCORM 1.2 run-time side (src/pages/scorm.ts) over stand-in windows: where the API object is found (this window,
// a parent some frames up, the top window's opener; not past the limit; past windows of another origin, which throw on
// every read), and what is said to the LMS: the score as a percentage, never lowered, the status only moved forward,
// the mastery score honoured, the session ended on pagehide, and nothing thrown by a failing LMS.
import { describe, expect, it } from 'vitest';
import { connectLms, findApi, statusFor, timespan, type Scorm12Api } from '../../src/pages/scorm.ts';

interface FakeWindow {
  API?: unknown;
  parent: unknown;
  opener?: unknown;
  listeners: Map<string, () => void>;
  addEventListener(type: string, listener: () => void): void;
}

function fakeWindow(parent?: unknown, extra: Partial<FakeWindow> = {}): FakeWindow {
  const win: FakeWindow = {
    parent: null,
    listeners: new Map(),
    addEventListener(type, listener) {
      this.listeners.set(type, listener);
    },
    ...extra,
  };
  // A top window is its own parent, as in a browser.
  win.parent = parent ?? win;
  return win;
}

/** A window of another origin: every property but the few the browser lets through throws. */
function foreignWindow(parent: unknown): unknown {
  return new Proxy(
    {},
    {
      get(_t, key) {
        if (key === 'parent') return parent;
        throw new DOMException(`Blocked a frame from accessing ${String(key)}`, 'SecurityError');
      },
    },
  );
}

/** A chain of `n` frames under `top`; the innermost is returned. */
function framesUnder(top: unknown, n: number): FakeWindow {
  let win = top;
  for (let i = 0; i < n; i++) win = fakeWindow(win);
  return win as FakeWindow;
}

interface Lms {
  api: Scorm12Api;
  calls: string[];
  values: Map<string, string>;
}

/** An LMS's API object that records every call and keeps the values set. */
function fakeLms(start: Record<string, string> = {}, initialize = 'true'): Lms {
  const calls: string[] = [];
  const values = new Map(Object.entries(start));
  const api: Scorm12Api = {
    LMSInitialize: () => (calls.push('LMSInitialize'), initialize),
    LMSFinish: () => (calls.push('LMSFinish'), 'true'),
    LMSGetValue: (e) => values.get(e) ?? '',
    LMSSetValue: (e, v) => (calls.push(`${e}=${v}`), values.set(e, v), 'true'),
    LMSCommit: () => (calls.push('LMSCommit'), 'true'),
  };
  return { api, calls, values };
}

/** The page's window inside the LMS's player frame, which holds the API. */
function launched(lms: Lms): FakeWindow {
  return fakeWindow(fakeWindow(undefined, { API: lms.api }));
}

describe('finding the LMS’s API object', () => {
  const { api } = fakeLms();

  it('on the window itself, on a parent some frames up, or from the top window’s opener (and its parents)', () => {
    expect(findApi(fakeWindow(undefined, { API: api }))).toBe(api);
    expect(findApi(framesUnder(fakeWindow(undefined, { API: api }), 5))).toBe(api);
    const lmsWindow = fakeWindow(undefined, { API: api });
    expect(findApi(framesUnder(fakeWindow(undefined, { opener: lmsWindow }), 3))).toBe(api);
    expect(findApi(fakeWindow(undefined, { opener: framesUnder(fakeWindow(undefined, { API: api }), 2) }))).toBe(api);
  });

  it('past windows of another origin, and past an API object that lacks a function', () => {
    const top = fakeWindow(undefined, { API: api });
    expect(findApi(fakeWindow(foreignWindow(foreignWindow(top))))).toBe(api);
    const broken = { ...api, LMSCommit: undefined };
    expect(findApi(fakeWindow(fakeWindow(top, { API: broken })))).toBe(api);
  });

  it('nowhere else: not on a window opened by none, not more than ten frames up, not from a foreign opener', () => {
    expect(findApi(fakeWindow())).toBeNull();
    expect(findApi(framesUnder(fakeWindow(), 4))).toBeNull();
    expect(findApi(framesUnder(fakeWindow(undefined, { API: api }), 10))).toBe(api);
    expect(findApi(framesUnder(fakeWindow(undefined, { API: api }), 11))).toBeNull();
    expect(findApi(fakeWindow(undefined, { opener: foreignWindow(null) }))).toBeNull();
    expect(findApi(null)).toBeNull();
  });
});

describe('reporting to the LMS', () => {
  it('starts the session, then sends the score as a percentage, never lower, and the status forward only', () => {
    const lms = fakeLms({ 'cmi.core.lesson_status': 'not attempted' });
    const report = connectLms(launched(lms) as unknown as Window)!;
    expect(lms.calls).toEqual(['LMSInitialize']);
    report(0, 30);
    expect(lms.calls.splice(0)).toEqual(['LMSInitialize', 'cmi.core.score.raw=0', 'cmi.core.score.min=0', 'cmi.core.score.max=100', 'cmi.core.lesson_status=incomplete', 'LMSCommit']);
    report(1, 30);
    expect(lms.calls.splice(0)).toEqual(['cmi.core.score.raw=3.33', 'cmi.core.score.min=0', 'cmi.core.score.max=100', 'LMSCommit']);
    // Nothing new: nothing said. Answers forgotten: the score the LMS holds stays.
    report(1, 30);
    report(0, 30);
    expect(lms.calls).toEqual([]);
    report(30, 30);
    expect(lms.calls.splice(0)).toEqual(['cmi.core.score.raw=100', 'cmi.core.score.min=0', 'cmi.core.score.max=100', 'cmi.core.lesson_status=completed', 'LMSCommit']);
    report(29, 30);
    expect(lms.calls).toEqual([]);
  });

  it('keeps what the LMS already holds from an earlier session, and passes at the LMS’s mastery score', () => {
    const lms = fakeLms({ 'cmi.core.score.raw': '50', 'cmi.core.lesson_status': 'incomplete', 'cmi.student_data.mastery_score': '80' });
    const report = connectLms(launched(lms) as unknown as Window)!;
    report(3, 10);
    expect(lms.calls).toEqual(['LMSInitialize']);
    report(8, 10);
    expect(lms.calls.slice(1)).toEqual(['cmi.core.score.raw=80', 'cmi.core.score.min=0', 'cmi.core.score.max=100', 'cmi.core.lesson_status=passed', 'LMSCommit']);
    expect(statusFor(79.99, false, 80)).toBe('incomplete');
    expect(statusFor(100, true, Number.NaN)).toBe('completed');
    expect(statusFor(95, false, Number.NaN)).toBe('incomplete');
  });

  it('ends the session when the page goes away: the time spent, LMSCommit, LMSFinish; nothing after', () => {
    const lms = fakeLms();
    const win = launched(lms);
    const report = connectLms(win as unknown as Window)!;
    win.listeners.get('pagehide')!();
    expect(lms.calls.slice(1, 2)[0]).toMatch(/^cmi\.core\.session_time=\d{2,4}:\d\d:\d\d\.\d\d$/);
    expect(lms.calls.slice(2)).toEqual(['LMSCommit', 'LMSFinish']);
    report(5, 10);
    expect(lms.calls).toHaveLength(4);
    expect(timespan(0)).toBe('00:00:00.00');
    expect(timespan(3_723_456)).toBe('01:02:03.46');
    expect(timespan(1e12)).toBe('9999:59:59.99');
  });

  it('does nothing where there is no LMS or it will not start, and throws nothing where its API throws', () => {
    expect(connectLms(fakeWindow() as unknown as Window)).toBeNull();
    const refusing = fakeLms({}, 'false');
    expect(connectLms(launched(refusing) as unknown as Window)).toBeNull();
    expect(refusing.calls).toEqual(['LMSInitialize']);
    const throwing = fakeLms();
    throwing.api.LMSSetValue = () => {
      throw new Error('LMS down');
    };
    throwing.api.LMSGetValue = () => {
      throw new Error('LMS down');
    };
    const win = launched(throwing);
    const report = connectLms(win as unknown as Window)!;
    expect(() => report(2, 10)).not.toThrow();
    expect(() => win.listeners.get('pagehide')!()).not.toThrow();
    expect(throwing.calls).toEqual(['LMSInitialize', 'LMSCommit', 'LMSCommit', 'LMSFinish']);
  });
});
