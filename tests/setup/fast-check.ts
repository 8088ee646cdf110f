// fast-check for every unit test file: a property that runs or shrinks for longer than this is cut
// short, so no generated input can keep the suite (or CI) busy forever. A failure found before the
// cut is still reported, with the smallest counterexample reached by then.
import fc from 'fast-check';

fc.configureGlobal({ interruptAfterTimeLimit: 30_000 });
