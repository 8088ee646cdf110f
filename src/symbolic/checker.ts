// The checker of a student's working, apart from index.ts: the calculator's first derivation never
// runs it, so the page loads it (with the error messages it writes into its verdicts) only with the
// check view or the engine worker's first check.
export { checkWorking, type CheckedLine, type CheckedWorking, type Verdict } from './check/working';
