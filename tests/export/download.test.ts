import { describe, expect, it } from 'vitest';
import { fileNameFor } from '../../src/export/download';

describe('fileNameFor', () => {
  it.each([
    ['Drehung q·p·q*', 'svg', 'drehung-q-p-q.svg'],
    ['Produkt (1 + j + k)(1 + i)', 'png', 'produkt-1-j-k-1-i.png'],
    ['Größe über Äquator', 'png', 'grosse-uber-aquator.png'],
    ['', 'png', 'quaternion-lab.png'],
    ['·°√', 'svg', 'quaternion-lab.svg'],
    ['a'.repeat(59) + ' b c', 'png', `${'a'.repeat(59)}.png`],
  ])('%j → %s', (title, ext, expected) => {
    expect(fileNameFor(title, ext)).toBe(expected);
  });
});
