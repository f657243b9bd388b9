// The list of keys: what each key does on these pages, in a modal dialog opened by "?" (anywhere but a text field)
// and by each demo's Keys button (and the article intro's). Each line says what the code does, no more: the views'
// keys are src/stage/orbit.ts's, the sliders' and the buttons' the browser's own, the fields' src/ui/controls.ts's,
// the answers' src/ui/question.ts's. A modal dialog keeps the focus inside and closes on Escape by itself.
import { h, uid } from '../dom/dom.ts';
import './keys-dialog.css';

/** A line of the list: the keys (each alternative a combination, its keys pressed together), on what, and what they do. */
interface KeyLine {
  readonly keys: readonly (readonly string[])[];
  readonly on?: string;
  readonly does: string;
}

interface KeyGroup {
  readonly title: string;
  /** Where these keys work, when it needs saying. */
  readonly where?: string;
  readonly lines: readonly KeyLine[];
}

const KEY_GROUPS: readonly KeyGroup[] = [
  {
    title: 'Anywhere',
    lines: [
      { keys: [['?']], does: 'Opens this list (except while you type in a field).' },
      { keys: [['Tab'], ['Shift', 'Tab']], does: 'Moves to the next or the previous control, view or link.' },
      { keys: [['Escape']], does: 'Closes this list (or the article’s Embed dialog); the focus goes back to where it was. With no dialog open, it leaves full screen.' },
    ],
  },
  {
    title: 'A 3D view',
    where: 'Once Tab has reached it (it shows an outline). A view that cannot be turned takes no Tab stop.',
    lines: [
      { keys: [['←'], ['→']], does: 'Turns the scene to the left or to the right, 7.5° a press.' },
      { keys: [['↑'], ['↓']], does: 'Tilts it, to see it from lower down or from higher up, 7.5° a press.' },
      { keys: [['Shift']], on: 'with an arrow', does: 'Turns or tilts it three times as far: 22.5° a press.' },
      { keys: [['Home']], does: 'Brings this view back to where it started (Reset view does it for every view of the demo).' },
    ],
  },
  {
    title: 'A slider',
    where: 'Every number, angle and component has one.',
    lines: [
      { keys: [['←'], ['↓']], does: 'One step less.' },
      { keys: [['→'], ['↑']], does: 'One step more.' },
      { keys: [['Page Down'], ['Page Up']], does: 'A tenth of the range less or more.' },
      { keys: [['Home'], ['End']], does: 'The smallest or the largest value.' },
    ],
  },
  {
    title: 'A number field',
    where: 'Beside each slider. Angles are in degrees.',
    lines: [
      {
        keys: [['0 … 9'], ['-'], ['.']],
        does: 'Type a value: it takes effect as you type, once it is a valid value. Until then a note under the field says what is wrong, and the last valid value stays.',
      },
    ],
  },
  {
    title: 'Buttons and choices',
    lines: [
      { keys: [['Enter'], ['Space']], does: 'Presses the focused button.' },
      {
        keys: [['Enter'], ['Space']],
        on: 'on Play',
        does: 'Sweeps the value up to its largest in a few seconds (from its smallest if it is there already). Pause, or any change you make, stops it.',
      },
      { keys: [['Enter'], ['Space']], on: 'on − or +', does: 'One step less or more (one degree for an angle). These two show where a demo is one column wide.' },
      { keys: [['←'], ['→'], ['↑'], ['↓']], on: 'in a group of round buttons', does: 'Chooses the previous or the next option.' },
      { keys: [['Space']], on: 'on a check box', does: 'Ticks it or clears it.' },
    ],
  },
  {
    title: 'Questions and formulas',
    lines: [
      { keys: [['Enter']], on: 'in an answer field', does: 'Checks the answer, as Check does.' },
      { keys: [['←'], ['→']], on: 'in a formula too wide for its box', does: 'Scrolls it sideways (such a formula takes a Tab stop).' },
    ],
  },
];

/** Inputs where "?" is a character the reader types, not a command. */
const NOT_TEXT = new Set(['button', 'checkbox', 'color', 'file', 'image', 'radio', 'range', 'reset', 'submit']);

