import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { attachMessageApi } from '../../src/embed/message-api';
import { parseCommand, parseStateMessage, targetOriginFor } from '../../src/embed/protocol';
import { MAX_INPUT_LENGTH } from '../../src/symbolic/parse/limits';
import { FakePostTarget, FakeTarget, fakeEmbedWindow } from './fakes';

const HOST = 'https://slides.example.org';

describe('parseCommand', () => {
  it.each([
    [{ type: 'qlab:next' }],
    [{ type: 'qlab:prev' }],
    [{ type: 'qlab:reset' }],
    [{ type: 'qlab:get-state' }],
    [{ type: 'qlab:goto', step: 3 }],
    [{ type: 'qlab:set-expression', expr: 'i · j' }],
    [{ type: 'qlab:set-expression', expr: '' }],
    [{ type: 'qlab:set-expression', expr: 'x'.repeat(MAX_INPUT_LENGTH) }],
  ])('accepts %j', (data) => {
    expect(parseCommand(data)).toEqual(data);
  });

  it.each([
    ['not an object', 'qlab:next'],
    ['null', null],
    ['an array', ['qlab:next']],
    ['no type', { step: 1 }],
    ['a type that is not a string', { type: 1 }],
    ['an unknown type', { type: 'qlab:eval', code: 'alert(1)' }],
    ['a type of another prefix', { type: 'next' }],
    ['a bare command with extra keys', { type: 'qlab:next', step: 2 }],
    ['goto without step', { type: 'qlab:goto' }],
    ['goto with a string step', { type: 'qlab:goto', step: '2' }],
    ['goto with a fraction', { type: 'qlab:goto', step: 1.5 }],
    ['goto with zero', { type: 'qlab:goto', step: 0 }],
    ['goto with a negative step', { type: 'qlab:goto', step: -1 }],
    ['goto with NaN', { type: 'qlab:goto', step: Number.NaN }],
    ['goto with Infinity', { type: 'qlab:goto', step: Infinity }],
    ['goto beyond safe integers', { type: 'qlab:goto', step: 2 ** 53 }],
    ['goto with extra keys', { type: 'qlab:goto', step: 2, expr: 'i' }],
    ['set-expression without expr', { type: 'qlab:set-expression' }],
    ['set-expression with a number', { type: 'qlab:set-expression', expr: 42 }],
    ['set-expression with an object', { type: 'qlab:set-expression', expr: { toString: 'i' } }],
    ['set-expression too long', { type: 'qlab:set-expression', expr: 'x'.repeat(MAX_INPUT_LENGTH + 1) }],
  ])('rejects %s', (_name, data) => {
    expect(parseCommand(data)).toBeNull();
  });

  it('reads only own keys, not inherited ones', () => {
    const inherited = Object.create({ step: 2 }) as Record<string, unknown>;
    inherited.type = 'qlab:goto';
    expect(parseCommand(inherited)).toBeNull();
  });
});

describe('parseStateMessage', () => {
  it('accepts a state and rejects malformed ones', () => {
    const good = { type: 'qlab:state', step: 2, total: 5, expr: 'i' };
    expect(parseStateMessage(good)).toEqual(good);
    expect(parseStateMessage({ type: 'qlab:state', step: 0, total: 0, expr: '' })).not.toBeNull();
    expect(parseStateMessage({ ...good, type: 'qlab:next' })).toBeNull();
    expect(parseStateMessage({ ...good, step: -1 })).toBeNull();
    expect(parseStateMessage({ ...good, total: 1.5 })).toBeNull();
    expect(parseStateMessage({ ...good, expr: 7 })).toBeNull();
    expect(parseStateMessage({ ...good, extra: true })).toBeNull();
  });
});

describe('targetOriginFor', () => {
  it('posts to opaque origins (file://) with "*", to all others by name', () => {
    expect(targetOriginFor('null')).toBe('*');
    expect(targetOriginFor(HOST)).toBe(HOST);
  });
});

