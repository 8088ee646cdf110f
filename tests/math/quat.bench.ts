/**
 * `npm run bench`: the hot operations of src/math against three.js and gl-matrix in one run.
 * vitest prints per-`describe` summaries ("… x faster than …"); the table printed at the end gives
 * each library's time per operation and its ratio to three.js.
 *
 * Each benchmark call runs the operation once on each of 1024 random inputs (so nothing is
 * constant-folded and the timer's own cost is spread over 1024 operations) and keeps the results
 * in a sink; the table divides by 1024. Our functions return new immutable values (that allocation is
 * part of the measured cost); three.js and gl-matrix write into preallocated objects, their
 * idiomatic use. gl-matrix runs with its default Float32Array storage.
 */
import { mat3 as glMat3Module, quat as glQuatModule, vec3 as glVec3Module } from 'gl-matrix';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { bench, describe } from 'vitest';
import type { Task } from 'tinybench';
import * as mathModule from '../../src/math';
import type { Mat3, Quat, Vec3 } from '../../src/math';
import { seededRandom } from './helpers';

// vitest runs this file through vite's module runner, which turns every use of an imported name
// into a getter call on the module's namespace object (`__vi_import_0__.mul(...)`). That getter
// would be timed too, for src/math and gl-matrix but not for three.js's methods; so every function
// is read once, here, into a local binding.
const { fromMat3, mul, randomUnit, rotateVector, rotateVectorFast, slerp, toMat3, toMat4, vec3 } = mathModule;
const glQuat = { ...glQuatModule };
const glVec3 = { ...glVec3Module };
const glMat3 = { ...glMat3Module };

const N = 1024;
const rng = seededRandom(42);
const qs: Quat[] = Array.from({ length: N }, () => randomUnit(rng));
const rs: Quat[] = Array.from({ length: N }, () => randomUnit(rng));
const vs: Vec3[] = Array.from({ length: N }, () => vec3(rng() * 2 - 1, rng() * 2 - 1, rng() * 2 - 1));
const ts: number[] = Array.from({ length: N }, () => rng());
const ms: Mat3[] = qs.map(toMat3);

const threeQ = qs.map((q) => new Quaternion(q.x, q.y, q.z, q.s));
const threeR = rs.map((q) => new Quaternion(q.x, q.y, q.z, q.s));
const threeV = vs.map((v) => new Vector3(v.x, v.y, v.z));
const threeM = qs.map((q) => new Matrix4().makeRotationFromQuaternion(new Quaternion(q.x, q.y, q.z, q.s)));
const glQ = qs.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.s));
const glR = rs.map((q) => glQuat.fromValues(q.x, q.y, q.z, q.s));
const glV = vs.map((v) => glVec3.fromValues(v.x, v.y, v.z));
// gl-matrix mat3 is column-major: the transpose of our row-major Mat3
const glM = ms.map((m) => glMat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]));

const threeOutQ = new Quaternion();
const threeOutV = new Vector3();
const threeOutM = new Matrix4();
const glOutQ = glQuat.create();
const glOutV = glVec3.create();
const glOutM = glMat3.create();

let sink: unknown;

// ---- explicit ratio table -------------------------------------------------------------------
// vitest's bench runner does not run afterAll hooks, so the table is built from tinybench's own
// 'complete' events (each bench's Task reports its mean time) and printed after the last bench.
type Library = 'src/math' | 'three.js' | 'gl-matrix';
const results = new Map<string, Map<string, { library: Library; meanNs: number }>>();
let expected = 0;
let completed = 0;

function printTable(): void {
  const lines = [
    '',
    'Quaternion Lab bench: mean time per operation and ratio to three.js (> 1 = faster than three.js)',
  ];
  lines.push(
    `${'operation'.padEnd(16)}${'implementation'.padEnd(34)}${'ns/op'.padStart(10)}${'× three.js'.padStart(13)}`,
  );
  for (const [group, entries] of results) {
    const reference = [...entries.values()].find((e) => e.library === 'three.js')?.meanNs;
    for (const [name, { meanNs }] of entries) {
      const ratio = reference === undefined ? '–' : (reference / meanNs).toFixed(2);
      lines.push(
        `${group.padEnd(16)}${name.padEnd(34)}${meanNs.toFixed(1).padStart(10)}${ratio.padStart(13)}`,
      );
    }
  }
  console.log(lines.join('\n'));
}

