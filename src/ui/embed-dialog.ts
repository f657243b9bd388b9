// The "Embed" dialog: a size and a height choice, the code for the demo in its current state, a copy button and a
// live preview (the iframe itself). The code's address is the embed page beside the page the reader is on, so it works
// wherever the site is hosted, and it names every parameter, defaults included, so that the frame stays as it is.
// The code is attributes only, no inline style: a course page whose Content-Security-Policy says style-src 'self'
// would refuse a style attribute, and the frame would lose its border rule and its max-width.
import type { AnyDemo, AnyParams } from '../demos/contract.ts';
import { serialize } from '../params/schema.ts';
import { queryString } from '../params/url.ts';
import { h, uid } from '../dom/dom.ts';
import { compactHeight, controlsValue, readerCanChange, type Allowed } from './embed-controls.ts';
import { embedCodeAddress, instructorsLink, linkFor } from './links.ts';
import './embed-dialog.css';

export const EMBED_SIZES = [
  { value: 'small', label: 'Small (400 × 720)', width: '400', height: '720' },
  { value: 'medium', label: 'Medium (720 × 760)', width: '720', height: '760' },
  { value: 'full', label: 'Full width (responsive)', width: '100%', height: '820' },
] as const;
export type EmbedSize = (typeof EMBED_SIZES)[number]['value'];

export const EMBED_HEIGHTS = [
  { value: 'fixed', label: 'Fixed (the size’s height, or the compact layout’s with fewer controls)' },
  { value: 'auto', label: 'Automatic: the frame follows its content (adds a short script)' },
] as const;
export type EmbedHeight = (typeof EMBED_HEIGHTS)[number]['value'];

/**
 * What the frame may use: the clipboard, for its "Copy link" (a frame of another site may not write to it unless its
 * page allows it). Full screen comes from allowfullscreen, which every browser reads: "fullscreen" here as well would
 * make Chromium warn in the course page's console that allow takes precedence over allowfullscreen.
 */
export const FRAME_ALLOW = 'clipboard-write';

