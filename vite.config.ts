// Vite: the site (index.html, embed.html, instructors.html from src/) built to dist/ with relative
// addresses (base './'), so it works from any sub-folder. `--mode single` builds the one-file
// version instead (dist-single/quaternions.html). `vite preview` serves a build; `--mode csp` adds
// the Content-Security-Policy header. `--mode sandboxed` is the embed page as one classic script, which the folder
// build makes on the way (sandboxedEmbed below) for frames sandboxed without allow-same-origin.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { build, defineConfig, type Plugin, type PluginOption, type Rolldown, type UserConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { prerender, type PrerenderApi } from './scripts/prerender.ts';

const src = resolve(import.meta.dirname, 'src');

/** The element of the single file that carries the instructors' page (src/pages/single.ts shows it). */
const INSTRUCTORS_TEMPLATE = 'page-instructors';

/**
 * The instructors' page as the folder build writes it (prerendered: the guide, the questions' list, the outputs
 * tables), made a part of the single file: its header, main and footer in an inert <template> at the end of the
 * article's body, which the browser parses but neither renders nor lays out, so the article's text comes no later.
 * Its title rides on the template. Its addresses become the single file's: the article is this same file (`?`), and
 * the example course page, a file of the folder build, is named rather than linked.
 */
async function instructorsTemplate(render: PrerenderApi['render']): Promise<string> {
  const page = await render(readFileSync(resolve(src, 'instructors.html'), 'utf8'));
  const body = /<body>([^]*)<\/body>/.exec(page)?.[1];
  const title = /<title>([^<]*)<\/title>/.exec(page)?.[1];
  if (!body || !title) throw new Error('src/instructors.html has no body or no title');
  const inner = body
    .replace(/href="\.\/"/g, 'href="?"')
    .replace(/<a href="\.\/examples\/course-page\.html">([^<]*)<\/a>/g, '$1 (<code>examples/course-page.html</code> in the folder build)');
  if (/(href|src)="\.\//.test(inner)) throw new Error('the instructors\' page links to a file the single file does not have');
  return `<template id="${INSTRUCTORS_TEMPLATE}" data-title="${title}">${inner}</template>`;
}

/**
 * The article is painted while the browser still reads the file, long before the file's script can put the
 * instructors' page in its place (measured: the article's heading on screen for 0.35 s): asked for that page
 * (?page=instructors, as src/pages/single.ts reads it), the article is not shown at all: a classic script, which runs
 * as the head is read, marks the page, until single.ts has put the instructors' page in the body and unmarks it.
 */
const HIDE_ARTICLE = `<style>.page-instructors body > * { display: none; }</style>
    <script>if (new URLSearchParams(location.search).get('page') === 'instructors') document.documentElement.classList.add('page-instructors');</script>`;

/**
 * In the single file, the article's script is the one that also serves as the embed page and the instructors' page
 * (carried in the file: instructorsTemplate), and the math font is inside the stylesheet, so there is nothing to preload.
 */
function singleEntry(render: PrerenderApi['render']): Plugin {
  return {
    name: 'quaternion-explainer:single-entry',
    transformIndexHtml: {
      order: 'pre',
      handler: async (html) => {
        const instructors = await instructorsTemplate(render);
        return html
          .replace('./pages/article.ts', './pages/single.ts')
          .replace(/\s*<link rel="preload"[^>]*as="font"[^>]*>/, '')
          .replace('</head>', `  ${HIDE_ARTICLE}\n  </head>`)
          // The list of demos is this same file with ?demo= (there is no embed.html beside it), the instructors' page
          // this file with ?page=instructors.
          .replace('<a href="./embed.html">', '<a href="?demo=">')
          .replace('<a href="./instructors.html">', '<a href="?page=instructors">')
          // The single file carries its notices in a comment at its end, not in a file beside it.
          .replace(/<a href="\.\/licenses\.txt" data-licences>licenses\.txt<\/a>/, 'a comment at the end of this file (view its source)')
          // By a function: a "$" in the page would mean something to replace() in a replacement string.
          .replace(/<\/body>/, () => `${instructors}\n  </body>`);
      },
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
function singleFile(render: PrerenderApi['render']): PluginOption[] {
  return [
    singleEntry(render),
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

/** What the folder build adds for sandboxed frames: the embed bootstrap, and the sandboxed bundle's script and stylesheet. */
interface SandboxedFiles {
  boot: string;
  script: string;
  style: string;
}

const EMBED_PAGE = 'embed.html';
const EMBED_BOOT = resolve(src, 'pages/embed-boot.ts');
const EMBED_SANDBOXED = resolve(src, 'pages/embed-sandboxed.ts');
const MODULE_ENTRY = /\s*<script type="module" crossorigin src="([^"]+)"><\/script>/g;
const MODULE_PRELOAD = /\s*<link rel="modulepreload" crossorigin href="([^"]+)">/g;

/**
 * Builds `entry` in memory as one classic script (classicConfig below) and gives its code and stylesheet (none for
 * the bootstrap); stops if it made any other file (a file beside them would be fetched from the opaque origin) or
 * if its script still imports (import() is fetched in CORS mode too).
 */
async function buildClassic(entry: string): Promise<{ script: string; style: string }> {
  const result = await build({ ...classicConfig(entry, false), configFile: false, mode: 'sandboxed', logLevel: 'warn' });
  const files = (Array.isArray(result) ? result : [result as Rolldown.RolldownOutput]).flatMap((r) => r.output);
  const script = files.find((f) => f.type === 'chunk');
  const style = files.find((f) => f.type === 'asset' && f.fileName.endsWith('.css'));
  const others = files.filter((f) => f !== script && f !== style).map((f) => f.fileName);
  if (script?.type !== 'chunk' || others.length) throw new Error(`${entry} did not build to one classic script: ${files.map((f) => f.fileName).join(', ')}`);
  if (/\bimport\s*\(|\bimport\.meta\b|^\s*(import|export)\b/m.test(script.code)) throw new Error(`${entry}'s classic script still imports or exports`);
  return { script: script.code, style: style?.type === 'asset' ? String(style.source) : '' };
}

/** The math font's rule, which the sandboxed bundle replaces by the font's bytes (src/pages/embed-sandboxed.ts says why). */
const FONT_FACE = /@font-face\{font-family:QE Math;[^}]*\}/g;

async function buildSandboxedFiles(): Promise<SandboxedFiles> {
  const [boot, sandboxed] = await Promise.all([buildClassic(EMBED_BOOT), buildClassic(EMBED_SANDBOXED)]);
  if (boot.style || !sandboxed.style) throw new Error('the embed bootstrap must have no stylesheet, the sandboxed bundle one');
  const faces = sandboxed.style.match(FONT_FACE)?.length ?? 0;
  if (faces !== 1) throw new Error(`the sandboxed stylesheet should declare the math font once, not ${faces} times`);
  return { boot: boot.script, script: sandboxed.script, style: sandboxed.style.replace(FONT_FACE, '') };
}

/**
 * The folder build's embed.html, for ordinary frames and for frames sandboxed without allow-same-origin alike (see
 * src/pages/embed-boot.ts): its module tags leave the page for the classic bootstrap's data attributes, which load
 * them as they were, or else the sandboxed bundle. Both classic builds start with the site's, to overlap it. The
 * stylesheets lose `crossorigin`, so that they load in either frame (same-origin, they load as before).
 */
function sandboxedEmbed(): Plugin {
  let files: Promise<SandboxedFiles> | undefined;
  return {
    name: 'quaternion-explainer:sandboxed-embed',
    apply: 'build',
    enforce: 'post',
    buildStart() {
      files = buildSandboxedFiles();
      // Awaited in generateBundle; a failure before it must not go unhandled.
      files.catch(() => undefined);
    },
    generateBundle: {
      order: 'post',
      async handler(_options, bundle) {
        const page = bundle[EMBED_PAGE];
        if (page?.type !== 'asset' || typeof page.source !== 'string') this.error(`${EMBED_PAGE} is missing`);
        const { boot, script, style } = await files!;
        const asset = (name: string, source: string): string => `./${this.getFileName(this.emitFile({ type: 'asset', name, source }))}`;
        const html = page.source;
        const entries = [...html.matchAll(MODULE_ENTRY)].map((m) => m[1]!);
        if (entries.length !== 1) this.error(`${EMBED_PAGE} should have one module entry, not ${entries.length}`);
        const attributes = {
          'data-module': entries[0]!,
          'data-modulepreload': [...html.matchAll(MODULE_PRELOAD)].map((m) => m[1]!).join(' '),
          'data-sandboxed-script': asset('embed-sandboxed.js', script),
          'data-sandboxed-style': asset('embed-sandboxed.css', style),
        };
        const tag = `<script defer src="${asset('embed-boot.js', boot)}"${Object.entries(attributes).map(([k, v]) => ` ${k}="${v}"`).join('')}></script>`;
        page.source = html
          .replace(MODULE_ENTRY, (m) => m.replace(/<script[^]*/, tag))
          .replace(MODULE_PRELOAD, '')
          .replace(/<link rel="stylesheet" crossorigin href=/g, '<link rel="stylesheet" href=');
      },
    },
  };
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
 * §6's two demos, the smallest part's, share §7's chunks (so do their questions): the three parts are then of a
 * size (13.5, 20.8 and 19.3 KB of models), and gzip packs §6 and §7 as one text 2.2 KB smaller than as two.
 */
export const DEMO_PARTS: Readonly<Record<string, string>> = {
  'axis-angle-matrix': 'algebra', 'triplet-modulus': 'algebra', 'ijk-table': 'algebra', 'hamilton-product': 'algebra', 'conjugate-norm-inverse': 'algebra',
  'why-sandwich': 'operator', 'rotate-vector': 'operator', 'double-cover': 'operator', 'matrix-form': 'operator', errata: 'operator',
  'circle-simulation': 'simulations-beyond', 'color-rotation': 'simulations-beyond',
  'gimbal-lock': 'simulations-beyond', interpolation: 'simulations-beyond', composition: 'simulations-beyond', hypersphere: 'simulations-beyond',
};
const DEMO_FILE = /[\\/]src[\\/]demos[\\/]([a-z-]+)[\\/]([\w.-]+)$/;
const CORE_CODE = /[\\/]src[\\/](math|tex|params)[\\/]|[\\/]src[\\/]demos[\\/](common[\\/]|contract\.ts$|registry\.ts$)|[\\/]src[\\/]ui[\\/]links\.ts$/;
// Not src/stage/snapshot.ts, which Save image and Copy image load at their first click.
const VIEW_CODE = /[\\/]node_modules[\\/]three[\\/]|[\\/]src[\\/]stage[\\/](?!snapshot\.ts$)/;
const QUESTION_SECTION = /[\\/]src[\\/]questions[\\/](s[1-7])\.ts$/;
/**
 * The questions' code by the same parts as the demos', each section's with the demos it sits beside: a part's
 * questions load with its first, and gzip packs them as one text better than as a file a section (measured: §1–§2's
 * 7.2 KB as two files, 6.7 KB as one; §3–§5's 7.5 KB as three, 6.4 KB as one).
 */
const QUESTION_PARTS: Readonly<Record<string, string>> = { s1: 'algebra', s2: 'algebra', s3: 'operator', s4: 'operator', s5: 'operator', s6: 'simulations-beyond', s7: 'simulations-beyond' };
const QUESTION_PROGRESS = /[\\/]src[\\/](ui[\\/]progress|questions[\\/]seed|pages[\\/]progress-summary)\.ts$/;
// Not src/questions/index.ts, which imports every part at once (the embed and instructors' pages use it), nor
// mistakes.ts and asks.ts, the mistakes and what each question asks in words, which only those pages show.
const QUESTION_CODE = /[\\/]src[\\/](questions[\\/](?!(index|mistakes|asks)\.)[\w-]+|ui[\\/]question[\w-]*|pages[\\/]questions-page)\.(ts|css)$/;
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
    // questions (questions-algebra …), the code they share with the page's question UI (questions), and the reader's
    // progress, which the article's contents show from the start (questions-progress).
    name: (id: string): string | null => {
      const section = QUESTION_SECTION.exec(id);
      if (section) return `questions-${QUESTION_PARTS[section[1]!]!}`;
      if (QUESTION_PROGRESS.test(id)) return 'questions-progress';
      return QUESTION_CODE.test(id) ? 'questions' : null;
    },
    includeDependenciesRecursively: false,
  },
  {
    // What every demo's model needs (the math, the typesetter, the parameters, the demos' shared words and forms)
    // in one chunk, and three.js with the stage in one more: gzip packs each far better as one text than as a dozen
    // small files (measured: 18.0 KB as ten files, 15.9 KB as one; 148.3 KB as seven, 146.7 KB as one). The demos'
    // registry and the pages' addresses (src/ui/links.ts) go with the core: every page that loads one loads the other
    // (0.2 KB less than as a chunk of their own).
    name: (id: string): string | null => (CORE_CODE.test(id) ? 'core' : VIEW_CODE.test(id) ? 'three' : null),
    includeDependenciesRecursively: false,
  },
];

/**
 * The groups above take modules without their dependencies (includeDependenciesRecursively: false), so a chunk can
 * need a module of a chunk that needs it back. Rolldown's strictExecutionOrder would make that safe by wrapping every
 * module in a function run at its first import, which cost 6.1 KB gzipped across the article's chunks (measured: the
 * article scrolled through, 283.6 → 277.5 KB with every demo and question). Without it a chunk's modules run when the chunk is evaluated, after
 * the chunks it imports, which is the order the source asks for as long as no two chunks import each other, directly
 * or round a loop (none of the grouped modules does anything but define when it runs, and their CSS loads with their
 * chunk either way). This stops the build if they ever do.
 */
function acyclicChunks(): Plugin {
  return {
    name: 'quaternion-explainer:acyclic-chunks',
    apply: 'build',
    generateBundle(_options, bundle) {
      const state = new Map<string, 'open' | 'done'>();
      const visit = (file: string, path: readonly string[]): void => {
        if (state.get(file) === 'done') return;
        if (state.get(file) === 'open') this.error(`chunks import each other, which needs strictExecutionOrder: ${[...path.slice(path.indexOf(file)), file].join(' → ')}`);
        state.set(file, 'open');
        const chunk = bundle[file];
        for (const next of chunk?.type === 'chunk' ? chunk.imports : []) visit(next, [...path, file]);
        state.set(file, 'done');
      };
      for (const file of Object.keys(bundle)) visit(file, []);
    },
  };
}

/**
 * One classic script (IIFE, every import() inlined) and its one stylesheet, the math font inside, all to be fetched
 * without CORS: the sandboxed embed (`--mode sandboxed`, which writes dist-sandboxed/ to look at) and the embed
 * bootstrap. The folder build makes both in memory (sandboxedEmbed above).
 */
function classicConfig(entry: string, write: boolean): UserConfig {
  return {
    root: src,
    base: './',
    publicDir: false,
    plugins: [],
    build: {
      outDir: resolve(import.meta.dirname, 'dist-sandboxed'),
      emptyOutDir: true,
      write,
      target: 'es2022',
      assetsInlineLimit: Number.MAX_SAFE_INTEGER,
      cssCodeSplit: false,
      modulePreload: false,
      // three.js's licence is in the folder build's licenses.txt, beside this script.
      license: false,
      // One file holds every demo and three.js: its weight is measured in tests/e2e/sandbox.spec.ts.
      chunkSizeWarningLimit: 2000,
      rolldownOptions: {
        input: entry,
        output: { format: 'iife', codeSplitting: false },
        // Vite passes import.meta.url to its preload helper at each import(); inlined, the helper has nothing to
        // preload and never reads it, so its emptiness here is harmless.
        onLog: (level, log, handler) => (log.code === 'EMPTY_IMPORT_META' ? undefined : handler(level, log)),
      },
    },
  };
}

export default defineConfig(({ mode }) => {
  if (mode === 'sandboxed') return classicConfig(EMBED_SANDBOXED, true);
  const single = mode === 'single';
  // QE_OUT_DIR lets several builds run side by side (each with its own E2E_DIST for the tests).
  const outDir = resolve(import.meta.dirname, process.env.QE_OUT_DIR ?? (single ? 'dist-single' : 'dist'));
  const pages = prerender(src);
  return {
    root: src,
    base: './',
    publicDir: single ? false : resolve(import.meta.dirname, 'public'),
    // A multi-page site: a missing file is a 404, never index.html (the single-page fallback).
    appType: 'mpa',
    plugins: [pages, previewHeaders(mode === 'csp'), ...(single ? singleFile(pages.api.render) : [licences(), sandboxedEmbed(), acyclicChunks()])],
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
        output: single ? { codeSplitting: false } : { codeSplitting: { groups: DEMO_GROUPS } },
      },
    },
    server: { host: '127.0.0.1' },
    // No CORS headers, as a plain static host sends none (preview's default allows localhost pages).
    preview: { host: '127.0.0.1', cors: false },
  };
});
