// The host-page API of an embedded demo (protocol version 1, documented in the README):
// messages are objects { type: 'quaternion-explainer:<verb>', … }.
//   frame → host: ready { demo, params, outputs }   (once, when the demo has loaded)
//                 state { demo, params, outputs }   (after every change, at most once a frame; and in reply to get/set)
//                 error { demo, errors: { <param>: <why> }, message }   (in reply to a set with invalid values)
//                 answer { demo, question, correct, attempts, answer, seed }   (with questions: after each checked answer)
//   With questions (embed.html?question=<id> or ?questions=<part>), ready names them (question: <id>, or
//   questions: [<id>, …]) and every state carries questions: { <id>: { seed, attempts, correct, answered } }.
//   host → frame: get {}                 → state
//                 set { params: {…} }    → state, or error (and nothing changes)
// Replies echo the request's `id` when it has one. With ?parentOrigin=<origin>, messages from any
// other origin are ignored and every message goes only to that origin; without it, replies go to
// the sender's origin only, and unsolicited ones (ready, state) to the last host that wrote, or to
// any parent before one has (they say only what the reader can see). Malformed messages are ignored.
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

type Verb = 'ready' | 'state' | 'error' | 'answer';

/** Reads ?parentOrigin: a valid http(s) origin, or null (and a notice) when absent or malformed. */
export function readParentOrigin(search: URLSearchParams): { origin: string | null; problem: string | null } {
  const raw = search.get('parentOrigin');
  if (raw === null) return { origin: null, problem: null };
  try {
    const url = new URL(raw);
    if ((url.protocol === 'http:' || url.protocol === 'https:') && url.origin !== 'null') return { origin: url.origin, problem: null };
  } catch {
    // fall through
  }
  return { origin: 'invalid', problem: `parentOrigin “${raw.slice(0, 60)}” is not an http(s) origin, so no host page may drive this demo.` };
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

export function attachEmbedApi(demo: MountedDemo, parentOrigin: string | null, target: Window = window.parent, questions?: QuestionsApi): () => void {
  if (target === window) return () => {};
  let lastHostOrigin: string | null = null;

  function post(verb: Verb, body: Record<string, unknown>, to: string | null): void {
    const origin = parentOrigin ?? to ?? lastHostOrigin ?? '*';
    if (origin === 'invalid') return;
    target.postMessage({ type: `${PROTOCOL}:${verb}`, version: PROTOCOL_VERSION, demo: demo.id, ...body }, origin);
  }
  const snapshot = (): Record<string, unknown> => ({
    params: plain(demo.params()),
    outputs: plain(demo.outputs()),
    ...(questions ? { questions: questions.states() } : {}),
  });
  const naming = (): Record<string, unknown> => (!questions ? {} : questions.ids.length === 1 ? { question: questions.ids[0] } : { questions: [...questions.ids] });

  function onMessage(event: MessageEvent): void {
    if (event.source !== target) return;
    if (parentOrigin !== null && event.origin !== parentOrigin) return;
    const data: unknown = event.data;
    if (!isPlainObject(data) || typeof data.type !== 'string' || !data.type.startsWith(`${PROTOCOL}:`)) return;
    const verb = data.type.slice(PROTOCOL.length + 1);
    const id = typeof data.id === 'string' || typeof data.id === 'number' ? { id: data.id } : {};
    const from = event.origin && event.origin !== 'null' ? event.origin : '*';
    if (verb === 'get') {
      lastHostOrigin = from;
      post('state', { ...id, ...snapshot() }, from);
    } else if (verb === 'set') {
      if (!isPlainObject(data.params)) return;
      lastHostOrigin = from;
      const result = demo.set(data.params, 'host');
      if (result.ok) post('state', { ...id, ...snapshot() }, from);
      else {
        const message = Object.entries(result.errors)
          .map(([name, why]) => `${name} ${why}`)
          .join('; ');
        post('error', { ...id, errors: result.errors, message }, from);
      }
    }
  }

  window.addEventListener('message', onMessage);
  const unsubscribe = demo.subscribe((source) => {
    if (source !== 'host') post('state', snapshot(), null);
  });
  const stopAnswers = questions?.onAnswer((r) => post('answer', { ...r }, null));
  post('ready', { ...naming(), ...snapshot() }, null);
  return () => {
    window.removeEventListener('message', onMessage);
    unsubscribe();
    stopAnswers?.();
  };
}
