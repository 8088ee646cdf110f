/**
 * Uniformly distributed random rotations.
 */
import { quat } from './quat';
import type { Quat } from './quat';

/** A source of uniform random numbers in [0, 1), like `Math.random`; inject a seeded one for tests. */
export type RandomSource = () => number;

/**
 * A uniformly random unit quaternion (uniform on the 3-sphere, so a uniformly random rotation), by
 * Shoemake's subgroup algorithm ("Uniform random rotations", Graphics Gems III, 1992):
 * with u₀, u₁, u₂ uniform in [0, 1), r₁ = √(1 − u₀), r₂ = √u₀, θ₁ = 2πu₁, θ₂ = 2πu₂:
 * q = [r₂ cos θ₂, (r₁ sin θ₁, r₁ cos θ₁, r₂ sin θ₂)].
 */
export function randomUnit(rng: RandomSource = Math.random): Quat {
  const u0 = rng();
  const theta1 = 2 * Math.PI * rng();
  const theta2 = 2 * Math.PI * rng();
  const r1 = Math.sqrt(1 - u0);
  const r2 = Math.sqrt(u0);
  return quat(r2 * Math.cos(theta2), r1 * Math.sin(theta1), r1 * Math.cos(theta1), r2 * Math.sin(theta2));
}
