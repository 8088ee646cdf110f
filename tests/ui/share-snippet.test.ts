import { describe, expect, it } from 'vitest';
import { defaultChoices, embedUrl, iframeSnippet, type EmbedChoices } from '../../src/ui/share-snippet';
import { readInputMode } from '../../src/ui/url-state';

const PAGE = 'https://lab.example.org/app/?lang=en&expr=%281+%2B+i%29j&step=2&notation=bracket';

const params = (href: string) => Object.fromEntries(new URL(href).searchParams);

describe('the Share dialog’s embed link', () => {
  it('is step by step and the derivation alone by default, keeping the page’s own settings', () => {
    const choices = defaultChoices(PAGE, 'en');
    expect(choices).toMatchObject({ view: 'calc', reading: 'step', input: 'hidden', frame: '960x540' });
    expect(params(embedUrl(PAGE, choices))).toEqual({
      lang: 'en',
      expr: '(1 + i)j',
      step: '2',
      notation: 'bracket',
      embed: '1',
      mode: 'step',
      show: 'derivation',
      input: 'hidden',
    });
    expect(new URL(embedUrl(PAGE, choices)).pathname).toBe('/app/');
  });

  it('follows each choice', () => {
    const choices: EmbedChoices = {
      ...defaultChoices(PAGE, 'en'),
      reading: 'all',
      input: 'compact',
      present: true,
      theme: 'dark',
      lang: 'de',
    };
    const p = params(embedUrl(PAGE, choices));
    expect(p).toMatchObject({ mode: 'all', input: 'compact', present: '1', theme: 'dark', lang: 'de' });
    expect(p.step).toBeUndefined(); // all steps at once have no current step
    expect(p.show).toBeUndefined();
  });

  it('starts another view from its defaults, without the calculator’s parameters', () => {
    const p = params(embedUrl(PAGE, { ...defaultChoices(PAGE, 'en'), view: 'gimbal' }));
    expect(p).toEqual({ view: 'gimbal', embed: '1', lang: 'en' });
  });
});

describe('the iframe snippet', () => {
  it('escapes the link and the title and takes the frame size', () => {
    const src = 'https://x.org/?a=1&b="<"';
    expect(iframeSnippet(src, 'Q & "A"', { width: 800, height: 600 })).toBe(
      '<iframe src="https://x.org/?a=1&amp;b=&quot;&lt;&quot;" title="Q &amp; &quot;A&quot;" width="800" height="600" style="border:0" allow="clipboard-write"></iframe>',
    );
  });

  it('fills the slide with width and height 100%', () => {
    expect(iframeSnippet('https://x.org/', 't', 'fill')).toContain('style="width:100%;height:100%;border:0"');
  });
});

describe('readInputMode', () => {
  it.each([
    ['', 'full'],
    ['input=hidden', 'full'],
    ['embed=1', 'compact'],
    ['embed=1&show=derivation', 'hidden'],
    ['embed=1&show=derivation&input=compact', 'compact'],
    ['embed=1&input=full', 'full'],
    ['embed=1&input=bogus', 'compact'],
  ])('%s → %s', (query, mode) => {
    expect(readInputMode(new URLSearchParams(query))).toBe(mode);
  });
});
