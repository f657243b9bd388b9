// What a mounted demo offers its page, and through the embed page's bridge (src/pages/embed-api.ts)
// a host page: its params and outputs, a strict set(), a change listener, and unmount.
import type { AnyDemo, AnyParams, Outputs } from '../demos/contract.ts';
import { coerce, type ParamValue, type Schema } from '../params/schema.ts';
import type { Hidden } from '../questions/types.ts';
import type { ChangeSource } from '../params/store.ts';

export type SetResult = { ok: true } | { ok: false; errors: Record<string, string> };

export interface MountedDemo {
  readonly id: string;
  readonly title: string;
  readonly schema: Schema;
  params(): Readonly<AnyParams>;
  outputs(): Readonly<Outputs>;
  /**
   * Applies raw values (from the host page), all or nothing: each is checked by the schema, and
   * if any is invalid nothing changes and the reasons come back by parameter name.
   */
  set(raw: Readonly<Record<string, unknown>>, source?: ChangeSource): SetResult;
  /** Called after every change, at most once per animation frame. */
  subscribe(listener: (source: ChangeSource) => void): () => void;
  /**
   * Hides what a question asks the reader to work out (readouts by label, the sentence, the panel, the picture),
   * until it is called again with null. The sentence for screen readers is hidden with the written one.
   */
  conceal(hidden: Hidden | null): void;
  unmount(): void;
}

/** Raw values read strictly by the demo's schema: the patch they make, or each refusal by name. */
export function strictPatch(
  demo: AnyDemo,
  raw: Readonly<Record<string, unknown>>,
): { ok: true; patch: Partial<AnyParams> } | { ok: false; errors: Record<string, string> } {
  const patch: Record<string, ParamValue> = {};
  const errors: Record<string, string> = {};
  for (const [name, value] of Object.entries(raw)) {
    const spec = demo.params.find((s) => s.name === name);
    if (!spec) {
      errors[name] = `is not a parameter of ${demo.id}`;
      continue;
    }
    const r = coerce(spec, value, 'strict');
    if (r.ok) patch[name] = r.value;
    else errors[name] = r.reason;
  }
  return Object.keys(errors).length ? { ok: false, errors } : { ok: true, patch };
}
