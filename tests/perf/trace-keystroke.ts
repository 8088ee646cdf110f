// Where a keystroke's main-thread time goes, from a Chromium trace: types KEYS coefficients into
// §3.3 (or the product) with the bench's measurement, and prints, per key, the self CPU time (thread time) of each
// kind of trace event on the page's main thread between the marks around the keys (script, style,
// layout, paint, commit …), the key's phases (its answer's task, the wait for the frame, the frame
// that paints the answer and its parts), the layouts forced by script, and the worker's time.
// A diagnostic for speed work: `npx tsx tests/perf/trace-keystroke.ts DIST [rotation|product]`
// (STILL=1: reduced motion, no animated preview; TIMELINE=N: key N's tasks in order, DETAIL=1 with
// their costliest events). A build instrumented for the occasion with pairs of
// `performance.mark('NAME-s')` / `performance.mark('NAME-e')` around parts of the key's work gets
// each part's CPU per key too (sum over the key, median over keys): how the answer's task divides.
import { openKeystrokePage } from './keystroke-page';
import { keystrokeScript, type KeyTiming } from './keystroke-script';
import { median } from './median';
import { startTrace, type TraceEvent } from './trace';

const KEYS = 20;
const {
  page,
  expr: EXPR,
  close,
} = await openKeystrokePage(process.argv.slice(2), {
  viewport: { width: 1280, height: 800 },
});
const stopTrace = await startTrace<TraceEvent>(page, [
  'devtools.timeline',
  'disabled-by-default-devtools.timeline',
  'blink.user_timing',
  'v8.execute',
  'toplevel',
  '__metadata',
]);
const keys = await page.evaluate<KeyTiming[]>(
  keystrokeScript(Array.from({ length: KEYS }, (_, i) => EXPR(7 + i))),
);
const wall = keys.map((k) => k.ms);
const events = await stopTrace();
await close();

const threadName = new Map<string, string>();
for (const e of events)
  if (e.ph === 'M' && e.name === 'thread_name') threadName.set(`${e.pid}:${e.tid}`, e.args?.name ?? '');
const marks = (name: string) => events.filter((e) => e.name === name).map((e) => e.ts);
const starts = marks('qlab-key-start');
const ends = marks('qlab-key-end');
const inKey = (ts: number) => starts.some((s, i) => ts >= s && ts <= (ends[i] ?? -1));

/** Self time by event name on threads whose name matches, within the keys' windows (µs). */
function selfTimes(thread: RegExp): Map<string, number> {
  const self = new Map<string, number>();
  const byThread = new Map<string, TraceEvent[]>();
  for (const e of events) {
    if (e.ph !== 'X' || e.dur === undefined || !inKey(e.ts)) continue;
    const key = `${e.pid}:${e.tid}`;
    if (!thread.test(threadName.get(key) ?? '')) continue;
    (byThread.get(key) ?? byThread.set(key, []).get(key)!).push(e);
  }
  for (const list of byThread.values()) {
    list.sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);
    const stack: TraceEvent[] = [];
    for (const e of list) {
      while (stack.length && stack.at(-1)!.ts + stack.at(-1)!.dur! <= e.ts) stack.pop();
      const parent = stack.at(-1);
      const cpu = e.tdur ?? 0;
      if (parent) self.set(parent.name, (self.get(parent.name) ?? 0) - cpu);
      self.set(e.name, (self.get(e.name) ?? 0) + cpu);
      stack.push(e);
    }
  }
  return self;
}

console.log(
  `keystroke → painted: median ${median(wall).toFixed(1)} ms (${wall.map((t) => t.toFixed(0)).join(' ')}); frames ${keys.map((k) => k.frames).join(' ')}`,
);
for (const [label, pattern] of [
  ['main thread', /CrRendererMain/],
  ['worker', /DedicatedWorker/],
  ['compositor', /Compositor/],
] as const) {
  const self = selfTimes(pattern);
  const total = [...self.values()].reduce((a, b) => a + b, 0);
  console.log(`\n${label}: ${(total / KEYS / 1000).toFixed(2)} ms per key`);
  [...self.entries()]
    .sort((a, b) => b[1] - a[1])
    .slice(0, 14)
    .forEach(([name, us]) => console.log(`  ${(us / KEYS / 1000).toFixed(2).padStart(6)} ${name}`));
}
// The script entered from the event loop, by function (inclusive CPU time): which callback costs what.
const calls = new Map<string, number>();
let outer = -1;
for (const e of events
  .filter((e) => e.ph === 'X' && e.name === 'FunctionCall' && inKey(e.ts))
  .filter((e) => /CrRendererMain/.test(threadName.get(`${e.pid}:${e.tid}`) ?? ''))
  .sort((a, b) => a.ts - b.ts)) {
  if (e.ts < outer) continue;
  outer = e.ts + (e.dur ?? 0);
  const d = e.args?.data;
  const key = `${d?.functionName || '(anon)'} ${d?.url?.split('/').pop() ?? ''}:${d?.lineNumber ?? ''}`;
  calls.set(key, (calls.get(key) ?? 0) + (e.tdur ?? 0));
}
console.log('\nscript by entry function (inclusive CPU per key):');
[...calls.entries()]
  .sort((a, b) => b[1] - a[1])
  .slice(0, 12)
  .forEach(([name, us]) => console.log(`  ${(us / KEYS / 1000).toFixed(2).padStart(6)} ${name}`));
