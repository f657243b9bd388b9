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
 * Reset values (a figure for a lecture); and lays the rest out compactly: the view with the chosen controls under
 * it, the presets and the readouts beside, and the page's look (`display`, the embed page's) under the shorter of the two.
 */
export function restrictControls(figure: HTMLElement, demo: AnyDemo, allowed: ReadonlySet<string>, display?: HTMLElement): void {
  for (const control of figure.querySelectorAll<HTMLElement>('.demo-controls > [data-param]')) {
    if (!allowed.has(control.dataset.param ?? '')) conceal(control);
  }
  const chips = figure.querySelectorAll('.demo-presets > .chip');
  demo.presets?.forEach((preset, i) => presetAllowed(preset, allowed) || conceal(chips[i]));
  if (!demo.presets?.some((p) => presetAllowed(p, allowed))) conceal(figure.querySelector('.demo-presets'));
  if (allowed.size === 0) conceal(figure.querySelector('.demo-controls'));
  // The demo's own panel, beside or below: the host's parts of the side column are known by their classes.
  conceal(figure.querySelector('.demo-below'));
  for (const part of figure.querySelectorAll('.demo-side > :not(.demo-presets, .demo-controls, .demo-readouts, .demo-summary, .demo-notices, .demo-actions, .visually-hidden)')) conceal(part);
  conceal(figure.querySelector('.demo-concealed-note'));
  const reset = [...figure.querySelectorAll('.demo-actions > button')].find((b) => b.textContent === 'Reset values');
  if (allowed.size === 0) conceal(reset);
  const view = figure.querySelector('.demo-view');
  const side = figure.querySelector<HTMLElement>('.demo-side');
  if (!view || !side) return;
  const column = h('div', { class: 'demo-compact-column' });
  view.before(column);
  // The presets stay at the head of the side column, which the readouts alone would leave the shorter.
  column.append(view, ...[figure.querySelector('.demo-controls')].filter((x) => x !== null));
  figure.classList.add('demo--compact');
  if (display) keepUnderShorter(display, column, side);
}

/**
 * Keeps `display` at the foot of the shorter of two columns side by side, each measured without it (so that moving
 * it never changes the choice), again whenever either changes size: the view's panes come with its code, after the
 * mount, and a phone turned may put the columns side by side.
 */
function keepUnderShorter(display: HTMLElement, a: HTMLElement, b: HTMLElement): void {
  const without = (column: HTMLElement): number => column.offsetHeight - (display.parentElement === column ? display.offsetHeight : 0);
  const place = (): void => {
    // In one column (a phone), the foot of the last.
    const sideBySide = b.getBoundingClientRect().left >= a.getBoundingClientRect().right - 1;
    const target = sideBySide && without(a) <= without(b) ? a : b;
    if (display.parentElement !== target) target.append(display);
  };
  place();
  const watch = new ResizeObserver(place);
  watch.observe(a);
  watch.observe(b);
}
