// Issue 10: a `…To` twin is only as fast as three.js if TurboFan inlines it into the per-frame code
// that calls it. It does so for a function of at most 460 bytes of bytecode
// (`--max-inlined-bytecode-size`, the same in Node and Chromium); fromMat3To (544) and fromEulerTo
// (521) were over it and were a real call each time, which was their whole gap to three.js. This
// asks TurboFan itself, in a Node of its own (inlining-probe.ts), for each twin called from a small
// function: inlined, or why not (reason 5 is the bytecode limit). No timing.
import { spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const TWINS = [
  'mulTo',
  'rotateVectorFastTo',
  'slerpTo',
  'toMat3To',
  'toMat4To',
  'fromMat3To',
  'toEulerTo',
  'fromEulerTo',
];

/** The trace lines "Inlining … <SharedFunctionInfo twin>} into … <SharedFunctionInfo caller>}", as [twin, caller]. */
function inlinings(trace: string): [string, string][] {
  const pattern = /^Inlining .*?<SharedFunctionInfo (\w+)>\} into .*?<SharedFunctionInfo (\w+)>\}/gm;
  return [...trace.matchAll(pattern)].map((match) => [match[1]!, match[2]!]);
}

describe('TurboFan inlines every …To twin into its caller', () => {
  it('for all eight twins of issue 10', () => {
    const probe = fileURLToPath(new URL('./inlining-probe.ts', import.meta.url));
    // The trace goes to a file: V8 prints it with C stdio, and a pipe, which Node makes
    // non-blocking, drops what does not fit its buffer (tens of KB of a 110 KB trace).
    const dir = mkdtempSync(join(tmpdir(), 'qlab-inlining-'));
    const traceFile = join(dir, 'trace.txt');
    const out = openSync(traceFile, 'w');
    const run = spawnSync(
      process.execPath,
      [
        '--allow-natives-syntax',
        '--trace-turbo-inlining',
        // every compilation on the main thread, feedback from the first call: no tier-up races
        '--no-concurrent-recompilation',
        '--no-lazy-feedback-allocation',
        '--import',
        'tsx',
        probe,
      ],
      { encoding: 'utf8', stdio: ['ignore', out, 'pipe'] },
    );
    closeSync(out);
    const trace = readFileSync(traceFile, 'utf8');
    rmSync(dir, { recursive: true, force: true });
    expect(run.status, run.stderr).toBe(0);
    const inlined = inlinings(trace);
    const refusal = (twin: string) =>
      trace.match(new RegExp(`^Cannot consider .*<SharedFunctionInfo ${twin}>.*$`, 'm'))?.[0] ??
      'no trace line';
    const notInlined = TWINS.filter(
      (twin) => !inlined.some(([callee, caller]) => callee === twin && caller === `call_${twin}`),
    ).map((twin) => `${twin}: ${refusal(twin)}`);
    expect(notInlined).toEqual([]);
  }, 60_000);
});
