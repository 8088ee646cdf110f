// The paper writes "die Quaternion"; the German texts follow it throughout (issue 11). Every source
// file with German text (strings, chapters, derivations, paper notes, README) is scanned for the
// neuter forms: das/ein/dem/des/eines/kein … Quaternion(s), also with an adjective in between.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOTS = ['src/i18n', 'src/symbolic', 'src/paper', 'src/ui', 'src/cli', 'src/render', 'README.md'];

function files(path: string): string[] {
  if (statSync(path).isFile()) return [path];
  return readdirSync(path).flatMap((name) => files(join(path, name)));
}

const NEUTER =
  /\b(das|dasselbe|ein|dem|demselben|des|desselben|eines|einem|kein|keines|keinem|jedes|jedem|dieses|diesem)\s+(\p{L}+(e|es|en|em)\s+)?\p{L}*quaternions?\b/giu;

/** The neuter uses in a text, as "file:line: match". */
function neuterUses(file: string): string[] {
  return readFileSync(file, 'utf8')
    .split('\n')
    .flatMap((line, n) => [...line.matchAll(NEUTER)].map((m) => `${file}:${n + 1}: ${m[0]}`));
}

describe('German: die Quaternion', () => {
  it('the scan finds the forms it is meant to find', () => {
    const bad = [
      'das Quaternion 0',
      'ein Quaternion ',
      'eines Quaternions',
      'kein Einheitsquaternion',
      'ein reines Quaternion',
    ];
    for (const text of bad) expect([...text.matchAll(NEUTER)].length, text).toBe(1);
    for (const text of [
      'die Quaternion',
      'eine Quaternion',
      'einer Quaternion',
      'das Ergebnis als Einheitsquaternion',
      'a quaternion',
    ])
      expect([...text.matchAll(NEUTER)].length, text).toBe(0);
  });

  it('no source text says "das Quaternion", "ein Quaternion" or "eines Quaternions"', () => {
    const uses = ROOTS.flatMap(files)
      .filter((f) => /\.(ts|md|html)$/.test(f))
      .flatMap(neuterUses);
    expect(uses).toEqual([]);
  });
});
