// A build plugin for vite.config.ts: the demo deck (src/deck) with reveal.js built from the modular
// sources it ships (node_modules/reveal.js/js, of which dist/reveal.mjs is the bundle), less what
// the deck never reaches. Its slides (index.html) and config (reveal-config.ts) have no auto-animate,
// auto-slide, plugins, speaker notes, media, slide backgrounds, preview links or shuffle. What a
// lecturer uses stays whole: slides and fragments, the keys (G jumps to a slide), the URL hash, the
// overview, the help and pause overlays, fullscreen, the controls, progress bar and slide number,
// touch, the print view (?print-pdf, for handouts) and the scroll view a phone gets. A stubbed part, reached after all, throws
// an error that names this file. The dev server and the reveal.js plugin build (vite.reveal.config.ts,
// which does not bundle reveal.js) are untouched. tests/build/reveal-trim.test.ts checks every edit
// against the installed reveal.js; tests/browser/deck-built.test.ts runs the built deck.
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import type { Plugin } from 'vite';
import { replaceExactly } from './vite-exact-edit.ts';

const NOTE = 'is trimmed from the demo deck (vite-reveal-trim.ts)';

/** The statement that throws for a trimmed feature. */
const TRIMMED = (feature: string) => `throw new Error(${JSON.stringify(`reveal.js: ${feature} ${NOTE}`)})`;

/** The folder of reveal.js's modular sources. */
export const REVEAL_SOURCES = join(dirname(createRequire(import.meta.url).resolve('reveal.js')), '../js');

/** The module that stands in for the stubbed controllers (and fitty, the r-fit-text library). */
const STUBS_ID = 'virtual:qlab-reveal-stubs';

/**
 * A controller of js/reveal.js replaced by a stand-in class: `variable` is the name reveal.js gives
 * its instance, `methods` the stand-in's method bodies, one for each method reveal.js calls on it.
 */
interface StubbedController {
  readonly file: string;
  readonly name: string;
  readonly variable: string;
  readonly methods: Readonly<Record<string, string>>;
}

export const STUBBED_CONTROLLERS: readonly StubbedController[] = [
  {
    // Only between slides that both have data-auto-animate; the deck's have none.
    file: 'autoanimate',
    name: 'AutoAnimate',
    variable: 'autoAnimate',
    methods: { reset: '', run: TRIMMED('auto-animate') },
  },
  {
    // Speaker notes: the deck has none (no data-notes, aside.notes, showNotes or notes plugin).
    file: 'notes',
    name: 'Notes',
    variable: 'notes',
    methods: {
      render: '',
      // showNotes can come from the URL (reveal reads its options from the query): ignored.
      configure: '',
      update: '',
      updateVisibility: '',
      isSpeakerNotesWindow: 'return !!window.location.search.match(/receiver/gi);',
      getSlideNotes: TRIMMED('speaker notes'),
      destroy: '',
    },
  },
  {
    // The deck registers no plugins and loads no dependencies.
    file: 'plugins',
    name: 'Plugins',
    variable: 'plugins',
    methods: {
      load: `if (arguments[0].length > 0 || arguments[1].length > 0) ${TRIMMED('loading plugins')}; return Promise.resolve();`,
      registerPlugin: TRIMMED('registering plugins'),
      hasPlugin: 'return false;',
      getPlugin: 'return undefined;',
      getRegisteredPlugins: 'return {};',
      destroy: '',
    },
  },
  {
    // For a deck that fills the page (not `embedded`) reveal's Focus keeps the deck focused for
    // good: `.focused` on the deck, isFocused() true.
    file: 'focus',
    name: 'Focus',
    variable: 'focus',
    methods: {
      // ?embedded=true in the URL: the deck still fills the page, so it stays focused.
      configure: `this.Reveal.getRevealElement().classList.add('focused');`,
      bind: '',
      unbind: '',
      focus: '',
      isFocused: 'return true;',
      destroy: `this.Reveal.getRevealElement().classList.remove('focused');`,
    },
  },
];

/**
 * Playback, the pie of auto-slide, exists only when the deck slides by itself (autoSlide); only the
 * URL can ask for it here (?autoSlide=…), and the deck does not slide, so there is nothing to show.
 */
const PLAYBACK_STUB = `export class Playback { destroy() {} on() {} setPlaying() {} }`;

/** fitty sizes `.r-fit-text` elements; the deck has none (and reveal's bundled copy of fitty goes). */
const FITTY_STUB = `export function fitty() { ${TRIMMED('r-fit-text')}; }`;

