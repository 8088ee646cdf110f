/**
 * The hot operations of src/math next to three.js and gl-matrix, and a ratio table measured in
 * interleaved rounds: every round times each implementation once (in a rotating order), so a
 * machine that gets busier or quieter during the run affects all of them alike. Each case's figure
 * is its fastest round; the whole measurement is repeated in several runs, and the table shows the
 * ratios src/math ÷ three.js and ÷ gl-matrix as the median and range over those runs (≤ 1 = as fast
 * as three.js or faster).
 *
 * `quat.bench.ts` registers the same cases as vitest benchmarks and prints this table in
 * `npm run bench`; `npx tsx tests/math/quat-ratios.ts` prints the table alone.
 *
 * Each case runs its operation once on each of N random inputs (nothing is constant-folded and the
 * timer's cost is spread over N operations). The immutable src/math functions return new values
 * (that allocation is part of their cost); the `…To` twins, three.js and gl-matrix write into
 * preallocated objects, their idiomatic use. gl-matrix runs with its default Float32Array storage.
 */
import { pathToFileURL } from 'node:url';
import { mat3 as glMat3Module, quat as glQuatModule, vec3 as glVec3Module } from 'gl-matrix';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import * as mathModule from '../../src/math';
import type { EulerAngles, Mat3, Quat, Vec3 } from '../../src/math';
import { seededRandom } from './helpers';

// Under vitest, vite's module runner turns every use of an imported name into a getter call on the
// module's namespace object (`__vi_import_0__.mul(...)`). That getter would be timed too, for
// src/math and gl-matrix but not for three.js's methods; so every function is read once, here,
// into a local binding.
const {
  createEulerResult,
  createMat3,
  createMat4,
  createQuat,
  createVec3,
  fromEuler,
  fromEulerTo,
  fromMat3,
  fromMat3To,
  mul,
  mulTo,
  randomUnit,
  rotateVector,
  rotateVectorFast,
  rotateVectorFastTo,
  slerp,
  slerpTo,
  toEuler,
  toEulerTo,
  toMat3,
  toMat3To,
  toMat4,
  toMat4To,
  vec3,
} = mathModule;
const glQuat = { ...glQuatModule };
const glVec3 = { ...glVec3Module };
const glMat3 = { ...glMat3Module };

export type Library = 'src/math' | 'three.js' | 'gl-matrix';

export interface BenchCase {
  /** The operation compared (one row group of the table). */
  readonly op: string;
  readonly name: string;
  readonly library: Library;
  /** Runs the operation once on each of the N inputs. */
  readonly run: () => void;
}

export const N = 1024;
const rng = seededRandom(42);
const qs: Quat[] = Array.from({ length: N }, () => randomUnit(rng));
const rs: Quat[] = Array.from({ length: N }, () => randomUnit(rng));
const vs: Vec3[] = Array.from({ length: N }, () => vec3(rng() * 2 - 1, rng() * 2 - 1, rng() * 2 - 1));
const ts: number[] = Array.from({ length: N }, () => rng());
const ms: Mat3[] = qs.map(toMat3);
const es: EulerAngles[] = qs.map((q) => toEuler(q, 'XYZ'));

const threeQ = qs.map((q) => new Quaternion(q.x, q.y, q.z, q.s));
const threeR = rs.map((q) => new Quaternion(q.x, q.y, q.z, q.s));
const threeV = vs.map((v) => new Vector3(v.x, v.y, v.z));
const threeM = qs.map((q) => new Matrix4().makeRotationFromQuaternion(new Quaternion(q.x, q.y, q.z, q.s)));
const threeE = es.map((e) => new Euler(e.angles[0], e.angles[1], e.angles[2], 'XYZ'));
const glQ = qs.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.s));
const glR = rs.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.s));
const glV = vs.map((v) => glVec3.fromValues(v.x, v.y, v.z));
// gl-matrix mat3 is column-major: the transpose of our row-major Mat3
const glM = ms.map((m) => glMat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]));
// gl-matrix's fromEuler takes degrees
const glE = es.map((e) => e.angles.map((a) => (a * 180) / Math.PI) as [number, number, number]);

