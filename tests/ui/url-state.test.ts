import { describe, expect, it } from 'vitest';
import { quat, vec3 } from '../../src/math';
import { DEFAULT_KEYS } from '../../src/scene/view-params';
import {
  DEFAULT_STATE,
  calculatorQuery,
  readEmbedOrigins,
  readState,
  rotationViewParams,
  stateChanges,
  writeState,
  type AppState,
} from '../../src/ui/url-state';
import {
  cameraChange,
  gimbalChanges,
  hamiltonChanges,
  interpolationChanges,
  readCamera,
  readGimbalParams,
  readHamiltonParams,
  readInterpolationParams,
  readQuatCamera,
  readRotationParams,
  rejectedParams,
  rotationChanges,
  readS3Params,
  s3Changes,
} from '../../src/ui/url-state-views';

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

const q = (s: string) => new URLSearchParams(s);

describe('the scene views’ URL parameters', () => {
  it("defaults the rotation view to the paper's §3.3 example and ignores bad values", () => {
    expect(readRotationParams(q(''))).toEqual({
      axis: vec3(0, 0, -1),
      angleDeg: 60,
      point: vec3(0, 2, 6),
      play: false,
    });
    const r = readRotationParams(q('axis=0,0,0&angle=x&point=1,2&play=1'));
    expect(r).toEqual({ axis: vec3(0, 0, -1), angleDeg: 60, point: vec3(0, 2, 6), play: true });
    expect(readRotationParams(q('axis=1,1,0&angle=-45&point=3,0,0')).axis).toEqual(vec3(1, 1, 0));
  });

  it('writes the rotation view’s settings back in the form it reads', () => {
    const changes = rotationChanges({ axis: vec3(1, 0, 0), angleDeg: 90.00001, point: vec3(0, -2.5, 6) });
    expect(changes).toEqual({ axis: '1,0,0', angle: '90', point: '0,-2.5,6' });
    const back = readRotationParams(q(new URLSearchParams(changes as Record<string, string>).toString()));
    expect(back).toEqual({ axis: vec3(1, 0, 0), angleDeg: 90, point: vec3(0, -2.5, 6), play: false });
  });

  it('builds the link the calculator uses (angle in radians in, degrees in the URL)', () => {
    const params = rotationViewParams({ axis: vec3(0, 0, -1), angle: Math.PI / 3, point: vec3(0, 2, 6) });
    expect(params).toEqual({ view: 'rotation', axis: '0,0,-1', angle: '60', point: '0,2,6' });
    const back = readRotationParams(new URLSearchParams(params));
    expect(back.angleDeg).toBe(60);
    expect(back.point).toEqual(vec3(0, 2, 6));
  });

  it('reads the gimbal angles clamped to their slider ranges, and writes them back', () => {
    expect(readGimbalParams(q('alpha=10&beta=120&gamma=-400'))).toEqual({ alpha: 10, beta: 90, gamma: -180 });
    expect(gimbalChanges({ alpha: -0.00001, beta: 90, gamma: 12.5 })).toEqual({
      alpha: '0',
      beta: '90',
      gamma: '12.5',
    });
  });

  it('reads the interpolation view and writes play only when paused', () => {
    expect(readInterpolationParams(q('keys=oops&t=2&dur=0')).keys).toBe(DEFAULT_KEYS);
    expect(readInterpolationParams(q('t=2&dur=0'))).toMatchObject({ t: 1, duration: 0.5, play: true });
    expect(readInterpolationParams(q('play=0')).play).toBe(false);
    expect(interpolationChanges({ playing: false, t: 0.12345 })).toEqual({ play: '0', t: '0.123' });
    expect(interpolationChanges({ playing: true })).toEqual({ play: null });
    const keys = [
      { alpha: 0, beta: 0, gamma: 0 },
      { alpha: 90, beta: 10, gamma: -5 },
    ];
    expect(interpolationChanges({ keys })).toEqual({ keys: '0,0,0;90,10,-5' });
  });

  it('reads a camera position, not the origin; the quaternion camera as given', () => {
    expect(readCamera(q('cam=1,2,3'))).toEqual(vec3(1, 2, 3));
    expect(readCamera(q('cam=0,0,0'))).toBeNull();
    expect(readCamera(q(''))).toBeNull();
    expect(readQuatCamera(q('qcam=4,5,6&cam=1,2,3'))).toEqual(vec3(4, 5, 6));
    expect(cameraChange('qcam', '1,2,3')).toEqual({ qcam: '1,2,3' });
  });

  it.each([
    ['', 'i', 'j'],
    ['a=-k&b=1', '-k', '1'],
    ['a=−j&b=x', '-j', 'j'],
    ['a=&b=--i', 'i', 'j'],
  ])('reads the Hamilton factors from %j', (search, a, b) => {
    const read = readHamiltonParams(q(search));
    expect(hamiltonChanges(read)).toEqual({ a, b });
  });
});

