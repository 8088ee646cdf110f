import { describe, expect, it } from 'vitest';
import { createTypesetCache } from '../../src/ui/calculator/typeset-cache';

describe('createTypesetCache', () => {
  it('gives back what was kept, and nothing for what was not', () => {
    const cache = createTypesetCache<string>(3);
    cache.set('a', 'A');
    expect(cache.get('a')).toBe('A');
    expect(cache.has('a')).toBe(true);
    expect(cache.get('b')).toBeUndefined();
    expect(cache.has('b')).toBe(false);
  });

  it('gives up the least recently used formula beyond its limit, not all of them', () => {
    const cache = createTypesetCache<string>(3);
    cache.set('a', 'A');
    cache.set('b', 'B');
    cache.set('c', 'C');
    cache.get('a'); // used again: now b is the oldest
    cache.set('d', 'D');
    expect(cache.size).toBe(3);
    expect(cache.has('b')).toBe(false);
    expect(['a', 'c', 'd'].map((latex) => cache.get(latex))).toEqual(['A', 'C', 'D']);
  });

  it('replaces a formula typeset again without growing', () => {
    const cache = createTypesetCache<string>(2);
    cache.set('a', 'A1');
    cache.set('b', 'B');
    cache.set('a', 'A2');
    cache.set('c', 'C'); // b is the oldest now
    expect(cache.get('a')).toBe('A2');
    expect(cache.has('b')).toBe(false);
    expect(cache.size).toBe(2);
  });
});
