// vite-reveal-trim.ts on the installed reveal.js: every edit still applies and fails loudly when its
// snippet is gone, the stand-ins answer every call reveal.js makes and throw where a trimmed feature
// is reached, the demo deck asks for none of what is trimmed, and the built deck chunk no longer
// holds it.
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { build, type Rolldown } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DECK_CONFIG } from '../../src/deck/reveal-config';
import {
  REVEAL_SOURCES,
  STUBBED_CONTROLLERS,
  TRIMMED_FILES,
  revealStubs,
  trimReveal,
} from '../../vite-reveal-trim';
import { importTransformed, type TransformedModule } from './transformed-module';

const original = (file: string) => readFileSync(join(REVEAL_SOURCES, file), 'utf8');

describe('vite-reveal-trim on the installed reveal.js', () => {
  it('edits every file it names, keeping their lines where they were', () => {
    for (const file of TRIMMED_FILES) {
      const code = original(file);
      const trimmed = trimReveal(code, file);
      expect(trimmed, file).not.toBe(code);
      // Line for line, so that reveal's source map still holds.
      expect(trimmed.split('\n').length, file).toBe(code.split('\n').length);
    }
    const core = trimReveal(original('reveal.js'), 'reveal.js');
    for (const { file } of STUBBED_CONTROLLERS) expect(core).not.toContain(`./controllers/${file}'`);
    expect(core).not.toContain("'./components/playback'");
    expect(trimReveal(original('controllers/slidecontent.js'), 'controllers/slidecontent.js')).not.toContain(
      "from 'fitty'",
    );
  });

  it('fails loudly when a snippet it edits is gone', () => {
    const core = original('reveal.js');
    expect(() => trimReveal(core.replace('autoAnimate.reset()', 'autoAnimate.clear()'), 'reveal.js')).toThrow(
      /calls autoAnimate\.clear, which the stand-in lacks; reveal\.js changed/,
    );
    expect(() =>
      trimReveal(core.replace("'./controllers/autoanimate'", "'./controllers/auto-animate'"), 'reveal.js'),
    ).toThrow(/expected 1× `import AutoAnimate from .*reveal\.js changed/);
    const content = original('controllers/slidecontent.js');
    expect(() =>
      trimReveal(
        content.replace('else if ( backgroundVideo ) {', 'else if( backgroundVideo ) {'),
        'controllers/slidecontent.js',
      ),
    ).toThrow(/`\/\/ Images` … .* is not as expected .*reveal\.js changed/);
    const overlay = original('controllers/overlay.js').replace(
      '\tpreviewIframe( url ) {',
      '\tpreviewIframe( href ) {',
    );
    expect(() => trimReveal(overlay, 'controllers/overlay.js')).toThrow(
      /previewIframe\( url \).*reveal\.js changed/,
    );
  });

  it('leaves the files it does not name as they are', () => {
    for (const file of ['controllers/fragments.js', 'controllers/overview.js', 'controllers/touch.js']) {
      expect(TRIMMED_FILES).not.toContain(file);
      expect(trimReveal(original(file), file)).toBe(original(file));
    }
  });
});

interface Stubs {
  readonly AutoAnimate: new (reveal: unknown) => { reset(): void; run(): void };
  readonly Plugins: new (reveal: unknown) => { load(plugins: unknown[], deps: unknown[]): Promise<void> };
  readonly Focus: new (reveal: unknown) => { configure(config: object): void; isFocused(): boolean };
  readonly Notes: new (reveal: unknown) => {
    configure(config: object): void;
    isSpeakerNotesWindow(): boolean;
    getSlideNotes(): string;
  };
  readonly Playback: new () => { setPlaying(): void };
  readonly fitty: () => void;
}

describe('the stand-ins', () => {
  let stubs: TransformedModule<Stubs>;
  beforeAll(async () => {
    stubs = await importTransformed<Stubs>('reveal-stubs', { 'stubs.mjs': revealStubs() }, 'stubs.mjs');
  });
  afterAll(() => stubs.remove());

  it('do what reveal.js asks of them for the deck', async () => {
    const { AutoAnimate, Plugins, Focus, Notes, Playback } = stubs.module;
    expect(() => new AutoAnimate({}).reset()).not.toThrow();
    await expect(new Plugins({}).load([], [])).resolves.toBeUndefined();
    const classes = new Set<string>();
    const reveal = { getRevealElement: () => ({ classList: { add: (name: string) => classes.add(name) } }) };
    // ?embedded=true in the URL: the deck fills the page all the same
    for (const embedded of [false, true]) {
      const focus = new Focus(reveal);
      focus.configure({ embedded });
      expect(focus.isFocused()).toBe(true);
      expect([...classes]).toEqual(['focused']);
    }
    // options only the URL can give (reveal reads its query): ignored, not thrown
    expect(() => new Notes({}).configure({ showNotes: true })).not.toThrow();
    expect(() => new Playback().setPlaying()).not.toThrow();
  });

  it('throw, naming the trim, where a trimmed feature is reached', () => {
    const { AutoAnimate, Plugins, Notes, fitty } = stubs.module;
    const named = /reveal\.js: .* is trimmed from the demo deck \(vite-reveal-trim\.ts\)/;
    expect(() => new AutoAnimate({}).run()).toThrow(named);
    expect(() => new Plugins({}).load([{ id: 'notes' }], [])).toThrow(named);
    expect(() => new Notes({}).getSlideNotes()).toThrow(/speaker notes is trimmed/);
    expect(() => fitty()).toThrow(/r-fit-text is trimmed/);
  });
});

describe('the demo deck', () => {
  it('asks for none of what is trimmed', () => {
    const config: Record<string, unknown> = DECK_CONFIG;
    for (const option of [
      'autoSlide',
      'plugins',
      'dependencies',
      'previewLinks',
      'parallaxBackgroundImage',
      'embedded',
      'view',
      'autoAnimate',
      'showNotes',
      'shuffle',
    ]) {
      expect(config[option], option).toBeUndefined();
    }
    const page = readFileSync(resolve('src/deck/index.html'), 'utf8');
    const script = readFileSync(resolve('src/deck/deck.ts'), 'utf8');
    for (const used of [
      'data-auto-animate',
      'data-autoslide',
      'data-background',
      'data-preview',
      'data-preload',
      'data-notes',
      'class="notes"',
      'r-fit-text',
      '<video',
      '<audio',
      '<img',
      'youtube.com',
      'vimeo.com',
    ]) {
      expect(page, used).not.toContain(used);
    }
    // The script makes iframes, paragraphs, markers and spans, and no media.
    const made = [...script.matchAll(/createElement\('(\w+)'\)/g)].map((m) => m[1]);
    expect(new Set(made)).toEqual(new Set(['iframe', 'p', 'div', 'span']));
  });
});

describe('the built deck chunk', () => {
  let deck: string;
  beforeAll(async () => {
    const output = (await build({
      configFile: resolve('vite.config.ts'),
      logLevel: 'silent',
      build: { write: false, sourcemap: false },
    })) as Rolldown.RolldownOutput;
    const chunk = output.output.find((file) => file.type === 'chunk' && file.name === 'deck');
    if (chunk?.type !== 'chunk') throw new Error('the build has no deck chunk');
    deck = chunk.code;
  }, 120_000);

  it('holds reveal.js without the trimmed controllers', () => {
    // what reveal's core, fragments, overview and scroll view say stays
    for (const kept of [
      'slidechanged',
      'fragmentshown',
      'overview',
      'reveal-scroll',
      'Keyboard Shortcuts',
      'Jump to slide',
      'pdf-page',
    ])
      expect(deck, kept).toContain(kept);
    // what only the trimmed parts said is gone
    for (const gone of [
      'data-auto-animate-target',
      'playback',
      'r-media-play-button',
      'pauseVideo',
      'Play media',
      'r-overlay-preview',
      'No notes on this slide',
    ])
      expect(deck, gone).not.toContain(gone);
    expect(deck).toContain('vite-reveal-trim.ts');
  });
});