/** The stand-ins' module, as the plugin serves it. */
export function revealStubs(): string {
  const classes = STUBBED_CONTROLLERS.map(({ name, methods }) => {
    const body = Object.entries(methods)
      .map(([method, code]) => `  ${method}() { ${code} }`)
      .join('\n');
    return `export class ${name} {\n  constructor(Reveal) { this.Reveal = Reveal; }\n${body}\n}`;
  });
  return [...classes, PLAYBACK_STUB, FITTY_STUB].join('\n');
}

/** One exact edit: `find` must occur `count` times in `file`, or reveal.js changed and the build fails. */
const replaceInReveal = (code: string, find: string, replace: string, file: string, count = 1) =>
  replaceExactly(code, find, replace, { trim: 'vite-reveal-trim', file, library: 'reveal.js' }, count);

/**
 * js/reveal.js with the stubbed controllers imported from the stand-ins, after checking that
 * every method it calls on one of them is one the stand-in has.
 */
function trimCore(code: string): string {
  for (const { variable, methods } of STUBBED_CONTROLLERS) {
    const called = new Set([...code.matchAll(new RegExp(`\\b${variable}\\.(\\w+)`, 'g'))].map((m) => m[1]!));
    const missing = [...called].filter((method) => !(method in methods));
    if (called.size === 0 || missing.length > 0) {
      throw new Error(
        `vite-reveal-trim: js/reveal.js calls ${variable}.${missing.join(', ') || '(nothing)'}, which the stand-in lacks; reveal.js changed`,
      );
    }
  }
  const imports: [string, string][] = [
    ...STUBBED_CONTROLLERS.map(({ file, name }): [string, string] => [
      `import ${name} from './controllers/${file}'\n`,
      `import { ${name} } from '${STUBS_ID}'\n`,
    ]),
    [`import Playback from './components/playback'\n`, `import { Playback } from '${STUBS_ID}'\n`],
  ];
  const stubbed = imports.reduce(
    (text, [find, replace]) => replaceInReveal(text, find, replace, 'js/reveal.js'),
    code,
  );
  // shuffle only runs with config.shuffle, which only the URL can set here (?shuffle=true): the
  // slides keep their order. So with ?autoSlide=…: the deck does not slide by itself.
  const unshuffled = stubMethod(
    stubbed,
    'js/reveal.js',
    '\tfunction shuffle( slides = getHorizontalSlides() ) {',
    '',
  );
  // Without data-autoslide there is nothing to cue (the timer is only cancelled).
  return stubMethod(
    unshuffled,
    'js/reveal.js',
    '\tfunction cueAutoSlide() {',
    `cancelAutoSlide(); if( dom.slides.querySelector( '[data-autoslide]' ) ) ${TRIMMED('auto-slide')};`,
  );
}

/**
 * Replaces the body of the method whose first line is `head` (once in the file) by `body`, up to
 * the first line after it that is `close`; blank lines stand in for the rest, so that the source
 * map still holds line by line.
 */
function stubMethod(code: string, file: string, head: string, body: string, close = '\t}'): string {
  const lines = code.split('\n');
  const at = lines.flatMap((line, i) => (line === head ? [i] : []));
  const end = at.length === 1 ? lines.indexOf(close, at[0]) : -1;
  if (at.length !== 1 || end < 0 || !head.endsWith('{')) {
    throw new Error(
      `vite-reveal-trim: expected 1× \`${head.trim()}\` ending in \`${close.trim()}\` in ${file}, found ${at.length}; reveal.js changed`,
    );
  }
  const start = at[0]!;
  lines.splice(
    start,
    end - start + 1,
    `${head} ${body} ${close.trim()}`,
    ...Array<string>(end - start).fill(''),
  );
  return lines.join('\n');
}

/**
 * Replaces the lines from the one that is `from` (once in the file) up to, without, the next one
 * that is `to` by the one line `replace` (and blank lines), after checking that the region holds
 * exactly the lines matching `heads` that it held when this was written.
 */
