// Which keystrokes the calculator answers on the page's thread (src/ui/calculator/engine/thread-cost.ts).
import { describe, expect, it } from 'vitest';
import { calculateWithin } from '../../src/symbolic';
import {
  CHEAP_MS,
  CHEAP_WORK,
  createThreadCost,
  PAGE_RUN,
  shapeOf,
} from '../../src/ui/calculator/engine/thread-cost';
import { courseExpressions } from '../build/katex-corpus';
import { LIMIT_INPUTS } from '../fixtures/hostile-corpus';

describe('the kind of an expression', () => {
  it('is the same when only a short number changed', () => {
    expect(shapeOf('(1 + j + 7k)(1 + i)')).toBe(shapeOf('(1 + j + 26k)(1 + i)'));
    expect(shapeOf('q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*')).toBe(
      shapeOf('q = cos(45°) - 0,5k; p = 2j + 123k; q · p · q*'),
    );
  });

  it('differs when anything else changed, or a long number', () => {
    expect(shapeOf('(1 + j + 7k)(1 + i)')).not.toBe(shapeOf('(1 + j + 7k)(1 + j)'));
    expect(shapeOf('(1 + j + 7k)(1 + i)')).not.toBe(shapeOf('(1 + j + 7k)(1 + i)(1 + i)'));
    expect(shapeOf('√1234')).not.toBe(shapeOf('√1235'));
  });

  it('keeps a zero, which makes a product vanish', () => {
    expect(shapeOf('0(a + bi)(c + dj)')).not.toBe(shapeOf('1(a + bi)(c + dj)'));
    expect(shapeOf('0,0(a + bi)')).toBe(shapeOf('0(a + bi)'));
  });

  it('is none for a power (its cost grows with the exponent) or input that does not read', () => {
    expect(shapeOf('q^*')).not.toBeNull(); // the conjugate, no power
    expect(shapeOf('(1 + i)^3')).toBeNull();
    expect(shapeOf('(a + b)²')).toBeNull();
    expect(shapeOf('1 + $')).toBeNull();
  });
});

describe('the memory of costs', () => {
  it('calls an expression cheap only when its kind took at most CHEAP_MS last time', () => {
    const costs = createThreadCost();
    expect(costs.cheap('(1 + j + 7k)(1 + i)')).toBe(false);
    costs.took('(1 + j + 7k)(1 + i)', CHEAP_MS / 2);
    expect(costs.cheap('(1 + j + 8k)(1 + i)')).toBe(true);
    expect(costs.cheap('(1 + j + 8k)(1 + j)')).toBe(false);
    costs.took('(1 + j + 9k)(1 + i)', CHEAP_MS * 2);
    expect(costs.cheap('(1 + j + 7k)(1 + i)')).toBe(false);
  });

  it('never calls a power cheap, however fast it was', () => {
    const costs = createThreadCost();
    costs.took('(1 + i)^2', 0.1);
    expect(costs.cheap('(1 + i)^3')).toBe(false);
  });
});

describe('the work the page’s thread may do', () => {
  // Five general quaternions multiplied: 9,109 term products, a kind that is cheap when one factor
  // is (5 − 5) and not when it is (5 − 4).
  const five = '(a+bi+cj+dk)(e+fi+gj+hk)(l+mi+nj+ok)(r+si+tj+uk)(v+wi+xj+yk)';

  it('holds the two examples of the bench and a product of four quaternions', () => {
    for (const text of ['(1 + j + k)(1 + i)', 'q = cos(30°) + sin(30°)k\np = i\nq·p·q*', five.slice(0, -13)])
      expect(calculateWithin(text, CHEAP_WORK)).not.toBeNull();
  });

  it('stops an expansion of the same kind as a vanishing one', () => {
    expect(shapeOf(`(5-5)${five}`)).toBe(shapeOf(`(5-4)${five}`));
    expect(calculateWithin(`(5-5)${five}`, CHEAP_WORK)).not.toBeNull();
    expect(calculateWithin(`(5-4)${five}`, CHEAP_WORK)).toBeNull();
  });
});

describe('the input the page’s thread tries at all', () => {
  it('holds every expression of the course, and not a product of a thousand conjugates', () => {
    const course = courseExpressions();
    expect(course.length).toBeGreaterThan(20);
    for (const text of course) expect(text.length).toBeLessThanOrEqual(PAGE_RUN.length);
    const conjugates = LIMIT_INPUTS.find((input) => input.name === 'q* a thousand times')!.expr;
    expect(conjugates.length).toBeGreaterThan(PAGE_RUN.length);
  });
});