function takesText(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && !NOT_TEXT.has(target.type);
}

/** Whether a key press asks for the list: "?" (Shift allowed, it makes "?" on most layouts), not typed into a field. */
function asksForKeys(e: KeyboardEvent): boolean {
  return e.key === '?' && !e.ctrlKey && !e.altKey && !e.metaKey && !e.repeat && !e.defaultPrevented && !takesText(e.target);
}

/**
 * The pages' "?" listener and the intro's Keys button come here (they load this module on first use): a key press
 * opens the list if it asks for it, a click on an element marked data-keys-help opens it with that element as opener.
 */
export function keysHelp(e: Event): void {
  if (e instanceof KeyboardEvent) {
    if (asksForKeys(e)) openKeysDialog(e.target instanceof HTMLElement ? e.target : null);
    return;
  }
  const opener = e.target instanceof Element ? e.target.closest<HTMLElement>('[data-keys-help]') : null;
  if (opener) openKeysDialog(opener);
}

function keyCombination(keys: readonly string[]): HTMLElement {
  const combination = h('kbd', { class: 'keys-combination' });
  keys.forEach((key, i) => combination.append(...(i ? [' + '] : []), h('kbd', {}, key)));
  return combination;
}

function keyLine(line: KeyLine): HTMLElement {
  const keys = h('dt', {});
  const last = line.keys.length - 1;
  line.keys.forEach((combination, i) => keys.append(...(i ? [i === last ? ' or ' : ', '] : []), keyCombination(combination)));
  if (line.on) keys.append(' ', h('span', { class: 'keys-on' }, line.on));
  return h('div', { class: 'keys-line' }, keys, h('dd', {}, line.does));
}

function keyGroup(group: KeyGroup): HTMLElement {
  return h(
    'section',
    { class: 'keys-group' },
    h('h3', {}, group.title),
    group.where ? h('p', { class: 'keys-where' }, group.where) : null,
    h('dl', {}, ...group.lines.map(keyLine)),
  );
}

/**
 * Tab and Shift+Tab go round the dialog's controls, as the ARIA modal dialog pattern has it: a modal dialog makes the
 * rest of the page inert, but from its last control the browser would go on to its own toolbar.
 */
function tabAround(dialog: HTMLDialogElement, e: KeyboardEvent): void {
  if (e.key !== 'Tab' || e.altKey || e.ctrlKey || e.metaKey) return;
  const stops = [...dialog.querySelectorAll<HTMLElement>('button, [href], input, select, textarea, [tabindex]:not([tabindex="-1"])')];
  const end = e.shiftKey ? stops[0] : stops.at(-1);
  if (!end || document.activeElement !== end) return;
  e.preventDefault();
  (e.shiftKey ? stops.at(-1)! : stops[0]!).focus();
}

/**
 * Opens the list as a modal dialog (unless a dialog is open already: a second one over it would only confuse), with
 * the focus on its Close button; on close it is removed and the focus goes back to `opener`. Returns the dialog, or
 * null if none was opened.
 */
export function openKeysDialog(opener: HTMLElement | null): HTMLDialogElement | null {
  if (document.querySelector('dialog[open]')) return null;
  const titleId = uid('keys-title');
  const close = h('button', { type: 'button', class: 'action' }, 'Close');
  const dialog = h(
    'dialog',
    // The box is the Embed dialog's (main.css), so that the site's dialogs look alike.
    { class: 'embed-dialog keys-dialog', 'aria-labelledby': titleId },
    h('div', { class: 'keys-head' }, h('h2', { id: titleId }, 'Keys'), close),
    h('p', {}, 'What the keys do on this page. Tab moves the focus from control to control; each control then takes these keys.'),
    ...KEY_GROUPS.map(keyGroup),
  );
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('keydown', (e) => tabAround(dialog, e));
  dialog.addEventListener('close', () => {
    dialog.remove();
    if (opener?.isConnected) opener.focus();
  });
  document.body.append(dialog);
  dialog.showModal();
  close.focus();
  return dialog;
}
