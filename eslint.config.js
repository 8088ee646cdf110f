// ESLint flat config: typescript-eslint's recommended rules everywhere, its type-checked rules for
// src/, and the layers of src/ (README "Layout") as lint errors.
import path from 'node:path';
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

/**
 * Which folders of src/ each folder may import from (besides itself). A file belongs to the deepest
 * folder listed here that contains it. Imports point downwards only, so the graph has no cycle; the
 * layers above the language see it only through src/symbolic/index.ts.
 */
export const LAYERS = {
  math: [],
  algebra: [],
  i18n: [],
  'i18n/chapters': ['i18n'],
  'symbolic/parse': ['i18n'],
  'symbolic/evaluate': ['symbolic/parse', 'algebra', 'i18n'],
  'symbolic/display': ['symbolic/parse', 'symbolic/evaluate', 'algebra'],
  'symbolic/derive': ['symbolic/parse', 'symbolic/evaluate', 'symbolic/display', 'algebra', 'i18n'],
  'symbolic/functions': [
    'symbolic/parse',
    'symbolic/evaluate',
    'symbolic/display',
    'symbolic/derive',
    'algebra',
    'i18n',
  ],
  'symbolic/check': [
    'symbolic/parse',
    'symbolic/evaluate',
    'symbolic/display',
    'symbolic/derive',
    'symbolic/functions',
    'algebra',
    'i18n',
  ],
  symbolic: [
    'symbolic/check',
    'symbolic/parse',
    'symbolic/evaluate',
    'symbolic/display',
    'symbolic/derive',
    'symbolic/functions',
    'algebra',
    'i18n',
  ],
  paper: ['symbolic', 'algebra', 'i18n'],
  render: ['symbolic', 'algebra', 'i18n'],
  scene: ['math', 'i18n'],
  // the parser's input limit only: the plugin bundle must not pull in the engine
  embed: ['symbolic/parse'],
  export: ['render', 'symbolic', 'i18n'],
  deck: ['embed', 'i18n', 'ui'],
  cli: ['symbolic', 'render', 'paper', 'i18n'],
  // the UI's shared parts at its root, the views above them, the shell (which view a URL opens) on top
  ui: ['math', 'algebra', 'i18n', 'i18n/chapters', 'symbolic', 'paper', 'render', 'scene', 'embed', 'export'],
  // the engine worker and the jobs it runs (calculate, check), with its latest-wins client: pure
  // work below the views that use it
  'ui/engine': ['symbolic', 'render', 'algebra', 'i18n'],
  'ui/views': [
    'ui',
    'math',
    'algebra',
    'i18n',
    'i18n/chapters',
    'symbolic',
    'paper',
    'render',
    'scene',
    'embed',
    'export',
  ],
  'ui/calculator': [
    'ui',
    'ui/engine',
    'ui/views',
    'math',
    'algebra',
    'i18n',
    'i18n/chapters',
    'symbolic',
    'paper',
    'render',
    'scene',
    'embed',
    'export',
  ],
  'ui/chapters': [
    'ui',
    'ui/calculator',
    'math',
    'algebra',
    'i18n',
    'i18n/chapters',
    'symbolic',
    'paper',
    'render',
    'scene',
    'embed',
    'export',
  ],
  // "Check my working": the calculator's typesetting limits below it, opened by links only
  'ui/check': [
    'ui',
    'ui/engine',
    'ui/calculator',
    'math',
    'algebra',
    'i18n',
    'i18n/chapters',
    'symbolic',
    'paper',
    'render',
    'scene',
    'embed',
    'export',
  ],
  'ui/shell': [
    'ui',
    'ui/engine',
    'ui/views',
    'ui/calculator',
    'ui/chapters',
    'ui/check',
    'math',
    'algebra',
    'i18n',
    'i18n/chapters',
    'symbolic',
    'paper',
    'render',
    'scene',
    'embed',
    'export',
  ],
  '.': ['ui/shell', 'ui', 'cli'],
};

