// The "Embed" dialog: a size choice, the iframe snippet for the demo in its current state, a copy
// button and a live preview (the snippet itself, in a frame). The snippet's address is the embed
// page beside the page the reader is on, so it works wherever the site is hosted.
import type { AnyDemo, AnyParams } from '../demos/contract.ts';
import { h, uid } from '../dom/dom.ts';
import { linkFor } from './links.ts';

export const EMBED_SIZES = [
  { value: 'small', label: 'Small (400 × 720)', width: '400', height: '720' },
  { value: 'medium', label: 'Medium (720 × 760)', width: '720', height: '760' },
  { value: 'full', label: 'Full width (responsive)', width: '100%', height: '820' },
] as const;
export type EmbedSize = (typeof EMBED_SIZES)[number]['value'];

/** Escapes text for an HTML attribute value in double quotes. */
export function escapeAttribute(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/**
 * The iframe snippet of an address of the embed page, at a size: the one shape of every snippet the site gives (a
 * demo's, a question's, a section's questions). No sandbox attribute (see the README).
 */
export function frameSnippet(src: string, title: string, size: EmbedSize): string {
  const s = EMBED_SIZES.find((x) => x.value === size) ?? EMBED_SIZES[1];
  const style = s.value === 'full' ? ' style="width:100%;max-width:100%;border:0"' : ' style="border:0;max-width:100%"';
  return `<iframe src="${escapeAttribute(src)}" title="${escapeAttribute(title)}" width="${s.width}" height="${s.height}"${style} loading="lazy" allowfullscreen></iframe>`;
}

/** The iframe snippet for a demo in a state, at a size. */
export function embedSnippet(demo: AnyDemo, params: Readonly<AnyParams>, size: EmbedSize, base: string): string {
  return frameSnippet(linkFor(demo, params, 'embed', base), `${demo.title} (interactive demo)`, size);
}

/** Opens the dialog for `demo` in state `params`; returns the dialog element (removed on close). */
export function openEmbedDialog(demo: AnyDemo, params: Readonly<AnyParams>, opener: HTMLElement): HTMLDialogElement {
  const id = uid(`embed-${demo.id}`);
  let size: EmbedSize = 'medium';
  const code = h('textarea', { id: `${id}-code`, class: 'embed-code', readonly: true, rows: 5, spellcheck: 'false' });
  const status = h('span', { class: 'copy-status', role: 'status' });
  const preview = h('div', { class: 'embed-preview' });
  const sizes = h(
    'fieldset',
    { class: 'control' },
    h('legend', { class: 'control-label' }, 'Size'),
    h(
      'div',
      { class: 'radio-group' },
      ...EMBED_SIZES.map((s) => {
        const input = h('input', { type: 'radio', name: `${id}-size`, value: s.value, checked: s.value === size });
        input.addEventListener('change', () => {
          if (!input.checked) return;
          size = s.value;
          refresh();
        });
        return h('label', { class: 'radio' }, input, h('span', {}, s.label));
      }),
    ),
  );
  const copy = h('button', { type: 'button', class: 'action' }, 'Copy code');
  const close = h('button', { type: 'button', class: 'action' }, 'Close');
  const dialog = h(
    'dialog',
    { class: 'embed-dialog', 'aria-labelledby': `${id}-title` },
    h('h2', { id: `${id}-title`, class: 'embed-dialog-title' }, `Embed “${demo.title}”`),
    h('p', {}, 'Paste this code into a course page (an LMS, a wiki, slides). The frame opens the demo in the state it is in now.'),
    sizes,
    h('label', { for: code.id, class: 'control-label' }, 'Code'),
    code,
    h('div', { class: 'demo-actions' }, copy, close, status),
    h('h3', { class: 'embed-preview-title' }, 'Preview'),
    preview,
  );

  function refresh(): void {
    code.value = embedSnippet(demo, params, size, location.href);
    const s = EMBED_SIZES.find((x) => x.value === size)!;
    const frame = h('iframe', {
      src: linkFor(demo, params, 'embed', location.href),
      title: `${demo.title} (preview of the embedded demo)`,
      width: s.width,
      height: s.height,
      loading: 'lazy',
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
  refresh();
  document.body.append(dialog);
  dialog.showModal();
  code.focus();
  return dialog;
}