/** Escapes text for an HTML attribute value in double quotes. */
export function escapeAttribute(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

const sizeOf = (size: EmbedSize): (typeof EMBED_SIZES)[number] => EMBED_SIZES.find((x) => x.value === size) ?? EMBED_SIZES[1];

/**
 * The iframe snippet of an address of the embed page, at a size: the one shape of every snippet the site gives (a
 * demo's, a question's, a section's questions). Attributes only (see above). frameborder="0" takes away the browser's
 * own 2 px border, which would make a width="100%" frame 4 px wider than its column; the host page's CSS can still
 * draw a border of its own. No sandbox attribute (see the README).
 */
export function frameSnippet(src: string, title: string, size: EmbedSize, height: string = sizeOf(size).height): string {
  const s = sizeOf(size);
  return `<iframe src="${escapeAttribute(src)}" title="${escapeAttribute(title)}" width="${s.width}" height="${height}" frameborder="0" allow="${FRAME_ALLOW}" loading="lazy" allowfullscreen></iframe>`;
}

/**
 * The embed address of a demo in a state with every parameter written, defaults included (a default left out would
 * change the embed if that default ever changed), what the reader may change (controls=, left out for all), then
 * what linkFor adds (the page's look).
 */
export function embedLink(demo: AnyDemo, params: Readonly<AnyParams>, base: string, allowed: Allowed = null): string {
  const url = new URL(linkFor(demo, params, 'embed', base));
  const search = new URLSearchParams({ demo: demo.id });
  for (const spec of demo.params) search.set(spec.name, serialize(spec, params[spec.name] ?? spec.default));
  const controls = controlsValue(demo.params, allowed);
  if (controls !== null) search.set('controls', controls);
  for (const [k, v] of url.searchParams) if (!search.has(k)) search.set(k, v);
  url.search = queryString(search);
  return url.href;
}

/**
 * The script that sizes frames of the embed page at `origin` to the height each reports (its resize message), as the
 * course page runs it: it sets the iframe's height attribute, not its style (a strict page refuses inline styles).
 * It finds the frame by the window that wrote, so one copy serves every frame of the page, and a second copy
 * (pasted with a second demo) only sets the same height again. (An origin, scheme, host and port, has no quote.)
 */
/** The script tags, made when the page runs: written out, "</script>" would end the single file's inlined script
 * early (a minifier writes even "<\/script>" back as "</script>"), and its build checks that no inlined code holds
 * either tag. */
const LT = String.fromCharCode(60);
const OPEN_SCRIPT = `${LT}script>`;
const CLOSE_SCRIPT = `${LT}/script>`;

/** `origin` null: the frames of a relative code come from the page's own site (the single file uploaded beside it). */
export function autoHeightScript(origin: string | null): string {
  return `${OPEN_SCRIPT}
// Each frame from ${origin ?? 'this page’s own site'} takes the height of its content, as it reports it.
addEventListener('message', function (event) {
  var data = event.data;
  if (event.origin !== ${origin === null ? 'location.origin' : `'${origin}'`} || !data || data.type !== 'quaternion-explainer:resize') return;
  if (typeof data.height !== 'number' || !(data.height > 0)) return;
  document.querySelectorAll('iframe').forEach(function (frame) {
    if (frame.contentWindow === event.source) frame.height = String(Math.ceil(data.height));
  });
});
${CLOSE_SCRIPT}`;
}

/**
 * The frame's height for a size and what the reader may change: the size's own, or for a compact embed (a
 * restriction) in a frame 720 px wide or more, the compact layout's (embed-controls.ts); the small frame keeps its
 * height, where the compact layout is one column.
 */
export function frameHeight(demo: AnyDemo, size: EmbedSize, allowed: Allowed): string {
  return allowed === null || size === 'small' ? sizeOf(size).height : String(compactHeight(demo.params, allowed));
}

/** The code for a demo in a state, at a size: the iframe, and with an automatic height the script after it. */
export function embedSnippet(demo: AnyDemo, params: Readonly<AnyParams>, size: EmbedSize, base: string, height: EmbedHeight = 'fixed', allowed: Allowed = null): string {
  const address = embedLink(demo, params, base, allowed);
  // The single file opened from disk writes its own name, not its place on the disk (links.ts: embedCodeAddress).
  const src = embedCodeAddress(address);
  const frame = frameSnippet(src, `${demo.title} (interactive demo)`, size, frameHeight(demo, size, allowed));
  return height === 'auto' ? `${frame}\n${autoHeightScript(src === address ? new URL(src).origin : null)}` : frame;
}

/** A fieldset of radio buttons, one per choice; `choose` hears the one chosen. */
function choiceGroup<V extends string>(name: string, legend: string, choices: readonly { value: V; label: string }[], initial: V, choose: (v: V) => void): HTMLElement {
  const radios = choices.map((c) => {
    const input = h('input', { type: 'radio', name, value: c.value, checked: c.value === initial });
    input.addEventListener('change', () => {
      if (input.checked) choose(c.value);
    });
    return h('label', { class: 'radio' }, input, h('span', {}, c.label));
  });
  return h('fieldset', { class: 'control' }, h('legend', { class: 'control-label' }, legend), h('div', { class: 'radio-group' }, ...radios));
}

type ControlsMode = 'all' | 'none' | 'some';
const CONTROLS_MODES: readonly { value: ControlsMode; label: string }[] = [
  { value: 'all', label: 'All: the whole demo' },
  { value: 'none', label: 'None: the view and the readouts (a figure for a lecture)' },
  { value: 'some', label: 'Only these:' },
];

/**
 * The choice of what the reader may change (controls=): All, None, or the parameters ticked, by their labels;
 * ticking one chooses "Only these". A sentence under it says what the reader can change; `choose` hears each choice.
 */
function controlsChoice(demo: AnyDemo, name: string, choose: (allowed: Allowed) => void): HTMLElement {
  let mode: ControlsMode = 'all';
  const picked = new Set<string>();
  const says = h('p', { class: 'embed-controls-says', 'aria-live': 'polite' }, readerCanChange(demo.params, null));
  const allowed = (): Allowed => (mode === 'all' ? null : mode === 'none' ? new Set() : new Set(picked));
  const modes = choiceGroup(`${name}-mode`, 'What the reader can change', CONTROLS_MODES, mode, (v) => {
    mode = v;
    update();
  });
  const some = modes.querySelector<HTMLInputElement>('input[value="some"]')!;
  const boxes = demo.params.map((spec) => {
    const box = h('input', { type: 'checkbox', value: spec.name });
    box.addEventListener('change', () => {
      if (box.checked) picked.add(spec.name);
      else picked.delete(spec.name);
      mode = 'some';
      some.checked = true;
      update();
    });
    return h('label', { class: 'toggle' }, box, h('span', {}, spec.label));
  });
  function update(): void {
    says.textContent = readerCanChange(demo.params, allowed());
    choose(allowed());
  }
  modes.append(h('div', { class: 'embed-controls-list', role: 'group', 'aria-label': 'The controls shown' }, ...boxes), says);
  return modes;
}

/** What the dialog says under the code: the attributes, how to keep a fixed width on a phone, the script. */
function embedNotes(): HTMLElement {
  const code = (text: string): HTMLElement => h('code', {}, text);
  // The single file from disk writes a code relative to itself (embedCodeAddress): say where the file must go.
  const relative = embedCodeAddress(location.href) !== location.href;
  const file = location.pathname.slice(location.pathname.lastIndexOf('/') + 1);
  return h(
    'ul',
    { class: 'embed-notes' },
    relative
      ? h('li', {}, 'The code names this file, ', code(file), ', not its place on your disk: upload ', code(file), ' beside your page, or put its web address in front (', code(`https://…/${file}?demo=…`), ').')
      : null,
    h(
      'li',
      {},
      'The code has attributes only, no inline style, so it works on a page whose Content-Security-Policy refuses inline styles. ',
      'A fixed width wider than the column is cut off on a phone: choose Full width, or add ',
      code('iframe { max-width: 100%; }'),
      ' to your page’s own style sheet. The frame has no border; your style sheet can give it one (an outline takes no room from it).',
    ),
    h(
      'li',
      {},
      'Automatic height: the script sets each frame’s ',
      code('height'),
      ' to the height its demo reports (the API’s resize message). One copy serves every demo on the page, and a second does no harm. Where the page refuses inline scripts, put the lines between the script tags in a file of your site and load it with ',
      code(`${LT}script src="…">`),
      '.',
    ),
    h('li', {}, code(`allow="${FRAME_ALLOW}"`), ' lets the demo’s Copy link write to the clipboard; ', code('allowfullscreen'), ' lets it go full screen.'),
    h('li', {}, 'To drive the demo from your page’s script (the API), and for every demo’s parameters and outputs, see ', h('a', { href: instructorsLink(location.href) }, 'the page for instructors'), '.'),
  );
}

/** The code field as tall as its text, so that the whole code shows (the script too): what is copied is what is read. */
function fitRows(area: HTMLTextAreaElement): void {
  area.rows = 3;
  while (area.scrollHeight > area.clientHeight && area.rows < 60) area.rows += 1;
}

/** Opens the dialog for `demo` in state `params`; returns the dialog element (removed on close). */
export function openEmbedDialog(demo: AnyDemo, params: Readonly<AnyParams>, opener: HTMLElement): HTMLDialogElement {
  const id = uid(`embed-${demo.id}`);
  let size: EmbedSize = 'medium';
  let height: EmbedHeight = 'fixed';
  let allowed: Allowed = null;
  const code = h('textarea', { id: `${id}-code`, class: 'embed-code', readonly: true, rows: 3, spellcheck: 'false' });
  const status = h('span', { class: 'copy-status', role: 'status' });
  const preview = h('div', { class: 'embed-preview' });
  const sizes = choiceGroup(`${id}-size`, 'Size', EMBED_SIZES, size, (v) => {
    size = v;
    showCode();
    showPreview();
  });
  const heights = choiceGroup(`${id}-height`, 'Height', EMBED_HEIGHTS, height, (v) => {
    height = v;
    showCode();
  });
  const controls = controlsChoice(demo, id, (v) => {
    allowed = v;
    showCode();
    showPreview();
  });
  const copy = h('button', { type: 'button', class: 'action' }, 'Copy code');
  const close = h('button', { type: 'button', class: 'action' }, 'Close');
  const dialog = h(
    'dialog',
    { class: 'embed-dialog', 'aria-labelledby': `${id}-title` },
    h('h2', { id: `${id}-title`, class: 'embed-dialog-title' }, `Embed “${demo.title}”`),
    h('p', {}, 'Paste this code into a course page (an LMS, a wiki, slides). The frame opens the demo in the state it is in now, every parameter written in its address.'),
    sizes,
    heights,
    controls,
    h('label', { for: code.id, class: 'control-label' }, 'Code'),
    code,
    h('div', { class: 'demo-actions' }, copy, close, status),
    embedNotes(),
    h('h3', { class: 'embed-preview-title' }, 'Preview'),
    preview,
  );

  function showCode(): void {
    code.value = embedSnippet(demo, params, size, location.href, height, allowed);
    if (dialog.isConnected) fitRows(code);
  }
  function showPreview(): void {
    const s = sizeOf(size);
    const frame = h('iframe', {
      src: embedLink(demo, params, location.href, allowed),
      title: `${demo.title} (preview of the embedded demo)`,
      width: s.width,
      height: frameHeight(demo, size, allowed),
      loading: 'lazy',
      allow: FRAME_ALLOW,
      allowfullscreen: true,
      class: 'embed-preview-frame',
    });
    preview.replaceChildren(frame);
  }
  copy.addEventListener('click', () => {
    const done = (ok: boolean): void => {
      status.textContent = ok ? 'Code copied.' : 'Select the code above and copy it.';
      if (!ok) code.select();
    };
    if (navigator.clipboard?.writeText) navigator.clipboard.writeText(code.value).then(() => done(true), () => done(false));
    else done(false);
  });
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => {
    dialog.remove();
    opener.focus();
  });
  showCode();
  showPreview();
  document.body.append(dialog);
  dialog.showModal();
  fitRows(code);
  // The code field has the focus, but the dialog opens at its top: on a phone the field, as tall as its code, would
  // otherwise scroll the title and the choices out of sight.
  code.focus({ preventScroll: true });
  return dialog;
}
