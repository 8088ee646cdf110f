// The paper's examples end to end through calculate(), each expected value worked out by hand here
// (comments) and cross-checked in floating point with src/math.
import { describe, expect, it } from 'vitest';
import type { Scalar } from '../../src/algebra';
import {
  ONE,
  PI,
  ZERO,
  add,
  int,
  isZero,
  mul,
  ratio,
  sqrtOf,
  sub,
  symbol,
  toInfix,
  toNumber,
} from '../../src/algebra';
import { calculate } from '../../src/symbolic/engine';
import type { Calculation } from '../../src/symbolic/engine';
import { valueComponents } from '../../src/symbolic/evaluate/value';
import * as M from '../../src/math';
import { PAPER_EXAMPLES as X } from './examples';

function ok(input: string): Extract<Calculation, { ok: true }> {
  const c = calculate(input);
  if (!c.ok) throw new Error(`${input}: ${c.error.code}`);
  return c;
}

function components(input: string): readonly Scalar[] {
  return valueComponents(ok(input).value);
}

function expectExact(input: string, expected: readonly Scalar[]): void {
  const got = components(input);
  expect(got.length).toBe(expected.length);
  got.forEach((c, n) => expect(isZero(sub(c, expected[n]!)), `${input} component ${n}`).toBe(true));
}

function numbers(input: string): number[] {
  return components(input).map((c) => toNumber(c)!);
}

const r3 = sqrtOf(3);

describe('paper examples, exact values computed by hand', () => {
  it('§2.2: [3, (3, 4, 5)] + [2, (4, 6, 8)] = [5, (7, 10, 13)] (3+2, 3+4, 4+6, 5+8)', () => {
    expectExact(X.add, [int(5), int(7), int(10), int(13)]);
  });

  it('§2.3: (1 + j + k)(1 + i) = 1 + i + 2j (not the printed 1 + i + j)', () => {
    // 1·1 + 1·i + j·1 + j·i + k·1 + k·i = 1 + i + j − k + k + j
    expectExact(X.multiply, [ONE, ONE, int(2), ZERO]);
    expectExact(X.multiplyBrackets, [ONE, ONE, int(2), ZERO]);
    const f = M.mul(M.quat(1, 0, 1, 1), M.quat(1, 1, 0, 0));
    expect(numbers(X.multiply)).toEqual([f.s, f.x, f.y, f.z]);
  });

  it("§2.3: the general product is the paper's expanded formula", () => {
    const s = symbol('s');
    const x = symbol('x');
    const y = symbol('y');
    const z = symbol('z');
    const s2 = symbol("s'");
    const x2 = symbol("x'");
    const y2 = symbol("y'");
    const z2 = symbol("z'");
    const m = mul;
    // s s' − (x x' + y y' + z z'), i(s x' + s' x + y z' − z y'), j(s y' + s' y + z x' − x z'), k(s z' + s' z + x y' − y x')
    expectExact(X.multiplyGeneral, [
      sub(m(s, s2), add(add(m(x, x2), m(y, y2)), m(z, z2))),
      sub(add(add(m(s, x2), m(s2, x)), m(y, z2)), m(z, y2)),
      sub(add(add(m(s, y2), m(s2, y)), m(z, x2)), m(x, z2)),
      sub(add(add(m(s, z2), m(s2, z)), m(x, y2)), m(y, x2)),
    ]);
  });

  it('§2.4–2.6: conjugate, norm √30, inverse q*/30', () => {
    expectExact(X.conjugate, [ONE, int(-2), int(-3), int(-4)]);
    expectExact(X.norm, [sqrtOf(30)]); // 1 + 4 + 9 + 16 = 30
    expectExact(X.inverse, [ratio(1, 30), ratio(-2, 30), ratio(-3, 30), ratio(-4, 30)]);
  });

  it('§3.3: q·p·q* = √3 i + j + 6k in every way of writing it', () => {
    // x = 2 cos 30° = √3, y = 2 cos² 30° − 1/2 = 3/2 − 1/2 = 1, z = 6 cos² 30° + 3/2 = 9/2 + 3/2 = 6
    for (const input of [X.rotation, X.rotationAsPrinted, X.rotationRot])
      expectExact(input, [ZERO, r3, ONE, int(6)]);
    const q = M.fromAxisAngle(M.vec3(0, 0, -1), M.degToRad(60));
    const v = M.rotateVector(q, M.vec3(0, 2, 6));
    const [, x, y, z] = numbers(X.rotation);
    expect(x).toBeCloseTo(v.x, 12);
    expect(y).toBeCloseTo(v.y, 12);
    expect(z).toBeCloseTo(v.z, 12);
  });

  it('§3.1: polar(q) is q itself (the derivation carries ‖q‖, θ, n̂)', () => {
    expectExact(X.polar, [mul(ratio(1, 2), r3), ZERO, ZERO, ratio(-1, 2)]);
  });

  it('§3.4: rot(k, 90°)·rot(i, 90°) = [1/2, (1/2, 1/2, 1/2)]', () => {
    // (√2/2)(1 + k)·(√2/2)(1 + i) = (1/2)(1 + i + k + ki) = (1/2)(1 + i + j + k)
    expectExact(X.compose, [ratio(1, 2), ratio(1, 2), ratio(1, 2), ratio(1, 2)]);
  });

  it('§3.4: matrix(cos 30° − 0,5k) is the rotation by −60° about z; equals src/math toMat3', () => {
    const c = ratio(1, 2);
    const s = mul(ratio(1, 2), r3);
    // Rz(−60°) = [[cos, sin, 0], [−sin, cos, 0], [0, 0, 1]]
    expectExact(X.matrix, [c, s, ZERO, mul(int(-1), s), c, ZERO, ZERO, ZERO, ONE]);
    const m = M.toMat3(M.quat(Math.sqrt(3) / 2, 0, 0, -0.5));
    const got = numbers(X.matrix);
    // src/math stores Mat3 column-major like three.js; compare entry by entry through entry3
    for (let r = 0; r < 3; r++)
      for (let col = 0; col < 3; col++) expect(got[3 * r + col]).toBeCloseTo(M.entry3(m, r, col), 12);
  });

  it('§3.4: euler(30°, 45°, 60°) equals Rx(γ)·Ry(β)·Rz(α) of src/math', () => {
    const got = numbers('euler(30°, 45°, 60°)');
    const rad = M.degToRad;
    const want = M.mulMat3(
      M.axisRotationMat3('X', rad(60)),
      M.mulMat3(M.axisRotationMat3('Y', rad(45)), M.axisRotationMat3('Z', rad(30))),
    );
    for (let r = 0; r < 3; r++)
      for (let col = 0; col < 3; col++) expect(got[3 * r + col]).toBeCloseTo(M.entry3(want, r, col), 12);
  });
});

