// Beamer frames as text (the PDF itself is checked in beamer-pdf.test.ts): overlays numbered per
// frame, long sums continued under their first term, frames that go on say what they are about.
import { describe, expect, it } from 'vitest';
import { beamerDocument, derivationToBeamer } from '../../src/render/beamer';
import { calculate } from '../../src/symbolic/engine';
import type { Derivation } from '../../src/symbolic';
import { katexAccepts } from './katex-check';
import { latexText } from '../../src/render/latex-text';
import { alignBlocks } from './beamer-check';

function derivation(input: string): Derivation {
  const c = calculate(input);
  if (!c.ok) throw new Error(input);
  return c.derivation;
}

const frameBodies = (tex: string): string[] =>
  [...tex.matchAll(/\\begin\{frame\}\{.*\}\n([\s\S]*?)\\end\{frame\}/g)].map((m) => m[1]!);

describe('Beamer frames', () => {
  const product = derivation('(1 + j + k)(1 + i)');

  it.each(['169', '43', undefined] as const)(
    'aspect %s: overlays 1..n per frame, in order, never \\pause',
    (aspect) => {
      const tex = derivationToBeamer(product, {
        lang: 'en',
        layout: 'frames',
        ...(aspect ? { aspect } : {}),
      });
      expect(tex).not.toContain('\\pause');
      for (const body of frameBodies(tex)) {
        const overlays = [...body.matchAll(/\\onslide<(\d+)->/g)].map((m) => Number(m[1]));
        // never a lower overlay after a higher one: rows appear top to bottom
        expect(overlays).toEqual([...overlays].sort((a, b) => a - b));
        expect(new Set(overlays)).toEqual(
          new Set(Array.from({ length: Math.max(...overlays) }, (_, i) => i + 1)),
        );
      }
      for (const block of alignBlocks(tex)) katexAccepts(block);
    },
  );

  it('breaks the sixteen products before a + and continues under the first term', () => {
    const tex = derivationToBeamer(product, { lang: 'en', layout: 'frames', aspect: '43' });
    const row =
      /^ &\\onslide<(\d+)->\{\{\}= 1 \\cdot 1 \+ .*\n(?: &\\onslide<\1->\{\\quad \{\}[+-] .*\n)+/m.exec(tex);
    expect(row, tex).not.toBeNull();
    // the pieces are the sum again
    const pieces = row![0]
      .trim()
      .split('\n')
      .map((l) => /\{(?:\{\}= |\\quad \{\})(.*)\} \\\\$/.exec(l)![1]!);
    const sixteen = ['1', 'i', '0j', '0k']
      .flatMap((a, k) => ['1', 'i', '0j', '0k'].map((b) => `${['1', '0i', 'j', 'k'][k]} \\cdot ${b}`))
      .join(' + ');
    expect(a(pieces.join(' '))).toBe(a(sixteen));
  });

  it('a frame that goes on repeats the left side of the chain it continues', () => {
    const tex = derivationToBeamer(product, { lang: 'de', layout: 'frames', aspect: '169' });
    const continued = tex.split('\n\n').filter((f) => f.includes('(Forts.)}'));
    expect(continued.length).toBeGreaterThan(0);
    for (const frame of continued) expect(frame).toMatch(/\\begin\{align\*\}\n\\onslide<1->\{[^}]/);
    expect(tex).toContain("\\onslide<1->{q \\cdot q'} &\\onslide<1->{{}= 1 + i + 0j");
  });

  it('writes the titles and explanations in the chosen language', () => {
    const stage = product.steps.find((st) => st.stage !== undefined)!.stage!;
    const explanation = product.steps[product.steps.length - 1]!.explanation;
    for (const [lang, other] of [
      ['de', 'en'],
      ['en', 'de'],
    ] as const) {
      const tex = derivationToBeamer(product, { lang, layout: 'frames' });
      expect(tex).toContain(`\\begin{frame}{${latexText(product.title[lang])}: ${latexText(stage[lang])}}`);
      expect(tex).toContain(`\\onslide<`);
      expect(tex).toContain(`{${latexText(explanation[lang])}}}`);
      expect(tex).not.toContain(latexText(stage[other]));
    }
  });
});

describe('beamerDocument', () => {
  it('is a complete document around the frames', () => {
    const doc = beamerDocument('\\begin{frame}{x}\\end{frame}', '43');
    expect(doc.split('\n')[0]).toBe('\\documentclass[aspectratio=43]{beamer}');
    expect(doc).toContain('\\usepackage{amsmath}');
    expect(doc).toMatch(/\\begin\{document\}\n\n\\begin\{frame\}\{x\}\\end\{frame\}\n\n\\end\{document\}$/);
  });
});

/** The same sum, whatever the spacing. */
function a(tex: string): string {
  return tex.replace(/\s+/g, '');
}