// The key's phases (medians): its answer's task, the wait for the frame, and the frame that paints
// the answer (the first main frame after the answer is in the page), with that frame's parts.
{
  const main = events
    .filter((e) => e.ph === 'X' && e.dur !== undefined && e.name === 'ThreadControllerImpl::RunTask')
    .filter((e) => /CrRendererMain/.test(threadName.get(`${e.pid}:${e.tid}`) ?? ''))
    .sort((a, b) => a.ts - b.ts);
  const answers = marks('qlab-key-answer');
  const rows = starts.map((start, i) => {
    const answer = answers[i] ?? NaN;
    const task = main.filter((e) => e.ts <= answer && e.ts + e.dur! >= answer).at(-1);
    const frame = main.find((e) => e.ts > answer && e.args?.src_func === 'ScheduledActionSendBeginMainFrame');
    const inFrame = (name: string) =>
      events
        .filter((e) => e.name === name && frame && e.ts >= frame.ts && e.ts <= frame.ts + frame.dur!)
        .filter((e) => /CrRendererMain/.test(threadName.get(`${e.pid}:${e.tid}`) ?? ''))
        .reduce((sum, e) => sum + (e.tdur ?? 0), 0) / 1000;
    return {
      'answer task CPU': (task?.tdur ?? NaN) / 1000,
      'frame begins after key': ((frame?.ts ?? NaN) - start) / 1000,
      'frame CPU': (frame?.tdur ?? NaN) / 1000,
      ...Object.fromEntries(
        ['FireAnimationFrame', 'UpdateLayoutTree', 'Layout', 'PrePaint', 'Paint', 'Layerize', 'Commit'].map(
          (name) => [`  ${name}`, inFrame(name)],
        ),
      ),
    };
  });
  console.log('\nper key (median ms):');
  for (const key of Object.keys(rows[0] ?? {}))
    console.log(
      `  ${median(rows.map((r) => r[key as keyof typeof r]))
        .toFixed(2)
        .padStart(6)} ${key}`,
    );
}
const forced = events.filter(
  (e) => (e.name === 'Layout' || e.name === 'UpdateLayoutTree') && e.args?.data?.stackTrace && inKey(e.ts),
);
console.log(`\nforced by script (style/layout with a stack): ${(forced.length / KEYS).toFixed(1)} per key`);
// TIMELINE=N: key N's main-thread tasks in order (start after the key's mark, wall and CPU), each
// with its costliest children: which task of the keystroke (input, answer, frame, idle) costs what.
if (process.env.TIMELINE) {
  const n = Number(process.env.TIMELINE);
  const [from, to] = [starts[n] ?? 0, ends[n] ?? 0];
  const main = events
    .filter((e) => e.ph === 'X' && e.dur !== undefined && e.ts >= from && e.ts <= to)
    .filter((e) => /CrRendererMain/.test(threadName.get(`${e.pid}:${e.tid}`) ?? ''))
    .sort((a, b) => a.ts - b.ts || b.dur! - a.dur!);
  console.log(`\nkey ${n}: ${((to - from) / 1000).toFixed(1)} ms`);
  let end = -1;
  for (const task of main) {
    if (task.ts < end) continue;
    end = task.ts + task.dur!;
    if ((task.tdur ?? 0) < 100) continue;
    const inside = main.filter((e) => e !== task && e.ts >= task.ts && e.ts + e.dur! <= end);
    const byName = new Map<string, number>();
    for (const e of inside) byName.set(e.name, Math.max(byName.get(e.name) ?? 0, 0) + (e.tdur ?? 0));
    const top = [...byName.entries()]
      .filter(([name]) => !/RunTask|ThreadController|mojo/.test(name))
      .sort((a, b) => b[1] - a[1])
      .slice(0, 6)
      .map(([name, us]) => `${name} ${(us / 1000).toFixed(1)}`)
      .join(', ');
    const fn = inside.find((e) => e.name === 'FunctionCall')?.args?.data?.functionName ?? '';
    console.log(
      `  +${((task.ts - from) / 1000).toFixed(1).padStart(5)} ${(task.tdur! / 1000).toFixed(1).padStart(5)} ms ${fn} | ${top}`,
    );
    if (process.env.DETAIL)
      for (const e of inside.filter((e) => (e.tdur ?? 0) > 50))
        console.log(
          `      ${((e.tdur ?? 0) / 1000).toFixed(2)} ${e.name} ${JSON.stringify(e.args ?? {}).slice(0, 160)}`,
        );
  }
}
// The parts marked NAME-s … NAME-e in an instrumented build: their CPU per key (thread clock).
{
  const parts = new Map<string, number[]>();
  const open = new Map<string, number>();
  let key = -1;
  for (const e of events
    .filter((e) => e.tts !== undefined && /^(qlab-key-start|.+-[se])$/.test(e.name))
    .sort((a, b) => a.ts - b.ts)) {
    if (e.name === 'qlab-key-start') key++;
    const [, name, end] = /^(.+)-([se])$/.exec(e.name) ?? [];
    if (!name || key < 0) continue;
    if (end === 's') open.set(name, e.tts!);
    else {
      const sums = parts.get(name) ?? parts.set(name, Array<number>(KEYS).fill(0)).get(name)!;
      sums[key] = (sums[key] ?? 0) + e.tts! - (open.get(name) ?? e.tts!);
    }
  }
  if (parts.size > 0) console.log('\nmarked parts (median CPU ms per key):');
  for (const [name, sums] of parts) console.log(`  ${(median(sums) / 1000).toFixed(2).padStart(6)} ${name}`);
}
