// The SCORM 1.2 run-time side of the LMS package (scripts/build-scorm.mjs): where an LMS launches the single file as
// its activity, the reader's score, the contents' count of questions answered right (progress-summary.ts, which loads
// this in the single file only), goes to the LMS through the `API` object the LMS provides. SCORM 1.2's run-time
// environment puts that object on a window around the page: this one, a parent frame (or its parent, …), or the
// window that opened the top one; the search below looks there, as the standard says, a limited number of steps up.
// Where none has it (the file opened from disk, from a web server, in a course page's frame) nothing is called; a
// window of another origin on the way, or an LMS whose API throws or says "false", stops nothing on the page either.

/** The functions of SCORM 1.2's API object that this page calls (each takes and gives strings). */
export interface Scorm12Api {
  LMSInitialize(empty: ''): string;
  LMSFinish(empty: ''): string;
  LMSGetValue(element: string): string;
  LMSSetValue(element: string, value: string): string;
  LMSCommit(empty: ''): string;
}

/** Gives the LMS the reader's count: questions answered right, of all the article's questions. */
export type ReportScore = (right: number, total: number) => void;

const CALLED: readonly (keyof Scorm12Api)[] = ['LMSInitialize', 'LMSFinish', 'LMSGetValue', 'LMSSetValue', 'LMSCommit'];
/** Frames above the page searched (SCORM 1.2's own sample code looked 7 up; no LMS nests its player deeper). */
const MAX_PARENTS = 10;

/** A property of a window that may belong to another origin, where reading it throws: that means "not here". */
function read(from: unknown, key: string): unknown {
  if (typeof from !== 'object' || from === null) return undefined;
  try {
    return (from as Record<string, unknown>)[key];
  } catch {
    return undefined;
  }
}

function apiOn(win: unknown): Scorm12Api | null {
  const api = read(win, 'API');
  return CALLED.every((name) => typeof read(api, name) === 'function') ? (api as Scorm12Api) : null;
}

/** The API on `win` or one of its parents; else the last window reached, where the search goes on from its opener. */
function searchUp(win: unknown): { api: Scorm12Api | null; top: unknown } {
  let at = win;
  for (let step = 0; step <= MAX_PARENTS; step++) {
    const api = apiOn(at);
    if (api) return { api, top: at };
    const parent = read(at, 'parent');
    if (parent === at || typeof parent !== 'object' || parent === null) break;
    at = parent;
  }
  return { api: null, top: at };
}

/** The LMS's API object nearest to `win`: on it or its parents, else on the window that opened the top one (or that window's parents). */
export function findApi(win: unknown): Scorm12Api | null {
  const here = searchUp(win);
  return here.api ?? searchUp(read(here.top, 'opener')).api;
}

/** A call into the LMS, whose answer is a string (some LMSs give booleans: true is "true"; "" where it threw). */
function ask(call: () => unknown): string {
  try {
    const answer = call();
    return typeof answer === 'string' ? answer : typeof answer === 'boolean' || typeof answer === 'number' ? String(answer) : '';
  } catch {
    return '';
  }
}

/** SCORM 1.2's CMITimespan, HHHH:MM:SS.SS (hours of two to four digits). */
export function timespan(ms: number): string {
  const cs = Math.min(Math.max(0, Math.round(ms / 10)), 9999 * 360000 + 359999);
  const pad = (n: number): string => String(n).padStart(2, '0');
  return `${pad(Math.floor(cs / 360000))}:${pad(Math.floor(cs / 6000) % 60)}:${pad(Math.floor(cs / 100) % 60)}.${pad(cs % 100)}`;
}

/** How far along a lesson status is: the page only ever moves it forward. */
function rank(status: string): number {
  if (status === 'completed' || status === 'passed') return 2;
  return status === 'incomplete' || status === 'failed' ? 1 : 0;
}

/**
 * The status a count earns: with the LMS's mastery score (a percentage, set by the instructor in the LMS), passed once
 * the score reaches it; without one, completed once every question is answered right; else incomplete.
 */
export function statusFor(percent: number, allRight: boolean, mastery: number): 'passed' | 'completed' | 'incomplete' {
  if (Number.isFinite(mastery)) return percent >= mastery ? 'passed' : 'incomplete';
  return allRight ? 'completed' : 'incomplete';
}

/**
 * Opens the session with the LMS found from `win` (LMSInitialize) and gives what reports the score, or null where
 * there is no LMS or it will not start one. The score goes as a percentage (cmi.core.score.raw, min 0, max 100), never
 * lower than the LMS already holds (an answer forgotten, or the package opened in another browser, where the answers
 * kept in this one are not, does not lower it), and the lesson status only moves forward. The session ends when the
 * page goes away (pagehide: the time spent, LMSCommit, LMSFinish).
 */
export function connectLms(win: Window = window): ReportScore | null {
  const api = findApi(win);
  if (!api || ask(() => api.LMSInitialize('')) !== 'true') return null;
  const started = Date.now();
  const get = (element: string): string => ask(() => api.LMSGetValue(element));
  const set = (element: string, value: string): void => void ask(() => api.LMSSetValue(element, value));
  const held = Number.parseFloat(get('cmi.core.score.raw'));
  const mastery = Number.parseFloat(get('cmi.student_data.mastery_score'));
  let best = Number.isFinite(held) ? held : -1;
  let status = get('cmi.core.lesson_status');
  let open = true;

  win.addEventListener(
    'pagehide',
    () => {
      open = false;
      set('cmi.core.session_time', timespan(Date.now() - started));
      ask(() => api.LMSCommit(''));
      ask(() => api.LMSFinish(''));
    },
    { once: true },
  );

  return (right, total) => {
    if (!open || total <= 0) return;
    const percent = Math.round((10_000 * right) / total) / 100;
    const next = statusFor(percent, right === total, mastery);
    const better = percent > best;
    const further = rank(next) > rank(status);
    if (better) {
      set('cmi.core.score.raw', String(percent));
      set('cmi.core.score.min', '0');
      set('cmi.core.score.max', '100');
      best = percent;
    }
    if (further) {
      set('cmi.core.lesson_status', next);
      status = next;
    }
    if (better || further) ask(() => api.LMSCommit(''));
  };
}
