import { describe, expect, it } from 'vitest';
import { calculate } from '../../src/symbolic/engine';
import { rotationViewQuery } from '../../src/ui/calculator/rotation-link';

function ok(expr: string) {
  const calculation = calculate(expr);
  if (!calculation.ok) throw new Error(`engine rejected ${expr}`);
  return calculation;
}

describe('rotationViewQuery', () => {
  it("opens the paper's §3.3 rotation: 60° about (0, 0, −1), the point (0, 2, 6)", () => {
    // q = cos 30° − sin 30°·k is the half angle 30° about −z, i.e. 60° about (0, 0, −1).
    const params = new URLSearchParams(
      rotationViewQuery(ok('q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*'), 'de')!,
    );
    expect(params.get('view')).toBe('rotation');
    expect(params.get('axis')).toBe('0,0,-1');
    expect(Number(params.get('angle'))).toBeCloseTo(60, 9);
    expect(params.get('point')).toBe('0,2,6');
    expect(params.get('lang')).toBe('de');
  });

  it('reads q·p·q⁻¹ with a non-unit q by its direction', () => {
    // q = 2 + 2k: 90° about z (half angle 45°); p = i.
    const params = new URLSearchParams(rotationViewQuery(ok('(2 + 2k) · i · inv(2 + 2k)'), 'en')!);
    expect(params.get('axis')).toBe('0,0,1');
    expect(Number(params.get('angle'))).toBeCloseTo(90, 9);
    expect(params.get('point')).toBe('1,0,0');
  });

  it.each(['(1 + j + k)(1 + i)', 'q = a + bk; q · i · q*', 'rot((0,0,1), 90°)'])(
    'gives none for %s',
    (expr) => {
      expect(rotationViewQuery(ok(expr), 'en')).toBeNull();
    },
  );
});
