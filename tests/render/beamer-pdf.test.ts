// The Beamer output of the paper's examples compiled with pdflatex, as a lecturer would, and read
// back from the PDF with poppler: every overlay shows the rows of its frame up to its own and no
// further, in order, each with its explanation in the chosen language; nothing leaves the slide's
// text area or its bottom. Needs pdflatex, pdfinfo and pdftotext (.ci/run installs them); outside
// CI the test is skipped when they are missing.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';
import { calculate } from '../../src/symbolic/engine';
import { latexText } from '../../src/render/latex-text';
import type { Aspect } from '../../src/render/beamer';
import { beamerDocument, derivationToBeamer } from '../../src/render/beamer';
import type { Lang } from '../../src/i18n/lang';

const EXAMPLES = [
  'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*',
  '(1 + j + k)(1 + i)',
  'matrix(rot((0,0,1), 60°))',
  '(a + bi + cj + dk)(e + fi + gj + hk)',
];

const TOOLS = ['pdflatex', 'pdfinfo', 'pdftotext'];
const haveTools = TOOLS.every((t) => spawnSync(t, ['-v'], { stdio: 'ignore' }).error === undefined);
if (!haveTools && process.env.CI) throw new Error(`CI needs ${TOOLS.join(', ')} (.ci/run installs them)`);

/** Beamer's margins: 1 cm beside the text, 0.3 cm beside the frame title (in pt). */
const TEXT_MARGIN = 28.45;
const TITLE_MARGIN = 8.5;
/** poppler's boxes are the glyphs' boxes, which may stand out of TeX's boxes a little */
const SLACK = 1;

interface Word {
  readonly text: string;
  readonly xMin: number;
  readonly yMin: number;
  readonly xMax: number;
  readonly yMax: number;
}

/** A frame of the source: its title and, per overlay, the explanation shown with it. */
interface Frame {
  readonly title: string;
  readonly explanations: readonly string[];
}

/**
 * Letters and digits only, without accents and LaTeX commands: what the source and the PDF's text
 * have in common through hyphenation, math ($\cdot$ is ·, $^{-1}$ is −1) and accents.
 */
const letters = (s: string): string =>
  s
    .replace(/\\[A-Za-z]+/g, '')
    .normalize('NFKD')
    .replace(/[^\p{L}\p{N}]/gu, '')
    .toLowerCase();

/**
 * The slides from the command line: made for this aspect ratio (`--standalone --aspect`), or the
 * frames a lecturer pastes into a deck of unknown shape (`--beamer` alone) in a document of ours.
 */
async function slides(aspect: Aspect, lang: Lang, made: 'for it' | 'for any'): Promise<string> {
  let out = '';
  const flags = made === 'for it' ? ['--standalone', '--aspect', aspect] : ['--beamer'];
  const status = await main(['--latex', ...flags, '--lang', lang, ...EXAMPLES], '', {
    write: (s: string) => (out += s),
  });
  expect(status).toBe(0);
  return made === 'for it' ? out : beamerDocument(out, aspect);
}

function framesOf(tex: string): Frame[] {
  return [...tex.matchAll(/^\\begin\{frame\}\{(.*)\}$([\s\S]*?)^\\end\{frame\}$/gm)].map((m) => {
    const body = m[2]!;
    const overlays = [...body.matchAll(/\\onslide<(\d+)->/g)].map((o) => Number(o[1]));
    const explanations: string[] = [];
    for (const e of body.matchAll(/^\\intertext\{.*?\\onslide<(\d+)->\{(.*)\}\}$/gm))
      explanations[Number(e[1]) - 1] = e[2]!;
    const count = Math.max(...overlays);
    // every overlay from 1 to the last reveals something, and has its explanation
    expect(new Set(overlays)).toEqual(new Set(Array.from({ length: count }, (_, i) => i + 1)));
    expect(explanations.filter((e) => e !== undefined)).toHaveLength(count);
    return { title: m[1]!, explanations };
  });
}

function compile(dir: string, name: string, tex: string): { log: string; pages: number; words: Word[][] } {
  writeFileSync(join(dir, `${name}.tex`), tex);
  const latex = spawnSync('pdflatex', ['-interaction=nonstopmode', '-halt-on-error', `${name}.tex`], {
    cwd: dir,
    encoding: 'utf8',
  });
  const log = readFileSync(join(dir, `${name}.log`), 'utf8');
  expect(latex.status, log.slice(-2000)).toBe(0);
  const pdf = join(dir, `${name}.pdf`);
  const info = execFileSync('pdfinfo', [pdf], { encoding: 'utf8' });
  const pages = Number(/^Pages:\s+(\d+)/m.exec(info)![1]);
  const xml = execFileSync('pdftotext', ['-bbox', pdf, '-'], { encoding: 'utf8', maxBuffer: 64 << 20 });
  const words = xml
    .split('<page ')
    .slice(1)
    .map((page) =>
      [
        ...page.matchAll(
          /<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">(.*?)<\/word>/g,
        ),
      ].map((w) => ({ xMin: +w[1]!, yMin: +w[2]!, xMax: +w[3]!, yMax: +w[4]!, text: w[5]! })),
    );
  return { log, pages, words };
}

function pageSize(xml: string): { width: number; height: number } {
  const m = /<page width="([\d.]+)" height="([\d.]+)"/.exec(xml)!;
  return { width: +m[1]!, height: +m[2]! };
}

