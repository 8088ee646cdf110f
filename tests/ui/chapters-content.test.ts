// The chapters' content as data: every formula must render in KaTeX, every text must exist in both
// languages, every example must be a valid expression of the calculator's language, and the section
// list must follow the paper's table of contents.
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { inline } from '../../src/i18n/chapters/build';
import { CHAPTERS, chapterOfView, sectionAnchor } from '../../src/i18n/chapters';
import type { Block, Inline } from '../../src/i18n/chapters';
import { parse } from '../../src/symbolic/parser';

const blocks: Block[] = CHAPTERS.flatMap((c) => c.sections.flatMap((s) => s.blocks));

function inlinesOf(block: Block): Inline[] {
  if (block.type === 'paragraph') return [...block.parts];
  if (block.type === 'list') return block.items.flat();
  return [];
}

const allMath: string[] = [
  ...blocks.flatMap((b) => (b.type === 'formula' ? [b.latex] : [])),
  ...blocks.flatMap(inlinesOf).flatMap((part) => ('math' in part ? [part.math] : [])),
];
const examples = blocks.flatMap((b) => (b.type === 'example' ? [b.expr] : []));

describe('chapter structure', () => {
  it('follows the paper: sections 2.1–2.6, 3.1–3.4, 4, 5.1–5.2 in order', () => {
    expect(CHAPTERS.map((c) => c.number)).toEqual([2, 3, 4, 5]);
    expect(CHAPTERS.flatMap((c) => c.sections.map((s) => s.number))).toEqual([
      '2.1',
      '2.2',
      '2.3',
      '2.4',
      '2.5',
      '2.6',
      '3.1',
      '3.2',
      '3.3',
      '3.4',
      '4',
      '5.1',
      '5.2',
    ]);
    for (const chapter of CHAPTERS) {
      for (const section of chapter.sections) {
        expect(section.number.split('.')[0]).toBe(String(chapter.number));
        expect(section.blocks.length).toBeGreaterThan(2);
      }
    }
  });

  it('finds chapters by their view name and rejects anything else', () => {
    expect(chapterOfView('chapter-2')?.number).toBe(2);
    expect(chapterOfView('chapter-5')?.number).toBe(5);
    for (const bad of ['chapter-1', 'chapter-6', 'chapter-', 'calc', '', null, 'chapter-2x']) {
      expect(chapterOfView(bad)).toBeUndefined();
    }
    expect(sectionAnchor('2.3')).toBe('section-2-3');
    expect(sectionAnchor('4')).toBe('section-4');
  });

  it('has every chapter, section and text in German and English, and they differ where prose is long', () => {
    const texts = [
      ...CHAPTERS.flatMap((c) => [c.title, c.summary, ...c.sections.map((s) => s.title)]),
      ...blocks.flatMap((b) => ('caption' in b ? [b.caption] : [])),
      ...blocks.flatMap(inlinesOf).flatMap((p) => ('text' in p ? [p.text] : [])),
    ];
    for (const text of texts) {
      expect(text.de.trim().length + text.en.trim().length).toBeGreaterThan(0);
      // Both languages are present (a part may be as short as ", " between two formulas).
      expect(text.de.trim() === '').toBe(text.en.trim() === '');
      if (text.de.length > 40) expect(text.de).not.toBe(text.en);
    }
  });

  it('links to scene views with the parameters those views read', () => {
    const known: Record<string, string[]> = {
      rotation: ['axis', 'angle', 'point', 'play', 'cam'],
      gimbal: ['alpha', 'beta', 'gamma', 'cam'],
      interpolation: ['keys', 't', 'play', 'dur', 'cam'],
      hamilton: ['a', 'b'],
    };
    const scenes = blocks.flatMap((b) => (b.type === 'scene' ? [b] : []));
    expect(scenes.map((s) => s.view)).toEqual(
      expect.arrayContaining(['rotation', 'gimbal', 'interpolation']),
    );
    for (const s of scenes) {
      for (const name of Object.keys(s.params)) expect(known[s.view]).toContain(name);
    }
    const p33 = scenes.find((s) => s.params.point === '0,2,6');
    expect(p33?.params).toEqual({ axis: '0,0,-1', angle: '60', point: '0,2,6' });
  });
});

describe('inline text with $…$ math', () => {
  it('splits prose and formulas and keeps both languages aligned', () => {
    expect(inline('Für $q$ gilt $x$.', 'For $q$ we have $x$.')).toEqual([
      { text: { de: 'Für ', en: 'For ' } },
      { math: 'q' },
      { text: { de: ' gilt ', en: ' we have ' } },
      { math: 'x' },
      { text: { de: '.', en: '.' } },
    ]);
  });

  it('refuses texts whose languages carry different formulas, or an odd number of $', () => {
    expect(() => inline('a $x$', 'a $y$')).toThrow(/different formulas/);
    expect(() => inline('a $x$ $z$', 'a $x$')).toThrow(/different formulas/);
    expect(() => inline('a $x', 'a $x$')).toThrow(/unbalanced/);
  });
});

describe('every formula renders in KaTeX', () => {
  it('has a good number of formulas', () => {
    expect(allMath.length).toBeGreaterThan(80);
  });
  it.each(allMath.map((m) => [m]))('%s', (latex) => {
    expect(() => katex.renderToString(latex, { throwOnError: true, strict: 'error' })).not.toThrow();
  });
});

describe('every example is an expression of the calculator language', () => {
  it.each(examples.map((e) => [e]))('%s', (expr) => {
    const result = parse(expr);
    expect(result.ok ? 'ok' : JSON.stringify(result.error)).toBe('ok');
  });
});