describe('attachMessageApi', () => {
  function setup(allowedOrigins = ['*'], total = 4) {
    const win = fakeEmbedWindow();
    const target = new FakeTarget(total);
    // Each command runs as it arrives: a batch of one behaves exactly like the command itself.
    const api = attachMessageApi(target, { window: win, allowedOrigins, schedule: (run) => run() });
    const send = (data: unknown, origin = HOST, source: unknown = win.parent) =>
      win.dispatch(data, origin, source);
    return { win, target, api, send };
  }

  it('runs each command on the target and answers with the state, to the sender’s origin', () => {
    const { win, target, send } = setup();
    send({ type: 'qlab:next' });
    send({ type: 'qlab:next' });
    send({ type: 'qlab:prev' });
    send({ type: 'qlab:goto', step: 4 });
    send({ type: 'qlab:reset' });
    send({ type: 'qlab:set-expression', expr: 'i · j' });
    send({ type: 'qlab:get-state' });
    expect(target.calls).toEqual(['next', 'next', 'prev', 'goto 4', 'reset', 'set i · j']);
    const steps = win.parent.posted.map((p) => (p.message as { step: number }).step);
    expect(steps).toEqual([2, 3, 2, 4, 1, 1, 1]);
    expect(win.parent.posted.at(-1)).toEqual({
      message: { type: 'qlab:state', step: 1, total: 4, expr: 'i · j' },
      targetOrigin: HOST,
    });
    expect(win.parent.posted.every((p) => p.targetOrigin === HOST)).toBe(true);
  });

  it('answers each command exactly once, though the view tells of its own changes', () => {
    const { win, target, api, send } = setup();
    // The calculator calls notify() after every step and every new expression, commands included.
    target.changed = () => api.notify();
    send({ type: 'qlab:next' });
    send({ type: 'qlab:goto', step: 4 });
    send({ type: 'qlab:set-expression', expr: 'i · j' });
    send({ type: 'qlab:get-state' });
    expect(win.parent.posted.map((p) => (p.message as { step: number }).step)).toEqual([2, 4, 1, 1]);
    // A change inside the embed (a presenter's key) is still told, once.
    target.next();
    expect(win.parent.posted).toHaveLength(5);
    expect(win.parent.posted.at(-1)?.message).toMatchObject({ step: 2 });
  });

  it('ignores invalid messages: no call, no answer', () => {
    const { win, target, send } = setup();
    send({ type: 'qlab:goto', step: '3' });
    send({ type: 'qlab:set-expression', expr: 'x'.repeat(MAX_INPUT_LENGTH + 1) });
    send({ type: 'qlab:eval', expr: 'alert(1)' });
    send('qlab:next');
    send(null);
    expect(target.calls).toEqual([]);
    expect(win.parent.posted).toEqual([]);
  });

  it('listens to its parent only, not to other frames or windows', () => {
    const { win, target, send } = setup();
    const other = new FakePostTarget();
    send({ type: 'qlab:next' }, HOST, other);
    send({ type: 'qlab:next' }, HOST, null);
    expect(target.calls).toEqual([]);
    expect(other.posted).toEqual([]);
    expect(win.parent.posted).toEqual([]);
  });

  it('takes commands from the allowed origins only', () => {
    const { target, win, send } = setup([HOST, 'https://b.example']);
    send({ type: 'qlab:next' }, 'https://evil.example');
    expect(target.calls).toEqual([]);
    send({ type: 'qlab:next' }, HOST);
    send({ type: 'qlab:next' }, 'https://b.example');
    expect(target.calls).toEqual(['next', 'next']);
    expect(win.parent.posted.map((p) => p.targetOrigin)).toEqual([HOST, 'https://b.example']);
  });

  it('takes any origin with "*", answering a file:// host (origin "null") with "*"', () => {
    const { win, target, send } = setup();
    send({ type: 'qlab:next' }, 'null');
    expect(target.calls).toEqual(['next']);
    expect(win.parent.posted[0]?.targetOrigin).toBe('*');
  });

  it('notify() tells only origins that have spoken or were named', () => {
    const anon = setup();
    anon.api.notify();
    expect(anon.win.parent.posted).toEqual([]); // nobody known yet: the state is not sent to "*"
    anon.send({ type: 'qlab:get-state' });
    anon.target.step = 3;
    anon.api.notify();
    expect(anon.win.parent.posted.at(-1)).toEqual({
      message: { type: 'qlab:state', step: 3, total: 4, expr: anon.target.expr },
      targetOrigin: HOST,
    });

    const named = setup([HOST]);
    named.api.notify();
    expect(named.win.parent.posted).toEqual([
      { message: { type: 'qlab:state', step: 1, total: 4, expr: named.target.expr }, targetOrigin: HOST },
    ]);
  });

  it('detach() stops listening and notifying', () => {
    const { win, target, api, send } = setup([HOST]);
    api.detach();
    expect(win.listenerCount).toBe(0);
    send({ type: 'qlab:next' });
    api.notify();
    expect(target.calls).toEqual([]);
    expect(win.parent.posted).toEqual([]);
  });
});

