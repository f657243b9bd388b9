// Build-time prerendering for the HTML pages, as a Vite plugin: expands
//   <!-- include article/s4-rotation.html -->   (a file under src/)
// and typesets TeX as MathML with the site's own typesetter (src/tex/index.ts, the one the live
// equations use), so that the article reads, equations included, before any script:
//   \( … \) inline,   \[ … \] display (wrapped in a box that scrolls sideways on narrow screens,
//   with its \tag{n} number beside it). Inside TeX, write &lt; &gt; &amp; for < > &.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import type { Plugin } from 'vite';
import { parseTex, toMarkup } from '../src/tex/index.ts';

const INCLUDE = /<!--\s*include\s+([\w./-]+)\s*-->/g;

function decodeEntities(s: string): string {
  return s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&amp;/g, '&');
}

export function expandIncludes(html: string, root: string, seen: string[] = []): { html: string; files: string[] } {
  const files: string[] = [];
  const out = html.replace(INCLUDE, (_m, rel: string) => {
    const file = resolve(root, rel);
    if (seen.includes(file)) throw new Error(`prerender: include cycle through ${rel}`);
    files.push(file);
    const inner = expandIncludes(readFileSync(file, 'utf8'), dirname(file), [...seen, file]);
    files.push(...inner.files);
    return inner.html;
  });
  return { html: out, files };
}

/** One equation as MathML markup; throws on TeX outside the typesetter's subset. */
function typesetOne(tex: string, display: boolean): string {
  const { root, errors, tag } = parseTex(tex, display);
  if (errors.length) throw new Error(`prerender: ${errors.join('; ')} in ${JSON.stringify(tex)}`);
  const math = toMarkup(root);
  if (!display) return math;
  return tag === undefined ? `<div class="eq">${math}</div>` : `<div class="eq eq--tagged">${math}<span class="eq-tag">(${tag})</span></div>`;
}

/**
 * Replaces each \( … \) and \[ … \] outside <script>, <style>, <code> and <pre> by what `f`
 * makes of its TeX (entities decoded) and whether it is a display equation.
 */
export function replaceTex(html: string, f: (tex: string, display: boolean) => string): string {
  const parts = html.split(/(<script[\s\S]*?<\/script>|<style[\s\S]*?<\/style>|<pre[\s\S]*?<\/pre>|<code[\s\S]*?<\/code>)/);
  return parts
    .map((part, i) => {
      if (i % 2 === 1) return part;
      return part
        .replace(/\\\[([\s\S]+?)\\\]/g, (_m, tex: string) => f(decodeEntities(tex.trim()), true))
        .replace(/\\\(([\s\S]+?)\\\)/g, (_m, tex: string) => f(decodeEntities(tex.trim()), false));
    })
    .join('');
}

/** Typesets the page's TeX. Throws on a TeX error. */
export function typesetTex(html: string): string {
  return replaceTex(html, typesetOne);
}

export function prerender(srcRoot: string): Plugin {
  let watched: string[] = [];
  return {
    name: 'quaternion-explainer:prerender',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        const { html: expanded, files } = expandIncludes(html, srcRoot);
        watched = files;
        return typesetTex(expanded);
      },
    },
    configureServer(server) {
      server.watcher.add(join(srcRoot, 'article'));
      server.watcher.on('change', (file) => {
        if (watched.includes(file) || file.startsWith(join(srcRoot, 'article'))) server.ws.send({ type: 'full-reload' });
      });
    },
  };
}