const outQ = createQuat();
const outV = createVec3();
const outM3 = createMat3();
const outM4 = createMat4();
const outE = createEulerResult();
const threeOutQ = new Quaternion();
const threeOutV = new Vector3();
const threeOutM = new Matrix4();
const threeOutE = new Euler();
const glOutQ = glQuat.create();
const glOutV = glVec3.create();
const glOutM = glMat3.create();

let sink: unknown;
/** Keeps the results observable, so no engine can drop the work. */
export const lastResult = () => sink;

// Every case is its own loop over the N inputs: one shared loop calling an `op(i)` callback would
// make that call site megamorphic and add the same call cost to every library.
export const CASES: readonly BenchCase[] = [
  // prettier-ignore
  { op: 'mul', name: 'src/math mul', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = mul(qs[i]!, rs[i]!); } },
  // prettier-ignore
  { op: 'mul', name: 'src/math mulTo', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = mulTo(outQ, qs[i]!, rs[i]!); } },
  // prettier-ignore
  { op: 'mul', name: 'three.js multiplyQuaternions', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutQ.multiplyQuaternions(threeQ[i]!, threeR[i]!); } },
  // prettier-ignore
  { op: 'mul', name: 'gl-matrix quat.multiply', library: 'gl-matrix', run: () => { for (let i = 0; i < N; i++) sink = glQuat.multiply(glOutQ, glQ[i]!, glR[i]!); } },

  // prettier-ignore
  { op: 'rotate vector', name: 'src/math rotateVectorFast', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = rotateVectorFast(qs[i]!, vs[i]!); } },
  // prettier-ignore
  { op: 'rotate vector', name: 'src/math rotateVectorFastTo', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = rotateVectorFastTo(outV, qs[i]!, vs[i]!); } },
  // prettier-ignore
  { op: 'rotate vector', name: 'src/math rotateVector (q·p·q⁻¹)', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = rotateVector(qs[i]!, vs[i]!); } },
  // prettier-ignore
  { op: 'rotate vector', name: 'three.js applyQuaternion', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutV.copy(threeV[i]!).applyQuaternion(threeQ[i]!); } },
  // prettier-ignore
  { op: 'rotate vector', name: 'gl-matrix vec3.transformQuat', library: 'gl-matrix', run: () => { for (let i = 0; i < N; i++) sink = glVec3.transformQuat(glOutV, glV[i]!, glQ[i]!); } },

  // prettier-ignore
  { op: 'slerp', name: 'src/math slerp', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = slerp(qs[i]!, rs[i]!, ts[i]!); } },
  // prettier-ignore
  { op: 'slerp', name: 'src/math slerpTo', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = slerpTo(outQ, qs[i]!, rs[i]!, ts[i]!); } },
  // prettier-ignore
  { op: 'slerp', name: 'three.js slerpQuaternions', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutQ.slerpQuaternions(threeQ[i]!, threeR[i]!, ts[i]!); } },
  // prettier-ignore
  { op: 'slerp', name: 'gl-matrix quat.slerp', library: 'gl-matrix', run: () => { for (let i = 0; i < N; i++) sink = glQuat.slerp(glOutQ, glQ[i]!, glR[i]!, ts[i]!); } },

  // prettier-ignore
  { op: 'toMat3', name: 'src/math toMat3', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = toMat3(qs[i]!); } },
  // prettier-ignore
  { op: 'toMat3', name: 'src/math toMat3To', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = toMat3To(outM3, qs[i]!); } },
  // prettier-ignore
  { op: 'toMat3', name: 'three.js makeRotationFromQuaternion', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutM.makeRotationFromQuaternion(threeQ[i]!); } },
  // prettier-ignore
  { op: 'toMat3', name: 'gl-matrix mat3.fromQuat', library: 'gl-matrix', run: () => { for (let i = 0; i < N; i++) sink = glMat3.fromQuat(glOutM, glQ[i]!); } },

  // three.js has one rotation matrix type (Matrix4), so it is the reference for both sizes.
  // prettier-ignore
  { op: 'toMat4', name: 'src/math toMat4', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = toMat4(qs[i]!); } },
  // prettier-ignore
  { op: 'toMat4', name: 'src/math toMat4To', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = toMat4To(outM4, qs[i]!); } },
  // prettier-ignore
  { op: 'toMat4', name: 'three.js makeRotationFromQuaternion', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutM.makeRotationFromQuaternion(threeQ[i]!); } },

  // prettier-ignore
  { op: 'fromMat3', name: 'src/math fromMat3 (checked)', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = fromMat3(ms[i]!); } },
  // prettier-ignore
  { op: 'fromMat3', name: 'src/math fromMat3To (unchecked)', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = fromMat3To(outQ, ms[i]!); } },
  // prettier-ignore
  { op: 'fromMat3', name: 'three.js setFromRotationMatrix', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutQ.setFromRotationMatrix(threeM[i]!); } },
  // prettier-ignore
  { op: 'fromMat3', name: 'gl-matrix quat.fromMat3', library: 'gl-matrix', run: () => { for (let i = 0; i < N; i++) sink = glQuat.fromMat3(glOutQ, glM[i]!); } },

  // prettier-ignore
  { op: 'toEuler', name: 'src/math toEuler XYZ', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = toEuler(qs[i]!, 'XYZ'); } },
  // prettier-ignore
  { op: 'toEuler', name: 'src/math toEulerTo XYZ', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = toEulerTo(outE, qs[i]!, 'XYZ'); } },
  // prettier-ignore
  { op: 'toEuler', name: 'three.js Euler.setFromQuaternion', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutE.setFromQuaternion(threeQ[i]!, 'XYZ'); } },

  // prettier-ignore
  { op: 'fromEuler', name: 'src/math fromEuler XYZ', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = fromEuler(es[i]!); } },
  // prettier-ignore
  { op: 'fromEuler', name: 'src/math fromEulerTo XYZ', library: 'src/math', run: () => { for (let i = 0; i < N; i++) sink = fromEulerTo(outQ, es[i]!); } },
  // prettier-ignore
  { op: 'fromEuler', name: 'three.js Quaternion.setFromEuler', library: 'three.js', run: () => { for (let i = 0; i < N; i++) sink = threeOutQ.setFromEuler(threeE[i]!); } },
  // prettier-ignore
  { op: 'fromEuler', name: 'gl-matrix quat.fromEuler', library: 'gl-matrix', run: () => { for (let i = 0; i < N; i++) { const e = glE[i]!; sink = glQuat.fromEuler(glOutQ, e[0], e[1], e[2], 'xyz'); } } },
];

