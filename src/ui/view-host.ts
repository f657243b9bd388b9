// Puts a demo's 3D view on the page's stage: one element per pane, a reset-view button, the
// "turn with touch" switch, the full-screen button, "Save image" and "Copy image" (under "Image"),
// the notices for no WebGL and for a lost context, and a rebuild when the colour scheme changes.
// Loads three.js (with the stage) only when a demo needs it.
import type { AnyDemo, AnyParams, LocalState, Outputs, ViewTools } from '../demos/contract.ts';
import type { DemoView, Pane } from '../stage/view.ts';
import type { Stage } from '../stage/stage.ts';
import { h, prefersReducedMotion, uid } from '../dom/dom.ts';
import type { Notify } from './notices.ts';
import './fullscreen.css';
import './picture-tools.css';

export interface MountedView {
  update(params: Readonly<AnyParams>, outputs: Readonly<Outputs>, words: string): void;
  /** Hides the picture (a question asks the reader to predict it) or shows it again. */
  conceal(hidden: boolean): void;
  unmount(): void;
}

export const VIEW_CONCEALED_TEXT = 'The picture is hidden until you answer the question below: predict first, then reveal it.';

export const NO_WEBGL_TEXT =
  'The 3D view needs WebGL, which this browser did not provide. Everything else in this demo works: the controls, the numbers and the sentence below follow each other as usual.';

/** The code a view needs: the stage (with three.js), its tracker and palette, and the demo's scene. */
export type ViewCode = [
  typeof import('../stage/stage.ts'),
  typeof import('../stage/tracker.ts'),
  typeof import('../stage/palette.ts'),
  (tools: ViewTools) => DemoView<AnyParams, Outputs>,
];

/** Starts loading a demo's view code, or gives null for a demo without a view. */
export function loadViewCode(demo: AnyDemo): Promise<ViewCode> | null {
  if (!demo.loadView) return null;
  return Promise.all([import('../stage/stage.ts'), import('../stage/tracker.ts'), import('../stage/palette.ts'), demo.loadView()]);
}

/**
 * The view of a mounted demo, in `box`, from its code as it arrives (or the box hidden, without a
 * view). Until then it keeps the latest update to show first; a failure to load is a notice; after
 * unmount, code that arrives late mounts nothing.
 */
export function startView(box: HTMLElement, demo: AnyDemo, local: LocalState, notify: Notify, code: Promise<ViewCode> | null): MountedView {
  let view: MountedView | null = null;
  let latest: Parameters<MountedView['update']> | null = null;
  let concealed = false;
  let unmounted = false;
  if (code) {
    code
      .then((loaded) => {
        if (unmounted) return;
        view = mountView(box, demo, local, notify, loaded);
        view?.conceal(concealed);
        if (latest) view?.update(...latest);
      })
      .catch((err: unknown) => {
        notify(`The 3D view could not be loaded (${err instanceof Error ? err.message : String(err)}).`, 'warn');
      });
  } else {
    box.hidden = true;
  }
  return {
    update(...args) {
      latest = args;
      view?.update(...args);
    },
    conceal(hidden) {
      concealed = hidden;
      view?.conceal(hidden);
    },
    unmount() {
      unmounted = true;
      view?.unmount();
      view = null;
    },
  };
}

