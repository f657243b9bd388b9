// Vite: the site (index.html, embed.html, instructors.html from src/) built to dist/ with relative
// addresses (base './'), so it works from any sub-folder. `--mode single` builds the one-file
// version instead (dist-single/quaternions.html). `vite preview` serves a build; `--mode csp` adds
// the Content-Security-Policy header.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, type Plugin, type PluginOption, type Rolldown } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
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
      handler: (html) =>
        html
          .replace('./pages/article.ts', './pages/single.ts')
          .replace(/\s*<link rel="preload"[^>]*as="font"[^>]*>/, '')
          // The single file carries its notices in a comment at its end, not in a file beside it.
          .replace(/<a href="\.\/licenses\.txt" data-licences>licenses\.txt<\/a>/, 'a comment at the end of this file (view its source)'),
    },
  };
}

const SINGLE_FILE = 'quaternions.html';

/** Vite writes the bundled packages' licences (three.js's) as JSON here; licences() turns them into LICENSES_FILE. */
const BUNDLED_LICENSES = 'bundled-licenses.json';
const LICENSES_FILE = 'licenses.txt';

/**
 * The notices that must travel with the built site: this project's licence (code MIT, article text CC BY 4.0), each
 * bundled package's licence as Vite found it in node_modules, and the math font's GUST Font License. Takes Vite's
 * JSON out of the bundle.
 */
function licenceNotices(bundle: Rolldown.OutputBundle): string {
  const json = bundle[BUNDLED_LICENSES];
  delete bundle[BUNDLED_LICENSES];
  const packages = json?.type === 'asset' ? (JSON.parse(String(json.source)) as { name: string; version: string; identifier?: string; text?: string }[]) : [];
  const read = (file: string): string => readFileSync(resolve(import.meta.dirname, file), 'utf8').trim();
  return [
    'Licences of the quaternion explainer and of what it bundles',
    `== The quaternion explainer (its code: MIT; its article's text: CC BY 4.0)\n\n${read('LICENSE')}`,
    ...packages.map((p) => `== ${p.name} ${p.version} (${p.identifier ?? 'licence not stated'}), bundled in the scripts\n\n${p.text ?? ''}`),
    `== QE Math (the math font, qe-math.woff2): a modified subset of Latin Modern Math 1.959 by B. Jackowski, P. Strzelczyk\nand P. Pianowski, under the GUST Font License\n\n${read('src/styles/fonts/GUST-FONT-LICENSE.txt')}`,
  ].join('\n\n\n');
}

/** In a folder build, the notices are a file of their own beside the pages (the single file carries them inside). */
function licences(): Plugin {
  return {
    name: 'quaternion-explainer:licences',
    enforce: 'post',
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        this.emitFile({ type: 'asset', fileName: LICENSES_FILE, source: `${licenceNotices(bundle)}\n` });
      },
    },
  };
}

/**
 * The one-file version: vite-plugin-singlefile inlines the script and the stylesheet (the math font is
 * inside it as a data URL) into quaternions.html. The build settings stay the ones below, with their
 * reasons (`useRecommendedBuildConfig: false`), and the build fails if a file would still have to sit
 * beside the single file, which could not then be opened from disk alone.
 */
function singleFile(): PluginOption[] {
  return [
    singleEntry(),
    viteSingleFile({ useRecommendedBuildConfig: false, outputFileName: SINGLE_FILE }),
    {
      name: 'quaternion-explainer:single-file-only',
      // The plugin keeps the attributes of the tags it replaced: `crossorigin` means nothing on inline code,
      // and `rel` is not an attribute of <style>. An inlined text that closed its own tag early would end it.
      enforce: 'post',
      generateBundle: {
        order: 'post',
        handler(_options, bundle) {
          const page = bundle[SINGLE_FILE];
          if (page?.type !== 'asset' || typeof page.source !== 'string') return;
          // The licence notices go at the end of the file, in a comment (a comment cannot hold "--").
          const notices = licenceNotices(bundle).replace(/--/g, '- -');
          const html = page.source
            .replace(/<script type="module" crossorigin>/g, '<script type="module">')
            .replace(/<style rel="stylesheet" crossorigin>/g, '<style>')
            .replace(/<\/html>\s*$/, `</html>\n<!--\n${notices}\n-->\n`);
          for (const tag of ['script', 'style']) {
            const opened = html.split(`<${tag}`).length - 1;
            const closed = html.split(`</${tag}`).length - 1;
            if (opened !== closed) this.error(`the single file's inlined ${tag} contains "</${tag}", which would end it early`);
          }
          page.source = html;
        },
      },
      writeBundle(_options, bundle) {
        const beside = Object.keys(bundle).filter((name) => name !== SINGLE_FILE);
        if (beside.length) this.error(`the single file still needs ${beside.join(', ')} beside it`);
      },
    },
  ];
}

