// KaTeX's font metrics table in a denser form, decoded at load (applied by vite-katex-trim.ts).

/** Font name → character code → [depth, height, italic correction, skew, width] in em. */
type FontMetrics = Record<string, Record<string, number[]>>;

/** Every metric is a multiple of 1e-5 em (buildMetrics.sh rounds to five places); checked when packing. */
const SCALE = 1e5;

/**
 * One line per font: `name|codes|depth|height|italic|skew|width`, where `codes` are the character
 * codes as base-36 steps from the previous one and each column holds the values × 1e5 in base 36,
 * all comma-separated. Column by column, similar numbers stand together and compress far better
 * than KaTeX's `"code": [five numbers]` entries.
 */
export function packFontMetrics(metrics: FontMetrics): string {
  return Object.entries(metrics)
    .map(([font, chars]) => {
      const codes = Object.keys(chars).map(Number);
      const steps = codes.map((code, i) => (code - (i === 0 ? 0 : codes[i - 1]!)).toString(36));
      const rows = Object.values(chars);
      const columns = [0, 1, 2, 3, 4].map((k) =>
        rows
          .map((row) => {
            const scaled = Math.round(row[k]! * SCALE);
            if (row.length !== 5 || scaled / SCALE !== row[k]) {
              throw new Error(
                `vite-katex-metrics: ${font} metric ${row.join(',')} is not five multiples of 1e-5`,
              );
            }
            return scaled.toString(36);
          })
          .join(','),
      );
      return [font, steps.join(','), ...columns].join('|');
    })
    .join('\n');
}

/** The inverse of {@link packFontMetrics}, as JavaScript for KaTeX's module. */
export const UNPACK_JS = `function unpackFontMetrics(packed) {
  const fonts = {};
  for (const line of packed.split('\\n')) {
    const [font, steps, ...columns] = line.split('|');
    const values = columns.map((column) => column.split(',').map((v) => parseInt(v, 36) / 1e5));
    const chars = {};
    let code = 0;
    steps.split(',').forEach((step, i) => {
      code += parseInt(step, 36);
      chars[code] = values.map((column) => column[i]);
    });
    fonts[font] = chars;
  }
  return fonts;
}`;

const HEAD = 'var fontMetricsData = {';

/**
 * katex.mjs with `var fontMetricsData = {…};` (a JSON object literal, exactly once) replaced by
 * the decoder and the packed table (of the `fonts` given, else all; of the characters `keep`
 * accepts, else all); blank lines keep the rest of the file on its lines, so KaTeX's source map
 * still holds.
 */
export function packKatexMetrics(
  code: string,
  fonts?: readonly string[],
  keep: (charCode: number) => boolean = () => true,
): string {
  const at = code.indexOf(HEAD);
  if (at < 0 || code.indexOf(HEAD, at + 1) >= 0) {
    throw new Error('vite-katex-metrics: expected one `var fontMetricsData = {` in katex.mjs; KaTeX changed');
  }
  const start = at + HEAD.length - 1;
  const end = code.indexOf('\n};\n', start) + 2;
  const literal = code.slice(start, end);
  const metrics = JSON.parse(literal) as FontMetrics;
  const missing = fonts?.filter((font) => metrics[font] === undefined) ?? [];
  if (missing.length > 0) {
    throw new Error(`vite-katex-metrics: katex.mjs has no metrics for ${missing.join(', ')}; KaTeX changed`);
  }
  const kept = Object.fromEntries(
    (fonts ?? Object.keys(metrics)).map((font) => [
      font,
      Object.fromEntries(Object.entries(metrics[font]!).filter(([char]) => keep(Number(char)))),
    ]),
  );
  const packed = packFontMetrics(kept);
  const replacement = `${UNPACK_JS.replace(/\n\s*/g, ' ')} var fontMetricsData = unpackFontMetrics(${JSON.stringify(packed)})`;
  const lines = literal.split('\n').length - 1;
  return code.slice(0, at) + replacement + '\n'.repeat(lines) + code.slice(end);
}