function mountView(box: HTMLElement, demo: AnyDemo, local: LocalState, notify: Notify, code: ViewCode): MountedView | null {
  const [{ getStage }, { ResourceTracker }, { currentScheme }, factory] = code;
  const stage = getStage();
  if (!stage) {
    box.classList.add('demo-view--fallback');
    box.append(h('p', { class: 'view-fallback' }, NO_WEBGL_TEXT));
    return null;
  }

  const panesBox = h('div', { class: 'demo-panes' });
  const resetButton = h('button', { type: 'button', class: 'action' }, 'Reset view');
  const touchButton = h('button', { type: 'button', class: 'action touch-toggle', 'aria-pressed': 'false' }, 'Turn with touch');
  const full = fullScreenButton(box.closest('figure'), notify);
  const shown = (): Shown | null => last && { panes: handles.map((p) => p.element), params: last.params };
  const tools = h('div', { class: 'view-tools' }, resetButton, touchButton, full?.button, pictureButtons(stage, demo, notify, shown));
  const lostNotice = h('p', { class: 'view-lost', hidden: true }, 'The graphics context was lost. Restoring the 3D view…');
  const concealNote = h('p', { class: 'view-concealed', hidden: true }, VIEW_CONCEALED_TEXT);
  box.append(panesBox, concealNote, lostNotice, tools);

  let touchEngaged = false;
  let tracker = new ResourceTracker();
  let view: DemoView<AnyParams, Outputs> = build();
  let handles = attach(view);
  let last: { params: Readonly<AnyParams>; outputs: Readonly<Outputs>; words: string } | null = null;

  function build(): DemoView<AnyParams, Outputs> {
    return factory({ track: (r) => tracker.track(r), reducedMotion: prefersReducedMotion(), local });
  }

  function attach(v: DemoView<AnyParams, Outputs>): { element: HTMLElement; handle: ReturnType<NonNullable<typeof stage>['addPane']>; label: string }[] {
    panesBox.replaceChildren();
    panesBox.dataset.panes = String(v.panes.length);
    // The lead pane, the first main one, is the picture a phone may hold at the top of the screen while the other
    // panes scroll under it (phone-layout.css). The stage draws its panes in the order they were added, a later one
    // over an earlier where they overlap: the lead is added last.
    const lead = v.panes.find((pane) => pane.size !== 'inset');
    const placed = v.panes.map((pane) => ({ pane, element: placePane(pane, pane === lead) }));
    const drawOrder = [...placed.filter((p) => p.pane !== lead), ...placed.filter((p) => p.pane === lead)];
    return drawOrder.map(({ pane, element }) => {
      const handle = stage!.addPane(`${demo.id}/${pane.name}`, element, pane);
      handle.setTouchEngaged(touchEngaged);
      return { element, handle, label: pane.label };
    });
  }

  /** A pane's element, in its wrapper (with an inset's caption) at the end of the panes box. */
  function placePane(pane: Pane, isLead: boolean): HTMLElement {
    const size = pane.size ?? 'main';
    const element = h('div', { class: `pane pane--${size}`, 'data-pane': pane.name, role: 'img', 'aria-roledescription': '3D view' });
    const caption = size === 'inset' ? h('span', { class: 'pane-caption', 'aria-hidden': 'true' }, pane.label) : null;
    panesBox.append(h('div', { class: `pane-wrap pane-wrap--${size}${isLead ? ' pane-wrap--lead' : ''}` }, element, caption));
    return element;
  }

  function apply(params: Readonly<AnyParams>, outputs: Readonly<Outputs>, words: string): void {
    last = { params, outputs, words };
    view.update(params, outputs);
    for (const p of handles) {
      p.handle.request();
      const orbits = p.handle.canOrbit();
      if (orbits) p.element.tabIndex = 0;
      else p.element.removeAttribute('tabindex');
      const hint = orbits ? ' Drag, or use the arrow keys, to turn the view.' : '';
      p.element.setAttribute('aria-label', `${p.label}: ${words}${hint}`);
    }
    showTools();
  }

  /** Reset view and the touch switch only where a view can be turned and is shown; the picture's buttons where it is
   * shown (picture-tools.css: a hidden one is the answer to a question); full screen wherever allowed. */
  function showTools(): void {
    const turnable = !panesBox.hidden && handles.some((p) => p.handle.canOrbit());
    resetButton.hidden = !turnable;
    touchButton.hidden = !turnable;
    tools.hidden = !turnable && !full && panesBox.hidden;
  }

  resetButton.addEventListener('click', () => {
    for (const p of handles) p.handle.resetView();
  });
  touchButton.addEventListener('click', () => {
    touchEngaged = !touchEngaged;
    touchButton.setAttribute('aria-pressed', String(touchEngaged));
    for (const p of handles) p.handle.setTouchEngaged(touchEngaged);
  });
  const unsubscribe = stage.subscribe({
    onContextLost(lost) {
      lostNotice.hidden = !lost;
      if (!lost) notify('The 3D view was restored after the graphics context was lost.', 'info', 'context');
    },
  });

  function teardown(): void {
    for (const p of handles) p.handle.remove();
    view.dispose?.();
    tracker.disposeAll();
  }

  const stopWatchingLook = watchLook(currentScheme, () => {
    teardown();
    tracker = new ResourceTracker();
    view = build();
    handles = attach(view);
    if (last) apply(last.params, last.outputs, last.words);
  });
  const unsubscribeLocal = local.subscribe(() => {
    if (last) apply(last.params, last.outputs, last.words);
  });

  return {
    update: apply,
    conceal(hidden) {
      // The note takes the panes' height, so that the demo does not jump; a pane with no size is not drawn.
      if (hidden && !panesBox.hidden) concealNote.style.minHeight = `${panesBox.getBoundingClientRect().height}px`;
      panesBox.hidden = hidden;
      concealNote.hidden = !hidden;
      showTools();
      if (last) apply(last.params, last.outputs, last.words);
      for (const p of handles) p.handle.request();
    },
    unmount() {
      full?.dispose();
      stopWatchingLook();
      unsubscribeLocal();
      unsubscribe();
      teardown();
      box.replaceChildren();
    },
  };
}

