// The embed's controls= (issue 21): which of a demo's parameters the reader of an embedded demo may change.
//   controls=all (the default): every control, the page as it is elsewhere;
//   controls=none: the view and the readouts only, a figure for a lecture;
//   controls=angle,axis: those controls only.
// A parameter the reader may not change keeps its value; the host page can still set it (the API's set). The host
// (host.ts) drops the rest from every change the reader makes (presets, Reset values, a panel); this module parses the
// value, says what it ignored, hides what the reader may not use and lays the demo out compactly (the view, the
// chosen controls and the readouts in one screen). The Embed dialog uses its words and heights.
import type { AnyDemo } from '../demos/contract.ts';
import type { Schema } from '../params/schema.ts';
import { h } from '../dom/dom.ts';
import './embed-controls.css';

/** The names the reader may change, or null for all of them. */
export type Allowed = ReadonlySet<string> | null;

export interface ControlsReading {
  readonly allowed: Allowed;
  /** What was ignored, in words, for the notices at the top of the frame. */
  readonly notices: string[];
}

const short = (text: string): string => (text.length > 40 ? `${text.slice(0, 39)}…` : text);

/**
 * Reads controls= against a demo's schema. "all" and "none" are words of their own (in any case); anything else is
 * a comma-separated list of parameter names, spaces around them allowed and a name given twice counted once. A name
 * the demo does not have is ignored, with a notice; a value that names no parameter at all (controls=spin, an empty
 * controls=) is ignored as a whole: the reader keeps every control.
 */
export function readControls(raw: string | null, schema: Schema, whose: string): ControlsReading {
  if (raw === null) return { allowed: null, notices: [] };
  const word = raw.trim().toLowerCase();
  if (word === 'all') return { allowed: null, notices: [] };
  if (word === 'none') return { allowed: new Set(), notices: [] };
  const names = [...new Set(raw.split(',').map((s) => s.trim()).filter((s) => s !== ''))];
  const known = new Set(schema.map((s) => s.name));
  const unknown = names.filter((n) => !known.has(n));
  const allowed = names.filter((n) => known.has(n));
  const takes = `controls takes all, none or a comma-separated list of ${schema.map((s) => s.name).join(', ')}`;
  if (allowed.length === 0) {
    const why = names.length === 0 ? 'it names no parameter' : `${whose} has no parameter ${unknown.map(short).join(', ')}`;
    return { allowed: null, notices: [`Ignored controls=“${short(raw)}” from the link: ${why} (${takes}). The reader has every control.`] };
  }
  const notices = unknown.length
    ? [`Ignored ${unknown.map((n) => `“${short(n)}”`).join(', ')} in controls=“${short(raw)}”: ${whose} has no such parameter (${takes}).`]
    : [];
  return { allowed: new Set(allowed), notices };
}

/** Whether the reader may change every parameter a preset names (only such presets are shown). */
export function presetAllowed(preset: { readonly params: object }, allowed: Allowed): boolean {
  return allowed === null || Object.keys(preset.params).every((name) => allowed.has(name));
}

/** What the reader can change, in a sentence, by the parameters' labels in the schema's order. */
export function readerCanChange(schema: Schema, allowed: Allowed): string {
  if (allowed === null) return 'The reader can change every parameter.';
  const labels = schema.filter((s) => allowed.has(s.name)).map((s) => s.label);
  return labels.length === 0 ? 'The reader can change nothing; your page can still set every parameter.' : `The reader can change: ${labels.join(', ')}.`;
}

/** The value of controls= for a choice (null: leave it out, all is the default), in the schema's order. */
export function controlsValue(schema: Schema, allowed: Allowed): string | null {
  if (allowed === null) return null;
  const names = schema.filter((s) => allowed.has(s.name)).map((s) => s.name);
  return names.length === 0 ? 'none' : names.join(',');
}

/** The frame's height that shows the compact demo whole at 720 px wide: 560 with no control, about 100 more a control. */
export function compactHeight(schema: Schema, allowed: ReadonlySet<string>): number {
  return 560 + 100 * schema.filter((s) => allowed.has(s.name)).length;
}

/** Hides a part the way a question conceals one (the class of questions.css, here in embed-controls.css). */
const conceal = (part: Element | null | undefined): void => void part?.classList.add('demo-part--concealed');

