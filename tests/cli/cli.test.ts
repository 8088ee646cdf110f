// The command line (npm run calc), run in-process through main(argv, stdin, stdout,
// stderr); one test spawns the real `tsx src/cli.ts` and `npm run calc` to prove the wiring.
import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';
import { calculate } from '../../src/symbolic/engine';
import { formatError } from '../../src/i18n/errors';
import { katexAccepts } from '../render/katex-check';
import { alignBlocks } from '../render/beamer-check';
import { wholeCorpus } from '../fixtures/hostile-corpus';

async function run(argv: string[], stdin = ''): Promise<{ status: number; out: string; err: string }> {
  let out = '';
  let err = '';
  const status = await main(
    argv,
    stdin,
    { write: (s: string) => (out += s) },
    { write: (s: string) => (err += s) },
  );
  return { status, out, err };
}

const jsonLines = (out: string): unknown[] =>
  out
    .trim()
    .split('\n')
    .map((line) => JSON.parse(line) as unknown);

describe('--json', () => {
  it('prints one object per expression with result and steps', async () => {
    const { status, out } = await run(['--json', '1+i', '2j']);
    expect(status).toBe(0);
    const [first, second] = jsonLines(out) as Record<string, unknown>[];
    expect(first).toMatchObject({
      input: '1+i',
      result: {
        kind: 'quaternion',
        text: '1 + i',
        latex: '1 + i',
        components: ['1', '1', '0', '0'],
        numeric: [1, 1, 0, 0],
      },
    });
    expect(Array.isArray(first!.steps)).toBe(true);
    for (const step of first!.steps as Record<string, unknown>[]) {
      expect(typeof step.rule).toBe('string');
      expect(step.explanation).toMatchObject({ de: expect.any(String), en: expect.any(String) });
      expect(typeof step.latex).toBe('string');
      expect(typeof step.text).toBe('string');
    }
    expect(second).toMatchObject({ input: '2j', result: { components: ['0', '0', '2', '0'] } });
  });

  it('reports a bad expression with message and position, evaluates the rest, exits 1', async () => {
    const { status, out } = await run(['--json', '1+i', '(1+', '2j']);
    expect(status).toBe(1);
    const lines = jsonLines(out) as Record<string, unknown>[];
    expect(lines).toHaveLength(3);
    const bad = calculate('(1+');
    if (bad.ok) throw new Error('(1+ should not parse');
    expect(lines[1]).toEqual({
      input: '(1+',
      error: { message: formatError(bad.error, 'en'), start: bad.error.start, end: bad.error.end },
    });
    expect(lines[1]!.error).toMatchObject({ message: expect.stringMatching(/\S/) });
    expect(lines[2]).toMatchObject({ input: '2j', result: { kind: 'quaternion' } });
  });

  it('the error message follows --lang', async () => {
    const { out } = await run(['--json', '--lang', 'de', '(1+']);
    const bad = calculate('(1+');
    if (bad.ok) throw new Error('(1+ should not parse');
    expect((jsonLines(out)[0] as { error: { message: string } }).error.message).toBe(
      formatError(bad.error, 'de'),
    );
  });

  it("'-' reads one expression per line from stdin, in place among the others", async () => {
    const { out } = await run(['--json', 'k', '-', '2'], '1+i\n\n  2j \r\n');
    expect((jsonLines(out) as { input: string }[]).map((l) => l.input)).toEqual(['k', '1+i', '2j', '2']);
  });

  it('-i is an expression, not a flag', async () => {
    const { status, out } = await run(['--json', '-i']);
    expect(status).toBe(0);
    expect(jsonLines(out)[0]).toMatchObject({ result: { components: ['0', '-1', '0', '0'] } });
  });

  it('--paper-check --json prints the array of claims', async () => {
    const { status, out } = await run(['--paper-check', '--json']);
    expect(status).toBe(0);
    const claims = JSON.parse(out) as Record<string, unknown>[];
    expect(claims.length).toBeGreaterThan(5);
    for (const c of claims) {
      const keys = Object.keys(c).filter((k) => k !== 'numericPoints');
      expect(keys.sort()).toEqual([
        'claim',
        'computed',
        'id',
        'note',
        'ok',
        'printed',
        'printedValue',
        'section',
        'verdict',
      ]);
      expect(c.note).toMatchObject({ de: expect.any(String), en: expect.any(String) });
      expect(typeof c.ok).toBe('boolean');
      expect(['right', 'wrong', 'undecided']).toContain(c.verdict);
      expect(c.ok).toBe(c.verdict === 'right');
    }
  });
});