function stubLines(
  code: string,
  file: string,
  edit: {
    /** the one line that the region follows (default: none) */
    readonly after?: string;
    readonly from: string;
    readonly to: string;
    readonly heads: RegExp;
    readonly expected: readonly string[];
    readonly replace: string;
  },
): string {
  const lines = code.split('\n');
  const anchor = edit.after === undefined ? 0 : lines.indexOf(edit.after);
  const at = lines.flatMap((line, i) => (line === edit.from && i > anchor ? [i] : []));
  const start = anchor < 0 ? -1 : (at[0] ?? -1);
  const end = start < 0 ? -1 : lines.indexOf(edit.to, start);
  const heads = end < 0 ? [] : lines.slice(start, end).filter((line) => edit.heads.test(line));
  if (start < 0 || end < 0 || heads.map((h) => h.trim()).join('\n') !== edit.expected.join('\n')) {
    throw new Error(
      `vite-reveal-trim: \`${edit.from.trim()}\` … \`${edit.to.trim()}\` in ${file} is not as expected (${heads.map((h) => h.trim()).join(' | ')}); reveal.js changed`,
    );
  }
  lines.splice(start, end - start, edit.replace, ...Array<string>(end - start - 1).fill(''));
  return lines.join('\n');
}

const MEDIA = 'video, audio and their autoplay';
const VIDEO_PLAYERS = 'iframe[src*="youtube.com/embed/"], iframe[src*="player.vimeo.com/"]';

/**
 * js/controllers/slidecontent.js without fitty and without media: the deck's slides hold no video,
 * audio or background image, video or iframe (its embeds are iframes with a src, which reveal
 * starts, stops and keeps from taking the focus as before).
 */
