// The demo host: mounts one demo into its element. It owns the demo's store (the params, the one
// source of truth), derives the outputs with the demo's pure compute(), and keeps the controls,
// readouts, words, the panel, the 3D view and any listener (the embedding API) in step with it, one way:
//   controls / URL / host page → store → compute() → readouts, words, panel, view, listeners.
// The parts are built by their own modules (controls, readouts, actions, notices, playback, layout,
// view-host); this file wires them to the store.
import type { AnyDemo, AnyParams } from '../demos/contract.ts';
import { defaults } from '../params/schema.ts';
import { createStore, type ChangeSource } from '../params/store.ts';
import { readUrlParams } from '../params/url.ts';
import { claimStem, debounce, h, perFrame } from '../dom/dom.ts';
import { buildActions, buildPresetBar } from './actions.ts';
import { buildControls } from './controls.ts';
import { strictPatch, type MountedDemo } from './demo-api.ts';
import { layOut } from './layout.ts';
import { urlPrefix } from './links.ts';
import { createLocalState } from './local-state.ts';
import { createNotices } from './notices.ts';
import { createPlayback } from './playback.ts';
import { buildReadouts } from './readouts.ts';
import type { Hidden } from '../questions/types.ts';
import { loadViewCode, startView } from './view-host.ts';

const CONCEALED_SENTENCE = 'The result is hidden until you answer the question below.';
const PANEL_CONCEALED_TEXT = 'This part of the demo is hidden until you answer the question below.';

export interface MountOptions {
  /** 'article': one demo among many; 'embed': the demo alone, filling its frame. */
  mode: 'article' | 'embed';
  /** The query string to read the initial state from. */
  search: URLSearchParams;
  /** The parameters the reader may change (an embed's controls=, src/ui/embed-controls.ts); absent: all of them. */
  controls?: ReadonlySet<string>;
}

/** The part of a reader's change they may make: the host page alone sets the others. */
function readerPart(patch: Partial<AnyParams>, allowed?: ReadonlySet<string>): Partial<AnyParams> {
  return allowed ? Object.fromEntries(Object.entries(patch).filter(([name]) => allowed.has(name))) : patch;
}

/**
 * Mounts `demo` in `container`. The view's code starts loading at once; the panel's (and any styles
 * of the demo's) is waited for, so that the demo's first paint is whole, and the view joins it later.
 */
export async function mountDemo(container: HTMLElement, demo: AnyDemo, options: MountOptions): Promise<MountedDemo> {
  const viewCode = loadViewCode(demo);
  // A failure to load the view is reported when the view starts; until then it is not unhandled.
  viewCode?.catch(() => undefined);
  const [makePanel] = await Promise.all([demo.loadPanel?.(), demo.loadStyles?.()]);

  const { stem, release: releaseStem } = claimStem(demo.id);
  const reading = readUrlParams(demo.params, options.search, urlPrefix(demo.id, options.mode));
  const store = createStore<AnyParams>({ ...defaults(demo.params), ...reading.values });
  let outputs = demo.compute(store.get());
  let unmounted = false;
  let hidden: Hidden | null = null;
  const listeners = new Set<(source: ChangeSource) => void>();

  const notices = createNotices();
  for (const n of reading.notices) notices.show(n, 'warn');
  const playback = createPlayback(
    demo.params,
    store,
    (name, playing) => controls.setPlaying(name, playing),
    (atEnd) => {
      announce(sentence(store.get()));
      if (atEnd) announce.flush();
    },
  );
  /** A change by the reader (a control, a preset, reset, the panel) stops any animation first. */
  const byReader = (patch: Partial<AnyParams>): void => {
    playback.stop();
    store.set(readerPart(patch, options.controls), 'reader');
  };
  const controls = buildControls(demo.params, stem, { change: (name, value) => byReader({ [name]: value }), togglePlay: playback.toggle });
  const readouts = buildReadouts();
  const summary = h('p', { class: 'demo-summary' });
  const live = h('p', { class: 'visually-hidden', 'aria-live': 'polite', 'aria-atomic': 'true' });
  const announce = debounce((text: string) => {
    live.textContent = text;
  }, 600);
  const presets = buildPresetBar(demo, byReader);
  const actions = buildActions(demo, options.mode, store, byReader);
  const local = createLocalState();
  const panel =
    makePanel?.({
      set: (patch) => {
        playback.stop();
        const r = api.set(readerPart(patch, options.controls), 'reader');
        if (!r.ok) notices.show(Object.entries(r.errors).map(([k, why]) => `${k} ${why}`).join('; '), 'warn', 'panel');
      },
      local,
    }) ?? null;
  // Where a question hides the panel, a note says so in its place.
  const panelNote = h('p', { class: 'demo-concealed-note', hidden: true }, PANEL_CONCEALED_TEXT);
  // The side column top to bottom; a panel placed 'below' goes across the whole demo, under it.
  const below = panel?.placement === 'below';
  const layout = layOut(
    container,
    demo,
    options.mode,
    [presets, controls.element, below ? null : panel?.element, readouts.element, summary, live, notices.element, actions],
    below ? panel.element : null,
  );
  panel?.element.after(panelNote);
  const view = startView(layout.viewBox, demo, local, notices.show, viewCode);

  // ---- the one update path: compute once a change, the view at once, everything else once a frame
  /** The sentence in words, or, while a question hides it, what the demo is set to do without its result. */
  function sentence(p: Readonly<AnyParams>): string {
    return hidden?.sentence ? CONCEALED_SENTENCE : demo.describe(p, outputs);
  }
  /** Brings the controls, the panel, the readouts and the sentence to the params; gives the sentence. */
  function paint(): string {
    const p = store.get();
    controls.sync(p);
    panel?.update(p, outputs);
    readouts.update(demo.readouts(p, outputs), new Set(hidden?.readouts ?? []));
    const words = sentence(p);
    summary.textContent = words;
    return words;
  }
  const render = perFrame((source: ChangeSource) => {
    if (unmounted) return;
    const words = paint();
    if (source !== 'animation') announce(words);
    for (const l of listeners) l(source);
  });
  /** The view follows each change at once (the stage draws it on its next frame). */
  const showInView = (p: Readonly<AnyParams>): void => view.update(p, outputs, sentence(p));
  store.subscribe((p, source) => {
    outputs = demo.compute(p);
    showInView(p);
    render(source);
  });
  // First paint: synchronous, so the numbers are there as soon as the demo is (the view keeps the
  // state to show first until its code has loaded).
  showInView(store.get());
  paint();

  const api: MountedDemo = {
    id: demo.id,
    title: demo.title,
    schema: demo.params,
    params: () => store.get(),
    outputs: () => outputs,
    set(raw, source = 'host') {
      const r = strictPatch(demo, raw);
      if (!r.ok) return r;
      playback.stop();
      store.set(r.patch, source);
      return { ok: true };
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    conceal(next) {
      hidden = next;
      summary.classList.toggle('demo-summary--concealed', !!next?.sentence);
      // A class hides the panel whatever its own display rule, and the presets, whose names can state a result ("ki = j").
      for (const [part, on] of [[panel?.element, !!next?.panel], [presets, next !== null]] as const) part?.classList.toggle('demo-part--concealed', on);
      panelNote.hidden = !(panel && next?.panel);
      view.conceal(!!next?.view);
      showInView(store.get());
      paint();
    },
    unmount() {
      unmounted = true;
      playback.stop();
      view.unmount();
      panel?.dispose?.();
      releaseStem();
      listeners.clear();
      layout.remove();
    },
  };
  return api;
}
