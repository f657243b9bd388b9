// The embed page as one classic script, for frames whose origin is opaque (sandbox="allow-scripts", see
// embed-boot.ts): `vite build --mode sandboxed` bundles this with every demo inlined and no import() left, and its
// CSS, the page's own stylesheets first as embed.html links them, into one file.
import '../styles/main.css';
import '../styles/print.css';
// A data: address here (the build inlines every asset), which the build also takes out of the stylesheet's
// @font-face (vite.config.ts): a font address is fetched in CORS mode, and a site whose policy names no font-src
// (the documented one, default-src 'self') blocks data: fonts. Bytes given to FontFace are fetched from nowhere.
import mathFont from '../styles/fonts/qe-math.woff2';
import './embed.ts';

/** The math font, as main.css's @font-face declares it, from the bytes this script carries. */
function addMathFont(dataUrl: string): void {
  const bytes = Uint8Array.from(atob(dataUrl.slice(dataUrl.indexOf(',') + 1)), (c) => c.charCodeAt(0));
  document.fonts.add(new FontFace('QE Math', bytes, { display: 'block' }));
}

// Before the demo's first layout: embed.ts has only started loading it (a promise), which runs after this script.
addMathFont(mathFont);