describe('links and embed origins', () => {
  it('names the origins that may drive an embed', () => {
    expect(readEmbedOrigins(q('embed=1'))).toBeNull();
    expect(readEmbedOrigins(q('origin='))).toBeNull();
    expect(readEmbedOrigins(q('origin=https://a.example,%20https://b.example'))).toEqual([
      'https://a.example',
      'https://b.example',
    ]);
  });

  it('drops defaults from state changes', () => {
    expect(stateChanges({ notation: 'sum', mode: 'step', step: null, present: true })).toEqual({
      notation: null,
      mode: 'step',
      step: null,
      present: '1',
    });
    expect(stateChanges({ embed: false, step: 3 })).toEqual({ embed: null, step: '3' });
  });

  it('links to an expression in the calculator', () => {
    const params = q(calculatorQuery('(1 + i)·j', 'en'));
    expect([...params]).toEqual([
      ['view', 'calc'],
      ['lang', 'en'],
      ['expr', '(1 + i)·j'],
    ]);
  });
});

describe('rejectedParams: what a view could not use as given', () => {
  const names = (view: Parameters<typeof rejectedParams>[0], query: string) => rejectedParams(view, q(query));

  it('names nothing for good or absent values', () => {
    expect(names('rotation', '')).toEqual([]);
    expect(names('rotation', 'axis=1,1,0&angle=-45&point=3,0,0&cam=5,5,5&play=1')).toEqual([]);
    expect(names('gimbal', 'alpha=180&beta=-90&gamma=0&qcam=1,2,3')).toEqual([]);
    expect(names('interpolation', 'keys=0,0,0;90,0,0&t=0.5&dur=0.5')).toEqual([]);
    expect(names('hamilton', 'a=-k&b=1')).toEqual([]);
    expect(names('calc', 'expr=1e308')).toEqual([]);
    // a and b of any finite size are normalised, as the view says: used as given
    expect(names('s3', 'axis=1,1,1&angle=-720&a=1e200,0,0,1e200&b=0,0,0,-2e-300&cam=1,2,3')).toEqual([]);
  });

  it.each([
    ['rotation', 'axis=1e200,0,0', ['axis']],
    ['rotation', 'axis=0,0,0&angle=NaN&point=1e308,1e308,1e308', ['axis', 'angle', 'point']],
    ['rotation', 'angle=1e308&cam=Infinity,0,0', ['angle', 'cam']],
    ['rotation', 'angle=&point=1,2', ['angle', 'point']],
    ['gimbal', 'alpha=-Infinity&beta=91&gamma=abc&qcam=0,0,0', ['alpha', 'beta', 'gamma', 'qcam']],
    ['interpolation', 'keys=0,0,0;1e308,1e308,1e308&t=2&dur=1e308', ['keys', 't', 'dur']],
    ['interpolation', 'keys=0,0,0', ['keys']],
    ['hamilton', 'a=x&b=--i', ['a', 'b']],
    [
      's3',
      'axis=0,0,0&angle=Infinity&a=0,0,0,0&b=1,2,3&cam=0,0,0&qcam=x',
      ['axis', 'angle', 'a', 'b', 'cam', 'qcam'],
    ],
    ['s3', 'a=1,0,0,NaN&b=0x1,0,0,0', ['a', 'b']],
  ] as const)('%s ?%s names %j', (view, query, expected) => {
    expect(names(view, query)).toEqual(expected);
  });

  it('reads what it names as defaults or clamped values, all finite', () => {
    const r = readRotationParams(q('axis=1e200,0,0&angle=1e308&point=1e308,1e308,1e308'));
    expect(r).toEqual({ axis: vec3(1, 0, 0), angleDeg: 720, point: vec3(0, 2, 6), play: false });
    expect(readInterpolationParams(q('keys=0,0,0;1e308,1e308,1e308&t=-Infinity')).keys).toEqual(DEFAULT_KEYS);
    expect(readCamera(q('cam=1e308,1e308,1e308'))).toBeNull();
    expect(readQuatCamera(q('qcam=0,0,0'))).toBeNull();
  });
});

describe('the S³ view', () => {
  it('reads q as axis and angle and the path ends normalised, w first', () => {
    const s = readS3Params(q('axis=0,0,2&angle=90&a=2,0,0,0&b=0,3,0,4'));
    expect(s.axis).toEqual(vec3(0, 0, 2));
    expect(s.angleDeg).toBe(90);
    expect(s.a).toEqual(quat(1, 0, 0, 0));
    // (0, 3, 0, 4)/5, computed by hand
    expect(s.b.s).toBe(0);
    expect(s.b.x).toBeCloseTo(0.6, 15);
    expect(s.b.z).toBeCloseTo(0.8, 15);
    // 1e200 would overflow when squared: scaled first
    const big = readS3Params(q('a=1e200,0,0,1e200')).a;
    expect(big.s).toBeCloseTo(Math.SQRT1_2, 15);
    expect(big.z).toBeCloseTo(Math.SQRT1_2, 15);
  });

  it('falls back to the defaults for what it cannot use, and writes what it reads', () => {
    const fallback = readS3Params(q('axis=0,0,0&angle=abc&a=0,0,0,0&b=1,2,3'));
    expect(fallback).toEqual(readS3Params(q('')));
    const changes = s3Changes(readS3Params(q('axis=1,1,1&angle=120&a=1,0,0,0&b=0,0,0,1')));
    expect(changes).toEqual({ axis: '1,1,1', angle: '120', a: '1,0,0,0', b: '0,0,0,1' });
  });
});