const SRC = path.resolve(import.meta.dirname, 'src');

/** The layer of a folder inside src/ ('symbolic/parse'), or null outside src/. */
function layerOf(folder) {
  const rel = path.relative(SRC, folder).split(path.sep).join('/');
  if (rel.startsWith('..') || path.isAbsolute(rel)) return null;
  const parts = rel === '' ? [] : rel.split('/');
  for (let n = parts.length; n > 0; n--) {
    const key = parts.slice(0, n).join('/');
    if (key in LAYERS) return key;
  }
  return '.';
}

const layersRule = {
  meta: {
    type: 'problem',
    schema: [],
    messages: { upward: "'{{from}}' may not import from '{{to}}' (see LAYERS)" },
  },
  create(context) {
    const from = layerOf(path.dirname(context.filename));
    if (from === null) return {};
    const check = (source) => {
      if (typeof source?.value !== 'string' || !source.value.startsWith('.')) return;
      const target = path.resolve(path.dirname(context.filename), source.value);
      // a specifier names a file (./x, ./x.css) or a folder's index (../symbolic)
      const folder = /\.[a-z]+$/.test(target) || !isFolderKey(target) ? path.dirname(target) : target;
      const to = layerOf(folder);
      if (to === null || to === from || LAYERS[from].includes(to)) return;
      context.report({ node: source, messageId: 'upward', data: { from, to } });
    };
    return {
      ImportDeclaration: (node) => check(node.source),
      ExportNamedDeclaration: (node) => check(node.source),
      ExportAllDeclaration: (node) => check(node.source),
      ImportExpression: (node) => check(node.source),
    };
  },
};

/** Whether an import target without extension is a layer folder itself (`../symbolic` → its index). */
function isFolderKey(target) {
  const rel = path.relative(SRC, target).split(path.sep).join('/');
  return rel in LAYERS;
}

const DOM_GLOBALS = [
  'window',
  'document',
  'navigator',
  'localStorage',
  'sessionStorage',
  'location',
  'HTMLElement',
];
const noDom = DOM_GLOBALS.map((name) => ({
  name,
  message: 'This layer is pure: no DOM here (pass values in).',
}));
const onlyIn = (pkg, where) => ({ regex: `^${pkg}(/|$)`, message: `${pkg} is imported only in ${where}.` });

export default tseslint.config(
  { ignores: ['dist/', 'coverage/', 'test-artifacts/', 'node_modules/'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    plugins: { local: { rules: { layers: layersRule } } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      eqeqeq: ['error', 'always'],
      'no-restricted-properties': [
        'error',
        ...['innerHTML', 'outerHTML', 'insertAdjacentHTML'].map((property) => ({
          property,
          message: 'Use textContent or DOM APIs; never markup from strings.',
        })),
        { object: 'document', property: 'write', message: 'Use DOM APIs.' },
        { object: 'document', property: 'writeln', message: 'Use DOM APIs.' },
      ],
    },
  },
  {
    files: ['src/**/*.ts'],
    extends: [tseslint.configs.recommendedTypeCheckedOnly],
    languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } },
    rules: {
      'local/layers': 'error',
      'max-lines-per-function': ['error', { max: 120 }],
    },
  },
  {
    files: ['src/**/*.ts'],
    ignores: ['src/scene/**', 'src/render/**', 'src/export/**'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [onlyIn('three', 'src/scene'), onlyIn('katex', 'src/render and src/export')] },
      ],
    },
  },
  {
    files: ['src/render/**/*.ts', 'src/export/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: [onlyIn('three', 'src/scene')] }] },
  },
  {
    files: ['src/scene/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [onlyIn('katex', 'src/render and src/export')] }],
    },
  },
  {
    files: ['src/math/**/*.ts', 'src/algebra/**/*.ts', 'src/symbolic/**/*.ts', 'src/paper/**/*.ts'],
    rules: { 'no-restricted-globals': ['error', ...noDom] },
  },
);
