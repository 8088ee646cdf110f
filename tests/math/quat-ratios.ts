/**
 * The hot operations of src/math next to three.js and gl-matrix, and a ratio table measured in
 * interleaved rounds. The table shows src/math ÷ three.js and ÷ gl-matrix as the median and range
 * over several runs (≤ 1 = as fast as three.js or faster), and a noise floor: the same src/math
 * code loaded twice (`…(module copy)`, a second instance of `src/math/euler.ts`) measured as two
 * contenders, copy ÷ original. A ratio closer to 1 than that floor says nothing.
 *
 * Why the measurement is built the way it is:
 * V8 compiles each contender's loop on its own, and identical loops compiled separately in one
 * process run at different, stable speeds (up to 1.5× apart for toEuler; min and median agree, so it
 * is not machine noise, but what the JIT made of that one compilation). One closure per contender
 * therefore measures one draw of that lottery, which is the ≈ 15 % per-process bias seen before.
 * So every case is compiled as `INSTANCES` independent instances per run (`new Function` with a
 * unique source: fresh bytecode, feedback and machine code, nothing shared with another contender
 * or instance), each run compiles new ones, and a case's figure in a run is the median over its
 * instances of each instance's fastest round.
 *
 * Equal conditions otherwise: all contenders of an operation repeat their loop the same number of
 * times per sample (calibrated on the slowest of them), so they get the same calls and the same
 * warm-up; every round visits all instances in a freshly shuffled order (no contender always runs
 * after the same neighbour); each instance has its own result sink. Each case runs its operation
 * once on each of N random inputs (nothing is constant-folded, the timer's cost is spread over N).
 * The immutable src/math functions return new values (that allocation is part of their cost); the
 * `…To` twins, three.js and gl-matrix write into preallocated objects, their idiomatic use.
 * gl-matrix runs with its default Float32Array storage.
 *
 * `quat.bench.ts` prints this table in `npm run bench`; `npx tsx tests/math/quat-ratios.ts` prints
 * it alone.
 */
import { pathToFileURL } from 'node:url';
import { mat3 as glMat3, quat as glQuat, vec3 as glVec3 } from 'gl-matrix';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import * as math from '../../src/math';
import type { EulerAngles, Mat3, Quat, Vec3 } from '../../src/math';
import { seededRandom } from './helpers';

/**
 * A second instance of the Euler module: the same source, its own functions (the noise check). The
 * query makes it a different module to both vite and Node; a variable keeps TypeScript from resolving it.
 */
const eulerCopyUrl = '../../src/math/euler.ts?copy';
const eulerCopy = (await import(/* @vite-ignore */ eulerCopyUrl)) as typeof import('../../src/math/euler');
if (eulerCopy.toEulerTo === math.toEulerTo) throw new Error('the module copy is the original module');

export type Library = 'src/math' | 'three.js' | 'gl-matrix';

export interface BenchCase {
  /** The operation compared (one row group of the table). */
  readonly op: string;
  readonly name: string;
  readonly library: Library;
  /** One instance of the case's loop: runs the operation once on each of the N inputs. */
  readonly run: () => void;
}

/** A case as source: the expression evaluated for input i, over the names of {@link SCOPE}. */
interface CaseSource {
  readonly op: string;
  /** The library and the label, "three.js setFromRotationMatrix". */
  readonly name: string;
  readonly library: Library;
  readonly expression: string;
  /** Noise check: the same code as the case `copyOf`, compiled from a second module instance. */
  readonly copyOf?: string;
}

/** One contender of an operation: library, label, expression, and for a module copy the original's label. */
type Contender = readonly [library: Library, label: string, expression: string, copyOf?: string];

export const N = 1024;
const rng = seededRandom(42);
const qs: Quat[] = Array.from({ length: N }, () => math.randomUnit(rng));
const rs: Quat[] = Array.from({ length: N }, () => math.randomUnit(rng));
const vs: Vec3[] = Array.from({ length: N }, () => math.vec3(rng() * 2 - 1, rng() * 2 - 1, rng() * 2 - 1));
const ts: number[] = Array.from({ length: N }, () => rng());
const ms: Mat3[] = qs.map(math.toMat3);
const es: EulerAngles[] = qs.map((q) => math.toEuler(q, 'XYZ'));

/**
 * Everything a case's loop may name. The loops are compiled by `new Function` with these as
 * parameters, so each name is a plain captured variable (no module namespace getter of vite's
 * module runner is timed, for any library).
 */
