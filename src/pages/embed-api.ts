// The host-page API of an embedded demo (protocol version 1, documented in the README and on the instructors' page):
// messages are objects { type: 'quaternion-explainer:<verb>', … }.
//   frame → host: ready { demo, params, outputs, notices }   (once, when the demo has loaded)
//                 state { demo, params, outputs }   (after every change, at most once a frame; and in reply to get/set)
//                 error { demo, errors: { <param>: <why> }, message }   (in reply to a set with invalid values, and to
//                       any malformed request: then errors is {})
//                 answer { demo, question, correct, attempts, answer, seed }   (with questions: after each checked answer)
//                 resize { demo, height }   (the page's content height in CSS pixels, rounded up: when it changes, at
//                       most once a frame; for a course page's script that sizes the frame to it)
//   With questions (embed.html?question=<id> or ?questions=<part>), ready names them (question: <id>, or
//   questions: [<id>, …]) and every state carries questions: { <id>: { seed, attempts, correct, answered } }.
//   host → frame: get {}                 → state
//                 set { params: {…} }    → state, or error (and nothing changes)
// Every request is answered, and a reply echoes the request's `id` (a string or a finite number; any other id is
// answered with an error). Requests that arrive before ready wait, up to QUEUE_LIMIT of them, and are answered
// after it, in order. With ?parentOrigin=<origin>[,<origin>…], messages from any other origin are ignored and every
// message goes only to those origins ("null": a page opened from disk); without it, replies go to the sender's
// origin only, and unsolicited ones (ready, state) to the last host that wrote, or to any parent before one has
// (they say only what the reader can see). Messages whose type is not the protocol's are ignored.
import type { MountedDemo } from '../ui/demo-api.ts';
import type { AnswerReport, QuestionState } from '../ui/question.ts';

/** The questions of an embed page with questions, as its API reports them. */
export interface QuestionsApi {
  readonly ids: readonly string[];
  states(): Record<string, QuestionState>;
  onAnswer(listener: (report: AnswerReport) => void): () => void;
}

export const PROTOCOL = 'quaternion-explainer';
export const PROTOCOL_VERSION = 1;
/** How many requests wait for the demo to be ready; one more is answered at once with an error. */
export const QUEUE_LIMIT = 100;

type Verb = 'ready' | 'state' | 'error' | 'answer' | 'resize';
/** What the frame itself posts: a message of these types reaching the frame is not a request, and gets no reply. */
const FRAME_VERBS: readonly string[] = ['ready', 'state', 'error', 'answer', 'resize'];

/** The origins allowed to drive the demo, as the frame's address names them. */
export interface ParentOrigins {
  /** The origins that may drive the demo ("null": a page opened from disk), or null when the address names none. */
  readonly allowed: readonly string[] | null;
  /** The page around the frame, where the browser tells (see embedderOrigin), or null. */
  readonly embedder: string | null;
  /** What the instructor must know: said at the top of the frame and as a console warning. */
  readonly problems: readonly string[];
  /** Values read after a harmless correction (a trailing slash): a console note. */
  readonly notes: readonly string[];
}

const EXAMPLE = 'parentOrigin=https://courses.example.edu';

/** A raw value of the address, cut short for a message. */
function short(raw: string, max = 60): string {
  return raw.length > max ? `${raw.slice(0, max)}…` : raw;
}

type OneOrigin = { origin: string; note?: string } | { problem: string };

/** A value that is an origin once decoded: "https%3A%2F%2Fx.edu" (encoded twice in the address), or null. */
function decodedOnce(text: string): string | null {
  if (!/%[0-9a-f]{2}/i.test(text)) return null;
  try {
    return decodeURIComponent(text);
  } catch {
    return null;
  }
}