describe('attachMessageApi under a burst of commands', () => {
  /** An API whose batches run only when the test says so, as a busy page gets to them. */
  function deferred(total = 6) {
    const win = fakeEmbedWindow();
    const target = new FakeTarget(total);
    const runs: (() => void)[] = [];
    const api = attachMessageApi(target, {
      window: win,
      allowedOrigins: ['*'],
      schedule: (r) => runs.push(r),
    });
    target.changed = () => api.notify();
    const send = (data: unknown, origin = HOST) => win.dispatch(data, origin, win.parent);
    const flush = () => runs.splice(0).forEach((r) => r());
    return { win, target, api, send, flush, runs };
  }

  /** The same commands, each run at once: what the batch must end in. */
  function oneByOne(commands: readonly unknown[], total: number) {
    const win = fakeEmbedWindow();
    const target = new FakeTarget(total);
    attachMessageApi(target, { window: win, allowedOrigins: ['*'], schedule: (r) => r() });
    for (const c of commands) win.dispatch(c, HOST, win.parent);
    return target.state();
  }

  it('runs 3000 commands as one update and one answer, ending where they lead', () => {
    const { win, target, send, flush, runs } = deferred();
    const commands: unknown[] = [];
    for (let i = 0; i < 3000; i++) {
      commands.push(
        i % 1000 === 999
          ? { type: 'qlab:set-expression', expr: `i^${i}` }
          : { type: i % 3 ? 'qlab:next' : 'qlab:prev' },
      );
    }
    commands.forEach((c) => send(c));
    expect(runs).toHaveLength(1); // one batch scheduled, nothing run yet
    expect(target.calls).toEqual([]);
    flush();
    // the last expression (i^2999), then the 0 moves after it: no move at all
    expect(target.calls).toEqual(['set i^2999']);
    expect(win.parent.posted).toHaveLength(1);
    expect(win.parent.posted[0]?.message).toEqual({ type: 'qlab:state', ...oneByOne(commands, 6) });
  });

  it('folds the moves after the last expression into one jump', () => {
    const { win, target, send, flush } = deferred(6);
    const commands = [
      { type: 'qlab:next' },
      { type: 'qlab:set-expression', expr: 'j · k' },
      ...Array.from({ length: 10 }, () => ({ type: 'qlab:next' })),
      { type: 'qlab:prev' },
      { type: 'qlab:get-state' },
    ];
    commands.forEach((c) => send(c));
    flush();
    // from step 1, ten times next stops at 6, prev gives 5
    expect(target.calls).toEqual(['set j · k', 'goto 5']);
    expect(win.parent.posted.map((p) => p.message)).toEqual([
      { type: 'qlab:state', step: 5, total: 6, expr: 'j · k' },
    ]);
    expect(oneByOne(commands, 6)).toEqual({ step: 5, total: 6, expr: 'j · k' });
  });

  it('runs and answers up to 8 commands one by one (a deck stepping), and nothing after detach', () => {
    const { win, target, api, send, flush, runs } = deferred();
    send({ type: 'qlab:next' }, HOST);
    send({ type: 'qlab:next' }, 'https://b.example');
    send({ type: 'qlab:goto', step: 5 }, HOST);
    flush();
    expect(target.calls).toEqual(['next', 'next', 'goto 5']);
    expect(win.parent.posted.map((p) => [p.targetOrigin, (p.message as { step: number }).step])).toEqual([
      [HOST, 2],
      ['https://b.example', 3],
      [HOST, 5],
    ]);
    send({ type: 'qlab:next' });
    api.detach();
    flush();
    expect(runs).toHaveLength(0);
    expect(win.parent.posted).toHaveLength(3);
  });

  it('answers each sender once after a longer burst', () => {
    const { win, target, send, flush } = deferred(6);
    for (let i = 0; i < 9; i++) send({ type: 'qlab:next' }, i % 2 ? 'https://b.example' : HOST);
    flush();
    expect(target.calls).toEqual(['goto 6']);
    expect(win.parent.posted.map((p) => p.targetOrigin)).toEqual([HOST, 'https://b.example']);
  });

  it('ends in the same state as running the commands one by one (any sequence)', () => {
    const command = fc.oneof(
      fc.constantFrom(
        { type: 'qlab:next' },
        { type: 'qlab:prev' },
        { type: 'qlab:reset' },
        { type: 'qlab:get-state' },
      ),
      fc.integer({ min: 1, max: 12 }).map((step) => ({ type: 'qlab:goto', step })),
      fc.constantFrom('i', 'j · k').map((expr) => ({ type: 'qlab:set-expression', expr })),
    );
    fc.assert(
      fc.property(fc.array(command, { maxLength: 40 }), fc.integer({ min: 1, max: 8 }), (commands, total) => {
        const { target, send, flush } = deferred(total);
        commands.forEach((c) => send(c));
        flush();
        expect(target.state()).toEqual(oneByOne(commands, total));
        // of a burst, at most one expression and one move reach the view
        if (commands.length > 8) expect(target.calls.length).toBeLessThanOrEqual(2);
      }),
    );
  });
});
