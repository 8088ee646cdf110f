/**
 * Run by `inlining.test.ts` in a Node of its own, with `--allow-natives-syntax
 * --trace-turbo-inlining`: each `…To` twin is called from a small function of its own,
 * `call_<twin>`, which is warmed up and then optimized by TurboFan, whose trace says whether the
 * twin was inlined into it. (`%` natives are not TypeScript; `new Function` parses them at run time.)
 */
import * as m from '../../src/math';

const native = (call: string) => new Function('f', `%${call}(f)`) as (f: () => unknown) => void;
const prepare = native('PrepareFunctionForOptimization');
const optimizeOnNextCall = native('OptimizeFunctionOnNextCall');

const q = m.quat(0.5, 0.5, 0.5, 0.5),
  r = m.normalize(m.quat(0.6, 0.1, 0.7, 0.2)),
  v = m.vec3(1, 2, 3),
  mat = m.toMat3(r),
  angles: m.EulerAngles = { sequence: 'XYZ', convention: 'intrinsic', angles: [0.1, 0.2, 0.3] };
const outQ = m.createQuat(),
  outV = m.createVec3(),
  outM3 = m.createMat3(),
  outM4 = m.createMat4(),
  outE = m.createEulerResult();

// the callers' names are what the trace prints: `call_` and the twin's name
const callers = [
  function call_mulTo() {
    return m.mulTo(outQ, q, r);
  },
  function call_rotateVectorFastTo() {
    return m.rotateVectorFastTo(outV, q, v);
  },
  function call_slerpTo() {
    return m.slerpTo(outQ, q, r, 0.3);
  },
  function call_toMat3To() {
    return m.toMat3To(outM3, r);
  },
  function call_toMat4To() {
    return m.toMat4To(outM4, r);
  },
  function call_fromMat3To() {
    return m.fromMat3To(outQ, mat);
  },
  function call_toEulerTo() {
    return m.toEulerTo(outE, r, 'XYZ');
  },
  function call_fromEulerTo() {
    return m.fromEulerTo(outQ, angles);
  },
];

for (const caller of callers) {
  prepare(caller);
  // calls that record the twin as the call target, which inlining needs
  for (let i = 0; i < 100; i++) caller();
  optimizeOnNextCall(caller);
  caller();
}
