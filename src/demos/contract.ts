// The demo contract. A demo is data (its params), a pure compute() over src/math, words for the
// readouts and the live region, and a view and a panel loaded only when they are needed (so a model
// imports no DOM code, no styles and no three.js, and runs in Node as it is). The host (src/ui/host.ts)
// does everything else: controls, URL state, validation, readouts, embedding.
import type { ParamValue, ParamsOf, Schema } from '../params/schema.ts';
import type { DemoView } from '../stage/view.ts';

/** A computed result, plain data so it can be posted to a host page. */
export type OutputValue = number | string | boolean | readonly number[] | null;
export type Outputs = Record<string, OutputValue>;

/** One line of the live readout: TeX (typeset as MathML by src/tex/index.ts) or plain text. */
export type Readout =
  | { readonly label: string; readonly tex: string; readonly display?: boolean }
  | { readonly label: string; readonly text: string };

export interface Preset<P> {
  readonly label: string;
  readonly params: Partial<P>;
}

export interface DemoDefinition<S extends Schema = Schema, O extends Outputs = Outputs> {
  readonly id: string;
  readonly title: string;
  /** What the demo shows, in one or two sentences (the instructors' page, the embed page). */
  readonly summary: string;
  /** Where it belongs in the paper, e.g. "§4, eq. 9". */
  readonly paperRef: string;
  readonly params: S;
  readonly presets?: readonly Preset<ParamsOf<S>>[];
  /**
   * 'wide': two square views side by side need the card's width, so on a wide screen the view spans
   * the card and the controls flow in two columns under it. Default: the view beside the controls.
   */
  readonly layout?: 'wide';
  /** Pure: the outputs from the params, with src/math alone. May throw nothing on valid params. */
  compute(params: ParamsOf<S>): O;
  /** The live readouts (numbers, live equations). */
  readouts(params: ParamsOf<S>, outputs: O): readonly Readout[];
  /** One sentence for screen readers and the view's text alternative, e.g. "j rotated 90° about i gives k." */
  describe(params: ParamsOf<S>, outputs: O): string;
  /** Loads the 3D view (three.js and the scene), or undefined for a demo without one. */
  loadView?: () => Promise<(tools: ViewTools) => DemoView<ParamsOf<S>, O>>;
  /**
   * Loads the demo's own DOM, beyond the generated controls and readouts: a clickable table, a
   * step-by-step derivation, a file picker. Its module brings the demo's styles. The panel writes
   * through tools.set (never around the store). The host waits for it before the demo's first
   * paint, so the demo appears whole; the model itself stays data and computation.
   */
  loadPanel?: () => Promise<(tools: PanelTools<ParamsOf<S>>) => DemoPanel<ParamsOf<S>, O>>;
  /**
   * Loads styles that shape the host's own elements (the demo's layout) for a demo with no panel to
   * bring them. The host waits for them with the panel, before the first paint, so nothing moves.
   */
  loadStyles?: () => Promise<unknown>;
}

/**
 * Per-mount state that is not a parameter (it cannot go into a URL), shared by the panel and the
 * view: for example an image the reader picked. Setting a key re-renders the view.
 */
export interface LocalState {
  get<T>(key: string): T | undefined;
  set(key: string, value: unknown): void;
  subscribe(listener: (key: string) => void): () => void;
}

export interface PanelTools<P> {
  /** Applies a change as if the reader had made it with a control (validated by the schema). */
  set(patch: Partial<P>): void;
  readonly local: LocalState;
}

export interface DemoPanel<P, O> {
  readonly element: HTMLElement;
  /** 'side' (default): after the controls; 'below': across the whole demo, under it. */
  readonly placement?: 'side' | 'below';
  update(params: Readonly<P>, outputs: Readonly<O>): void;
  dispose?(): void;
}

/** What the stage hands a view when it is built. */
export interface ViewTools {
  /** Registers a three.js resource for disposal when the demo unmounts. */
  readonly track: <T>(resource: T) => T;
  /** True when the reader prefers reduced motion. */
  readonly reducedMotion: boolean;
  /** The mount's local state (see LocalState); the view is updated again whenever it changes. */
  readonly local: LocalState;
}

export type AnyDemo = DemoDefinition<Schema, Outputs>;
export type AnyParams = Record<string, ParamValue>;

/** Keeps the literal types of a definition while checking it against the contract. */
export function defineDemo<const S extends Schema, O extends Outputs>(d: DemoDefinition<S, O>): DemoDefinition<S, O> {
  return d;
}