/** The page's words after the frame title (pdftotext gives the title first). */
function splitTitle(words: readonly Word[], title: string): { title: Word[]; body: Word[] } {
  const want = letters(title);
  let got = '';
  let n = 0;
  while (n < words.length && got.length < want.length) got += letters(words[n++]!.text);
  expect(got).toBe(want);
  return { title: words.slice(0, n), body: words.slice(n) };
}

const same = (a: Word, b: Word): boolean =>
  a.text === b.text && Math.abs(a.xMin - b.xMin) < 0.1 && Math.abs(a.yMin - b.yMin) < 0.1;

const dirs: string[] = [];
afterAll(() => dirs.forEach((d) => rmSync(d, { recursive: true, force: true })));

describe.skipIf(!haveTools)('Beamer PDF of the paper’s examples', () => {
  it.each([
    ['169', 'de', 'for it'],
    ['169', 'en', 'for it'],
    ['43', 'de', 'for it'],
    ['43', 'en', 'for it'],
    ['169', 'en', 'for any'],
    ['43', 'de', 'for any'],
  ] as const)(
    'aspect %s, %s, frames made %s: overlays reveal the rows in order with their explanations, all inside the slide',
    async (aspect, lang, made) => {
      const dir = mkdtempSync(join(tmpdir(), 'qlab-beamer-'));
      dirs.push(dir);
      const tex = await slides(aspect, lang, made);
      const frames = framesOf(tex);
      const { log, pages, words } = compile(dir, 'slides', tex);
      expect(log).not.toMatch(/Overfull \\[hv]box/);
      expect(pages).toBe(frames.reduce((n, f) => n + f.explanations.length, 0));
      const xml = execFileSync('pdftotext', ['-bbox', '-f', '1', '-l', '1', join(dir, 'slides.pdf'), '-'], {
        encoding: 'utf8',
      });
      const page = pageSize(xml);
      expect(page.width).toBeCloseTo(aspect === '169' ? 453.54 : 362.84, 0);

      // the explanations are those of the steps, in the chosen language
      const known = new Set(
        EXAMPLES.flatMap((e) => {
          const c = calculate(e);
          return c.ok ? c.derivation.steps.map((s) => latexText(s.explanation[lang])) : [];
        }),
      );
      let index = 0;
      for (const frame of frames) {
        for (const e of frame.explanations) expect(known).toContain(e);
        let before: Word[] = [];
        frame.explanations.forEach((_, k) => {
          const n = k + 1;
          const { title, body } = splitTitle(words[index++]!, frame.title);
          for (const w of title) {
            expect(w.xMin).toBeGreaterThanOrEqual(TITLE_MARGIN - SLACK);
            expect(w.xMax).toBeLessThanOrEqual(page.width - TITLE_MARGIN + SLACK);
          }
          for (const w of body) {
            expect(w.xMin, w.text).toBeGreaterThanOrEqual(TEXT_MARGIN - SLACK);
            expect(w.xMax, w.text).toBeLessThanOrEqual(page.width - TEXT_MARGIN + SLACK);
            expect(w.yMax, w.text).toBeLessThanOrEqual(page.height);
          }
          // what overlay n − 1 showed stays where it was; what is new lies below it
          for (const w of before)
            expect(
              body.some((v) => same(v, w)),
              w.text,
            ).toBe(true);
          const fresh = body.filter((w) => !before.some((v) => same(v, w)));
          expect(fresh.length).toBeGreaterThan(0);
          const bottom = Math.max(0, ...before.map((w) => w.yMax));
          for (const w of fresh) expect(w.yMin, w.text).toBeGreaterThanOrEqual(bottom - 3 * SLACK);
          // the explanations of rows 1..n, in order, and not the next one's after them
          // TeX builds ↦ from a bar and →; poppler reads the bar as a 7
          const text = letters(body.map((w) => w.text.replace('7→', '→')).join(''));
          let at = 0;
          for (const e of frame.explanations.slice(0, n)) {
            const found = text.indexOf(letters(e), at);
            expect(found, `overlay ${n} of "${frame.title}" lacks "${e}"`).toBeGreaterThanOrEqual(0);
            at = found + letters(e).length;
          }
          const next = frame.explanations[n];
          if (next !== undefined) expect(text.indexOf(letters(next), at)).toBe(-1);
          before = body;
        });
      }
      expect(index).toBe(pages);
    },
    240_000,
  );

  it.each(['169', '43'] as const)(
    'aspect %s: the Copy LaTeX align* block is as wide as a frame at most',
    (aspect) => {
      const dir = mkdtempSync(join(tmpdir(), 'qlab-beamer-'));
      dirs.push(dir);
      // the block is made for a slide of any shape, so it has no aspect option here
      const frames = EXAMPLES.map((e) => {
        const c = calculate(e);
        if (!c.ok) throw new Error(e);
        return `\\begin{frame}{${latexText(e)}}\n${derivationToBeamer(c.derivation, { lang: 'de' })}\n\\end{frame}`;
      });
      const { log, words } = compile(dir, 'align', beamerDocument(frames.join('\n\n'), aspect));
      expect(log).not.toMatch(/Overfull \\hbox/);
      const width = aspect === '169' ? 453.54 : 362.84;
      for (const page of words)
        for (const w of page.slice(1))
          expect(w.xMax, w.text).toBeLessThanOrEqual(width - TEXT_MARGIN + SLACK);
    },
    120_000,
  );
});
