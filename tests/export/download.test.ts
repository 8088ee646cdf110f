import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fileNameFor, SHORT_NAME_LENGTH, shortFileName } from '../../src/export/download';
import { lastStatement } from '../../src/ui/calculator/output-actions';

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

describe('shortFileName', () => {
  it.each([
    [['rotation', '1080p'], 'png', 'qlab-rotation-1080p.png'],
    [['interpolation', '4k'], 'png', 'qlab-interpolation-4k.png'],
    [['gimbal-quat', '720p'], 'png', 'qlab-gimbal-quat-720p.png'],
    [['calc', 'q*p*conj(q)'], 'svg', 'qlab-calc-q-p-conj-q.svg'],
    [['calc', 'Größe'], 'png', 'qlab-calc-grosse.png'],
    [['calc', '·°√'], 'png', 'qlab-calc.png'],
    [[], 'png', 'qlab.png'],
    // 28 characters of room before ".png": "qlab-calc-q-cos-30-0-5k-p-2j-6k" (31) is cut at the dash
    // that ends its first 29 characters, after "2j"
    [['calc', 'q = cos(30°) - 0,5k; p = 2j + 6k'], 'png', 'qlab-calc-q-cos-30-0-5k-p-2j.png'],
    // one word longer than the room: cut inside it, "qlab-" and 23 letters
    [['x'.repeat(40)], 'png', `qlab-${'x'.repeat(23)}.png`],
  ])('%j, %s → %s', (parts, ext, expected) => {
    const name = shortFileName(parts, ext);
    expect(name).toBe(expected);
    expect(name.length).toBeLessThanOrEqual(SHORT_NAME_LENGTH);
  });

  it('is short, safe and starts with qlab for any parts', () => {
    fc.assert(
      fc.property(fc.array(fc.string({ unit: 'grapheme', maxLength: 80 }), { maxLength: 6 }), (parts) => {
        const name = shortFileName(parts, 'png');
        expect(name.length).toBeLessThanOrEqual(SHORT_NAME_LENGTH);
        expect(name).toMatch(/^qlab(-[a-z0-9]+)*\.png$/);
      }),
    );
  });

  it('keeps a name that fits whole', () => {
    fc.assert(
      fc.property(fc.array(fc.stringMatching(/^[a-z0-9]{1,6}$/), { maxLength: 3 }), (parts) => {
        expect(shortFileName(parts, 'png')).toBe(`${['qlab', ...parts].join('-')}.png`);
      }),
    );
  });
});

describe('lastStatement', () => {
  it.each([
    ['q = cos(30°) + sin(30°)k; p = 2j + 6k; q*p*conj(q)', ' q*p*conj(q)'],
    ['(1 + j + k)(1 + i)', '(1 + j + k)(1 + i)'],
    ['a;\nb;  ', 'b'],
    ['', ''],
  ])('%j → %j', (expression, expected) => {
    expect(lastStatement(expression)).toBe(expected);
  });
});
