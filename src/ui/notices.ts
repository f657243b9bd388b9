// A demo's notices, a status list beside its readouts: what the reader should know that no control
// shows (a value in the link that was out of range, a change a panel could not make, the 3D view's
// troubles). A notice with a key is replaced in place when the same key speaks again.
import { h } from '../dom/dom.ts';

export type NoticeKind = 'info' | 'warn';
export type Notify = (text: string, kind?: NoticeKind, key?: string) => HTMLElement;

export interface Notices {
  readonly element: HTMLElement;
  readonly show: Notify;
}

export function createNotices(): Notices {
  const element = h('div', { class: 'demo-notices', role: 'status' });
  const show: Notify = (text, kind = 'info', key) => {
    const existing = key ? element.querySelector<HTMLElement>(`[data-key="${key}"]`) : null;
    const p = existing ?? h('p', { class: `notice notice-${kind}`, 'data-key': key });
    p.textContent = text;
    if (!existing) element.append(p);
    return p;
  };
  return { element, show };
}
