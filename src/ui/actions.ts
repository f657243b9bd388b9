// The buttons of a demo besides its controls: the preset chips, and under the readouts "Reset values",
// "Copy link" (with a field to copy by hand where the clipboard is refused), "Embed" in the article
// or "Open in the full article" in an embed, and "Keys" (the list of keys). Presets and reset are the
// reader's changes, as a control's.
import type { AnyDemo, AnyParams } from '../demos/contract.ts';
import { defaults } from '../params/schema.ts';
import type { Store } from '../params/store.ts';
import { h } from '../dom/dom.ts';
import { linkFor, type Page } from './links.ts';

type Choose = (patch: Partial<AnyParams>) => void;

/** The preset chips, or null for a demo without presets. A preset starts from the defaults. */
export function buildPresetBar(demo: AnyDemo, choose: Choose): HTMLElement | null {
  if (!demo.presets?.length) return null;
  const bar = h('div', { class: 'demo-presets', role: 'group', 'aria-label': 'Presets' });
  for (const preset of demo.presets) {
    const b = h('button', { type: 'button', class: 'chip' }, preset.label);
    b.addEventListener('click', () => choose({ ...defaults(demo.params), ...preset.params }));
    bar.append(b);
  }
  return bar;
}

export function buildActions(demo: AnyDemo, page: Page, store: Store<AnyParams>, choose: Choose): HTMLElement {
  const copyButton = h('button', { type: 'button', class: 'action' }, page === 'embed' ? 'Copy link to this view' : 'Copy link');
  const resetButton = h('button', { type: 'button', class: 'action' }, 'Reset values');
  const actions = h('div', { class: 'demo-actions' }, resetButton, copyButton, page === 'article' ? embedButton(demo, store) : articleLink(demo, store), keysButton());
  const status = h('span', { class: 'copy-status', role: 'status' });
  actions.append(status);
  resetButton.addEventListener('click', () => choose(defaults(demo.params)));
  copyButton.addEventListener('click', () => copyLink(linkFor(demo, store.get(), page, location.href), actions, status));
  return actions;
}

/** The article's Embed button. The dialog's code loads on the first click: most readers never embed. */
function embedButton(demo: AnyDemo, store: Store<AnyParams>): HTMLElement {
  const button = h('button', { type: 'button', class: 'action', 'aria-haspopup': 'dialog' }, 'Embed');
  button.addEventListener('click', () => {
    void import('./embed-dialog.ts').then(({ openEmbedDialog }) => openEmbedDialog(demo, store.get(), button));
  });
  return button;
}

/** The Keys button: the list of keys, whose code loads on the first click or "?" (src/ui/keys-dialog.ts). */
function keysButton(): HTMLElement {
  const button = h('button', { type: 'button', class: 'action', 'aria-haspopup': 'dialog' }, 'Keys');
  button.addEventListener('click', () => {
    void import('./keys-dialog.ts').then(({ openKeysDialog }) => openKeysDialog(button));
  });
  return button;
}

/** An embed's way back to the article, at this demo in its current state. */
function articleLink(demo: AnyDemo, store: Store<AnyParams>): HTMLElement {
  const link = h('a', { class: 'action', href: linkFor(demo, store.get(), 'article', location.href), target: '_blank', rel: 'noopener' }, 'Open in the full article');
  store.subscribe((p) => (link.href = linkFor(demo, p, 'article', location.href)));
  return link;
}

/** Copies the link; where the clipboard is missing or refused, shows it selected in a field instead. */
function copyLink(link: string, actions: HTMLElement, status: HTMLElement): void {
  const done = (ok: boolean): void => {
    status.textContent = ok ? 'Link copied.' : '';
    if (!ok) showLinkField(link, actions, status);
  };
  if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(() => done(true), () => done(false));
  else done(false);
}

function showLinkField(link: string, actions: HTMLElement, status: HTMLElement): void {
  let field = actions.querySelector<HTMLInputElement>('input.link-field');
  if (!field) {
    field = h('input', { class: 'link-field', type: 'text', readonly: true, 'aria-label': 'Link to this state' });
    actions.append(field);
  }
  field.value = link;
  field.focus();
  field.select();
  status.textContent = 'Copy the selected link.';
}
