// The build tests' common set-up: a library's files as a build plugin transforms them, written into
// a fresh temporary folder and imported from there as ES modules, as the bundle would load them.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

export interface TransformedModule<T> {
  readonly module: T;
  /** the temporary folder holding the transformed files */
  readonly dir: string;
  remove(): void;
}

/** An ES module from a file, by path. */
export async function importFile<T>(path: string): Promise<T> {
  return (await import(pathToFileURL(path).href)) as T;
}

/** Writes `files` (name → transformed code) into a new temporary folder and imports `entry` from it. */
export async function importTransformed<T>(
  prefix: string,
  files: Readonly<Record<string, string>>,
  entry: string,
): Promise<TransformedModule<T>> {
  const dir = mkdtempSync(join(tmpdir(), `qlab-${prefix}-`));
  for (const [name, code] of Object.entries(files)) writeFileSync(join(dir, name), code);
  return {
    module: await importFile<T>(join(dir, entry)),
    dir,
    remove: () => rmSync(dir, { recursive: true, force: true }),
  };
}
