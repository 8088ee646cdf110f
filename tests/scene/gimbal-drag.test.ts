// The angle a dragged ring ends at: α and γ go round (one turn is 360°), β stops at the lock.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ringAngle } from '../../src/scene/gimbal-drag';

describe('ringAngle', () => {
  it('wraps α and γ into (−180°, 180°] without changing the orientation', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('alpha' as const, 'gamma' as const),
        fc.double({ min: -5000, max: 5000, noNaN: true }),
        (ring, deg) => {
          const wrapped = ringAngle(ring, deg);
          expect(wrapped).toBeGreaterThan(-180);
          expect(wrapped).toBeLessThanOrEqual(180);
          const turns = (deg - wrapped) / 360;
          expect(Math.abs(turns - Math.round(turns))).toBeLessThan(1e-9);
        },
      ),
    );
    expect(ringAngle('gamma', 190)).toBe(-170);
    expect(ringAngle('alpha', -180)).toBe(180);
    expect(ringAngle('alpha', 180)).toBe(180);
    expect(ringAngle('gamma', -190)).toBe(170);
  });

  it('stops β at ±90° (the lock) and leaves it alone inside', () => {
    expect(ringAngle('beta', 120)).toBe(90);
    expect(ringAngle('beta', -95)).toBe(-90);
    expect(ringAngle('beta', 42.5)).toBe(42.5);
  });
});