/** One item of parentOrigin: an origin (perhaps read after a correction, with a note), or why it is not one. */
function readOneOrigin(text: string): OneOrigin {
  if (text === 'null') return { origin: 'null' };
  const decoded = decodedOnce(text);
  if (decoded !== null) {
    const inner = readOneOrigin(decoded);
    if ('problem' in inner) return inner;
    return { origin: inner.origin, note: `parentOrigin “${short(text)}” is URL-encoded twice; it was read as ${inner.origin}.` };
  }
  let url: URL;
  try {
    url = new URL(text);
  } catch {
    return { problem: `parentOrigin “${short(text)}” is not an origin: write your course page's scheme, host and port, as in ${EXAMPLE}.` };
  }
  if (url.protocol === 'file:') {
    return { problem: `parentOrigin “${short(text)}” is a file: a page opened from disk has no origin to name; write parentOrigin=null for it.` };
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') return { problem: `parentOrigin “${short(text)}” is not an http or https origin.` };
  if (url.pathname !== '/' || url.search || url.hash || url.username || url.password) {
    return { problem: `parentOrigin “${short(text)}” has a path: an origin is the scheme, host and port alone (here ${url.origin}), so it is not used.` };
  }
  return text === url.origin ? { origin: url.origin } : { origin: url.origin, note: `parentOrigin “${short(text)}” was read as ${url.origin}.` };
}

/**
 * The origin of the page around the frame, where the browser tells: location.ancestorOrigins (Chromium, WebKit),
 * else the referrer (which a page's referrer policy may hide). A page opened from disk is "null"; an origin
 * withheld is unknown.
 */
export function embedderOrigin(ancestors: readonly string[] | undefined, referrer: string): string | null {
  let origin = ancestors?.[0] ?? null;
  if (origin === null && referrer) {
    try {
      origin = new URL(referrer).origin;
    } catch {
      origin = null;
    }
  }
  // "null" here is a page that withholds its origin (its referrer policy), not one we could name.
  if (origin === 'null') return null;
  return origin === 'file://' ? 'null' : origin;
}

/**
 * Reads ?parentOrigin: a comma-separated list of http(s) origins or "null". Each value that is not an origin is
 * left out with a problem; with none left, no page may drive the demo. `embedder` (the page around the frame, or
 * null where it is unknown) not among them is a problem too: that page would hear nothing.
 */
export function readParentOrigin(search: URLSearchParams, embedder: string | null = null): ParentOrigins {
  const raw = search.get('parentOrigin');
  if (raw === null) return { allowed: null, embedder, problems: [], notes: [] };
  const items = raw.split(',').map((s) => s.trim()).filter(Boolean);
  const read = items.map(readOneOrigin);
  const allowed = [...new Set(read.flatMap((r) => ('origin' in r ? [r.origin] : [])))];
  const problems = read.flatMap((r) => ('problem' in r ? [r.problem] : []));
  const notes = read.flatMap((r) => ('note' in r && r.note ? [r.note] : []));
  if (items.length === 0) problems.push(`parentOrigin is empty: name your course page's origin, as in ${EXAMPLE}.`);
  if (allowed.length === 0) problems.push('So no page may drive this demo or hear from it.');
  else if (embedder !== null && !allowed.includes(embedder)) {
    problems.push(
      `This frame is in a page from ${embedder}, which parentOrigin (${allowed.join(', ')}) does not name: that page can neither drive this demo nor hear from it. Add it: parentOrigin=${embedder}.`,
    );
  }
  return { allowed, embedder, problems, notes };
}

/** Says parentOrigin's problems and corrections in the console, where an instructor trying a page looks. */
export function logParentOrigin(parent: ParentOrigins): void {
  for (const p of parent.problems) console.warn(`${PROTOCOL}: ${p}`);
  for (const n of parent.notes) console.info(`${PROTOCOL}: ${n}`);
}

/** The address's parameters that the page does not read, each as a notice. */
export function unknownParams(search: URLSearchParams, known: readonly string[], whose: string): string[] {
  const unknown = [...new Set(search.keys())].filter((k) => !known.includes(k));
  return unknown.map((k) => `Ignored ${short(k, 32)}=“${short(search.get(k) ?? '', 32)}” from the link: ${whose} has no parameter ${short(k, 32)} (it takes ${known.join(', ')}).`);
}

function isPlainObject(x: unknown): x is Record<string, unknown> {
  if (typeof x !== 'object' || x === null || Array.isArray(x)) return false;
  const proto = Object.getPrototypeOf(x) as unknown;
  return proto === Object.prototype || proto === null;
}

/** Params and outputs as plain data (structured-clone safe, no typed arrays). */
function plain(value: Readonly<Record<string, unknown>>): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(value)) out[k] = isArrayish(v) ? Array.from(v as ArrayLike<number>) : v;
  return out;
}
function isArrayish(v: unknown): boolean {
  return Array.isArray(v) || ArrayBuffer.isView(v);
}

