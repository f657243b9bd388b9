// Controls built from a demo's parameter schema: slider + number field for numbers and angles,
// component rows with presets for axes and vectors, four rows and a normalise button for
// quaternions, radio groups or a select for choices, checkboxes for toggles. Every edit goes
// through the schema's coerce(); a bad entry shows a message beside its field and changes nothing.
import { normalize as normalizeQuat, normalize3 } from '../math/index.ts';
import type { Quat, Vec3 } from '../math/index.ts';
import {
  coerce,
  formatNumber,
  sameValue,
  type AngleSpec,
  type AxisSpec,
  type ChoiceSpec,
  type NumberSpec,
  type ParamSpec,
  type ParamValue,
  type QuaternionSpec,
  type Schema,
  type ToggleSpec,
  type VectorSpec,
} from '../params/schema.ts';
import { h } from '../dom/dom.ts';
import './controls.css';

export interface ControlEvents {
  /** A valid new value from the reader. */
  change(name: string, value: ParamValue): void;
  /** The play button of a number or angle was pressed. */
  togglePlay?(name: string): void;
}

interface Control {
  readonly element: HTMLElement;
  sync(value: ParamValue): void;
  setPlaying?(playing: boolean): void;
}

export interface ControlPanel {
  readonly element: HTMLElement;
  /** Shows these values in every control (a field being edited keeps the reader's text). */
  sync(params: Readonly<Record<string, ParamValue>>): void;
  setPlaying(name: string, playing: boolean): void;
}

/** The number shown in a field: short, but exact enough to round-trip a slider step. */
function fieldText(n: number): string {
  return formatNumber(n, 4);
}

function errorLine(id: string): HTMLParagraphElement {
  return h('p', { class: 'field-error', id, hidden: true, 'aria-live': 'polite' });
}

function showError(line: HTMLElement, inputs: HTMLInputElement[], message: string | null): void {
  line.hidden = message === null;
  line.textContent = message ?? '';
  for (const input of inputs) {
    if (message === null) input.removeAttribute('aria-invalid');
    else input.setAttribute('aria-invalid', 'true');
  }
}

/** The thumb's width in Chromium and Firefox: the track's usable length is the range's width less this. */
const THUMB_PX = 16;
/** How far a finger moves before its direction says whether it drags the slider or scrolls the page. */
const SLOP_PX = 8;

/** Sets a range to `n` (the browser snaps it to the step and the bounds) and, if it moved, tells its listeners. */
function moveRange(range: HTMLInputElement, n: number): void {
  const before = range.value;
  range.value = String(n);
  if (range.value !== before) range.dispatchEvent(new Event('input', { bubbles: true }));
}

/** The value under a point of the range's track. */
function valueAt(range: HTMLInputElement, clientX: number): number {
  const r = range.getBoundingClientRect();
  const f = (clientX - r.left - THUMB_PX / 2) / Math.max(1, r.width - THUMB_PX);
  return Number(range.min) + Math.min(1, Math.max(0, f)) * (Number(range.max) - Number(range.min));
}

/**
 * A swipe that starts on a slider belongs to the page unless it goes sideways. Chromium moves a range's thumb to the
 * finger as soon as it touches, before anyone can know which way the finger will go, so on a touch screen the range
 * takes no pointer events (controls.css) and its wrapper, which lets the browser pan vertically (touch-action), does
 * this: a finger that first moves sideways drags the value from where it was, by the distance dragged at the track's
 * scale (it never jumps to the finger); one that first moves up or down is the browser's, which scrolls and cancels
 * the pointer; a tap does nothing (it may only be stopping a scroll). A mouse or pen there acts as on the range itself.
 */
