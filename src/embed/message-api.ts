/**
 * The embed's side of the message API: a hosting page (a slide deck) steps the derivation and sets
 * the expression with `postMessage`, and hears back where it stands. Only messages from the frame's
 * own parent are read, only from allowed origins, and only the commands of protocol.ts; the
 * expression goes to `setExpression` as text and nothing else sent here is ever evaluated.
 */
import {
  parseCommand,
  targetOriginFor,
  type EmbedCommand,
  type EmbedState,
  type StateMessage,
} from './protocol';

/** What the embedded view lets the message API do. */
export interface EmbedTarget {
  next(): void;
  prev(): void;
  /** Shows step `n` (1-based; the view clamps it to its steps). */
  goto(n: number): void;
  /** Back to the first step. */
  reset(): void;
  /** Replaces the expression; the view parses it as text. */
  setExpression(expr: string): void;
  state(): EmbedState;
}

/** The few parts of `window` the API uses (so tests can hand in a fake one). */
export interface MessageWindow {
  readonly parent: { postMessage(message: unknown, targetOrigin: string): void };
  addEventListener(type: 'message', listener: (event: MessageEvent) => void): void;
  removeEventListener(type: 'message', listener: (event: MessageEvent) => void): void;
}

export interface MessageApiOptions {
  /**
   * Origins whose pages may send commands, e.g. `['https://slides.example.org']`; `['*']` allows any.
   * The app takes them from its `?origin=` URL parameter (src/ui/url-state.ts).
   */
  readonly allowedOrigins: readonly string[];
  /** The window to listen on; the real one by default. */
  readonly window?: MessageWindow;
}

export interface MessageApi {
  /** Stops listening. */
  detach(): void;
  /** Tells the host the current state (call it after the user stepped or typed in the embed). */
  notify(): void;
}

function run(target: EmbedTarget, command: EmbedCommand): void {
  switch (command.type) {
    case 'qlab:next':
      return target.next();
    case 'qlab:prev':
      return target.prev();
    case 'qlab:reset':
      return target.reset();
    case 'qlab:goto':
      return target.goto(command.step);
    case 'qlab:set-expression':
      return target.setExpression(command.expr);
    case 'qlab:get-state':
      return;
  }
}

/**
 * Listens for the host's commands on `window` and answers each with `{ type: 'qlab:state', … }`.
 * @example const api = attachMessageApi(view, { allowedOrigins: ['*'] }); … api.notify(); … api.detach();
 */
export function attachMessageApi(target: EmbedTarget, options: MessageApiOptions): MessageApi {
  // the real window has every member MessageWindow names (a test passes a fake)
  const realWindow: unknown = typeof window === 'undefined' ? undefined : window;
  const win = options.window ?? (realWindow as MessageWindow);
  const allowed = options.allowedOrigins;
  const anyOrigin = allowed.includes('*');
  // Whom notify() may tell: the origins that have sent a command, and the ones named explicitly
  // (a postMessage to a named origin is dropped by the browser unless the parent has that origin).
  const listeners = new Set(allowed.filter((origin) => origin !== '*'));
  // While a command runs, the view's own notify() is held back: the command's answer follows it, and
  // a host hears exactly one state per command.
  let running = false;

  const reply = (origin: string) => {
    const message: StateMessage = { type: 'qlab:state', ...target.state() };
    win.parent.postMessage(message, targetOriginFor(origin));
  };

  const onMessage = (event: MessageEvent) => {
    // From the page that frames us, nobody else (not other frames, not windows we opened).
    if (event.source === null || event.source !== (win.parent as unknown)) return;
    if (!anyOrigin && !allowed.includes(event.origin)) return;
    const command = parseCommand(event.data);
    if (!command) return;
    listeners.add(event.origin);
    running = true;
    try {
      run(target, command);
    } finally {
      running = false;
    }
    reply(event.origin);
  };

  win.addEventListener('message', onMessage);
  let attached = true;
  return {
    detach() {
      attached = false;
      win.removeEventListener('message', onMessage);
    },
    notify() {
      if (!attached || running) return;
      for (const origin of listeners) reply(origin);
    },
  };
}
