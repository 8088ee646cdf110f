// The exact text edits of the build's trims of third-party code (vite-three-trim.ts,
// vite-katex-trim.ts, vite-reveal-trim.ts): an edit whose text is no longer found as often as when
// it was written fails the build, naming the trim, the file and the library that changed.

/** How often `find` occurs in `code`. */
export function countOf(code: string, find: string): number {
  return code.split(find).length - 1;
}

/** Where an edit is made: the trim that makes it, the file it edits, the library that file is of. */
export interface EditSite {
  readonly trim: string;
  readonly file: string;
  readonly library: string;
}

/** `code` with every `find` replaced by `replace`; `find` must occur exactly `count` times. */
export function replaceExactly(
  code: string,
  find: string,
  replace: string,
  site: EditSite,
  count = 1,
): string {
  const found = countOf(code, find);
  if (found !== count) {
    throw new Error(
      `${site.trim}: expected ${count}× \`${find.trim()}\` in ${site.file}, found ${found}; ${site.library} changed`,
    );
  }
  return code.split(find).join(replace);
}
