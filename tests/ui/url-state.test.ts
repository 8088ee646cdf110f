import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE, readState, writeState, type AppState } from '../../src/ui/url-state';

describe('readState', () => {
  it('gives the defaults for an empty query', () => {
    expect(readState('')).toEqual(DEFAULT_STATE);
  });

  it('reads every parameter', () => {
    const state = readState(
      '?view=rotation&lang=de&expr=(1%2Bj%2Bk)(1%2Bi)&notation=bracket&numbers=decimal&mode=step&step=3&embed=1&present=true&theme=dark&show=derivation',
    );
    expect(state).toEqual<AppState>({
      view: 'rotation',
      lang: 'de',
      expr: '(1+j+k)(1+i)',
      notation: 'bracket',
      numbers: 'decimal',
      mode: 'step',
      step: 3,
      embed: true,
      present: true,
      theme: 'dark',
      show: 'derivation',
    });
  });

  it.each([
    ['view=nope', { view: 'calc' }],
    ['lang=fr', { lang: null }],
    ['notation=polar', { notation: 'sum' }],
    ['step=0', { step: null }],
    ['step=-2', { step: null }],
    ['step=abc', { step: null }],
    ['embed=yes', { embed: false }],
    ['theme=blue', { theme: 'system' }],
    ['show=input', { show: 'all' }],
  ])('falls back to the default for a malformed %s', (query, expected) => {
    expect(readState(query)).toMatchObject(expected);
  });
});

describe('writeState', () => {
  it('leaves defaults out so links stay short', () => {
    expect(writeState(DEFAULT_STATE).toString()).toBe('');
  });

  it('round-trips through readState', () => {
    const state: AppState = {
      ...DEFAULT_STATE,
      view: 'gimbal',
      lang: 'en',
      expr: 'q = cos(30°) - 0,5k; q*',
      mode: 'step',
      step: 2,
      embed: true,
    };
    expect(readState(writeState(state))).toEqual(state);
  });

  it('keeps parameters that belong to a view', () => {
    const params = new URLSearchParams('axis=0,0,-1&angle=60&view=calc');
    writeState({ ...DEFAULT_STATE, view: 'rotation' }, params);
    expect(params.get('axis')).toBe('0,0,-1');
    expect(params.get('angle')).toBe('60');
    expect(params.get('view')).toBe('rotation');
  });
});