function dragOnTouch(wrap: HTMLElement, range: HTMLInputElement): void {
  let drag: { id: number; x0: number; y0: number; from: number; decided: boolean; touch: boolean } | null = null;
  const begin = (): void => {
    range.focus({ preventScroll: true });
    drag!.decided = true;
  };
  wrap.addEventListener('pointerdown', (e) => {
    // Where the range takes events itself (a fine pointer), it handles them.
    if (e.target !== wrap || range.disabled || (e.pointerType !== 'touch' && e.button !== 0)) return;
    drag = { id: e.pointerId, x0: e.clientX, y0: e.clientY, from: Number(range.value), decided: false, touch: e.pointerType === 'touch' };
    wrap.setPointerCapture(e.pointerId);
    if (drag.touch) return;
    begin();
    moveRange(range, valueAt(range, e.clientX));
  });
  wrap.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x0;
    if (!drag.decided) {
      const dy = e.clientY - drag.y0;
      if (Math.hypot(dx, dy) < SLOP_PX) return;
      if (Math.abs(dy) >= Math.abs(dx)) {
        drag = null;
        return;
      }
      begin();
      // The drag counts from here, so the slop the finger moved to say "sideways" moves nothing.
      drag.x0 = e.clientX;
      return;
    }
    if (drag.touch) {
      const span = Number(range.max) - Number(range.min);
      moveRange(range, drag.from + (dx / Math.max(1, range.getBoundingClientRect().width - THUMB_PX)) * span);
    } else {
      moveRange(range, valueAt(range, e.clientX));
    }
  });
  const end = (e: PointerEvent): void => {
    if (!drag || e.pointerId !== drag.id) return;
    if (drag.decided && Number(range.value) !== drag.from) range.dispatchEvent(new Event('change', { bubbles: true }));
    drag = null;
  };
  wrap.addEventListener('pointerup', end);
  wrap.addEventListener('pointercancel', end);
}

/** A slider and a text field that show one number; used alone or as a component row. */
function sliderField(opts: {
  id: string;
  label: string;
  min: number;
  max: number;
  step: number;
  unit?: string;
  describedBy: string;
  onSlider(n: number): void;
  onField(text: string): void;
}): { row: HTMLElement; range: HTMLInputElement; field: HTMLInputElement; set(n: number): void } {
  const range = h('input', {
    type: 'range',
    id: `${opts.id}-range`,
    min: opts.min,
    max: opts.max,
    step: opts.step,
    'aria-describedby': opts.describedBy,
  });
  const field = h('input', {
    type: 'text',
    id: `${opts.id}-field`,
    inputmode: 'decimal',
    autocomplete: 'off',
    spellcheck: 'false',
    class: 'num-field',
    'aria-label': `${opts.label}${opts.unit ? ` in ${opts.unit === '°' ? 'degrees' : opts.unit}` : ''}`,
    'aria-describedby': opts.describedBy,
  });
  range.setAttribute('aria-label', opts.label);
  range.addEventListener('input', () => opts.onSlider(Number(range.value)));
  field.addEventListener('input', () => opts.onField(field.value));
  field.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      opts.onField(field.value);
    }
  });
  const track = h('span', { class: 'range-wrap' }, range);
  dragOnTouch(track, range);
  const row = h('div', { class: 'slider-row' }, track, field, opts.unit ? h('span', { class: 'unit', 'aria-hidden': 'true' }, opts.unit) : null);
  return {
    row,
    range,
    field,
    set(n: number) {
      range.value = String(n);
      const shown = Number(field.value.trim().replace(/^\u2212/, '-'));
      // Keep what the reader is typing while it already means this value ("0.50" stays "0.50").
      if (!(document.activeElement === field && shown === n)) field.value = fieldText(n);
      if (range.getAttribute('aria-valuetext') !== null || opts.unit)
        range.setAttribute('aria-valuetext', `${fieldText(n)}${opts.unit === '°' ? ' degrees' : opts.unit ? ` ${opts.unit}` : ''}`);
    },
  };
}

/**
 * − and + beside a number's field, one step each (one degree for an angle): on a phone's short track a finger moves
 * the slider by a few degrees a pixel, so these hit the value the reader wants. Shown only where the slider has a
 * row of its own (controls.css).
 */
