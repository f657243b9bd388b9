// Put first into every page's <head> by the smoke suite's server (tests/engines/server.ts): it keeps
// what a reader's console would show as an error, for the engine whose driver cannot listen to the
// console (WebKitGTK's WebDriver has no BiDi), and so for both engines alike. The suite reads
// window.__engineErrors after each check.
(() => {
  const errors = [];
  window.__engineErrors = errors;
  const text = (v) => (v instanceof Error ? `${v.name}: ${v.message}` : String(v));
  // Uncaught exceptions and the browser's own errors raised on the window, such as a ResizeObserver loop.
  addEventListener('error', (e) => errors.push(`uncaught: ${e.message || text(e.error)}`));
  addEventListener('unhandledrejection', (e) => errors.push(`unhandled rejection: ${text(e.reason)}`));
  // The site's own warnings (a TeX command outside the subset, say) count as the Chromium suite counts them.
  for (const level of ['error', 'warn']) {
    const original = console[level];
    console[level] = (...args) => {
      errors.push(`console.${level}: ${args.map(text).join(' ')}`);
      original.apply(console, args);
    };
  }
})();
