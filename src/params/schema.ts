// The parameter schema: a demo declares its parameters as data, and this file turns raw input
// (a URL value, a form field, a postMessage payload) into a valid value, or says why it cannot.
// One code path for every source. Values are in display units (angles in degrees).
import type { Quat, Vec3 } from '../math/index.ts';

interface BaseSpec<N extends string, K extends string, V> {
  readonly kind: K;
  readonly name: N;
  readonly label: string;
  readonly default: V;
  /** One sentence for the instructors' page and the control's description. */
  readonly help?: string;
}

export interface NumberSpec<N extends string = string> extends BaseSpec<N, 'number', number> {
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly unit?: string;
  /** Offer a play button that sweeps the value from min to max over this many seconds. */
  readonly playSeconds?: number;
}
export interface AngleSpec<N extends string = string> extends BaseSpec<N, 'angle', number> {
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly playSeconds?: number;
}
export interface AxisSpec<N extends string = string> extends BaseSpec<N, 'axis', Vec3> {
  readonly presets?: readonly { readonly label: string; readonly value: Vec3 }[];
}
export interface VectorSpec<N extends string = string> extends BaseSpec<N, 'vector', Vec3> {
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly componentLabels?: readonly [string, string, string];
}
export interface QuaternionSpec<N extends string = string> extends BaseSpec<N, 'quaternion', Quat> {
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The rows' names, scalar first; q₀ … q₃ unless given (p₀ … p₃ for a quaternion P). */
  readonly componentLabels?: readonly [string, string, string, string];
}
export interface ChoiceSpec<N extends string = string, T extends string = string> extends BaseSpec<N, 'choice', T> {
  readonly options: readonly { readonly value: T; readonly label: string }[];
}
export type ToggleSpec<N extends string = string> = BaseSpec<N, 'toggle', boolean>;

export type ParamSpec =
  | NumberSpec
  | AngleSpec
  | AxisSpec
  | VectorSpec
  | QuaternionSpec
  | ChoiceSpec
  | ToggleSpec;

export type ParamKind = ParamSpec['kind'];
export type ParamValue = number | boolean | string | Vec3 | Quat;
export type Schema = readonly ParamSpec[];

/** The params object a schema describes, e.g. { angle: number; axis: Vec3 }. */
export type ParamsOf<S extends Schema> = { -readonly [K in S[number] as K['name']]: K['default'] };

/** The presets most axis parameters offer: the three basis directions and the diagonal (1, 1, 1). */
export const BASIS_AXIS_PRESETS: readonly { readonly label: string; readonly value: Vec3 }[] = [
  { label: 'i (x)', value: [1, 0, 0] },
  { label: 'j (y)', value: [0, 1, 0] },
  { label: 'k (z)', value: [0, 0, 1] },
  { label: '(1, 1, 1)', value: [1, 1, 1] },
];

/** Axis components are free (the axis is normalised where used), but bounded so that sums stay finite. */
export const AXIS_LIMIT = 1000;
/** Below this length an axis has no direction. */
export const AXIS_MIN_LENGTH = 1e-9;

export type Coerced<V> = { ok: true; value: V; clamped: boolean } | { ok: false; reason: string };

const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;

/** Reads one finite number from a number or a plain decimal string ("−3" with a Unicode minus too). */
export function readNumber(raw: unknown): number | undefined {
  if (typeof raw === 'number') return Number.isFinite(raw) ? raw : undefined;
  if (typeof raw !== 'string') return undefined;
  const s = raw.trim().replace(/^\u2212/, '-');
  if (s.length === 0 || s.length > 40 || !NUMBER_RE.test(s)) return undefined;
  const n = Number(s);
  return Number.isFinite(n) ? n : undefined;
}

/** Reads a list of `count` finite numbers from an array, or a string separated by commas or spaces. */
export function readNumbers(raw: unknown, count: number): number[] | undefined {
  let parts: unknown[];
  if (Array.isArray(raw)) parts = raw;
  else if (typeof raw === 'string' && raw.length <= 400) parts = raw.trim().split(/\s*[,;\s]\s*/);
  else return undefined;
  if (parts.length !== count) return undefined;
  const out: number[] = [];
  for (const p of parts) {
    const n = readNumber(p);
    if (n === undefined) return undefined;
    out.push(n);
  }
  return out;
}

function clampTo(n: number, min: number, max: number): number {
  return Math.min(max, Math.max(min, n));
}

function fmtRange(min: number, max: number, unit = ''): string {
  return `${formatNumber(min)}${unit} and ${formatNumber(max)}${unit}`;
}

/**
 * Turns a raw value into a valid one for `spec`. In 'clamp' mode (URLs) an out-of-range number is
 * brought into range and flagged; in 'strict' mode (fields, the host-page API) it is refused.
 */