export interface RatioRow {
  readonly op: string;
  readonly name: string;
  readonly library: Library;
  /** Median over the runs of the time per single operation (each run's figure is its fastest round). */
  readonly nsPerOp: number;
  /** nsPerOp ÷ three.js's for the same op, per run (≤ 1: at least as fast as three.js). */
  readonly ratios: readonly number[];
  /** The same ÷ gl-matrix, per run; empty where gl-matrix has no such operation. */
  readonly glRatios: readonly number[];
}

function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** How often each case's run must repeat to take about `sampleMs` (timer cost and resolution spread thin). */
function calibrate(sampleMs: number): number[] {
  return CASES.map((c) => {
    let reps = 1;
    for (;;) {
      const start = performance.now();
      for (let r = 0; r < reps; r++) c.run();
      if (performance.now() - start >= sampleMs / 4 || reps >= 1 << 16) return Math.max(1, reps * 4);
      reps *= 2;
    }
  });
}

/**
 * One run: every case timed in `rounds` interleaved rounds (in an order rotated from round to round)
 * after `warmup` unrecorded ones, all cases with the same inputs and the same warm-up. A case's
 * figure is its fastest round: on a shared machine the other processes only ever add time (a
 * preempted sample is slower, never faster), so the minimum is the estimate least moved by them,
 * where the median drifts with the load.
 */
