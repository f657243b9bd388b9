// The reader's answers to the questions, kept in this browser only (localStorage; nothing leaves it), per question
// and variant (seed), and the reader's own seed. Where storage is blocked (a sandboxed or private frame, a browser
// setting) it all works the same for the page's life, and `kept` says that nothing will be kept. What is read back
// is checked field by field: storage is another page's to write too.
import { normaliseSeed } from '../questions/seed.ts';

export interface AnswerRecord {
  /** Checked answers (an unreadable one is not a try). */
  readonly attempts: number;
  readonly correct: boolean;
  /** The last answer as the reader gave it: the text typed, the option's id, or the demo's parameters as JSON. */
  readonly answer: string;
  /** The reader pressed Reveal (a prediction) or saw the worked solution. */
  readonly revealed: boolean;
}

type Records = Record<string, Record<string, AnswerRecord>>;

const ANSWERS_KEY = 'quaternion-explainer:answers:v1';
const SEED_KEY = 'quaternion-explainer:seed';
const MAX_ANSWER = 500;

function openStorage(): Storage | null {
  try {
    const s = window.localStorage;
    s.setItem(`${SEED_KEY}:probe`, '1');
    s.removeItem(`${SEED_KEY}:probe`);
    return s;
  } catch {
    return null;
  }
}

const storage = openStorage();
/** False where the browser refuses storage: answers are then kept only until the page closes. */
export const kept = storage !== null;
let memory: Records = read();
const listeners = new Set<() => void>();

function isRecord(x: unknown): x is AnswerRecord {
  if (typeof x !== 'object' || x === null) return false;
  const r = x as Record<string, unknown>;
  return Number.isInteger(r.attempts) && (r.attempts as number) >= 0 && typeof r.correct === 'boolean' && typeof r.answer === 'string' && typeof r.revealed === 'boolean';
}

function read(): Records {
  let raw: unknown;
  try {
    raw = JSON.parse(storage?.getItem(ANSWERS_KEY) ?? '{}');
  } catch {
    return {};
  }
  const out: Records = {};
  if (typeof raw !== 'object' || raw === null) return out;
  for (const [question, seeds] of Object.entries(raw as Record<string, unknown>)) {
    if (typeof seeds !== 'object' || seeds === null) continue;
    for (const [seed, record] of Object.entries(seeds as Record<string, unknown>)) {
      if (isRecord(record)) (out[question] ??= {})[seed] = { ...record, answer: record.answer.slice(0, MAX_ANSWER) };
    }
  }
  return out;
}

function write(): void {
  try {
    storage?.setItem(ANSWERS_KEY, JSON.stringify(memory));
  } catch {
    // Full or refused since the page opened: what is in memory still holds for this page.
  }
  for (const l of [...listeners]) l();
}

export function answerOf(question: string, seed: number): AnswerRecord | undefined {
  return memory[question]?.[String(seed)];
}

export function saveAnswer(question: string, seed: number, record: AnswerRecord): void {
  (memory[question] ??= {})[String(seed)] = { ...record, answer: record.answer.slice(0, MAX_ANSWER) };
  write();
}

/** Every record, by question and seed. */
export function allAnswers(): Readonly<Records> {
  return memory;
}

/** Forgets every answer (the seed stays, so the numbers do not change under the reader). */
export function resetAnswers(): void {
  memory = {};
  write();
}

/** Called after every change, here or in another tab of the same site. */
export function onAnswers(listener: () => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}
window.addEventListener('storage', (event) => {
  if (event.key !== ANSWERS_KEY && event.key !== null) return;
  memory = read();
  for (const l of [...listeners]) l();
});

/** A seed from the address (`seed=`), else the reader's own (drawn once, then kept). */
export function readerSeed(search: URLSearchParams): { seed: number; shared: boolean; problem?: string } {
  const given = search.get('seed');
  if (given !== null && /^\s*\d{1,10}\s*$/.test(given)) return { seed: normaliseSeed(Number(given)), shared: true };
  const problem = given === null ? undefined : `seed “${given.slice(0, 30)}” is not a whole number from 0 up, so these questions use your own numbers.`;
  return { ...ownSeed(), ...(problem ? { problem } : {}) };
}

function ownSeed(): { seed: number; shared: boolean } {
  const stored = Number(storage?.getItem(SEED_KEY) ?? NaN);
  if (Number.isInteger(stored) && stored >= 0) return { seed: normaliseSeed(stored), shared: false };
  const seed = normaliseSeed(Math.floor(Math.random() * 1e9));
  try {
    storage?.setItem(SEED_KEY, String(seed));
  } catch {
    // Not kept: the next page load draws another.
  }
  return { seed, shared: false };
}