/**
 * Applies a restriction to a mounted demo in `figure`: hides the controls and presets the reader may not use (out
 * of the tab order and the accessibility tree, as display: none is), the demo's own panel and, with no control,
 * Reset values (a figure for a lecture); and lays the rest out compactly: the presets and a matrix pipeline folded,
 * the view, the readouts, the sentence, the chosen controls, the actions and the page's look (`display`, the embed
 * page's) in that order, which embed-controls.css flows through two columns.
 */
export function restrictControls(figure: HTMLElement, demo: AnyDemo, allowed: ReadonlySet<string>, display?: HTMLElement): void {
  for (const control of figure.querySelectorAll<HTMLElement>('.demo-controls > [data-param]')) {
    if (!allowed.has(control.dataset.param ?? '')) conceal(control);
  }
  const chips = figure.querySelectorAll('.demo-presets > .chip');
  demo.presets?.forEach((preset, i) => presetAllowed(preset, allowed) || conceal(chips[i]));
  const offered = demo.presets?.filter((p) => presetAllowed(p, allowed)).length ?? 0;
  const bar = figure.querySelector('.demo-presets');
  if (offered === 0) conceal(bar);
  if (allowed.size === 0) conceal(figure.querySelector('.demo-controls'));
  // The demo's own panel, beside or below: the host's parts of the side column are known by their classes.
  conceal(figure.querySelector('.demo-below'));
  for (const part of figure.querySelectorAll('.demo-side > :not(.demo-presets, .demo-controls, .demo-readouts, .demo-summary, .demo-notices, .demo-actions, .visually-hidden)')) conceal(part);
  conceal(figure.querySelector('.demo-concealed-note'));
  // A preset is a shortcut, not one of the chosen controls: folded, a row of them (four long ones are 200 px in a
  // column) leaves the controls and the readouts the frame's height.
  if (bar && offered > 0) foldInto(`Presets (${offered})`, 'demo-presets-fold', [bar]);
  const reset = [...figure.querySelectorAll('.demo-actions > button')].find((b) => b.textContent === 'Reset values');
  if (allowed.size === 0) conceal(reset);
  foldMatrices(figure.querySelector('.demo-readouts'));
  const view = figure.querySelector('.demo-view');
  const side = figure.querySelector<HTMLElement>('.demo-side');
  if (!view || !side) return;
  // The view in a box of its own, out of phone-layout.css's reach: a view of many panes there lays out the whole of
  // .demo-main, whose parts here flow in columns instead.
  const box = h('div', { class: 'demo-compact-view' });
  view.before(box);
  box.append(view);
  // The parts flow through two columns (embed-controls.css): the view and the numbers it shows first, then the
  // controls, which so come beside the view, and their presets, then the actions and the page's look (a phone's one
  // column: the same).
  const after = [figure.querySelector('.demo-controls'), figure.querySelector('.demo-presets-fold')].filter((x) => x !== null);
  figure.querySelector('.demo-summary')?.after(...after);
  figure.classList.add('demo--compact');
  if (display) side.append(display);
}

/** Readouts with this many matrices or more fold them in the compact layout. */
const FOLD_FROM = 3;

/**
 * Folds a demo's matrix pipeline, where its readouts show several matrices, into one closed section in its place:
 * the lines from the first matrix to the one after the last (the point they draw). circle-simulation's three 4 × 4
 * matrices (ExportToMatrix, GL_MODELVIEW and their product) and its drawn point are about 430 px tall and wider than
 * a column; its readouts would otherwise be 1,000 px, two frames of 560 beside its view. A line the host updates
 * stays where it is moved: the host keeps each line and changes it in place (readouts.ts).
 */
function foldMatrices(readouts: Element | null): void {
  const rows = [...(readouts?.querySelectorAll<HTMLElement>(':scope > .readout') ?? [])];
  const matrices = rows.filter((r) => r.querySelector(':scope > .readout-display'));
  if (matrices.length < FOLD_FROM) return;
  const pipeline = rows.slice(rows.indexOf(matrices[0]!), rows.indexOf(matrices.at(-1)!) + 2);
  const names = pipeline.map((r) => r.querySelector('.readout-label')?.textContent ?? '').join(', ');
  foldInto(`The matrix pipeline: ${names}`, 'readout-fold', pipeline);
}

/** Puts `parts` into a closed <details> headed `title`, where the first of them was. */
function foldInto(title: string, className: string, parts: readonly Element[]): void {
  const fold = h('details', { class: `compact-fold ${className}` }, h('summary', {}, title));
  parts[0]!.before(fold);
  fold.append(...parts);
}
