// The site's one typesetter: the part of TeX that the article and the demos' readouts write,
// turned into MathML, which the browser lays out itself with the bundled math font (a subset of
// Latin Modern Math, whose MATH table places scripts, fractions and radicals). The article's fixed
// equations go through it at build time (scripts/prerender.ts, with toMarkup), the live ones on
// every slider move (renderTex): a converter for this subset is a few kilobytes of script.
//
// It is a small compiler, one module a stage:
//   tokenize.ts   TeX → tokens, and the cursor the parser reads them with
//   parse.ts      tokens → a tree of plain objects (tree.ts; parseTex, testable without a DOM)
//   commands.ts   the commands the subset has, a table with one entry each, and their symbols
//   render.ts     the tree → MathML markup (toMarkup), or elements built with createElementNS (renderTex)
// The TeX source is kept in an <annotation>, for copying and for tests. Anything outside the subset
// (an unknown command or environment, an optional [argument], unbalanced braces) is shown as an
// <merror> and listed in `errors`: the build fails on one in the article, and a unit test runs
// every demo's readouts through it, so the subset is proved enough.

export type { MathNode } from './tree.ts';
export { parseTex, type ParsedTex } from './parse.ts';
export { renderInlineText, renderTex, toMarkup } from './render.ts';