/** Calls `changed` when the look the views are built for changes: the colour scheme, and projector mode (thicker
 * arrows, larger labels). Gives the function that stops watching. */
function watchLook(currentScheme: () => string, changed: () => void): () => void {
  const scheme = matchMedia('(prefers-color-scheme: dark)');
  const look = (): string => `${currentScheme()} ${document.documentElement.dataset.projector ?? ''}`;
  let lookNow = look();
  const onChange = (): void => {
    if (look() === lookNow) return;
    lookNow = look();
    changed();
  };
  scheme.addEventListener('change', onChange);
  // The theme the page fixes (theme=, or the reader's choice) changes the scheme too, and projector mode the look.
  const themeWatch = new MutationObserver(onChange);
  themeWatch.observe(document.documentElement, { attributes: true, attributeFilter: ['data-theme', 'data-projector'] });
  return () => {
    scheme.removeEventListener('change', onChange);
    themeWatch.disconnect();
  };
}

/** "Save image" draws the view at twice its size in device pixels. */
const PICTURE_SCALE = 2;

/** The view's pane elements in the stage's drawing order, and the parameters shown; null before the first update. */
interface Shown {
  readonly panes: readonly HTMLElement[];
  readonly params: Readonly<AnyParams>;
}

/** Whether this browser lets a page write a PNG to the clipboard (a page served over plain http does not). */
function canCopyImages(): boolean {
  if (typeof ClipboardItem !== 'function' || typeof navigator.clipboard?.write !== 'function') return false;
  return typeof ClipboardItem.supports !== 'function' || ClipboardItem.supports('image/png');
}

/** Why a picture could not be made or copied, in words. */
function reasonOf(err: unknown): string {
  if (err instanceof DOMException && err.name === 'NotAllowedError')
    return 'the browser does not let this page write to the clipboard here; in a frame, the host page must allow it';
  return err instanceof Error ? err.message : String(err);
}

/**
 * "Image": a button that opens the view's picture tools below it, so that the row of tools keeps to one line on a
 * phone and beside the controls. It is a disclosure (a button and the group it shows, in the order Tab takes), not
 * a menu: Escape closes it and goes back to the button, and so does leaving it (a click or Tab elsewhere) or using
 * one of its buttons.
 */
function pictureTools(items: readonly HTMLButtonElement[]): HTMLElement {
  const group = h('div', { class: 'picture-menu', id: uid('picture-tools'), role: 'group', 'aria-label': 'Picture of the view', hidden: true }, ...items);
  const name = 'Image: save or copy a picture of the view';
  const toggle = h('button', { type: 'button', class: 'action picture-toggle', 'aria-expanded': 'false', 'aria-controls': group.id, 'aria-label': name }, 'Image');
  const tools = h('div', { class: 'picture-tools' }, toggle, group);
  // A press anywhere else closes it: listened to only while it is open.
  function outside(event: PointerEvent): void {
    if (!(event.target instanceof Node && tools.contains(event.target))) show(false);
  }
  function show(open: boolean, focusToggle = false): void {
    group.hidden = !open;
    toggle.setAttribute('aria-expanded', String(open));
    if (open) document.addEventListener('pointerdown', outside);
    else document.removeEventListener('pointerdown', outside);
    if (focusToggle) toggle.focus();
  }
  toggle.addEventListener('click', () => {
    show(toggle.getAttribute('aria-expanded') !== 'true');
    if (group.hidden) return;
    // Opened at the foot of the screen (or of a full-screen figure), it is scrolled up into sight whole.
    items[0]?.focus({ preventScroll: true });
    group.scrollIntoView({ block: 'nearest' });
  });
  for (const item of items) item.addEventListener('click', () => show(false, true));
  tools.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || group.hidden) return;
    event.preventDefault();
    show(false, true);
  });
  tools.addEventListener('focusout', (event) => {
    if (!(event.relatedTarget instanceof Node && tools.contains(event.relatedTarget))) show(false);
  });
  return tools;
}

