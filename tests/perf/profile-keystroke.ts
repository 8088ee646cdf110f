// Where a keystroke's time goes: serves the bench's build, types KEYS coefficients into §3.3 and
// prints Chromium's Performance.getMetrics deltas and the JavaScript self time by function. The
// keys are the bench's (keystroke-script.ts). The sampling profiler slows the script it samples
// (a key's task took about three times its traced CPU time): read the shares, not the times.
// A diagnostic for speed work (`npx tsx tests/perf/profile-keystroke.ts [dist-dir] [expr-kind]`).
import { openKeystrokePage } from './keystroke-page';
import { keystrokeScript, type KeyTiming } from './keystroke-script';

const { page, expr: EXPR, close } = await openKeystrokePage(process.argv.slice(2));
const cdp = await page.context().newCDPSession(page);
await cdp.send('Performance.enable');
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
const metrics = async () =>
  Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
const before = await metrics();
await cdp.send('Profiler.start');
const times = (
  await page.evaluate<KeyTiming[]>(keystrokeScript(Array.from({ length: 20 }, (_, i) => EXPR(7 + i))))
).map((k) => k.ms);
const { profile } = await cdp.send('Profiler.stop');
const after = await metrics();
console.log('keystroke ms', times.map((t) => t.toFixed(0)).join(' '));
for (const key of [
  'TaskDuration',
  'ScriptDuration',
  'LayoutDuration',
  'RecalcStyleDuration',
  'LayoutCount',
  'RecalcStyleCount',
  'Nodes',
])
  console.log(key, ((after[key]! - before[key]!) / 20).toFixed(4), '(per key)');
const self = new Map<string, number>();
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const dt = profile.timeDeltas!;
profile.samples!.forEach((id, i) => {
  const n = byId.get(id)!;
  const f = n.callFrame;
  const key = `${f.functionName || '(anon)'} ${f.url.split('/').pop()}:${f.lineNumber}`;
  self.set(key, (self.get(key) ?? 0) + (dt[i] ?? 0) / 1000);
});
[...self.entries()]
  .sort((a, b) => b[1] - a[1])
  .slice(0, 30)
  .forEach(([k, v]) => console.log((v / 20).toFixed(2), k));
await close();
