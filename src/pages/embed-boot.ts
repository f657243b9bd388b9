// The embed page's first script, a classic one (vite.config.ts builds it apart, as one classic script, and writes
// on its tag the addresses below). It chooses how the page's code loads:
// - in an ordinary frame (or alone), the module entry and the modules it imports, as Vite would have put them in
//   the page (data-module, data-modulepreload);
// - in a frame sandboxed without allow-same-origin (many LMSs write sandbox="allow-scripts"), the page's origin is
//   opaque ("null"), so every module script, module preload, font and stylesheet marked crossorigin is fetched in
//   CORS mode and refused by a static server that sends no Access-Control-Allow-Origin (a console error each). There
//   it loads one classic script with every demo and the math font in it, and its one stylesheet, both fetched
//   without CORS (data-sandboxed-script, data-sandboxed-style; src/pages/embed-sandboxed.ts).
// The page holds no module tag itself: a browser's preload scanner would fetch it before any script could decide.
// localStorage throws in an opaque origin; src/ui/progress.ts, its one user, keeps answers in memory there.

const tag = document.currentScript as HTMLScriptElement | null;

function element<K extends 'link' | 'script'>(name: K, attributes: Record<string, string>): HTMLElementTagNameMap[K] {
  const el = document.createElement(name);
  for (const [key, value] of Object.entries(attributes)) el.setAttribute(key, value);
  return el;
}

/** As Vite writes them into a page: the module preloads, then the entry, all in CORS mode without credentials. */
function loadModules(entry: string, preloads: readonly string[]): void {
  for (const href of preloads) document.head.append(element('link', { rel: 'modulepreload', crossorigin: '', href }));
  document.head.append(element('script', { type: 'module', crossorigin: '', src: entry }));
}

/**
 * The one classic script and its stylesheet, fetched side by side; the page's own stylesheets give way to that one
 * once it has loaded (it holds all their rules, but not their @font-face, whose font would be fetched in CORS mode),
 * and only then does the script run: no formula is laid out while theirs is still there.
 */
function loadSandboxed(script: string, style: string): void {
  const own = [...document.querySelectorAll<HTMLLinkElement>('link[rel="stylesheet"]')];
  document.head.append(element('link', { rel: 'preload', as: 'script', href: script }));
  const sheet = element('link', { rel: 'stylesheet', href: style });
  const run = (): void => {
    for (const link of own) link.remove();
    document.head.append(element('script', { src: script }));
  };
  sheet.addEventListener('load', run, { once: true });
  sheet.addEventListener('error', run, { once: true });
  document.head.append(sheet);
}

if (tag) {
  const { module = '', modulepreload = '', sandboxedScript = '', sandboxedStyle = '' } = tag.dataset;
  // window.origin, not location.origin: the address is still http(s)://…, only the document's origin is opaque.
  if (window.origin === 'null') loadSandboxed(sandboxedScript, sandboxedStyle);
  else loadModules(module, modulepreload.split(' ').filter(Boolean));
}