/**
 * "Save image" (a PNG of the view as it is now, downloaded under a name from the demo and its state) and, where the
 * browser may write images to the clipboard, "Copy image", under the "Image" button. The picture is taken at the
 * click, then encoded; what fails is said in the view's notices, and the page goes on.
 */
function pictureButtons(stage: Stage, demo: AnyDemo, notify: Notify, shown: () => Shown | null): HTMLElement {
  const say = (text: string, kind: 'info' | 'warn' = 'info'): void => {
    notify(text, kind, 'picture');
  };
  /** The view's PNG now, with its name; fails where there is no picture (the context lost, the view not shown). The
   * code that composes and names it loads at the first click (it is not needed to draw the views). */
  const png = async (): Promise<{ blob: Blob; name: string }> => {
    const snapshot = await import('../stage/snapshot.ts');
    const now = shown();
    const view = now && snapshot.composeView(stage.pictures(now.panes, PICTURE_SCALE));
    if (!now || !view) throw new Error('the view has no picture now');
    return { blob: await snapshot.pngOf(view), name: snapshot.pictureName(demo.id, demo.params, now.params) };
  };
  const save = h('button', { type: 'button', class: 'action', 'aria-label': 'Save image: download a PNG picture of the view as it is now' }, 'Save image');
  save.addEventListener('click', () => {
    void (async () => {
      const { blob, name } = await png();
      const url = URL.createObjectURL(blob);
      const link = h('a', { href: url, download: name, hidden: true });
      save.after(link);
      link.click();
      link.remove();
      // Revoked once the browser has surely begun the download (some read the address only after the click).
      setTimeout(() => URL.revokeObjectURL(url), 10_000);
      say(`The picture is downloading as ${name}.`);
    })().catch((err: unknown) => say(`The picture could not be saved (${reasonOf(err)}).`, 'warn'));
  });
  if (!canCopyImages()) return pictureTools([save]);
  const copy = h('button', { type: 'button', class: 'action', 'aria-label': 'Copy image: put a picture of the view as it is now on the clipboard' }, 'Copy image');
  copy.addEventListener('click', () => {
    void (async () => {
      // The item is made at the click, its picture to follow: Safari writes only within the click itself.
      await navigator.clipboard.write([new ClipboardItem({ 'image/png': png().then((p) => p.blob) })]);
      say('Image copied.');
    })().catch((err: unknown) => say(`The picture could not be copied (${reasonOf(err)}). Save image downloads it instead.`, 'warn'));
  });
  return pictureTools([save, copy]);
}

/**
 * The "Full screen" button: the whole demo (its figure: the view, the controls, the numbers) fills the screen, so
 * that a lecturer can still move a slider; pressed while it does (Escape leaves too). None where the page may not
 * go full screen (a frame of another site without allowfullscreen; an iPhone, where only a video may).
 */
function fullScreenButton(figure: HTMLElement | null, notify: Notify): { button: HTMLButtonElement; dispose(): void } | null {
  if (!figure || !document.fullscreenEnabled) return null;
  const button = h('button', { type: 'button', class: 'action', 'aria-pressed': 'false' }, 'Full screen');
  const follow = (): void => {
    const on = document.fullscreenElement === figure;
    button.setAttribute('aria-pressed', String(on));
    button.textContent = on ? 'Leave full screen' : 'Full screen';
  };
  button.addEventListener('click', () => {
    const change = document.fullscreenElement === figure ? document.exitFullscreen() : figure.requestFullscreen();
    change.catch((err: unknown) => notify(`Full screen was refused (${err instanceof Error ? err.message : String(err)}).`, 'warn'));
  });
  // A browser leaves full screen on Escape itself; headless Chromium (the tests') does not and hands the key to the
  // page, which then leaves it, unless the key was for a dialog.
  const onKey = (event: KeyboardEvent): void => {
    const inDialog = event.target instanceof Element && !!event.target.closest('dialog[open]');
    if (event.key === 'Escape' && !event.defaultPrevented && !inDialog && document.fullscreenElement === figure) void document.exitFullscreen();
  };
  document.addEventListener('fullscreenchange', follow);
  document.addEventListener('keydown', onKey);
  return {
    button,
    dispose() {
      document.removeEventListener('fullscreenchange', follow);
      document.removeEventListener('keydown', onKey);
      if (document.fullscreenElement === figure) void document.exitFullscreen();
    },
  };
}
