// What each script in dist/ costs, and what it is made of: builds the app (vite.config.ts, with
// source maps) into a temporary folder and prints, per .js file, its minified and gzip size and
// the packages and src/ folders its minified code comes from (attributed through the source map),
// then every source that ends up in more than one file (code shipped twice). The total is the
// bench's "all JS in dist/" figure. A diagnostic for issue 10's byte budget:
// `npx tsx tests/perf/chunk-costs.ts [dist-dir]` (with a folder: reads that build instead).
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

interface SourceMap {
  readonly sources: readonly string[];
  readonly mappings: string;
}

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** The fields of one source-map segment (base64 VLQ, each relative to the previous segment's). */
function segmentFields(segment: string): number[] {
  const fields: number[] = [];
  let value = 0;
  let shift = 0;
  for (const char of segment) {
    const digit = BASE64.indexOf(char);
    value += (digit & 31) << shift;
    if (digit & 32) {
      shift += 5;
      continue;
    }
    fields.push(value & 1 ? -(value >>> 1) : value >>> 1);
    value = 0;
    shift = 0;
  }
  return fields;
}

/**
 * Minified characters per source: each segment's text (up to the next segment or the line's end)
 * counts for the source it maps to. Unmapped text (long string literals such as three.js's GLSL,
 * which its own build left as one segment's tail) counts for no source.
 */
function bytesBySource(code: string, map: SourceMap): Map<string, number> {
  const bytes = new Map<string, number>();
  const lines = code.split('\n');
  let source = 0;
  map.mappings.split(';').forEach((line, index) => {
    let column = 0;
    const points: [number, number][] = [];
    for (const segment of line === '' ? [] : line.split(',')) {
      const fields = segmentFields(segment);
      column += fields[0]!;
      if (fields.length > 1) source += fields[1]!;
      points.push([column, fields.length > 1 ? source : -1]);
    }
    const length = lines[index]?.length ?? 0;
    points.forEach(([start, src], k) => {
      if (src < 0) return;
      const name = map.sources[src]!;
      const end = k + 1 < points.length ? points[k + 1]![0] : length;
      bytes.set(name, (bytes.get(name) ?? 0) + end - start);
    });
  });
  return bytes;
}

/** `node_modules/three/build/x.js` → `three`; `…/src/render/katex.ts` → `src/render`; `src/main.ts` → `src`. */
function groupOf(source: string): string {
  const pkg = /node_modules\/((?:@[^/]+\/)?[^/]+)/.exec(source);
  if (pkg) return pkg[1]!;
  const own = /(?:^|\/)src\/(?:([^/]+)\/)?/.exec(source);
  if (own) return own[1] ? `src/${own[1]}` : 'src';
  return source.replace(/^(\.\.\/)+/, '');
}

/** A source's name the same in every map (workers' maps are written from another folder). */
const sourceKey = (source: string) =>
  source.replace(/^(\.\.\/)+/, '').replace(/^.*?(node_modules|src)\//, '$1/');

function jsFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return jsFiles(path);
    return name.endsWith('.js') ? [path] : [];
  });
}

const kib = (bytes: number) => (bytes / 1024).toFixed(1);

function report(dir: string): void {
  const where = new Map<string, { file: string; bytes: number }[]>();
  let total = 0;
  const rows = jsFiles(dir).map((file) => {
    const code = readFileSync(file, 'utf8');
    const gzip = gzipSync(code, { level: 9 }).length;
    total += gzip;
    const groups = new Map<string, number>();
    const name = relative(dir, file);
    if (existsSync(`${file}.map`)) {
      const map = JSON.parse(readFileSync(`${file}.map`, 'utf8')) as SourceMap;
      for (const [source, bytes] of bytesBySource(code, map)) {
        groups.set(groupOf(source), (groups.get(groupOf(source)) ?? 0) + bytes);
        const key = sourceKey(source);
        where.set(key, [...(where.get(key) ?? []), { file: name, bytes }]);
      }
    }
    const parts = [...groups]
      .sort((a, b) => b[1] - a[1])
      .slice(0, 4)
      .map(([group, bytes]) => `${group} ${Math.round((100 * bytes) / code.length)}%`);
    return { file: name, min: kib(code.length), gzip: kib(gzip), gzipBytes: gzip, from: parts.join(', ') };
  });
  rows.sort((a, b) => b.gzipBytes - a.gzipBytes);
  console.log(
    '\nScripts in %s (KiB; "from": shares of the minified code by source map, the rest unmapped, e.g. three.js’s GLSL)',
    dir,
  );
  console.table(rows.map(({ file, min, gzip, from }) => ({ file, min, gzip, from })));
  console.log('All JS (gzip): %s KiB', kib(total));
  const twice = [...where]
    .filter(([, files]) => files.length > 1)
    .map(([source, files]) => ({ source, extra: files.slice(1).reduce((sum, f) => sum + f.bytes, 0), files }))
    .sort((a, b) => b.extra - a.extra);
  const extra = twice.reduce((sum, t) => sum + t.extra, 0);
  console.log(
    '\nSources in more than one script: %d, %s KiB minified beyond their first copy',
    twice.length,
    kib(extra),
  );
  console.table(
    twice.slice(0, 15).map((t) => ({
      source: t.source,
      'extra KiB': kib(t.extra),
      in: t.files.map((f) => f.file).join(', '),
    })),
  );
}

async function main(): Promise<void> {
  const given = process.argv[2];
  if (given) return report(resolve(given));
  const outDir = mkdtempSync(join(tmpdir(), 'qlab-chunks-'));
  try {
    await build({ logLevel: 'error', build: { outDir, emptyOutDir: true, sourcemap: true } });
    report(outDir);
  } finally {
    rmSync(outDir, { recursive: true, force: true });
  }
}

await main();
