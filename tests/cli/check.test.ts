// `calc --check`: the working from standard input (task first, then one line of working per
// non-empty line), a JSON object with a verdict per line, and the exit status 0 only when every
// line is right.
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';

async function run(argv: string[], stdin: string): Promise<{ status: number; out: string }> {
  let out = '';
  const status = await main(argv, stdin, { write: (s: string) => (out += s) }, { write: () => undefined });
  return { status, out };
}

interface CheckJson {
  input: string;
  lines: {
    line: number;
    text: string;
    verdict: string;
    difference: string[] | null;
    message: { de: string; en: string };
    error?: { message: string; start: number; end: number };
  }[];
  firstWrong: number | null;
}

const WORKING = '[1, (0, 1, 1)] · [1, (1, 0, 0)]\n= 1 + i + j·i + k·i\n\n= 1 + i + 2j\n= 1 + i +* j\n';

describe('--check', () => {
  it('--json: one object with a verdict per line; line counts the task as 1, blank lines skipped', async () => {
    const { status, out } = await run(['--check', '--json'], WORKING);
    expect(status).toBe(1);
    const report = JSON.parse(out) as CheckJson;
    expect(report.input).toBe('[1, (0, 1, 1)] · [1, (1, 0, 0)]');
    expect(report.firstWrong).toBe(2);
    expect(report.lines.map((l) => [l.line, l.verdict])).toEqual([
      [2, 'wrong'],
      [3, 'right'],
      [4, 'error'],
    ]);
    // task 1 + i + 2j minus the line's 1 + i + j − k (j·i = −k, k·i = j)
    expect(report.lines[0]!.difference).toEqual(['0', '0', '1', '1']);
    expect(report.lines[0]!.message.de).toContain('fehlen die Produkte j·1, k·1');
    expect(report.lines[1]!.difference).toBeNull();
    expect(report.lines[2]!.error).toMatchObject({ start: 8, end: 9 });
    expect(report.lines[0]!.error).toBeUndefined();
  });

  it('exit status 0 when every line is right; a readable report without --json, in German', async () => {
    expect((await run(['--check'], '(1 + i)(1 + j)\n= 1 + i + j + k\n')).status).toBe(0);
    const { out } = await run(['--check', '--lang', 'de'], WORKING);
    expect(out).toContain('Aufgabe: [1, (0, 1, 1)] · [1, (1, 0, 0)]');
    expect(out).toContain('  2 ✗ = 1 + i + j·i + k·i');
    expect(out).toContain('Die erste falsche Zeile ist Zeile 2.');
  });

  it('the text report prints the difference of a wrong line, which the message does not repeat', async () => {
    // (1 + i)(1 + j) = 1 + i + j + k; minus the line 2 + 2i: −1 − i + j + k
    const { out } = await run(['--check'], '(1 + i)(1 + j)\n= 2 + 2i\n');
    const lines = out.split('\n');
    const at = lines.findIndex((l) => l.includes('2 ✗ = 2 + 2i'));
    expect(lines[at + 1]).toContain('Differs from the task');
    expect(lines[at + 2]).toBe('      Difference task − line: −1 − i + j + k');
    expect(out.match(/−1 − i \+ j \+ k/g)).toHaveLength(1);
  });
});

describe('warnings', () => {
  it('--json carries a top-level warnings list: undefined letters read as real numbers', async () => {
    const { out } = await run(['--json', 'q·p'], '');
    const line = JSON.parse(out) as { warnings: { code: string; name: string; de: string; en: string }[] };
    expect(line.warnings.map((w) => [w.code, w.name])).toEqual([
      ['undefined-symbol', 'q'],
      ['undefined-symbol', 'p'],
    ]);
    const plain = JSON.parse((await run(['--json', '(1 + i)(1 + j)'], '')).out) as { warnings: unknown[] };
    expect(plain.warnings).toEqual([]);
  });

  it('the text report says it after the result', async () => {
    expect((await run(['--lang', 'de', 'conj(q)'], '')).out).toContain('Hinweis: q ist nicht definiert');
  });
});