const SCOPE = {
  N,
  qs,
  rs,
  vs,
  ts,
  ms,
  es,
  threeQ: qs.map((q) => new Quaternion(q.x, q.y, q.z, q.s)),
  threeR: rs.map((q) => new Quaternion(q.x, q.y, q.z, q.s)),
  threeV: vs.map((v) => new Vector3(v.x, v.y, v.z)),
  threeM: qs.map((q) => new Matrix4().makeRotationFromQuaternion(new Quaternion(q.x, q.y, q.z, q.s))),
  threeE: es.map((e) => new Euler(e.angles[0], e.angles[1], e.angles[2], 'XYZ')),
  glQ: qs.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.s)),
  glR: rs.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.s)),
  glV: vs.map((v) => glVec3.fromValues(v.x, v.y, v.z)),
  // gl-matrix mat3 is column-major: the transpose of our row-major Mat3
  glM: ms.map((m) => glMat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8])),
  // gl-matrix's fromEuler takes degrees
  glE: es.map((e) => e.angles.map((a) => (a * 180) / Math.PI) as [number, number, number]),
  outQ: math.createQuat(),
  outV: math.createVec3(),
  outM3: math.createMat3(),
  outM4: math.createMat4(),
  outE: math.createEulerResult(),
  threeOutQ: new Quaternion(),
  threeOutV: new Vector3(),
  threeOutM: new Matrix4(),
  threeOutE: new Euler(),
  glOutQ: glQuat.create(),
  glOutV: glVec3.create(),
  glOutM: glMat3.create(),
  ...math,
  toEulerToCopy: eulerCopy.toEulerTo,
  fromEulerToCopy: eulerCopy.fromEulerTo,
  glMultiply: glQuat.multiply,
  glTransformQuat: glVec3.transformQuat,
  glSlerp: glQuat.slerp,
  glFromQuat: glMat3.fromQuat,
  glFromMat3: glQuat.fromMat3,
  glFromEuler: glQuat.fromEuler,
};

/** The operations and their contenders, the rows of the table in this order. */
const CONTENDERS: Readonly<Record<string, readonly Contender[]>> = {
  mul: [
    ['src/math', 'mul', 'mul(qs[i], rs[i])'],
    ['src/math', 'mulTo', 'mulTo(outQ, qs[i], rs[i])'],
    ['three.js', 'multiplyQuaternions', 'threeOutQ.multiplyQuaternions(threeQ[i], threeR[i])'],
    ['gl-matrix', 'quat.multiply', 'glMultiply(glOutQ, glQ[i], glR[i])'],
  ],
  'rotate vector': [
    ['src/math', 'rotateVectorFast', 'rotateVectorFast(qs[i], vs[i])'],
    ['src/math', 'rotateVectorFastTo', 'rotateVectorFastTo(outV, qs[i], vs[i])'],
    ['src/math', 'rotateVector (q·p·q⁻¹)', 'rotateVector(qs[i], vs[i])'],
    ['three.js', 'applyQuaternion', 'threeOutV.copy(threeV[i]).applyQuaternion(threeQ[i])'],
    ['gl-matrix', 'vec3.transformQuat', 'glTransformQuat(glOutV, glV[i], glQ[i])'],
  ],
  slerp: [
    ['src/math', 'slerp', 'slerp(qs[i], rs[i], ts[i])'],
    ['src/math', 'slerpTo', 'slerpTo(outQ, qs[i], rs[i], ts[i])'],
    ['three.js', 'slerpQuaternions', 'threeOutQ.slerpQuaternions(threeQ[i], threeR[i], ts[i])'],
    ['gl-matrix', 'quat.slerp', 'glSlerp(glOutQ, glQ[i], glR[i], ts[i])'],
  ],
  toMat3: [
    ['src/math', 'toMat3', 'toMat3(qs[i])'],
    ['src/math', 'toMat3To', 'toMat3To(outM3, qs[i])'],
    ['three.js', 'makeRotationFromQuaternion', 'threeOutM.makeRotationFromQuaternion(threeQ[i])'],
    ['gl-matrix', 'mat3.fromQuat', 'glFromQuat(glOutM, glQ[i])'],
  ],
  // three.js has one rotation matrix type (Matrix4), so it is the reference for both sizes.
  toMat4: [
    ['src/math', 'toMat4', 'toMat4(qs[i])'],
    ['src/math', 'toMat4To', 'toMat4To(outM4, qs[i])'],
    ['three.js', 'makeRotationFromQuaternion', 'threeOutM.makeRotationFromQuaternion(threeQ[i])'],
  ],
  fromMat3: [
    ['src/math', 'fromMat3 (checked)', 'fromMat3(ms[i])'],
    ['src/math', 'fromMat3To (unchecked)', 'fromMat3To(outQ, ms[i])'],
    ['three.js', 'setFromRotationMatrix', 'threeOutQ.setFromRotationMatrix(threeM[i])'],
    ['gl-matrix', 'quat.fromMat3', 'glFromMat3(glOutQ, glM[i])'],
  ],
  toEuler: [
    ['src/math', 'toEuler XYZ', "toEuler(qs[i], 'XYZ')"],
    ['src/math', 'toEulerTo XYZ', "toEulerTo(outE, qs[i], 'XYZ')"],
    ['src/math', 'toEulerTo XYZ (module copy)', "toEulerToCopy(outE, qs[i], 'XYZ')", 'toEulerTo XYZ'],
    ['three.js', 'Euler.setFromQuaternion', "threeOutE.setFromQuaternion(threeQ[i], 'XYZ')"],
  ],
  fromEuler: [
    ['src/math', 'fromEuler XYZ', 'fromEuler(es[i])'],
    ['src/math', 'fromEulerTo XYZ', 'fromEulerTo(outQ, es[i])'],
    ['src/math', 'fromEulerTo XYZ (module copy)', 'fromEulerToCopy(outQ, es[i])', 'fromEulerTo XYZ'],
    ['three.js', 'Quaternion.setFromEuler', 'threeOutQ.setFromEuler(threeE[i])'],
    ['gl-matrix', 'quat.fromEuler', "glFromEuler(glOutQ, glE[i][0], glE[i][1], glE[i][2], 'xyz')"],
  ],
};