describe('--text (default)', () => {
  it('prints the working and the result in the chosen language', async () => {
    const en = await run(['(1 + j + k)(1 + i)']);
    expect(en.status).toBe(0);
    expect(en.out).toContain('\nResult: 1 + i + 2j\n');
    const de = await run(['--lang', 'de', '(1 + j + k)(1 + i)']);
    expect(de.out).toContain('\nErgebnis: 1 + i + 2j\n');
  });

  it('adds the decimal value when it differs, in the notation asked for', async () => {
    const { out } = await run([
      '--notation',
      'bracket',
      '--lang=de',
      'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)',
    ]);
    expect(out).toContain('Ergebnis: [0, (√3, 1, 6)] ≈ [0; (1,7321; 1; 6)]');
  });

  it('shows an error with a caret under the input on stderr and exits 1', async () => {
    const { status, out, err } = await run(['1 + i', '2 + )']);
    expect(status).toBe(1);
    expect(out).toContain('Result: 1 + i');
    const bad = calculate('2 + )');
    if (bad.ok) throw new Error('2 + ) should not parse');
    const caret = `  ${' '.repeat(bad.error.start)}${'^'.repeat(Math.max(1, bad.error.end - bad.error.start))}`;
    expect(err).toBe(`error: ${formatError(bad.error, 'en')}\n  2 + )\n${caret}\n`);
  });
});

describe('--latex', () => {
  it('prints an align* fragment per expression that KaTeX renders', async () => {
    const { status, out } = await run(['--latex', '(1 + j + k)(1 + i)', '[1, (2, 3, 4)]*']);
    expect(status).toBe(0);
    expect(out.startsWith('% (1 + j + k)(1 + i)\n\\begin{align*}\n')).toBe(true);
    expect(out).toContain('\n\n% [1, (2, 3, 4)]*\n\\begin{align*}\n');
    expect(out).not.toContain('htmlClass');
    const blocks = alignBlocks(out);
    expect(blocks).toHaveLength(2);
    for (const b of blocks) katexAccepts(b);
  });

  it('--beamer prints frames whose rows appear one per overlay, with explanations', async () => {
    const { status, out } = await run([
      '--latex',
      '--beamer',
      '--lang',
      'de',
      'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)',
    ]);
    expect(status).toBe(0);
    expect(out).toMatch(/\\begin\{frame\}\{[^\n]+\}\n\\setlength[^\n]*\n\\begin\{align\*\}/);
    expect(out).not.toContain('\\pause');
    expect(out).not.toContain('\\documentclass');
    expect(out).toContain('\\onslide<2->');
    expect(out).toMatch(
      /\\intertext\{\\small\\color\{black!70\}(\\leftskip=[\d.]+pt)?\\onslide<1->\{Gegeben: q\}\}/,
    );
    expect(out.match(/\\begin\{frame\}/g)!.length).toBe(out.match(/\\end\{frame\}/g)!.length);
    for (const b of alignBlocks(out)) katexAccepts(b);
  });

  it('--standalone prints one complete document for all expressions, 16:9 unless --aspect says', async () => {
    const { status, out, err } = await run([
      '--latex',
      '--standalone',
      '--lang',
      'en',
      '1 + i',
      '2 +',
      'j*k',
    ]);
    expect(status).toBe(1);
    expect(err).toContain('error: ');
    expect(out.startsWith('\\documentclass[aspectratio=169]{beamer}\n')).toBe(true);
    expect(out.trimEnd().endsWith('\\end{document}')).toBe(true);
    expect(out.match(/\\begin\{document\}/g)).toHaveLength(1);
    expect(out).toContain('% 1 + i\n\\begin{frame}');
    expect(out).toContain('% j*k\n\\begin{frame}');
    const four = await run(['--latex', '--standalone', '--aspect', '4:3', '1 + i']);
    expect(four.out.startsWith('\\documentclass[aspectratio=43]{beamer}\n')).toBe(true);
  });
});

describe('usage', () => {
  it.each([
    [['--foo', '1'], "unknown option '--foo'"],
    [['--json', '--latex', '1'], '--json and --latex exclude each other'],
    [['--beamer', '1'], '--beamer only works with --latex'],
    [['--standalone', '1'], '--standalone only works with --latex'],
    [['--json', '--aspect', '43', '1'], '--aspect only works with --latex'],
    [['--latex', '--aspect', '21:9', '1'], "'21:9' is not a value for --aspect; allowed: 169, 43"],
    [['--lang', 'fr', '1'], "'fr' is not a value for --lang; allowed: de, en"],
    [['--lang'], "'--lang' needs a value"],
    [[], 'no expression given'],
  ])('%j exits 2 with a clear message', async (argv, message) => {
    const { status, out, err } = await run(argv);
    expect(status).toBe(2);
    expect(out).toBe('');
    expect(err).toBe(`${message} (help: --help)\n`);
  });

  it('usage errors in German with --lang de', async () => {
    const { status, err } = await run(['--lang', 'de', '--foo']);
    expect(status).toBe(2);
    expect(err).toBe("unbekannte Option '--foo' (Hilfe: --help)\n");
  });

  it('--help is bilingual, or in the language asked for', async () => {
    const both = await run(['--help']);
    expect(both.status).toBe(0);
    expect(both.out).toContain('Aufruf: npm run --silent calc');
    expect(both.out).toContain('Usage: npm run --silent calc');
    const de = await run(['-h', '--lang', 'de']);
    expect(de.out).toContain('Aufruf:');
    expect(de.out).not.toContain('Usage:');
  });
});

