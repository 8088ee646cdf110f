/** Saves a Blob as a file through the browser's download (the user's download folder or dialog). */
export function downloadBlob(blob: Blob, filename: string): void {
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = filename;
  link.rel = 'noopener';
  link.style.display = 'none';
  document.body.append(link);
  link.click();
  link.remove();
  // The download has started from the click; the URL can go once this task is over.
  setTimeout(() => URL.revokeObjectURL(url), 0);
}

/** Letters and digits of `text` in lower case, runs of anything else as one dash, none at the ends. */
function slug(text: string): string {
  return text
    .replace(/ß/g, 'ss') // German ß has no decomposition
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '') // accents and umlaut dots
    .replace(/[^A-Za-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .toLowerCase();
}

/** A file name from a title: letters, digits and dashes, at most 60 characters, never empty. */
export function fileNameFor(title: string, extension: string): string {
  const base = slug(title).slice(0, 60).replace(/-+$/, '');
  return `${base || 'quaternion-lab'}.${extension}`;
}

/** The longest name {@link shortFileName} gives, extension included: readable in any file list. */
export const SHORT_NAME_LENGTH = 32;

/**
 * A short download name `qlab-<part>-<part>.<extension>` (`qlab-rotation-1080p.png`): lower-case
 * letters, digits and dashes only, at most {@link SHORT_NAME_LENGTH} characters with the extension.
 * Parts are slugged; empty ones are left out, and the tail is cut (at a dash where there is one
 * close by) when the whole would be longer.
 */
export function shortFileName(parts: readonly string[], extension: string): string {
  const ext = slug(extension).slice(0, 8) || 'bin';
  const room = SHORT_NAME_LENGTH - ext.length - 1;
  const whole = ['qlab', ...parts.map(slug)].filter((part) => part !== '').join('-');
  if (whole.length <= room) return `${whole}.${ext}`;
  const cut = whole.slice(0, room + 1);
  const dash = cut.lastIndexOf('-');
  // Cut at the last dash unless that throws away more than a third of the room.
  const base = (dash >= (room * 2) / 3 ? cut.slice(0, dash) : cut.slice(0, room)).replace(/-+$/, '');
  return `${base}.${ext}`;
}