/**
 * `bench` that also records its mean time for the table. Every body is its own loop over the N
 * inputs: one shared loop calling an `op(i)` callback would make that call site megamorphic and add
 * the same call cost to every library.
 */
function measured(group: string, name: string, library: Library, fn: () => void): void {
  expected++;
  bench(name, fn, {
    setup: (task: Task, mode) => {
      if (mode !== 'run') return;
      task.addEventListener('complete', () => {
        const mean = task.result?.mean;
        if (mean === undefined) return;
        if (!results.has(group)) results.set(group, new Map());
        results.get(group)!.set(name, { library, meanNs: (mean * 1e6) / N });
        if (++completed === expected) printTable();
      });
    },
  });
}

describe('mul (Hamilton product)', () => {
  const g = 'mul';
  measured(g, 'src/math mul', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = mul(qs[i]!, rs[i]!);
  });
  measured(g, 'three.js multiplyQuaternions', 'three.js', () => {
    for (let i = 0; i < N; i++) sink = threeOutQ.multiplyQuaternions(threeQ[i]!, threeR[i]!);
  });
  measured(g, 'gl-matrix quat.multiply', 'gl-matrix', () => {
    for (let i = 0; i < N; i++) sink = glQuat.multiply(glOutQ, glQ[i]!, glR[i]!);
  });
});

describe('rotate vector', () => {
  const g = 'rotate vector';
  measured(g, 'src/math rotateVectorFast', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = rotateVectorFast(qs[i]!, vs[i]!);
  });
  measured(g, 'src/math rotateVector (q·p·q⁻¹)', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = rotateVector(qs[i]!, vs[i]!);
  });
  measured(g, 'three.js applyQuaternion', 'three.js', () => {
    for (let i = 0; i < N; i++) sink = threeOutV.copy(threeV[i]!).applyQuaternion(threeQ[i]!);
  });
  measured(g, 'gl-matrix vec3.transformQuat', 'gl-matrix', () => {
    for (let i = 0; i < N; i++) sink = glVec3.transformQuat(glOutV, glV[i]!, glQ[i]!);
  });
});

describe('slerp', () => {
  const g = 'slerp';
  measured(g, 'src/math slerp', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = slerp(qs[i]!, rs[i]!, ts[i]!);
  });
  measured(g, 'three.js slerpQuaternions', 'three.js', () => {
    for (let i = 0; i < N; i++) sink = threeOutQ.slerpQuaternions(threeQ[i]!, threeR[i]!, ts[i]!);
  });
  measured(g, 'gl-matrix quat.slerp', 'gl-matrix', () => {
    for (let i = 0; i < N; i++) sink = glQuat.slerp(glOutQ, glQ[i]!, glR[i]!, ts[i]!);
  });
});

describe('to matrix', () => {
  const g = 'to matrix';
  measured(g, 'src/math toMat3', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = toMat3(qs[i]!);
  });
  measured(g, 'src/math toMat4', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = toMat4(qs[i]!);
  });
  measured(g, 'three.js makeRotationFromQuaternion', 'three.js', () => {
    for (let i = 0; i < N; i++) sink = threeOutM.makeRotationFromQuaternion(threeQ[i]!);
  });
  measured(g, 'gl-matrix mat3.fromQuat', 'gl-matrix', () => {
    for (let i = 0; i < N; i++) sink = glMat3.fromQuat(glOutM, glQ[i]!);
  });
});

describe('from matrix', () => {
  const g = 'from matrix';
  measured(g, 'src/math fromMat3 (checked)', 'src/math', () => {
    for (let i = 0; i < N; i++) sink = fromMat3(ms[i]!);
  });
  measured(g, 'three.js setFromRotationMatrix', 'three.js', () => {
    for (let i = 0; i < N; i++) sink = threeOutQ.setFromRotationMatrix(threeM[i]!);
  });
  measured(g, 'gl-matrix quat.fromMat3', 'gl-matrix', () => {
    for (let i = 0; i < N; i++) sink = glQuat.fromMat3(glOutQ, glM[i]!);
  });
});

// keep the sink observable so no engine can drop the work
export const lastResult = () => sink;
