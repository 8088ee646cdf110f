// Issue 10: a `…To` twin is only as fast as three.js if TurboFan inlines it into the per-frame code
// that calls it. It does so for a function of at most 460 bytes of bytecode
// (`--max-inlined-bytecode-size`, the same in Node and Chromium); fromMat3To (544) and fromEulerTo
// (521) were over it and were a real call each time, which was their whole gap to three.js. This
// asks TurboFan itself, in a Node of its own (inlining-probe.ts), for each twin called from a small
// function: inlined, or why not (reason 5 is the bytecode limit). No timing.
import { spawnSync } from 'node:child_process';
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
      { encoding: 'utf8', maxBuffer: 64 << 20 },
    );
    expect(run.status, run.stderr).toBe(0);
    const inlined = inlinings(run.stdout);
    const refusal = (twin: string) =>
      run.stdout.match(new RegExp(`^Cannot consider .*<SharedFunctionInfo ${twin}>.*$`, 'm'))?.[0] ??
      'no trace line';
    const notInlined = TWINS.filter(
      (twin) => !inlined.some(([callee, caller]) => callee === twin && caller === `call_${twin}`),
    ).map((twin) => `${twin}: ${refusal(twin)}`);
    expect(notInlined).toEqual([]);
  }, 60_000);
});
