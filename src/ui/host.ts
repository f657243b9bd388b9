// The demo host: mounts one demo into its element. It owns the demo's store (the params, the one
// source of truth), derives the outputs with the demo's pure compute(), and keeps the controls,
// readouts, words, the 3D view and any listener (the embedding API) in step with it, one way:
//   controls / URL / host page → store → compute() → readouts, words, view, listeners.
import type { AnyDemo, AnyParams, Outputs } from '../demos/contract.ts';
import { coerce, defaults, type ParamValue } from '../params/schema.ts';
import { createStore, type ChangeSource } from '../params/store.ts';
import { readUrlParams } from '../params/url.ts';
import { buildControls } from './controls.ts';
import { linkFor, urlPrefix } from './links.ts';
import { claimStem, debounce, h, perFrame } from '../dom/dom.ts';
import { createLocalState } from './local-state.ts';
import { buildReadouts } from './readouts.ts';
import { mountView, type MountedView } from './view-host.ts';

export interface MountOptions {
  /** 'article': one demo among many; 'embed': the demo alone, filling its frame. */
  mode: 'article' | 'embed';
  /** The query string to read the initial state from. */
  search: URLSearchParams;
}

export interface MountedDemo {
  readonly id: string;
  readonly title: string;
  params(): Readonly<AnyParams>;
  outputs(): Readonly<Outputs>;
  /**
   * Applies raw values (from the host page), all or nothing: each is checked by the schema, and
   * if any is invalid nothing changes and the reasons come back by parameter name.
   */
  set(raw: Readonly<Record<string, unknown>>, source?: ChangeSource): { ok: true } | { ok: false; errors: Record<string, string> };
  /** Called after every change, at most once per animation frame. */
  subscribe(listener: (source: ChangeSource) => void): () => void;
  unmount(): void;
}