function addSteps(
  sf: { row: HTMLElement; field: HTMLInputElement },
  spec: NumberSpec | AngleSpec,
  unit: string | undefined,
  set: (n: number) => void,
  now: () => number,
): void {
  const decimals = (String(spec.step).split('.')[1] ?? '').length;
  const amount = `${fieldText(spec.step)}${unit === '°' ? '°' : unit ? ` ${unit}` : ''}`;
  const button = (dir: -1 | 1): HTMLButtonElement => {
    const b = h('button', { type: 'button', class: 'step-button', 'aria-label': `${spec.label}: ${amount} ${dir < 0 ? 'less' : 'more'}` }, dir < 0 ? '−' : '+');
    b.addEventListener('click', () => {
      const n = Math.min(spec.max, Math.max(spec.min, now() + dir * spec.step));
      set(Number(n.toFixed(decimals)));
    });
    return b;
  };
  sf.field.before(button(-1));
  const unitMark = sf.field.nextElementSibling?.classList.contains('unit') ? sf.field.nextElementSibling : sf.field;
  unitMark.after(button(1));
}

function numberControl(spec: NumberSpec | AngleSpec, stem: string, events: ControlEvents): Control {
  const id = `${stem}-${spec.name}`;
  const err = errorLine(`${id}-error`);
  const unit = spec.kind === 'angle' ? '°' : spec.unit;
  let current = spec.default;
  const sf = sliderField({
    id,
    label: spec.label,
    min: spec.min,
    max: spec.max,
    step: spec.step,
    unit,
    describedBy: err.id,
    onSlider: (n) => {
      showError(err, [sf.field], null);
      sf.field.value = fieldText(n);
      events.change(spec.name, n);
    },
    onField: (text) => {
      const r = coerce(spec, text, 'strict');
      if (!r.ok) {
        showError(err, [sf.field], `${text.trim() === '' ? 'Enter a number' : `“${text.slice(0, 24)}” ${r.reason}`}; still using ${fieldText(current)}${unit ?? ''}.`);
        return;
      }
      showError(err, [sf.field], null);
      events.change(spec.name, r.value);
    },
  });
  const label = h('label', { for: sf.range.id, class: 'control-label' }, spec.label);
  let play: HTMLButtonElement | null = null;
  if (spec.playSeconds && events.togglePlay) {
    play = h('button', { type: 'button', class: 'play-button', 'aria-pressed': 'false' }, 'Play');
    play.addEventListener('click', () => events.togglePlay?.(spec.name));
    sf.row.append(play);
  }
  addSteps(sf, spec, unit, (n) => {
    showError(err, [sf.field], null);
    events.change(spec.name, n);
  }, () => current);
  const element = h('div', { class: 'control control-number', 'data-param': spec.name }, label, sf.row, err);
  return {
    element,
    sync(value) {
      current = value as number;
      sf.set(current);
      if (!sf.field.matches(':focus')) showError(err, [sf.field], null);
    },
    setPlaying(playing) {
      if (!play) return;
      play.setAttribute('aria-pressed', String(playing));
      play.textContent = playing ? 'Pause' : 'Play';
    },
  };
}

