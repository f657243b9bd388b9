// Addresses of the site's pages and of a demo in a given state. The built site has index.html (the
// article) and embed.html (one demo); the single-file build is one HTML file that is both (it acts
// as the embed page when its address has ?demo=).
import type { AnyDemo, AnyParams } from '../demos/contract.ts';
import { queryString, writeUrlParams } from '../params/url.ts';
import { displayEntries } from './display.ts';

export type Page = 'article' | 'embed';

/** True in the single-file build (vite build --mode single). */
export const SINGLE_FILE = import.meta.env.MODE === 'single';

/** The query-string key prefix of a demo's params: "rotate-vector." in the article, none when embedded. */
export function urlPrefix(id: string, page: Page): string {
  return page === 'article' ? `${id}.` : '';
}

/** The page's own address without query and hash, for the single file (whatever it is called). */
function pageFile(page: Page, base: string): string {
  const url = new URL(base);
  url.search = '';
  url.hash = '';
  if (SINGLE_FILE) return url.href;
  return new URL(page === 'embed' ? 'embed.html' : './', url).href;
}

/** The article beside `base`, without query: the folder build's ./, or the single file itself. */
export function articlePage(base: string): string {
  return pageFile('article', base);
}

/** The embed page beside `base`, without query: embed.html in a folder build, the single file itself in the single file. */
export function embedPage(base: string): string {
  return pageFile('embed', base);
}

/** The instructors' page: instructors.html beside `base` in a folder build, the same file with ?page=instructors in the single file. */
export function instructorsLink(base: string): string {
  return SINGLE_FILE ? `${articlePage(base)}?page=instructors` : new URL('instructors.html', base).href;
}

/**
 * An address of the single file on disk as the file's own name and what follows it (`quaternions.html?demo=…`), for
 * code that will be pasted into a page uploaded beside the file: the disk path (`file:///tmp/…`) means nothing there.
 * Any other address (one served over http, a folder build's) is kept as it is.
 */
export function relativeOnDisk(address: string): string {
  const url = new URL(address);
  if (url.protocol !== 'file:') return address;
  return `${url.pathname.slice(url.pathname.lastIndexOf('/') + 1)}${url.search}${url.hash}`;
}

/**
 * The address an embed code (or a link on the instructors' page) should carry: relative when the single file runs
 * from disk (relativeOnDisk), as it is everywhere else. A folder build keeps none of this code (SINGLE_FILE is false).
 */
export function embedCodeAddress(address: string): string {
  return SINGLE_FILE ? relativeOnDisk(address) : address;
}

/** The address that reopens demo `demo` in state `params` (and the page's theme): the article at the demo, or the embed page. */
export function linkFor(demo: AnyDemo, params: Readonly<AnyParams>, page: Page, base: string): string {
  const search = new URLSearchParams();
  if (page === 'embed') search.set('demo', demo.id);
  writeUrlParams(demo.params, params, search, urlPrefix(demo.id, page));
  // The page's look goes with the link (and so with an embed code): a fixed theme stays fixed.
  for (const [k, v] of displayEntries()) search.set(k, v);
  return `${pageFile(page, base)}${queryString(search)}${page === 'article' ? `#demo-${demo.id}` : ''}`;
}