export type RequestId = string | number;
type WithId = { id?: RequestId };
/** A message read as a request: one to carry out, one to refuse (with why), or none at all (not the protocol's). */
export type Reading = ({ kind: 'get' } & WithId) | ({ kind: 'set'; params: Record<string, unknown> } & WithId) | ({ kind: 'refuse'; message: string } & WithId) | { kind: 'ignore' };

const isRequestId = (x: unknown): x is RequestId => typeof x === 'string' || (typeof x === 'number' && Number.isFinite(x));

/** A value's kind in words, for a message: "an array", "the number NaN". */
function kindOf(x: unknown): string {
  if (x === null) return 'null';
  if (Array.isArray(x)) return 'an array';
  if (typeof x === 'number') return `the number ${String(x)}`;
  return typeof x === 'object' ? 'an object of another kind' : `a ${typeof x}`;
}

const SET_SHAPE = 'an object of parameter names and values, as in { "angle": 45 }';

/** Reads a message as a request of the protocol. */
export function readRequest(data: unknown): Reading {
  if (!isPlainObject(data) || typeof data.type !== 'string' || !data.type.startsWith(`${PROTOCOL}:`)) return { kind: 'ignore' };
  const verb = data.type.slice(PROTOCOL.length + 1);
  if (FRAME_VERBS.includes(verb)) return { kind: 'ignore' };
  if (data.id !== undefined && !isRequestId(data.id)) {
    return { kind: 'refuse', message: `id must be a string or a finite number, not ${kindOf(data.id)}: the request was not carried out.` };
  }
  const id: WithId = data.id === undefined ? {} : { id: data.id };
  if (verb === 'get') return { kind: 'get', ...id };
  if (verb === 'set') {
    if (data.params === undefined) return { kind: 'refuse', ...id, message: `set needs params: ${SET_SHAPE}.` };
    if (!isPlainObject(data.params)) return { kind: 'refuse', ...id, message: `set's params must be ${SET_SHAPE}, not ${kindOf(data.params)}.` };
    return { kind: 'set', ...id, params: data.params };
  }
  return { kind: 'refuse', ...id, message: `“${short(verb, 40)}” is not a request of this API: a demo answers get and set.` };
}

/** What the page has mounted, for the bridge to answer about. */
export interface Attached {
  readonly demo: MountedDemo;
  readonly questions?: QuestionsApi;
  /** The notices at the top of the frame (values of the address ignored, parentOrigin's problems): sent in ready. */
  readonly notices?: readonly string[];
}

export interface EmbedBridge {
  /** Starts answering for `what`: posts ready, then answers the requests that came before it, in order. */
  attach(what: Attached): () => void;
  /** The page shows no demo (an unknown id, a failed load): every request, waiting or to come, gets this error. */
  refuse(message: string): void;
  /**
   * Posts resize { height } now and whenever the height of `root` (the page's content) changes, in whole CSS pixels
   * rounded up (a fraction cut off would give the frame a scroll bar), to where ready and state go. Returns a stop.
   */
  reportHeight(root?: Element): () => void;
}

/** The height of the page's content, in whole pixels rounded up: the box of the root, not the frame's viewport. */
const contentHeight = (root: Element): number => Math.ceil(root.getBoundingClientRect().height);

/**
 * Listens to the host page from the start, before the demo is mounted: requests wait until attach() and are
 * answered then (or refused). `target` is the host page's window.
 */