/** Rows for the components of a vector, an axis or a quaternion, edited together as one value. */
function componentsControl(
  spec: AxisSpec | VectorSpec | QuaternionSpec,
  stem: string,
  events: ControlEvents,
): Control {
  const id = `${stem}-${spec.name}`;
  const err = errorLine(`${id}-error`);
  const count = spec.kind === 'quaternion' ? 4 : 3;
  const names =
    spec.kind === 'quaternion'
      ? [...(spec.componentLabels ?? ['q₀', 'q₁', 'q₂', 'q₃'])]
      : spec.kind === 'vector' && spec.componentLabels
        ? [...spec.componentLabels]
        : ['x', 'y', 'z'];
  const range = spec.kind === 'axis' ? { min: -1, max: 1, step: 0.01 } : { min: spec.min, max: spec.max, step: spec.step };
  let current: number[] = [...(spec.default as readonly number[])];
  const rows = names.map((n, i) => {
    const sf = sliderField({
      id: `${id}-${i}`,
      label: `${spec.label}, ${n}`,
      ...range,
      describedBy: err.id,
      onSlider: (v) => propose(i, String(v), true),
      onField: (text) => propose(i, text, false),
    });
    const label = h('label', { for: sf.range.id, class: 'component-label' }, n);
    return { sf, element: h('div', { class: 'component-row' }, label, sf.row) };
  });
  const note = spec.kind === 'axis' || spec.kind === 'quaternion' ? h('p', { class: 'control-note' }) : null;
  let axisBound = 1;
  /**
   * An axis's components are free (it is normalised where used), so its sliders span ±1 or, for a longer axis such
   * as (2, 3, 6), the whole numbers that hold every component: a slider always shows the value it holds. The span
   * grows at once; it shrinks only while none of these sliders has the focus, so it never moves under a drag.
   */
  function fitAxisRange(values: readonly number[]): void {
    const need = Math.max(1, Math.ceil(Math.max(...values.map(Math.abs))));
    const inUse = rows.some((r) => r.sf.range.matches(':focus'));
    if (need === axisBound || (need < axisBound && inUse)) return;
    axisBound = need;
    for (const r of rows) {
      r.sf.range.min = String(-need);
      r.sf.range.max = String(need);
    }
  }

  function propose(i: number, text: string, fromSlider: boolean): void {
    const candidate = current.map((v, j) => (j === i ? text : String(v)));
    const r = coerce(spec, candidate, 'strict');
    if (!r.ok) {
      const what = text.trim() === '' ? 'Enter a number' : `“${text.slice(0, 24)}”: ${spec.label} ${r.reason}`;
      showError(err, rows.map((x) => x.sf.field), `${what}; the last valid value stays in force.`);
      return;
    }
    showError(err, rows.map((x) => x.sf.field), null);
    if (fromSlider) rows[i]!.sf.field.value = fieldText(Number(text));
    // Two edits within one frame (before sync) must build on each other.
    current = [...(r.value as readonly number[])];
    events.change(spec.name, r.value);
  }

  const legend = h('legend', { class: 'control-label' }, spec.label);
  const fieldset = h('fieldset', { class: `control control-${spec.kind}`, 'data-param': spec.name }, legend);
  if (spec.kind === 'axis' && spec.presets?.length) {
    const presets = h('div', { class: 'axis-presets', role: 'group', 'aria-label': `${spec.label} presets` });
    for (const p of spec.presets) {
      const b = h('button', { type: 'button', class: 'chip' }, p.label);
      b.addEventListener('click', () => {
        showError(err, rows.map((x) => x.sf.field), null);
        events.change(spec.name, p.value);
      });
      presets.append(b);
    }
    fieldset.append(presets);
  }
  for (const r of rows) fieldset.append(r.element);
  if (spec.kind === 'quaternion') {
    const b = h('button', { type: 'button', class: 'chip' }, 'Normalise');
    b.addEventListener('click', () => {
      const q = current as unknown as Quat;
      if (Math.hypot(...q) < 1e-12) {
        showError(err, rows.map((x) => x.sf.field), 'The zero quaternion has no direction: it cannot be normalised.');
        return;
      }
      const n = normalizeQuat(q).map((x) => Number(x.toFixed(6)));
      const r = coerce(spec, n, 'strict');
      if (r.ok) events.change(spec.name, r.value);
    });
    fieldset.append(h('div', { class: 'axis-presets' }, b));
  }
  if (note) fieldset.append(note);
  fieldset.append(err);

  return {
    element: fieldset,
    sync(value) {
      current = [...(value as readonly number[])];
      if (spec.kind === 'axis') fitAxisRange(current);
      rows.forEach((r, i) => r.sf.set(current[i]!));
      if (!rows.some((r) => r.sf.field.matches(':focus'))) showError(err, rows.map((x) => x.sf.field), null);
      if (note && spec.kind === 'axis') {
        const u = normalize3(current as unknown as Vec3);
        note.textContent = `Unit axis û = (${u.map((x) => fieldText(x)).join(', ')})`;
      } else if (note) {
        note.textContent = `|${names[0]!.replace('₀', '')}| = ${fieldText(Math.hypot(...current))}${count === 4 && Math.abs(Math.hypot(...current) - 1) < 1e-9 ? ' (a unit quaternion)' : ''}`;
      }
    },
  };
}