const SOURCES: readonly CaseSource[] = Object.entries(CONTENDERS).flatMap(([op, contenders]) =>
  contenders.map(([library, label, expression, copyOf]) => ({
    op,
    name: `${library} ${label}`,
    library,
    expression,
    ...(copyOf === undefined ? {} : { copyOf: `${library} ${copyOf}` }),
  })),
);

let compiled = 0;

/**
 * A fresh instance of a case's loop. The source is unique (it names the instance), so V8's
 * compilation cache cannot hand back an earlier function: new bytecode, new feedback, new machine
 * code. Its `sink` keeps the results observable, so no engine can drop the work.
 */
function compile(source: CaseSource): { run: () => void; last: () => unknown } {
  const names = Object.keys(SCOPE);
  const body = `// ${source.name}, instance ${compiled++}
let sink;
return { run() { for (let i = 0; i < N; i++) sink = ${source.expression}; }, last: () => sink };`;
  const make = new Function(...names, body) as (...values: unknown[]) => {
    run: () => void;
    last: () => unknown;
  };
  return make(...Object.values(SCOPE));
}

/** The cases with one instance each, for vitest's `bench` (tinybench times them one after the other). */
export const CASES: readonly BenchCase[] = SOURCES.map((s) => ({
  op: s.op,
  name: s.name,
  library: s.library,
  run: compile(s).run,
}));

export interface RatioRow {
  readonly op: string;
  readonly name: string;
  readonly library: Library;
  /** Median over the runs of the time per single operation. */
  readonly nsPerOp: number;
  /** nsPerOp ÷ three.js's for the same op, per run (≤ 1: at least as fast as three.js). */
  readonly ratios: readonly number[];
  /** The same ÷ gl-matrix, per run; empty where gl-matrix has no such operation. */
  readonly glRatios: readonly number[];
  /** Slowest ÷ fastest instance of this case, per run: how far the JIT's compilations of one loop differ. */
  readonly instanceSpread: readonly number[];
  /** For a module copy: copy ÷ original per run (the noise floor); empty otherwise. */
  readonly copyRatios: readonly number[];
}

function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** Time of `reps` calls of `run`, in ms. */
function time(run: () => void, reps: number): number {
  const start = performance.now();
  for (let r = 0; r < reps; r++) run();
  return performance.now() - start;
}

/**
 * Calls per sample for each operation: enough that its slowest contender's sample takes about
 * `sampleMs`. Every contender of the operation gets this count, so all get the same calls.
 */
function calibrate(instances: readonly (() => void)[][], sampleMs: number): number[] {
  const perOp = new Map<string, number>();
  SOURCES.forEach((s, c) => {
    let reps = 1;
    while (time(instances[c]![0]!, reps) < sampleMs / 4 && reps < 1 << 16) reps *= 2;
    perOp.set(s.op, Math.min(perOp.get(s.op) ?? Infinity, Math.max(1, reps * 4)));
  });
  return SOURCES.map((s) => perOp.get(s.op)!);
}

/** Fisher–Yates shuffle with the seeded source, in place. */
function shuffle<T>(items: T[], random: () => number): T[] {
  for (let i = items.length - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [items[i], items[j]] = [items[j]!, items[i]!];
  }
  return items;
}

interface RunResult {
  /** Per case: the median over its instances of each instance's fastest round, ns per operation. */
  readonly ns: number[];
  /** Per case: slowest ÷ fastest instance. */
  readonly spread: number[];
}