function trimSlideContent(code: string): string {
  const file = 'js/controllers/slidecontent.js';
  let out = replaceInReveal(
    code,
    `import fitty from 'fitty';\n`,
    `import { fitty } from '${STUBS_ID}';\n`,
    file,
  );
  out = stubLines(out, file, {
    from: '\t\t\t\t// Images',
    to: '\t\t\t// Start loading preloadable iframes',
    heads: /^\t\t\t\t(?:\} )?(?:else )?if ?\(/,
    expected: [
      'if( backgroundImage ) {',
      'else if ( backgroundVideo ) {',
      'else if( backgroundIframe && options.excludeIframes !== true ) {',
    ],
    replace: `\t\t\t\tif( backgroundImage || backgroundVideo || backgroundIframe ) ${TRIMMED('a slide background image, video or iframe')}; }`,
  });
  out = stubLines(out, file, {
    after: '\tstartEmbeddedContent( element ) {',
    from: '\t\t\t// HTML5 media elements',
    to: "\t\t\t// Don't play iframe content in the speaker view since we can't",
    heads: /^\t\t\tqueryAll\(/,
    expected: ["queryAll( element, 'video, audio' ).forEach( el => {"],
    replace: `\t\t\tif( queryAll( element, 'video, audio' ).length > 0 ) ${TRIMMED(MEDIA)};`,
  });
  out = stubLines(out, file, {
    after: '\tstopEmbeddedContent( element, options = {} ) {',
    from: '\t\t\t// HTML5 media elements',
    to: '\t\t\t// Generic postMessage API for non-lazy loaded iframes',
    heads: /^\t\t\tqueryAll\(/,
    expected: ["queryAll( element, 'video, audio' ).forEach( el => {"],
    replace: `\t\t\tif( queryAll( element, 'video, audio' ).length > 0 ) ${TRIMMED(MEDIA)};`,
  });
  out = stubLines(out, file, {
    after: '\tstopEmbeddedContent( element, options = {} ) {',
    from: '\t\t\t// YouTube postMessage API',
    to: '\t\t\tif( options.unloadIframes === true ) {',
    heads: /^\t\t\tqueryAll\(/,
    expected: [
      'queryAll( element, \'iframe[src*="youtube.com/embed/"]\' ).forEach( el => {',
      'queryAll( element, \'iframe[src*="player.vimeo.com/"]\' ).forEach( el => {',
    ],
    replace: `\t\t\tif( queryAll( element, ${JSON.stringify(VIDEO_PLAYERS)} ).length > 0 ) ${TRIMMED('YouTube and Vimeo players')};`,
  });
  out = stubLines(out, file, {
    after: '\tload( slide, options = {} ) {',
    from: '\t\t// Media elements with <source> children',
    to: '\t\t// Show the corresponding background element',
    heads: /^\t\tqueryAll\(/,
    expected: ["queryAll( slide, 'video, audio' ).forEach( media => {"],
    replace: `\t\tif( queryAll( slide, 'video, audio' ).length > 0 ) ${TRIMMED(MEDIA)};`,
  });
  // YouTube and Vimeo frames get their API parameters here; the deck's frames are its own.
  const players = VIDEO_PLAYERS.replace(/iframe\[src(\*="[^"]+")\]/g, 'iframe[src$1], iframe[data-src$1]');
  out = stubMethod(
    out,
    file,
    '\tformatEmbeddedContent() {',
    `if( queryAll( this.Reveal.getSlidesElement(), ${JSON.stringify(players)} ).length > 0 ) ${TRIMMED('YouTube and Vimeo players')};`,
  );
  // Only media reach these; the play button is made for them (clearMediaPlaybackErrors allows none).
  out = stubMethod(out, file, '\trenderMediaPlayButton() {', '');
  for (const head of [
    '\tensureMobileMediaPlaying( event ) {',
    '\tstartEmbeddedMedia( event ) {',
    '\tplayMediaElement( mediaElement ) {',
    '\tshowPlayOrUnmuteButton() {',
    '\tonAudioPlaybackNotAllowed( target ) {',
    '\tonVideoPlaybackNotAllowed( target ) {',
    '\tonMutedVideoPlaybackNotAllowed( target ) {',
  ])
    out = stubMethod(out, file, head, `${TRIMMED(MEDIA)};`);
  return out;
}

/** js/controllers/overlay.js without the lightboxes of data-preview-link (the help overlay stays). */
function trimOverlay(code: string): string {
  const file = 'js/controllers/overlay.js';
  // update() listens for clicks only when a slide has a preview trigger; the deck's have none.
  const heads = [
    '\tpreviewIframe( url ) {',
    '\tpreviewMedia( url, mediaType, fitMode ) {',
    '\tonSlidesClicked( event ) {',
  ];
  return heads.reduce(
    (text, head) => stubMethod(text, file, head, `${TRIMMED('the preview lightbox')};`),
    code,
  );
}

/**
 * js/controllers/backgrounds.js without slide backgrounds and the parallax background: no slide of
 * the deck has a data-background… attribute, so each slide's background element stays as created,
 * transparent (the theme's), which gives no contrast class either.
 */
function trimBackgrounds(code: string): string {
  const file = 'js/controllers/backgrounds.js';
  const backgrounds = TRIMMED('slide backgrounds (data-background…)');
  const stubs: [string, string][] = [
    [
      '\tsync( slide ) {',
      `if( slide.getAttributeNames().some( name => /^data-(background|preload)/.test( name ) ) ) ${backgrounds};`,
    ],
    ['\tgetContrastClass( slide ) {', `${backgrounds};`],
    [
      '\tupdateParallax() {',
      `if( this.Reveal.getConfig().parallaxBackgroundImage ) ${TRIMMED('the parallax background')};`,
    ],
  ];
  return stubs.reduce((text, [head, body]) => stubMethod(text, file, head, body), code);
}

/** js/controllers/scrollview.js without the scroll triggers of auto-animate steps (there are none). */
function trimScrollView(code: string): string {
  return stubMethod(
    code,
    'js/controllers/scrollview.js',
    '\tcreateAutoAnimateTriggersForPage( page ) {',
    `${TRIMMED('auto-animate')};`,
  );
}

/** The edits by file of reveal.js's sources (relative to js/). */
const TRIMS: Readonly<Record<string, (code: string) => string>> = {
  'reveal.js': trimCore,
  'controllers/slidecontent.js': trimSlideContent,
  'controllers/overlay.js': trimOverlay,
  'controllers/backgrounds.js': trimBackgrounds,
  'controllers/scrollview.js': trimScrollView,
};

/** The source files of reveal.js (relative to js/) that the trim edits. */
export const TRIMMED_FILES: readonly string[] = Object.keys(TRIMS);

/** A source file of reveal.js (`file` relative to js/), trimmed; any other file unchanged. */
export function trimReveal(code: string, file: string): string {
  return TRIMS[file]?.(code) ?? code;
}

/** The plugin: the deck's `reveal.js` from the trimmed sources, in the production build only. */
export function revealTrim(): Plugin {
  return {
    name: 'qlab:reveal-trim',
    apply: 'build',
    enforce: 'pre',
    resolveId(source, importer) {
      if (source === STUBS_ID) return `\0${STUBS_ID}`;
      // The deck's own import; the reveal.js plugin's build does not bundle reveal.js.
      if (source === 'reveal.js' && importer?.includes('/src/deck/')) return join(REVEAL_SOURCES, 'index.ts');
      return null;
    },
    load(id) {
      return id === `\0${STUBS_ID}` ? revealStubs() : null;
    },
    transform(code, id) {
      const path = id.split('?')[0]!;
      if (!path.startsWith(`${REVEAL_SOURCES}/`)) return null;
      const file = path.slice(REVEAL_SOURCES.length + 1);
      return file in TRIMS ? { code: trimReveal(code, file), map: null } : null;
    },
  };
}