/**
 * The policy the README and the instructors' page document: no inline script or style at all;
 * img-src data:/blob: for the favicon stub and a picture the reader opens in the colour demo.
 */
const CSP =
  "default-src 'self'; script-src 'self'; object-src 'none'; base-uri 'none'; " +
  "style-src 'self'; img-src 'self' data: blob:";

/**
 * `vite preview` serves the built site as a static host would: it compresses text and takes `--base`
 * for a course site's sub-folder. This adds the headers it lacks, to every response, 404s included:
 * nosniff, Vary (a cache must not hand gzip to a client that did not ask for it), and with
 * `--mode csp` the Content-Security-Policy that a test counts violations of.
 */
function previewHeaders(csp: boolean): Plugin {
  return {
    name: 'quaternion-explainer:preview-headers',
    configurePreviewServer(server) {
      server.middlewares.use((_req, res, next) => {
        res.setHeader('X-Content-Type-Options', 'nosniff');
        res.setHeader('Vary', 'Accept-Encoding');
        if (csp) res.setHeader('Content-Security-Policy', CSP);
        next();
      });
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
const CORE_CODE = /[\\/]src[\\/](math|tex|params)[\\/]|[\\/]src[\\/]demos[\\/](common[\\/]|contract\.ts$)/;
const VIEW_CODE = /[\\/]node_modules[\\/]three[\\/]|[\\/]src[\\/]stage[\\/]/;
const QUESTION_PART = /[\\/]src[\\/]questions[\\/](s[1-7])\.ts$/;
const QUESTION_PROGRESS = /[\\/]src[\\/](ui[\\/]progress|questions[\\/]seed|pages[\\/]progress-summary)\.ts$/;
// Not src/questions/index.ts, which imports every part at once (the embed and instructors' pages use it).
const QUESTION_CODE = /[\\/]src[\\/](questions[\\/](?!index\.)[\w-]+|ui[\\/]question[\w-]*|pages[\\/]questions-page)\.(ts|css)$/;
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
  {
    // The questions' code apart from the demos', so that each is measured against its own budget: each part's
    // questions (questions-s1 …), the code they share with the page's question UI (questions), and the reader's
    // progress, which the article's contents show from the start (questions-progress).
    name: (id: string): string | null => {
      const part = QUESTION_PART.exec(id);
      if (part) return `questions-${part[1]!}`;
      if (QUESTION_PROGRESS.test(id)) return 'questions-progress';
      return QUESTION_CODE.test(id) ? 'questions' : null;
    },
    includeDependenciesRecursively: false,
  },
  {
    // What every demo's model needs (the math, the typesetter, the parameters, the demos' shared words and forms)
    // in one chunk, and three.js with the stage in one more: gzip packs each far better as one text than as a dozen
    // small files (measured: 18.0 KB as ten files, 15.9 KB as one; 148.3 KB as seven, 146.7 KB as one).
    name: (id: string): string | null => (CORE_CODE.test(id) ? 'core' : VIEW_CODE.test(id) ? 'three' : null),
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
    // A multi-page site: a missing file is a 404, never index.html (the single-page fallback).
    appType: 'mpa',
    plugins: [prerender(src), previewHeaders(mode === 'csp'), ...(single ? singleFile() : [licences()])],
    build: {
      outDir,
      emptyOutDir: true,
      target: 'es2022',
      license: { fileName: BUNDLED_LICENSES },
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
    // No CORS headers, as a plain static host sends none (preview's default allows localhost pages).
    preview: { host: '127.0.0.1', cors: false },
  };
});
