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

/** A file name from a title: letters, digits and dashes, at most 60 characters, never empty. */
export function fileNameFor(title: string, extension: string): string {
  const base = title
    .replace(/ß/g, 'ss') // German ß has no decomposition
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '') // accents and umlaut dots
    .replace(/[^A-Za-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 60)
    .replace(/-+$/, '');
  return `${(base || 'quaternion-lab').toLowerCase()}.${extension}`;
}