/**
 * One run: `instances` fresh compilations of every case, timed in `rounds` rounds after `warmup`
 * unrecorded ones; each round visits every instance once, in a shuffled order. An instance's figure
 * is its fastest round: on a shared machine the other processes only ever add time (a preempted
 * sample is slower, never faster), so the minimum is the estimate least moved by them.
 */
function measureRun(
  instances: number,
  rounds: number,
  warmup: number,
  sampleMs: number,
  random: () => number,
): RunResult {
  const runs = SOURCES.map((s) => Array.from({ length: instances }, () => compile(s).run));
  const reps = calibrate(runs, sampleMs);
  const best = runs.map((list) => list.map(() => Infinity));
  const order = SOURCES.flatMap((_, c) => runs[c]!.map((_, k) => [c, k] as const));
  for (let round = 0; round < warmup + rounds; round++) {
    for (const [c, k] of shuffle(order, random)) {
      const ns = (time(runs[c]![k]!, reps[c]!) * 1e6) / (reps[c]! * N);
      if (round >= warmup && ns < best[c]![k]!) best[c]![k] = ns;
    }
  }
  return { ns: best.map(median), spread: best.map((b) => Math.max(...b) / Math.min(...b)) };
}

/**
 * Times every case in `runs` runs (see {@link measureRun}; each compiles its own instances) and
 * gives per case the median time and each run's ratios to three.js, gl-matrix and (copies) the original.
 */
export function measureRatios(runs = 3, instances = 4, rounds = 25, warmup = 5, sampleMs = 0.5): RatioRow[] {
  const random = seededRandom(7);
  const perRun = Array.from({ length: runs }, () => measureRun(instances, rounds, warmup, sampleMs, random));
  const index = (predicate: (s: CaseSource) => boolean) => SOURCES.findIndex(predicate);
  return SOURCES.map((s, i) => {
    const three = index((r) => r.op === s.op && r.library === 'three.js');
    const gl = index((r) => r.op === s.op && r.library === 'gl-matrix');
    const original = s.copyOf === undefined ? -1 : index((r) => r.name === s.copyOf);
    const ratiosTo = (j: number) => (j < 0 ? [] : perRun.map((run) => run.ns[i]! / run.ns[j]!));
    return {
      op: s.op,
      name: s.name,
      library: s.library,
      nsPerOp: median(perRun.map((run) => run.ns[i]!)),
      ratios: ratiosTo(three),
      glRatios: ratiosTo(gl),
      instanceSpread: perRun.map((run) => run.spread[i]!),
      copyRatios: ratiosTo(original),
    };
  });
}

/** "0.87 (0.85–0.90)": the median of a ratio over the runs and its range. */
function spread(ratios: readonly number[]): string {
  if (ratios.length === 0) return '';
  return `${median(ratios).toFixed(2)} (${Math.min(...ratios).toFixed(2)}–${Math.max(...ratios).toFixed(2)})`;
}

/** The rows as a text table, with the noise floor and the worst src/math ÷ three.js ratio among the `…To` twins. */
export function formatRatios(rows: readonly RatioRow[]): string {
  const runs = rows[0]?.ratios.length ?? 0;
  const lines = [
    `src/math, three.js and gl-matrix in shuffled interleaved rounds, ${runs} runs of fresh compilations: time per operation`,
    "(median of the runs' figures, each the median over the instances of their fastest rounds), ratio ÷ three.js and",
    '÷ gl-matrix as median (range) over the runs; ≤ 1 is the goal. "instances" is slowest ÷ fastest compilation of one loop.',
    `${'operation'.padEnd(15)}${'implementation'.padEnd(40)}${'ns/op'.padStart(8)}${'÷ three.js'.padStart(20)}${'÷ gl-matrix'.padStart(20)}${'instances'.padStart(20)}`,
  ];
  for (const r of rows)
    lines.push(
      `${r.op.padEnd(15)}${r.name.padEnd(40)}${r.nsPerOp.toFixed(2).padStart(8)}${spread(r.ratios).padStart(20)}${spread(r.glRatios).padStart(20)}${spread(r.instanceSpread).padStart(20)}`,
    );
  for (const r of rows.filter((row) => row.copyRatios.length > 0))
    lines.push(`noise floor: ${r.name} ÷ original = ${spread(r.copyRatios)}`);
  const twins = rows.filter(
    (r) => r.library === 'src/math' && /To\b/.test(r.name) && r.copyRatios.length === 0,
  );
  const worstOf = (r: RatioRow) => Math.max(...r.ratios);
  const worst = twins.reduce((a, b) => (worstOf(b) > worstOf(a) ? b : a));
  lines.push(`worst …To twin ÷ three.js in any run: ${worstOf(worst).toFixed(2)} (${worst.name})`);
  return lines.join('\n');
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  console.log(formatRatios(measureRatios()));
}
