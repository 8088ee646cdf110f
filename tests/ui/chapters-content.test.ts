// The chapters' content as data: every formula must render in KaTeX, every text must exist in both
// languages, every example must be a valid expression of the calculator's language, and the section
// list must follow the paper's table of contents.
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { inline } from '../../src/i18n/chapters/build';
import { CHAPTERS, chapterOfView, sectionAnchor } from '../../src/i18n/chapters';
import type { Block, Inline } from '../../src/i18n/chapters';
import { calculate } from '../../src/symbolic/engine';
import { paperCheck } from '../../src/paper/paper-check';
import { parse } from '../../src/symbolic';
import { katexOptions } from '../../src/render/katex-settings';

const blocks: Block[] = CHAPTERS.flatMap((c) => c.sections.flatMap((s) => s.blocks));

function inlinesOf(block: Block): Inline[] {
  if (block.type === 'paragraph') return [...block.parts];
  if (block.type === 'list') return block.items.flat();
  return [];
}

const displayMath = blocks.flatMap((b) => (b.type === 'formula' ? [b.latex] : []));
const inlineMath = blocks.flatMap(inlinesOf).flatMap((part) => ('math' in part ? [part.math] : []));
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
      s3: ['axis', 'angle', 'a', 'b', 'cam', 'qcam'],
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
    // chapter 5 shows q and −q of its example, 90° about z, on S³
    expect(scenes.filter((s) => s.view === 's3').map((s) => s.params)).toContainEqual({
      axis: '0,0,1',
      angle: '90',
    });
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

// With the app's own KaTeX settings (throwOnError, strict), as display or inline math as shown.
describe('every formula renders in KaTeX', () => {
  it('has a good number of formulas', () => {
    expect(displayMath.length).toBeGreaterThan(20);
    expect(inlineMath.length).toBeGreaterThan(100);
  });
  it.each(displayMath.map((m) => [m]))('display: %s', (latex) => {
    expect(() => katex.renderToString(latex, katexOptions(true))).not.toThrow();
  });
  it.each(inlineMath.map((m) => [m]))('inline: %s', (latex) => {
    expect(() => katex.renderToString(latex, katexOptions(false))).not.toThrow();
  });
});

describe('every example is an expression of the calculator language', () => {
  it.each(examples.map((e) => [e]))('%s', (expr) => {
    const result = parse(expr);
    expect(result.ok ? 'ok' : JSON.stringify(result.error)).toBe('ok');
  });
});

// The engine must accept every example (the chapter shows its live derivation), and quickly: a
// chapter computes all its examples when it opens.
describe('every example is calculated by the engine', () => {
  it.each(examples.map((e) => [e]))('%s', (expr) => {
    const start = performance.now();
    const result = calculate(expr);
    const ms = performance.now() - start;
    expect(result.ok ? 'ok' : JSON.stringify(result.error)).toBe('ok');
    if (result.ok) expect(result.derivation.steps.length).toBeGreaterThan(0);
    expect(ms).toBeLessThan(500);
  });
});

// Each section of the paper check is shown exactly once, so every wrong claim of the paper appears
// beside its corrected working (and no chapter refers to a section the check does not have).
describe('paper-check notes', () => {
  const referenced = blocks.flatMap((b) => (b.type === 'paper-check' ? [b.paperCheck] : []));
  const checked = [...new Set(paperCheck().map((c) => c.section))];
  it('refers to every checked section once and to nothing else', () => {
    expect([...referenced].sort()).toEqual([...checked].sort());
  });
  it('covers the paper slips of 2.3, 3.1, 3.3 and 3.4', () => {
    const wrong = new Set(
      paperCheck()
        .filter((c) => !c.ok)
        .map((c) => c.section),
    );
    for (const section of ['2.3', '3.1', '3.3', '3.4']) {
      expect(wrong.has(section)).toBe(true);
      expect(referenced).toContain(section);
    }
  });
  it('puts each note in the chapter section of the same number', () => {
    for (const chapter of CHAPTERS) {
      for (const section of chapter.sections) {
        for (const block of section.blocks) {
          if (block.type === 'paper-check') expect(block.paperCheck).toBe(section.number);
        }
      }
    }
  });
});
