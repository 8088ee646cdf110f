// The host helper against fakes, and a round trip: host → embed's message API → host.
import { describe, expect, it } from 'vitest';
import { connectEmbed, type HostWindow } from '../../src/embed/host';
import { attachMessageApi } from '../../src/embed/message-api';
import type { EmbedState } from '../../src/embed/protocol';
import { FakePostTarget, FakeTarget, FakeWindow, fakeEmbedWindow } from './fakes';

const HOST = 'https://slides.example.org';
const EMBED = 'https://qlab.example';

/** A host window whose interval runs only when the test calls `tick`. */
class FakeHostWindow extends FakeWindow implements HostWindow {
  private timers = new Map<number, () => void>();
  private nextId = 1;
  readonly location = { href: `${HOST}/deck/` };
  setInterval(handler: () => void): number {
    const id = this.nextId++;
    this.timers.set(id, handler);
    return id;
  }
  clearInterval(id: number): void {
    this.timers.delete(id);
  }
  tick(): void {
    for (const handler of [...this.timers.values()]) handler();
  }
  get activeTimers(): number {
    return this.timers.size;
  }
}

describe('connectEmbed', () => {
  it('asks for the state until answered, queues commands meanwhile, then sends them in order', () => {
    const host = new FakeHostWindow();
    const frameWindow = new FakePostTarget();
    const embed = connectEmbed(
      { src: `${EMBED}/index.html?embed=1`, contentWindow: frameWindow },
      { window: host },
    );
    embed.next();
    embed.goto(3);
    host.tick();
    expect(frameWindow.posted).toEqual([
      { message: { type: 'qlab:get-state' }, targetOrigin: EMBED },
      { message: { type: 'qlab:get-state' }, targetOrigin: EMBED },
    ]);
    const states: EmbedState[] = [];
    embed.onState((s) => states.push(s));
    host.dispatch({ type: 'qlab:state', step: 1, total: 5, expr: 'i' }, EMBED, frameWindow);
    expect(states).toEqual([{ step: 1, total: 5, expr: 'i' }]);
    expect(embed.state).toEqual({ step: 1, total: 5, expr: 'i' });
    expect(frameWindow.posted.slice(2).map((p) => p.message)).toEqual([
      { type: 'qlab:next' },
      { type: 'qlab:goto', step: 3 },
    ]);
    expect(host.activeTimers).toBe(0);
  });

  it('ignores replies from other frames, other origins and malformed ones', () => {
    const host = new FakeHostWindow();
    const frameWindow = new FakePostTarget();
    const embed = connectEmbed({ src: `${EMBED}/?embed=1`, contentWindow: frameWindow }, { window: host });
    const states: EmbedState[] = [];
    embed.onState((s) => states.push(s));
    const good = { type: 'qlab:state', step: 1, total: 2, expr: '' };
    host.dispatch(good, EMBED, new FakePostTarget());
    host.dispatch(good, 'https://evil.example', frameWindow);
    host.dispatch({ ...good, step: 'one' }, EMBED, frameWindow);
    expect(states).toEqual([]);
    expect(embed.state).toBeNull();
  });

  it('gives up polling after maxPolls, and disconnect() stops everything', () => {
    const host = new FakeHostWindow();
    const frameWindow = new FakePostTarget();
    const embed = connectEmbed(
      { src: `${EMBED}/`, contentWindow: frameWindow },
      { window: host, maxPolls: 2 },
    );
    for (let i = 0; i < 5; i++) host.tick();
    expect(frameWindow.posted).toHaveLength(3); // the first ask and two polls
    expect(host.activeTimers).toBe(0);
    embed.disconnect();
    expect(host.listenerCount).toBe(0);
  });

  it('asks for five minutes by default, ten times a second, before it gives up', () => {
    const host = new FakeHostWindow();
    const frameWindow = new FakePostTarget();
    connectEmbed({ src: `${EMBED}/`, contentWindow: frameWindow }, { window: host });
    // an embed that mounts after 60 s (600 polls) is still asked, and would answer
    for (let i = 0; i < 600; i++) host.tick();
    expect(host.activeTimers).toBe(1);
    for (let i = 0; i < 2401; i++) host.tick();
    expect(host.activeTimers).toBe(0);
    expect(frameWindow.posted).toHaveLength(1 + 3000);
  });

  it('talks to a file:// embed (origin "null") with "*"', () => {
    const host = new FakeHostWindow();
    const frameWindow = new FakePostTarget();
    connectEmbed(
      { src: 'file:///stick/quaternion-lab.html?embed=1', contentWindow: frameWindow },
      { window: host },
    );
    expect(frameWindow.posted[0]?.targetOrigin).toBe('*');
  });
});

describe('round trip host ↔ embed', () => {
  it('steps the embed’s derivation and hears back each step', () => {
    // Two windows wired like a page and its iframe: a post from one is a message event at the other.
    const host = new FakeHostWindow();
    const embedWindow = fakeEmbedWindow();
    const frameProxy = {
      postMessage: (message: unknown, targetOrigin: string) => {
        if (targetOrigin === '*' || targetOrigin === EMBED)
          embedWindow.dispatch(message, HOST, embedWindow.parent);
      },
    };
    embedWindow.parent.postMessage = (message: unknown, targetOrigin: string) => {
      if (targetOrigin === '*' || targetOrigin === HOST) host.dispatch(message, EMBED, frameProxy);
    };
    const target = new FakeTarget(3, 'q = cos(30°) - 0,5k; p = 2j + 6k; q · p · q*');
    // Each command runs as it arrives (in a page, a burst would run as one batch).
    const api = attachMessageApi(target, {
      window: embedWindow,
      allowedOrigins: [HOST],
      schedule: (run) => run(),
    });
    const embed = connectEmbed({ src: `${EMBED}/?embed=1`, contentWindow: frameProxy }, { window: host });
    // The answer to connectEmbed's first get-state came synchronously, before this subscription.
    expect(embed.state?.step).toBe(1);
    const steps: number[] = [];
    embed.onState((s) => steps.push(s.step));
    embed.next();
    embed.next();
    embed.next(); // clamped at the last step
    embed.prev();
    embed.setExpression('i · j');
    expect(steps).toEqual([2, 3, 3, 2, 1]);
    expect(embed.state).toEqual({ step: 1, total: 3, expr: 'i · j' });
    // A step taken inside the embed (keys) reaches the host through notify().
    target.next();
    api.notify();
    expect(embed.state?.step).toBe(2);
  });
});
