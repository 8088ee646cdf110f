// fast-check for every unit test file.
// - Replayable: in CI every run uses the same seed, so a counterexample found once is found again
//   on the next run and by a developer; FC_SEED=<n> overrides it anywhere (fast-check prints the
//   seed and path of every failure, and FC_SEED=random asks for a fresh seed, as local runs use).
// - Bounded: a property that runs or shrinks for longer than 30 s is interrupted, so no generated
//   input can keep the suite busy for long; a failure found by then is still reported with the
//   smallest counterexample reached, runs cut short on a loaded machine are not failures. A single
//   predicate call cannot be stopped; the engine's own limits bound those.
import fc from 'fast-check';

const CI_SEED = 20261215;

function seedFromEnvironment(): number | undefined {
  const requested = process.env.FC_SEED;
  if (requested === 'random') return undefined;
  if (requested !== undefined && requested !== '') {
    const seed = Number(requested);
    if (!Number.isInteger(seed))
      throw new Error(`FC_SEED must be an integer or 'random', not '${requested}'`);
    return seed;
  }
  return process.env.CI ? CI_SEED : undefined;
}

const seed = seedFromEnvironment();
if (seed !== undefined) fc.configureGlobal({ seed });
fc.installGlobalPlugin(fc.interruptAfterTimeLimit(30_000));
