import { describe, expect, it } from 'vitest';
import { randomUnit } from '../../src/math';
import { expectClose, seededRandom } from './helpers';

describe('randomUnit (Shoemake’s subgroup algorithm)', () => {
  const N = 200_000;
  const rng = seededRandom(20240601);
  const qs = Array.from({ length: N }, () => randomUnit(rng));
  const mean = (f: (q: (typeof qs)[number]) => number) => qs.reduce((acc, q) => acc + f(q), 0) / N;

  it('is a unit quaternion', () => {
    for (const q of qs.slice(0, 1000)) expectClose(Math.hypot(q.s, q.x, q.y, q.z), 1, 1e-15);
  });

  it('uses the injected random source (same seed → same quaternion)', () => {
    expect(randomUnit(seededRandom(7))).toEqual(randomUnit(seededRandom(7)));
    expect(randomUnit(seededRandom(7))).not.toEqual(randomUnit(seededRandom(8)));
    // u = (0, 0, 0): r₂ = 0, θ₁ = 0 → [0, (0, 1, 0)]
    expect(randomUnit(() => 0)).toEqual({ s: 0, x: 0, y: 1, z: 0 });
  });

  // Uniform on S³: each coordinate has density (2/π)√(1 − s²) on [−1, 1], so
  // E|s| = (4/π)∫₀¹ s√(1 − s²) ds = 4/(3π) ≈ 0.4244 and E[s²] = 1/4 (by symmetry of the four squares summing to 1).
  // (Standard error of the mean of |s| over 200 000 samples ≈ 0.265/√200000 ≈ 6e-4.)
  it('mean of |c| is 4/(3π) for every component c', () => {
    for (const key of ['s', 'x', 'y', 'z'] as const) {
      expect(Math.abs(mean((q) => Math.abs(q[key])) - 4 / (3 * Math.PI))).toBeLessThan(3e-3);
    }
  });

  it('mean of c² is 1/4 and mean of c is 0 for every component c', () => {
    for (const key of ['s', 'x', 'y', 'z'] as const) {
      expect(Math.abs(mean((q) => q[key] * q[key]) - 0.25)).toBeLessThan(3e-3);
      expect(Math.abs(mean((q) => q[key]))).toBeLessThan(5e-3);
    }
  });

  // Uniform rotations have angle density (1 − cos θ)/π on [0, π], so E[θ] = (1/π)(π²/2 + 2) = π/2 + 2/π ≈ 2.2074.
  it('mean rotation angle is π/2 + 2/π', () => {
    expect(
      Math.abs(mean((q) => 2 * Math.acos(Math.min(1, Math.abs(q.s)))) - (Math.PI / 2 + 2 / Math.PI)),
    ).toBeLessThan(5e-3);
  });
});
