// Hand-made stand-ins for the browser's windows and message events (the unit tests run in Node).
import type { MessageWindow } from '../../src/embed/message-api';
import type { EmbedState } from '../../src/embed/protocol';

export interface Posted {
  readonly message: unknown;
  readonly targetOrigin: string;
}

/** Something that can be posted to and remembers what it got. */
export class FakePostTarget {
  readonly posted: Posted[] = [];
  postMessage(message: unknown, targetOrigin: string): void {
    this.posted.push({ message, targetOrigin });
  }
}

/** A window with message listeners; `dispatch` plays the browser delivering a message. */
export class FakeWindow {
  private readonly listeners = new Set<(event: MessageEvent) => void>();
  addEventListener(_type: 'message', listener: (event: MessageEvent) => void): void {
    this.listeners.add(listener);
  }
  removeEventListener(_type: 'message', listener: (event: MessageEvent) => void): void {
    this.listeners.delete(listener);
  }
  get listenerCount(): number {
    return this.listeners.size;
  }
  dispatch(data: unknown, origin: string, source: unknown): void {
    const event = { data, origin, source } as unknown as MessageEvent;
    for (const listener of [...this.listeners]) listener(event);
  }
}

/** The embed's window: its parent is a post target. */
export function fakeEmbedWindow(): FakeWindow & MessageWindow & { parent: FakePostTarget } {
  const win = new FakeWindow() as FakeWindow & {
    parent: FakePostTarget;
  };
  win.parent = new FakePostTarget();
  return win;
}

/** A derivation of `total` steps that records the calls it gets, clamping like the calculator. */
export class FakeTarget {
  readonly calls: string[] = [];
  step = 1;
  /** Runs after every change, as the calculator tells the message API of each change. */
  changed: () => void = () => {};
  constructor(
    public total: number,
    public expr = '(1 + j + k)(1 + i)',
  ) {}
  next(): void {
    this.calls.push('next');
    this.step = Math.min(this.step + 1, this.total);
    this.changed();
  }
  prev(): void {
    this.calls.push('prev');
    this.step = Math.max(this.step - 1, 1);
    this.changed();
  }
  goto(n: number): void {
    this.calls.push(`goto ${n}`);
    this.step = Math.max(1, Math.min(n, this.total));
    this.changed();
  }
  reset(): void {
    this.calls.push('reset');
    this.step = 1;
    this.changed();
  }
  setExpression(expr: string): void {
    this.calls.push(`set ${expr}`);
    this.expr = expr;
    this.step = 1;
    this.changed();
  }
  state(): EmbedState {
    return { step: this.step, total: this.total, expr: this.expr };
  }
}