function measureRun(repeats: readonly number[], rounds: number, warmup: number): number[] {
  const best = CASES.map(() => Infinity);
  for (let round = 0; round < warmup + rounds; round++) {
    for (let k = 0; k < CASES.length; k++) {
      const index = (k + round) % CASES.length;
      const c = CASES[index]!;
      const reps = repeats[index]!;
      const start = performance.now();
      for (let r = 0; r < reps; r++) c.run();
      const ns = ((performance.now() - start) * 1e6) / (reps * N);
      if (round >= warmup && ns < best[index]!) best[index] = ns;
    }
  }
  return best;
}

/**
 * Times every case in `runs` independent runs (see {@link measureRun}) and gives, per case, the
 * median time and each run's ratio to three.js and to gl-matrix, so the table can show their spread.
 */
export function measureRatios(runs = 3, rounds = 40, warmup = 5, sampleMs = 1): RatioRow[] {
  const repeats = calibrate(sampleMs);
  const perRun = Array.from({ length: runs }, () => measureRun(repeats, rounds, warmup));
  const reference = (op: string, library: Library) =>
    CASES.findIndex((r) => r.op === op && r.library === library);
  return CASES.map((c, i) => {
    const three = reference(c.op, 'three.js');
    const gl = reference(c.op, 'gl-matrix');
    return {
      op: c.op,
      name: c.name,
      library: c.library,
      nsPerOp: median(perRun.map((ns) => ns[i]!)),
      ratios: perRun.map((ns) => ns[i]! / ns[three]!),
      glRatios: gl < 0 ? [] : perRun.map((ns) => ns[i]! / ns[gl]!),
    };
  });
}

/** "0.87 (0.85–0.90)": the median of a ratio over the runs and its range. */
function spread(ratios: readonly number[]): string {
  if (ratios.length === 0) return '';
  return `${median(ratios).toFixed(2)} (${Math.min(...ratios).toFixed(2)}–${Math.max(...ratios).toFixed(2)})`;
}

/** The rows as a text table, with the worst src/math ÷ three.js ratio among the `…To` twins. */
export function formatRatios(rows: readonly RatioRow[]): string {
  const runs = rows[0]?.ratios.length ?? 0;
  const lines = [
    `src/math, three.js and gl-matrix in interleaved rounds, ${runs} runs: time per operation (median of the runs' fastest rounds),`,
    'ratio ÷ three.js and ÷ gl-matrix as median (range) over the runs; ≤ 1 is the goal',
    `${'operation'.padEnd(15)}${'implementation'.padEnd(38)}${'ns/op'.padStart(8)}${'÷ three.js'.padStart(20)}${'÷ gl-matrix'.padStart(20)}`,
  ];
  for (const r of rows)
    lines.push(
      `${r.op.padEnd(15)}${r.name.padEnd(38)}${r.nsPerOp.toFixed(2).padStart(8)}${spread(r.ratios).padStart(20)}${spread(r.glRatios).padStart(20)}`,
    );
  const twins = rows.filter((r) => r.library === 'src/math' && /To\b/.test(r.name));
  const worstOf = (r: RatioRow) => Math.max(...r.ratios);
  const worst = twins.reduce((a, b) => (worstOf(b) > worstOf(a) ? b : a));
  lines.push(`worst …To twin ÷ three.js in any run: ${worstOf(worst).toFixed(2)} (${worst.name})`);
  return lines.join('\n');
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  console.log(formatRatios(measureRatios()));
}
