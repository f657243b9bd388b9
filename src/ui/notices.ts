// A demo's notices, a status list beside its readouts: what the reader should know that no control
// shows (a value in the link that was out of range, a change a panel could not make, the 3D view's
// troubles). A notice with a key is replaced in place when the same key speaks again. The article
// keeps the list where the host puts it, under the readouts; the embed page moves it to the top of the
// frame (src/pages/embed.ts), the first thing an instructor trying a small frame sees, and adds its own.
import { h } from '../dom/dom.ts';

export type NoticeKind = 'info' | 'warn';
export type Notify = (text: string, kind?: NoticeKind, key?: string) => HTMLElement;

export interface Notices {
  readonly element: HTMLElement;
  readonly show: Notify;
}

/** Shows notices in `element`, a list made by createNotices (wherever it has been moved since). */
export function noticesIn(element: HTMLElement): Notify {
  return (text, kind = 'info', key) => {
    const existing = key ? element.querySelector<HTMLElement>(`[data-key="${key}"]`) : null;
    const p = existing ?? h('p', { 'data-key': key });
    // A notice said again under its key takes the new kind too (a warning after a note).
    p.className = `notice notice-${kind}`;
    p.textContent = text;
    if (!existing) element.append(p);
    return p;
  };
}

export function createNotices(): Notices {
  const element = h('div', { class: 'demo-notices', role: 'status' });
  return { element, show: noticesIn(element) };
}

/** The texts the list shows now, in order. */
export function noticeTexts(element: HTMLElement): string[] {
  return [...element.querySelectorAll('.notice')].map((p) => p.textContent ?? '');
}