describe('language features', () => {
  it.each([
    ['0,5 + 0.25', [ratio(3, 4)]],
    ['30°', [mul(ratio(1, 6), PI)]],
    ['cos(15°)', [mul(ratio(1, 4), add(sqrtOf(6), sqrtOf(2)))]],
    ['(1 + i)^2', [ZERO, int(2), ZERO, ZERO]],
    ['(1 + i)^-1', [ratio(1, 2), ratio(-1, 2), ZERO, ZERO]],
    ['i^*', [ZERO, int(-1), ZERO, ZERO]],
    ['normalize(3i + 4j)', [ZERO, ratio(3, 5), ratio(4, 5), ZERO]],
    ['dot((1, 2, 3), (4, 5, 6))', [int(32)]],
    ['cross((1, 0, 0), (0, 1, 0))', [ZERO, ZERO, ONE]],
    ['axis(rot((0, 0, 2), 60°))', [ZERO, ZERO, ONE]],
    ['angle(rot((0, 0, 2), 60°))', [mul(ratio(1, 3), PI)]],
    ['exp(0)', [ONE]],
    ['log(1)', [ZERO]],
    ['slerp(1, k, 1/2)', [mul(ratio(1, 2), sqrtOf(2)), ZERO, ZERO, mul(ratio(1, 2), sqrtOf(2))]],
    ['(1 + i)/2', [ratio(1, 2), ratio(1, 2), ZERO, ZERO]],
    ['sqrt(12)', [mul(int(2), r3)]],
  ] as const)('%s', (input, expected) => expectExact(input, expected));

  it('exp and log of a quaternion are inverse on a half turn about k: log(exp(π/2·k)) = π/2·k', () => {
    expectExact('log(exp(pi/2 k))', [ZERO, ZERO, ZERO, mul(ratio(1, 2), PI)]);
    // exp(π/2·k) = cos(π/2) + k sin(π/2) = k
    expectExact('exp(pi/2 k)', [ZERO, ZERO, ZERO, ONE]);
  });

  it('slerp halfway from 1 to rot(k, 90°) is rot(k, 45°) = cos 22.5° + sin 22.5°·k, reduced', () => {
    // â = 1, b̂ = cos 45° + k sin 45°, Ω = 45°: the point at t = 1/2 is cos 22.5° + k sin 22.5°
    expectExact('slerp(rot((0,0,1),0°), rot((0,0,1),90°), 1/2)', components('cos(22.5°) + sin(22.5°)k'));
    const text = toInfix(components('slerp(rot((0,0,1),0°), rot((0,0,1),90°), 1/2)')[0]!);
    expect(text).not.toContain('√');
  });

  it('slerp(1 + i, 2j, 1/3) = √6/4·(1 + i) + j/2 (Ω = 90°: sin 60°·â + sin 30°·b̂)', () => {
    const s6 = mul(ratio(1, 4), sqrtOf(6));
    expectExact('slerp(1 + i, 2j, 1/3)', [s6, s6, ratio(1, 2), ZERO]);
  });

  it('slerp(a, b, t) matches src/math slerp at t = 1/3', () => {
    const got = numbers('slerp(rot(i, 40°), rot(j, 100°), 1/3)');
    const f = M.slerp(
      M.fromAxisAngle(M.vec3(1, 0, 0), M.degToRad(40)),
      M.fromAxisAngle(M.vec3(0, 1, 0), M.degToRad(100)),
      1 / 3,
    );
    expect(got[0]).toBeCloseTo(f.s, 12);
    expect(got[1]).toBeCloseTo(f.x, 12);
    expect(got[2]).toBeCloseTo(f.y, 12);
    expect(got[3]).toBeCloseTo(f.z, 12);
  });

  it('assignments are returned as bindings', () => {
    const c = ok('q = 1 + i; p = q^2; p');
    expect([...c.bindings.keys()]).toEqual(['q', 'p']);
    expect(valueComponents(c.bindings.get('p')!).map((s) => toNumber(s))).toEqual([0, 2, 0, 0]);
  });
});

describe('arccos in the language (what the infix printer emits for non-exact angles)', () => {
  it('arccos(1/2) = π/3, and an atom re-parses to the same value', () => {
    expectExact('arccos(1/2)', [mul(ratio(1, 3), PI)]);
    const atom = components('arccos(1/3)')[0]!;
    expectExact(toInfix(atom), [atom]);
  });
});