export function mountDemo(container: HTMLElement, demo: AnyDemo, options: MountOptions): MountedDemo {
  const { stem, release: releaseStem } = claimStem(demo.id);
  const reading = readUrlParams(demo.params, options.search, urlPrefix(demo.id, options.mode));
  const store = createStore<AnyParams>({ ...defaults(demo.params), ...reading.values });
  let outputs = demo.compute(store.get());
  const listeners = new Set<(source: ChangeSource) => void>();

  // ---- DOM
  const notices = h('div', { class: 'demo-notices', role: 'status' });
  const showNotice = (text: string, kind: 'info' | 'warn' = 'info', key?: string): HTMLElement => {
    const existing = key ? notices.querySelector<HTMLElement>(`[data-key="${key}"]`) : null;
    const p = existing ?? h('p', { class: `notice notice-${kind}`, 'data-key': key });
    p.textContent = text;
    if (!existing) notices.append(p);
    return p;
  };
  for (const n of reading.notices) showNotice(n, 'warn');

  let playing: string | null = null;
  let playFrame = 0;
  const controls = buildControls(demo.params, stem, {
    change: (name, value) => {
      stopPlaying();
      store.set({ [name]: value }, 'reader');
    },
    togglePlay: (name) => (playing === name ? stopPlaying() : startPlaying(name)),
  });
  const readouts = buildReadouts();
  const summary = h('p', { class: 'demo-summary' });
  const live = h('p', { class: 'visually-hidden', 'aria-live': 'polite', 'aria-atomic': 'true' });

  const presetBar = demo.presets?.length ? h('div', { class: 'demo-presets', role: 'group', 'aria-label': 'Presets' }) : null;
  for (const preset of demo.presets ?? []) {
    const b = h('button', { type: 'button', class: 'chip' }, preset.label);
    b.addEventListener('click', () => {
      stopPlaying();
      store.set({ ...defaults(demo.params), ...preset.params }, 'reader');
    });
    presetBar?.append(b);
  }

  const copyButton = h('button', { type: 'button', class: 'action' }, options.mode === 'embed' ? 'Copy link to this view' : 'Copy link');
  const resetButton = h('button', { type: 'button', class: 'action' }, 'Reset values');
  const actions = h('div', { class: 'demo-actions' }, resetButton, copyButton);
  if (options.mode === 'article') {
    const embedButton = h('button', { type: 'button', class: 'action', 'aria-haspopup': 'dialog' }, 'Embed');
    // The dialog's code loads on the first click: most readers never embed, and it is not needed to read.
    embedButton.addEventListener('click', () => {
      void import('./embed-dialog.ts').then(({ openEmbedDialog }) => openEmbedDialog(demo, store.get(), embedButton));
    });
    actions.append(embedButton);
  }
  if (options.mode === 'embed') {
    const article = h('a', { class: 'action', href: linkFor(demo, store.get(), 'article', location.href), target: '_blank', rel: 'noopener' }, 'Open in the full article');
    actions.append(article);
    store.subscribe((p) => (article.href = linkFor(demo, p, 'article', location.href)));
  }
  const copyStatus = h('span', { class: 'copy-status', role: 'status' });
  actions.append(copyStatus);

  const local = createLocalState();
  const panel =
    demo.panel?.({
      set: (patch) => {
        stopPlaying();
        const r = api.set(patch, 'reader');
        if (!r.ok) showNotice(Object.entries(r.errors).map(([k, why]) => `${k} ${why}`).join('; '), 'warn', 'panel');
      },
      local,
    }) ?? null;
  const viewBox = h('div', { class: 'demo-view' });
  const side = h(
    'div',
    { class: 'demo-side' },
    presetBar,
    controls.element,
    panel && panel.placement !== 'below' ? panel.element : null,
    readouts.element,
    summary,
    live,
    notices,
    actions,
  );
  const body = h('div', { class: 'demo-body' }, viewBox, side, panel?.placement === 'below' ? h('div', { class: 'demo-below' }, panel.element) : null);
  const classes = ['demo--mounted', `demo--${options.mode}`, ...(demo.layout === 'wide' ? ['demo--wide'] : [])];
  container.classList.add(...classes);
  // Alone on a page (embed), the demo brings its own headings: the site as h1, the demo as h2, so
  // that a panel's h3 headings nest the same way as in the article (section h2, panel h3).
  const ownTitle = container.querySelector('.demo-title')
    ? null
    : h('div', { class: 'demo-heading' }, h('h1', { class: 'embed-kicker' }, 'Quaternions as a rotation operator: a demo'), h('h2', { class: 'demo-title' }, demo.title));
  if (ownTitle) container.append(ownTitle);
  container.append(body);

  // ---- view (3D); lazy, with its own fallback and context-loss notices
  let view: MountedView | null = null;
  let unmounted = false;
  if (demo.loadView) {
    mountView(viewBox, demo, local, (text, kind, key) => showNotice(text, kind, key))
      .then((v) => {
        if (unmounted) return v?.unmount();
        view = v;
        view?.update(store.get(), outputs, demo.describe(store.get(), outputs));
      })
      .catch((err: unknown) => {
        showNotice(`The 3D view could not be loaded (${err instanceof Error ? err.message : String(err)}).`, 'warn');
      });
  } else {
    viewBox.hidden = true;
  }

  // ---- the one update path
  const announce = debounce((text: string) => {
    live.textContent = text;
  }, 600);
  const render = perFrame((source: ChangeSource) => {
    if (unmounted) return;
    const p = store.get();
    controls.sync(p);
    panel?.update(p, outputs);
    readouts.update(demo.readouts(p, outputs));
    const words = demo.describe(p, outputs);
    summary.textContent = words;
    if (source !== 'animation') announce(words);
    for (const l of listeners) l(source);
  });
  store.subscribe((p, source) => {
    outputs = demo.compute(p);
    view?.update(p, outputs, demo.describe(p, outputs));
    render(source);
  });
  // First paint: synchronous, so the numbers are there as soon as the demo is.
  controls.sync(store.get());
  panel?.update(store.get(), outputs);
  readouts.update(demo.readouts(store.get(), outputs));
  summary.textContent = demo.describe(store.get(), outputs);

  // ---- animation (a play button): only ever started by the reader
  function startPlaying(name: string): void {
    const spec = demo.params.find((s) => s.name === name);
    if (!spec || (spec.kind !== 'angle' && spec.kind !== 'number') || !spec.playSeconds) return;
    stopPlaying();
    playing = name;
    controls.setPlaying(name, true);
    const rate = (spec.max - spec.min) / spec.playSeconds;
    let value = store.get()[name] as number;
    if (value >= spec.max) value = spec.min;
    let last = performance.now();
    const step = (now: number): void => {
      if (playing !== name) return;
      value = Math.min(spec.max, value + (rate * (now - last)) / 1000);
      last = now;
      store.set({ [name]: Number(value.toFixed(3)) }, 'animation');
      if (value >= spec.max) {
        stopPlaying();
        announce.flush();
        return;
      }
      playFrame = requestAnimationFrame(step);
    };
    playFrame = requestAnimationFrame(step);
  }
  function stopPlaying(): void {
    if (playing === null) return;
    cancelAnimationFrame(playFrame);
    controls.setPlaying(playing, false);
    playing = null;
    announce(demo.describe(store.get(), outputs));
  }

  resetButton.addEventListener('click', () => {
    stopPlaying();
    store.set(defaults(demo.params), 'reader');
  });
  copyButton.addEventListener('click', () => {
    const link = linkFor(demo, store.get(), options.mode, location.href);
    const done = (ok: boolean): void => {
      copyStatus.textContent = ok ? 'Link copied.' : '';
      if (!ok) showLinkField(link);
    };
    if (navigator.clipboard?.writeText) navigator.clipboard.writeText(link).then(() => done(true), () => done(false));
    else done(false);
  });
  function showLinkField(link: string): void {
    let field = actions.querySelector<HTMLInputElement>('input.link-field');
    if (!field) {
      field = h('input', { class: 'link-field', type: 'text', readonly: true, 'aria-label': 'Link to this state' });
      actions.append(field);
    }
    field.value = link;
    field.focus();
    field.select();
    copyStatus.textContent = 'Copy the selected link.';
  }

  const api: MountedDemo = {
    id: demo.id,
    title: demo.title,
    params: () => store.get(),
    outputs: () => outputs,
    set(raw, source = 'host') {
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
      if (Object.keys(errors).length) return { ok: false, errors };
      stopPlaying();
      store.set(patch, source);
      return { ok: true };
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    unmount() {
      unmounted = true;
      stopPlaying();
      view?.unmount();
      view = null;
      panel?.dispose?.();
      releaseStem();
      listeners.clear();
      body.remove();
      ownTitle?.remove();
      container.classList.remove(...classes);
    },
  };
  return api;
}