export function openEmbedApi(parent: ParentOrigins, target: Window = window.parent): EmbedBridge {
  let mounted: Attached | null = null;
  let refusal: string | null = null;
  let lastHostOrigin: string | null = null;
  const waiting: { reading: Reading; from: string }[] = [];
  const inFrame = target !== window;

  /** Where unsolicited messages go: the one allowed origin the page around the frame has, or each allowed one. */
  function unsolicitedTargets(): string[] {
    if (parent.allowed === null) return [lastHostOrigin ?? '*'];
    const reachable = parent.embedder === null ? parent.allowed : parent.allowed.filter((o) => o === parent.embedder);
    return reachable.map((o) => (o === 'null' ? '*' : o));
  }
  function post(verb: Verb, body: Record<string, unknown>, to: string | null): void {
    if (!inFrame) return;
    const message = { type: `${PROTOCOL}:${verb}`, version: PROTOCOL_VERSION, ...(mounted ? { demo: mounted.demo.id } : {}), ...body };
    for (const origin of to === null ? unsolicitedTargets() : [to]) target.postMessage(message, origin);
  }
  const snapshot = (): Record<string, unknown> => ({
    params: plain(mounted!.demo.params()),
    outputs: plain(mounted!.demo.outputs()),
    ...(mounted!.questions ? { questions: mounted!.questions.states() } : {}),
  });
  function naming(questions: QuestionsApi | undefined): Record<string, unknown> {
    if (!questions) return {};
    return questions.ids.length === 1 ? { question: questions.ids[0] } : { questions: [...questions.ids] };
  }
  const refuse = (id: WithId, message: string, from: string): void => post('error', { ...id, errors: {}, message }, from);

  function answer(reading: Reading, from: string): void {
    const id: WithId = 'id' in reading && reading.id !== undefined ? { id: reading.id } : {};
    if (reading.kind === 'ignore') return;
    if (refusal !== null) return refuse(id, reading.kind === 'refuse' ? reading.message : refusal, from);
    if (!mounted) {
      if (waiting.length < QUEUE_LIMIT) waiting.push({ reading, from });
      else refuse(id, `This request came before the demo was ready, after the ${QUEUE_LIMIT} that wait for it, and was dropped: wait for ready.`, from);
      return;
    }
    if (reading.kind === 'refuse') return refuse(id, reading.message, from);
    lastHostOrigin = from;
    if (reading.kind === 'get') return post('state', { ...id, ...snapshot() }, from);
    const result = mounted.demo.set(reading.params, 'host');
    if (result.ok) return post('state', { ...id, ...snapshot() }, from);
    const message = Object.entries(result.errors)
      .map(([name, why]) => `${name} ${why}`)
      .join('; ');
    post('error', { ...id, errors: result.errors, message }, from);
  }

  function onMessage(event: MessageEvent): void {
    if (event.source !== target) return;
    if (parent.allowed !== null && !parent.allowed.includes(event.origin || 'null')) return;
    answer(readRequest(event.data), event.origin && event.origin !== 'null' ? event.origin : '*');
  }
  /** The requests that waited for the demo, answered in the order they came. */
  const drain = (): void => waiting.splice(0).forEach((w) => answer(w.reading, w.from));
  if (inFrame) window.addEventListener('message', onMessage);

  return {
    attach(what) {
      mounted = what;
      const { demo, questions } = what;
      const unsubscribe = demo.subscribe((source) => {
        if (source !== 'host') post('state', snapshot(), null);
      });
      const stopAnswers = questions?.onAnswer((r) => post('answer', { ...r }, null));
      post('ready', { ...naming(questions), ...snapshot(), notices: [...(what.notices ?? [])] }, null);
      drain();
      return () => {
        window.removeEventListener('message', onMessage);
        unsubscribe();
        stopAnswers?.();
      };
    },
    refuse(message) {
      refusal = message;
      drain();
    },
    reportHeight(root = document.documentElement) {
      if (!inFrame || typeof ResizeObserver === 'undefined') return () => undefined;
      let last = -1;
      const report = (): void => {
        const height = contentHeight(root);
        if (height === last) return;
        last = height;
        post('resize', { height }, null);
      };
      // Now, measured: a frame of another site out of sight is not rendered (Chromium throttles it), so the observer
      // would say nothing until the reader scrolls to it, and the course page would keep the code's height till then.
      report();
      // Then after each layout that changes the root's box, at most once a frame; a change of width alone is not posted.
      const observer = new ResizeObserver(report);
      observer.observe(root);
      return () => observer.disconnect();
    },
  };
}
