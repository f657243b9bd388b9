// Vite: the site (index.html, embed.html, instructors.html from src/) built to dist/ with relative
// addresses (base './'), so it works from any sub-folder. `--mode single` builds the one-file
// version instead (scripts/build-single.mjs inlines it into one HTML file).
import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { prerender } from './scripts/prerender.ts';

const src = resolve(import.meta.dirname, 'src');

/**
 * In the single file, the article's script is the one that also serves as the embed page, and the
 * math font is inside the stylesheet, so there is nothing to preload.
 */
function singleEntry(): Plugin {
  return {
    name: 'quaternion-explainer:single-entry',
    transformIndexHtml: {
      order: 'pre',
      handler: (html) => html.replace('./pages/article.ts', './pages/single.ts').replace(/\s*<link rel="preload"[^>]*as="font"[^>]*>/, ''),
    },
  };
}

/**
 * The demos' code in a few chunks, one per part of the article, not one chunk a file: the article loads
 * a part's demos as the reader nears them, and gzip compresses a part's code as one text far better
 * than as a dozen small files (measured: the demos' code 95 KB gzipped as one text, 117 KB as 54 files).
 * Views (with three.js) and models stay apart, so that a demo's text and controls come before its 3D view.
 */
export const DEMO_PARTS: Readonly<Record<string, string>> = {
  'axis-angle-matrix': 'algebra', 'triplet-modulus': 'algebra', 'ijk-table': 'algebra', 'hamilton-product': 'algebra', 'conjugate-norm-inverse': 'algebra',
  'why-sandwich': 'operator', 'rotate-vector': 'operator', 'double-cover': 'operator', 'matrix-form': 'operator', errata: 'operator',
  'circle-simulation': 'simulations', 'color-rotation': 'simulations',
  'gimbal-lock': 'beyond', interpolation: 'beyond', composition: 'beyond', hypersphere: 'beyond',
};
const DEMO_FILE = /[\\/]src[\\/]demos[\\/]([a-z-]+)[\\/]([\w.-]+)$/;
const DEMO_GROUPS = [
  {
    name: (id: string): string | null => {
      const m = DEMO_FILE.exec(id);
      const part = m ? DEMO_PARTS[m[1]!] : undefined;
      if (!m || !part) return null;
      return `${m[2] === 'view.ts' ? 'views' : 'demos'}-${part}`;
    },
    includeDependenciesRecursively: false,
  },
];

export default defineConfig(({ mode }) => {
  const single = mode === 'single';
  // QE_OUT_DIR lets several builds run side by side (each with its own E2E_DIST for the tests).
  const outDir = resolve(import.meta.dirname, process.env.QE_OUT_DIR ?? (single ? 'dist-single' : 'dist'));
  return {
    root: src,
    base: './',
    publicDir: single ? false : resolve(import.meta.dirname, 'public'),
    plugins: [prerender(src), ...(single ? [singleEntry()] : [])],
    build: {
      outDir,
      emptyOutDir: true,
      target: 'es2022',
      assetsInlineLimit: single ? Number.MAX_SAFE_INTEGER : 0,
      cssCodeSplit: !single,
      modulePreload: single ? false : { polyfill: false },
      rolldownOptions: {
        input: Object.fromEntries(
          (single ? ['index'] : ['index', 'embed', 'instructors']).map((page) => [page, resolve(src, `${page}.html`)]),
        ),
        output: single ? { codeSplitting: false } : { codeSplitting: { groups: DEMO_GROUPS }, strictExecutionOrder: true },
      },
    },
    server: { host: '127.0.0.1' },
    preview: { host: '127.0.0.1' },
  };
});
