// The one statement loop that the calculator and the working check share: statements in order, an
// assignment binding its name for the statements after it (not for its own right-hand side), the
// visitor seeing each value before the binding. Values worked out by hand.
import { describe, expect, it } from 'vitest';
import { toText } from '../../../src/algebra';
import { calculate, valueComponents } from '../../../src/symbolic';
import { checkWorking } from '../../../src/symbolic/checker';
import { Bindings } from '../../../src/symbolic/evaluate/environment';
import { runStatements } from '../../../src/symbolic/evaluate/statements';
import type { Value } from '../../../src/symbolic/evaluate/value';
import { FUNCTION_TABLE, GRAMMAR } from '../../../src/symbolic/functions';
import { parse } from '../../../src/symbolic/parse/parser';

const text = (v: Value | null | undefined) => (v ? valueComponents(v).map((x) => toText(x)) : null);

function statementsOf(source: string) {
  const parsed = parse(source, GRAMMAR);
  if (!parsed.ok) throw new Error(`does not parse: ${source}`);
  return parsed.program.statements;
}

describe('runStatements', () => {
  it('binds each assignment for the statements after it and returns the last value', () => {
    const env = new Bindings(FUNCTION_TABLE);
    // q = 1 + i; q = q·q = (1 + i)² = 1 + 2i + i² = 2i; then q + 1 = 1 + 2i
    const value = runStatements(statementsOf('q = 1 + i; q = q·q; q + 1'), env);
    expect(text(value)).toEqual(['1', '2', '0', '0']);
    expect(text(env.get('q')?.value)).toEqual(['0', '2', '0', '0']);
  });

  it('the visitor sees each value while the name still has its old binding', () => {
    const env = new Bindings(FUNCTION_TABLE);
    const seen: (string[] | null)[] = [];
    runStatements(statementsOf('q = 1 + i; q = q·q'), env, (statement, value) => {
      seen.push(text(value), text(env.get('q')?.value));
    });
    expect(seen).toEqual([['1', '1', '0', '0'], null, ['0', '2', '0', '0'], ['1', '1', '0', '0']]);
  });

  it('no statements: null, nothing bound', () => {
    const env = new Bindings(FUNCTION_TABLE);
    expect(runStatements([], env)).toBeNull();
    expect(env.has('q')).toBe(false);
  });
});

describe('the calculator and the check read a task alike', () => {
  const tasks = [
    'q = 1 + i; p = 2j; q·p',
    'q = rot((0,0,1), 90°); q*i*conj(q)',
    'a = 2; q = a + i; q = q·q; q',
  ];
  it.each(tasks)('%s: the calculated value is a right line of working', (task) => {
    const calculation = calculate(task);
    if (!calculation.ok) throw new Error(`fails: ${task}`);
    const line = `= ${valueComponents(calculation.value)
      .map((x, n) => `(${toText(x)})${['', 'i', 'j', 'k'][n]}`)
      .join(' + ')}`;
    expect(checkWorking(task, [line]).lines.map((l) => l.verdict)).toEqual(['right']);
  });
});