describe('the real command', () => {
  it('tsx src/cli.ts and npm run calc print parseable JSON and the exit status', () => {
    const direct = spawnSync('npx', ['tsx', 'src/cli.ts', '--json', '1+i', '(1+'], { encoding: 'utf8' });
    expect(direct.status).toBe(1);
    const lines = direct.stdout.trim().split('\n');
    expect(JSON.parse(lines[0]!)).toMatchObject({
      input: '1+i',
      result: { components: ['1', '1', '0', '0'] },
    });
    expect(JSON.parse(lines[1]!)).toMatchObject({ input: '(1+', error: { start: expect.any(Number) } });
    const viaNpm = spawnSync('npm', ['run', '--silent', 'calc', '--', '--json', '1+i'], { encoding: 'utf8' });
    expect(viaNpm.status).toBe(0);
    expect(JSON.parse(viaNpm.stdout)).toMatchObject({
      result: { kind: 'quaternion', numeric: [1, 1, 0, 0] },
    });
  }, 60_000);

  it('stops quietly with status 0 when the reader closes the pipe early (head -c 100)', () => {
    // Four times (a+b+c)^20 print about 110 kB, more than a pipe holds, so the writer meets the
    // closed end. (A single larger expansion is refused before it is worked out.)
    const piped = spawnSync('bash', [
      '-c',
      `set -o pipefail; npm run --silent calc -- --json ${"'(a+b+c)^20' ".repeat(4)}| head -c 100`,
    ]);
    // bytes, not text: the 100th byte may cut a character such as ² in two
    expect(piped.stderr.toString()).toBe('');
    expect(piped.status).toBe(0);
    expect(piped.stdout.length).toBe(100);
    expect(piped.stdout.toString().startsWith('{"input":"(a+b+c)^20","result":{"kind":"scalar"')).toBe(true);
  }, 60_000);
});

describe('no expression under the input limits keeps the CLI for long or prints megabytes', () => {
  // The hostile corpus (tests/fixtures/hostile-corpus.ts): big products and powers, nested
  // functions, every parser limit, pastes, and the fuzzers' sample. Before the engine's size checks
  // some took 3 s to a minute, or printed megabytes. The limit is 2 s each, measured by
  // `npx tsx tests/perf/hostile-inputs.ts --cli`; here a bound no loaded machine reaches unless
  // something is quadratic again (in-process, so node's start-up is not counted).
  const GENEROUS_MS = 10_000;
  const MEGABYTE = 1_000_000;
  it.each(wholeCorpus().map((input) => [input.name, input.expr]))(
    '%s: answered, under 1 MB in every format, refusals with their position',
    async (_name, input) => {
      const start = performance.now();
      const json = await run(['--json', '--', input]);
      expect([0, 1]).toContain(json.status);
      expect(json.out.length + json.err.length).toBeLessThan(MEGABYTE);
      const line = JSON.parse(json.out) as { error?: { start: number; end: number; message: string } };
      if (line.error) {
        expect(line.error.start).toBeGreaterThanOrEqual(0);
        expect(line.error.start).toBeLessThanOrEqual(line.error.end);
        expect(line.error.end).toBeLessThanOrEqual(input.length);
        expect(line.error.message).not.toMatch(/internal/i);
      }
      for (const format of [[], ['--latex'], ['--lang', 'de']]) {
        const printed = await run([...format, '--', input]);
        expect(printed.status).toBe(json.status);
        expect(printed.out.length + printed.err.length).toBeLessThan(MEGABYTE);
      }
      expect(performance.now() - start).toBeLessThan(GENEROUS_MS);
    },
    30_000,
  );
});

describe('the powers that took seconds before their size was estimated', () => {
  // Each took 2 to 7 s or printed hundreds of kilobytes before the size of a power was estimated
  // first. The limit: at most 2 s each (in-process, so node's start-up is not counted).
  it.each([
    '(1234567a+7654321b+999c)^40',
    '(a+b+c+d)^20',
    'inv(1234567+7654321i+999j+12345k)^20',
    'inv(sqrt(2)+sqrt(3)i+sqrt(5)j+sqrt(7)k)^20',
    'inv(123456789+987654321i+sqrt(7)j+sqrt(11)k)^64',
  ])('%s: within 2 s and 200 kB', async (input) => {
    const start = performance.now();
    const { out, err } = await run(['--json', input]);
    expect(performance.now() - start).toBeLessThan(2000);
    expect(out.length + err.length).toBeLessThan(200_000);
  });
});