function choiceControl(spec: ChoiceSpec, stem: string, events: ControlEvents): Control {
  const id = `${stem}-${spec.name}`;
  if (spec.options.length > 4) {
    const select = h('select', { id, class: 'choice-select' });
    for (const o of spec.options) select.append(h('option', { value: o.value }, o.label));
    select.addEventListener('change', () => {
      const r = coerce(spec, select.value, 'strict');
      if (r.ok) events.change(spec.name, r.value);
    });
    const element = h('div', { class: 'control control-choice', 'data-param': spec.name }, h('label', { for: id, class: 'control-label' }, spec.label), select);
    return { element, sync: (v) => (select.value = String(v)) };
  }
  const radios = spec.options.map((o, i) => {
    const input = h('input', { type: 'radio', name: id, id: `${id}-${i}`, value: o.value });
    input.addEventListener('change', () => {
      if (input.checked) events.change(spec.name, o.value);
    });
    return { input, element: h('label', { class: 'radio', for: input.id }, input, h('span', {}, o.label)) };
  });
  const element = h(
    'fieldset',
    { class: 'control control-choice', 'data-param': spec.name },
    h('legend', { class: 'control-label' }, spec.label),
    h('div', { class: 'radio-group' }, ...radios.map((r) => r.element)),
  );
  return {
    element,
    sync: (v) => {
      for (const r of radios) r.input.checked = r.input.value === v;
    },
  };
}

function toggleControl(spec: ToggleSpec, stem: string, events: ControlEvents): Control {
  const id = `${stem}-${spec.name}`;
  const input = h('input', { type: 'checkbox', id });
  input.addEventListener('change', () => events.change(spec.name, input.checked));
  const element = h('div', { class: 'control control-toggle', 'data-param': spec.name }, h('label', { class: 'toggle', for: id }, input, h('span', {}, spec.label)));
  return { element, sync: (v) => (input.checked = v === true) };
}

function controlFor(spec: ParamSpec, stem: string, events: ControlEvents): Control {
  switch (spec.kind) {
    case 'number':
    case 'angle':
      return numberControl(spec, stem, events);
    case 'axis':
    case 'vector':
    case 'quaternion':
      return componentsControl(spec, stem, events);
    case 'choice':
      return choiceControl(spec, stem, events);
    case 'toggle':
      return toggleControl(spec, stem, events);
  }
}

/** Builds the controls of a schema; `stem` makes their ids unique on the page. */
export function buildControls(schema: Schema, stem: string, events: ControlEvents): ControlPanel {
  const controls = new Map<string, Control>();
  const element = h('div', { class: 'demo-controls' });
  for (const spec of schema) {
    const c = controlFor(spec, stem, events);
    controls.set(spec.name, c);
    element.append(c.element);
  }
  let last: Readonly<Record<string, ParamValue>> | null = null;
  return {
    element,
    sync(params) {
      for (const [name, c] of controls) {
        const v = params[name];
        if (v !== undefined && !(last && last[name] !== undefined && sameValue(last[name], v))) c.sync(v);
      }
      last = params;
    },
    setPlaying(name, playing) {
      controls.get(name)?.setPlaying?.(playing);
    },
  };
}