export function coerce(spec: ParamSpec, raw: unknown, mode: 'strict' | 'clamp'): Coerced<ParamValue> {
  switch (spec.kind) {
    case 'number':
    case 'angle': {
      const n = readNumber(raw);
      if (n === undefined) return { ok: false, reason: 'is not a number' };
      const unit = spec.kind === 'angle' ? '°' : (spec.unit ?? '');
      if (n < spec.min || n > spec.max) {
        if (mode === 'strict') return { ok: false, reason: `must be between ${fmtRange(spec.min, spec.max, unit)}` };
        return { ok: true, value: clampTo(n, spec.min, spec.max), clamped: true };
      }
      return { ok: true, value: n, clamped: false };
    }
    case 'vector':
    case 'quaternion': {
      const count = spec.kind === 'vector' ? 3 : 4;
      const ns = readNumbers(raw, count);
      if (!ns) return { ok: false, reason: `needs ${count} numbers` };
      const out = ns.map((n) => clampTo(n, spec.min, spec.max));
      const clamped = out.some((n, i) => n !== ns[i]);
      if (clamped && mode === 'strict')
        return { ok: false, reason: `each component must be between ${fmtRange(spec.min, spec.max)}` };
      return { ok: true, value: out as unknown as Vec3 | Quat, clamped };
    }
    case 'axis': {
      const ns = readNumbers(raw, 3);
      if (!ns) return { ok: false, reason: 'needs 3 numbers' };
      const out = ns.map((n) => clampTo(n, -AXIS_LIMIT, AXIS_LIMIT));
      const clamped = out.some((n, i) => n !== ns[i]);
      if (clamped && mode === 'strict')
        return { ok: false, reason: `each component must be between ${fmtRange(-AXIS_LIMIT, AXIS_LIMIT)}` };
      if (Math.hypot(out[0]!, out[1]!, out[2]!) < AXIS_MIN_LENGTH)
        return { ok: false, reason: 'cannot be the zero vector: an axis needs a direction' };
      return { ok: true, value: out as unknown as Vec3, clamped };
    }
    case 'choice': {
      const option = spec.options.find((o) => o.value === raw);
      if (!option) return { ok: false, reason: `must be one of ${spec.options.map((o) => o.value).join(', ')}` };
      return { ok: true, value: option.value, clamped: false };
    }
    case 'toggle': {
      if (typeof raw === 'boolean') return { ok: true, value: raw, clamped: false };
      if (raw === 'true' || raw === '1' || raw === 'on' || raw === 'yes') return { ok: true, value: true, clamped: false };
      if (raw === 'false' || raw === '0' || raw === 'off' || raw === 'no') return { ok: true, value: false, clamped: false };
      return { ok: false, reason: 'must be true or false' };
    }
  }
}

/** A number written briefly: at most 6 decimals, no trailing zeros, no "-0". */
export function formatNumber(n: number, decimals = 6): string {
  const r = Number(n.toFixed(decimals));
  return Object.is(r, -0) || r === 0 ? '0' : String(r);
}

/** The value as text, the inverse of coerce for URLs and fields: 90, 1,0,0, true, qvq*. */
export function serialize(spec: ParamSpec, value: ParamValue): string {
  if (typeof value === 'number') return formatNumber(value);
  if (typeof value === 'boolean') return value ? 'true' : 'false';
  if (typeof value === 'string') return value;
  return value.map((n) => formatNumber(n)).join(',');
}

/** Component-wise equality of two values of the same parameter. */
export function sameValue(a: ParamValue, b: ParamValue): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => x === b[i]);
  return a === b;
}

/** The default values of a schema. */
export function defaults<S extends Schema>(schema: S): ParamsOf<S> {
  const out: Record<string, ParamValue> = {};
  for (const spec of schema) out[spec.name] = spec.default;
  return out as ParamsOf<S>;
}

/** Whether `value` is valid for `spec` as it stands (used to check defaults and presets). */
export function isValid(spec: ParamSpec, value: ParamValue): boolean {
  const r = coerce(spec, value, 'strict');
  return r.ok && sameValue(r.value, value);
}

/** Builders that keep each parameter's name as a literal type, so ParamsOf can name the fields. */
export const param = {
  number: <const N extends string>(s: Omit<NumberSpec<N>, 'kind'>): NumberSpec<N> => ({ kind: 'number', ...s }),
  angle: <const N extends string>(s: Omit<AngleSpec<N>, 'kind'>): AngleSpec<N> => ({ kind: 'angle', ...s }),
  axis: <const N extends string>(s: Omit<AxisSpec<N>, 'kind'>): AxisSpec<N> => ({ kind: 'axis', ...s }),
  vector: <const N extends string>(s: Omit<VectorSpec<N>, 'kind'>): VectorSpec<N> => ({ kind: 'vector', ...s }),
  quaternion: <const N extends string>(s: Omit<QuaternionSpec<N>, 'kind'>): QuaternionSpec<N> => ({
    kind: 'quaternion',
    ...s,
  }),
  choice: <const N extends string, const T extends string>(s: Omit<ChoiceSpec<N, T>, 'kind'>): ChoiceSpec<N, T> => ({
    kind: 'choice',
    ...s,
  }),
  toggle: <const N extends string>(s: Omit<ToggleSpec<N>, 'kind'>): ToggleSpec<N> => ({ kind: 'toggle', ...s }),
};

/**
 * The axis most demos share: a parameter named `axis`, labelled "Axis u" unless told, with the basis
 * presets and then any of the demo's own; it is normalised before use.
 */
export function basisAxis(s: {
  readonly default: Vec3;
  readonly help: string;
  readonly label?: string;
  readonly morePresets?: readonly { readonly label: string; readonly value: Vec3 }[];
}): AxisSpec<'axis'> {
  return param.axis({ name: 'axis', label: s.label ?? 'Axis u', default: s.default, help: s.help, presets: [...BASIS_AXIS_PRESETS, ...(s.morePresets ?? [])] });
}
