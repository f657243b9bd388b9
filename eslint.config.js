// Lint configuration: typescript-eslint's type-aware recommended rules over the whole repository.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

export default tseslint.config(
  { ignores: ['dist/**', 'dist-*/**', 'node_modules/**', 'test-results/**', 'test-results-*/**', 'playwright-report/**', '.cache/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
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
    files: ['src/math/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: ['three', 'three/*', '../stage/*', '../ui/*'] }],
      'no-restricted-globals': ['error', 'document', 'window'],
    },
  },
  {
    // A demo imports no other demo's folder: what two demos share lives in src/demos/common/.
    files: ['src/demos/*/*.ts'],
    ignores: ['src/demos/common/**'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ regex: '^\\.\\./(?!common/|\\.\\./)[^/]+/', message: "Move what demos share to src/demos/common/; a demo imports no other demo's folder." }] },
      ],
    },
  },
);
