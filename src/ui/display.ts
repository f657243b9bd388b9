// How the page looks, set by the address and by controls, for every page alike: `theme=light|dark|auto` (auto, the
// default, follows the reader's system; a course page can fix it so that a dark laptop does not turn a white page's
// demo dark), as the root's data-theme, which the stylesheets (light-dark()) and the 3D views' palette
// (src/stage/palette.ts) read; and `projector=1`, for a room's back row (data-projector: larger type and higher
// contrast in main.css, thicker arrows and larger labels in the views, src/stage/projector.ts). Both are kept in the
// address, so that a copied link and an embed code carry them.
import { h } from '../dom/dom.ts';

export type Theme = 'auto' | 'light' | 'dark';
const THEMES: readonly Theme[] = ['auto', 'light', 'dark'];
const THEME_NAMES: Record<Theme, string> = { auto: 'As the system', light: 'Light', dark: 'Dark' };

const isTheme = (s: string | null): s is Theme => (THEMES as readonly (string | null)[]).includes(s);

/** The theme the address asks for, or auto and a message for a value that is none. */
export function readTheme(search: URLSearchParams): { theme: Theme; problem?: string } {
  const raw = search.get('theme');
  if (raw === null || isTheme(raw)) return { theme: raw ?? 'auto' };
  return { theme: 'auto', problem: `theme “${raw.slice(0, 30)}” is not light, dark or auto, so the page follows the system's colours.` };
}

/** The root element, where there is a page (the instructors' snippets are also built in unit tests, without one). */
const root = (): HTMLElement | undefined => globalThis.document?.documentElement;

export function currentTheme(): Theme {
  const t = root()?.dataset.theme ?? null;
  return isTheme(t) ? t : 'auto';
}

export function applyTheme(theme: Theme): void {
  if (theme === 'auto') delete document.documentElement.dataset.theme;
  else document.documentElement.dataset.theme = theme;
}

export const projectorOn = (): boolean => root()?.dataset.projector === 'on';

export function applyProjector(on: boolean): void {
  if (on) document.documentElement.dataset.projector = 'on';
  else delete document.documentElement.dataset.projector;
}

/** What a link to this page in its current look adds to its address (nothing for the defaults). */
export function displayEntries(): [string, string][] {
  const theme = currentTheme();
  return [...(theme === 'auto' ? [] : [['theme', theme] as [string, string]]), ...(projectorOn() ? [['projector', '1'] as [string, string]] : [])];
}

/** Keeps the address in step with the look, without a new history entry. */
function rememberInAddress(): void {
  const url = new URL(location.href);
  url.searchParams.delete('theme');
  url.searchParams.delete('projector');
  for (const [k, v] of displayEntries()) url.searchParams.set(k, v);
  history.replaceState(history.state, '', url);
}

/** projector=1 (or true, on) turns it on, 0 (false, off) or none leaves it off; anything else says so. */
function readProjector(search: URLSearchParams): { on: boolean; problem?: string } {
  const raw = search.get('projector');
  if (raw === null || ['0', 'false', 'off'].includes(raw)) return { on: false };
  if (['1', 'true', 'on'].includes(raw)) return { on: true };
  return { on: false, problem: `projector “${raw.slice(0, 30)}” is not 1 or 0, so projector mode is off.` };
}

/** Applies the address's look at once (before the page paints more than it must) and gives its messages, if any. */
export function startDisplay(search: URLSearchParams): string | undefined {
  const theme = readTheme(search);
  const projector = readProjector(search);
  applyTheme(theme.theme);
  applyProjector(projector.on);
  return [theme.problem, projector.problem].filter(Boolean).join(' ') || undefined;
}

/** The controls: the colours (as the system, light, dark) and projector mode, with the address's message if there was one. */
export function buildDisplayControls(problem?: string): HTMLElement {
  const projector = h('input', { type: 'checkbox', id: 'display-projector' });
  projector.checked = projectorOn();
  projector.addEventListener('change', () => {
    applyProjector(projector.checked);
    rememberInAddress();
  });
  const select = h('select', { class: 'display-theme', id: 'display-theme' });
  for (const t of THEMES) select.append(h('option', { value: t }, THEME_NAMES[t]));
  select.value = currentTheme();
  select.addEventListener('change', () => {
    applyTheme(isTheme(select.value) ? select.value : 'auto');
    rememberInAddress();
  });
  return h(
    'div',
    { class: 'display-controls' },
    h('label', { for: 'display-theme' }, 'Colours'),
    select,
    h('label', { class: 'display-projector', for: 'display-projector' }, projector, 'Projector: large type and lines'),
    problem ? h('p', { class: 'notice notice-warn' }, problem) : null,
  );
}
