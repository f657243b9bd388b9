// Lint configuration: typescript-eslint's type-aware recommended rules over the whole repository.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const NO_HOST = {
  regex: '^(\\.\\./)+(ui|pages)/',
  message: 'A demo imports nothing from the host (src/ui) or the pages; DOM helpers are in src/dom, the typesetter in src/tex.',
};
const NO_OTHER_DEMO = {
  regex: '^\\.\\./(?!common/|\\.\\./)[^/]+/',
  message: "Move what demos share to src/demos/common/; a demo imports no other demo's folder.",
};

export default tseslint.config(
  { ignores: ['dist/**', 'dist-*/**', 'node_modules/**', 'test-results/**', 'test-results-*/**', 'playwright-report/**', '.cache/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  // Type-aware: the rules that need the types (a promise left floating, a method passed unbound, a value in a
  // template string that prints as "[object Object]", an assertion the types already make) read tsconfig.json's
  // program through the project service. The plain scripts (.js, .mjs) are not in that program.
  ...tseslint.configs.recommendedTypeChecked.map((config) => ({ ...config, files: ['**/*.ts'] })),
  { files: ['**/*.ts'], languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } } },
  { files: ['**/*.js', '**/*.mjs'], ...tseslint.configs.disableTypeChecked },
  {
    languageOptions: {
      globals: { ...globals.browser, ...globals.node },
    },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      'no-restricted-properties': [
        'error',
        { property: 'innerHTML', message: 'Build DOM nodes; never insert strings as HTML (URL and postMessage values must not reach markup).' },
        { property: 'outerHTML', message: 'Build DOM nodes instead.' },
      ],
    },
  },
  {
    // Small named functions: a factory that grows past this is split into parts with names (issue 17).
    files: ['src/**/*.ts'],
    rules: { 'max-lines-per-function': ['error', { max: 120, skipBlankLines: true, skipComments: true }] },
  },
  // The layers import downwards only (docs/architecture.md): pages → ui → demos → stage, params → math;
  // dom and tex sit under ui and the demos' panels and import no layer of the site.
  {
    files: ['src/math/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: ['three', 'three/*', '../*', '!../math/*'] }],
      'no-restricted-globals': ['error', 'document', 'window'],
    },
  },
  {
    files: ['src/dom/**/*.ts', 'src/tex/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: [{ regex: '^\\.\\./(?!dom/|tex/)', message: 'dom and tex are the lowest UI layer: they import no other folder of the site.' }] }] },
  },
  // The questions (issue 18) are read and checked by the mathematics alone: no DOM, no three.js, no host.
  {
    files: ['src/questions/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*'], message: 'a question is checked by src/math alone.' },
            { regex: '^(\\.\\./)+(ui|pages|stage|dom|tex)/', message: 'a question is checked by src/math alone.' },
          ],
        },
      ],
      'no-restricted-globals': ['error', 'document', 'window'],
    },
  },
  {
    files: ['src/params/**/*.ts', 'src/stage/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ regex: '^(\\.\\./)+(ui|demos|pages)/', message: 'params and stage sit below the demos and the host: they import neither.' }] },
      ],
    },
  },
  // A demo imports nothing from the host (src/ui) or the pages (DOM helpers are in src/dom, the typesetter in
  // src/tex), and no other demo's folder: what two demos share lives in src/demos/common/.
  {
    files: ['src/demos/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: [NO_HOST] }] },
  },
  {
    files: ['src/demos/*/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: [NO_HOST, NO_OTHER_DEMO] }] },
  },
  // A demo's model (index.ts) is data and computation, so that Node imports the registry as it is: its
  // panel, its view and its styles load lazily (loadPanel, loadView, loadStyles), never statically.
  {
    files: ['src/demos/*/index.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            NO_HOST,
            NO_OTHER_DEMO,
            { regex: '\\.css$', message: "A demo's model imports no styles: its panel module does (or loadStyles, for a demo without a panel)." },
            { regex: '^\\./(panel|steps|view|styles)\\.ts$', message: "A demo's model loads its panel, view and styles lazily (loadPanel, loadView, loadStyles)." },
            { regex: '^(\\.\\./)+(dom|tex)/', message: "A demo's model has no DOM code: DOM helpers and the typesetter belong to its panel." },
            { group: ['three', 'three/*'], message: "A demo's model computes with src/math; three.js belongs to its view." },
          ],
        },
      ],
    },
  },
  // A demo's outputs-doc.ts (what each field of its outputs means) is read by the build alone (scripts/prerender.ts),
  // for the instructors' page: a page that imported it would carry every sentence in the demos' chunks.
  {
    files: ['src/**/*.ts'],
    rules: {
      'no-restricted-syntax': [
        'error',
        {
          selector: ':matches(ImportDeclaration, ImportExpression, ExportAllDeclaration, ExportNamedDeclaration)[source.value=/outputs-doc(\\.ts)?$/]',
          message: "A demo's outputs-doc.ts is read by the build alone (scripts/prerender.ts), never by a page.",
        },
      ],
    },
  },
);
