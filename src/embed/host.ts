/**
 * The hosting page's side of the message API, for slide decks: drive an embedded Quaternion Lab in
 * an <iframe> and hear where its derivation stands. Commands given before the embed is ready (its
 * view loads after the frame's `load` event) wait and are sent, in order, once it has answered.
 *
 * @example
 * const embed = connectEmbed(document.querySelector('iframe')!);
 * embed.onState(({ step, total }) => console.log(`${step}/${total}`));
 * embed.next();
 */
import { parseStateMessage, targetOriginFor, type EmbedCommand, type EmbedState } from './protocol';

/** The parts of an <iframe> the helper uses. */
export interface FrameLike {
  readonly src: string;
  readonly contentWindow: { postMessage(message: unknown, targetOrigin: string): void } | null;
}

/** The parts of the host's `window` the helper uses. */
export interface HostWindow {
  readonly location: { readonly href: string };
  addEventListener(type: 'message', listener: (event: MessageEvent) => void): void;
  removeEventListener(type: 'message', listener: (event: MessageEvent) => void): void;
  setInterval(handler: () => void, ms: number): number;
  clearInterval(id: number): void;
}

export interface ConnectOptions {
  /** The embed's origin; by default the origin of the frame's `src`. */
  readonly origin?: string;
  /** How often to ask a not yet answering embed for its state (ms). */
  readonly pollMs?: number;
  /** How many times to ask before giving up (default 3,000: five minutes at the default pollMs). */
  readonly maxPolls?: number;
  readonly window?: HostWindow;
}

export interface EmbedConnection {
  next(): void;
  prev(): void;
  goto(step: number): void;
  reset(): void;
  setExpression(expr: string): void;
  /** Asks for the state (answered through onState). */
  requestState(): void;
  /** Calls `callback` with every state the embed reports; returns the function that unsubscribes. */
  onState(callback: (state: EmbedState) => void): () => void;
  /** The last state reported, or null before the embed has answered. */
  readonly state: EmbedState | null;
  /** Stops listening and polling. */
  disconnect(): void;
}

export function connectEmbed(frame: FrameLike, options: ConnectOptions = {}): EmbedConnection {
  // the real window has every member HostWindow names (a test passes a fake)
  const realWindow: unknown = typeof window === 'undefined' ? undefined : window;
  const win = options.window ?? (realWindow as HostWindow);
  const origin = options.origin ?? new URL(frame.src, win.location.href).origin;
  const callbacks = new Set<(state: EmbedState) => void>();
  const queue: EmbedCommand[] = [];
  let state: EmbedState | null = null;

  const post = (command: EmbedCommand) => frame.contentWindow?.postMessage(command, targetOriginFor(origin));
  const send = (command: EmbedCommand) => {
    if (state === null) queue.push(command);
    else post(command);
  };

  const onMessage = (event: MessageEvent) => {
    if (event.source === null || event.source !== (frame.contentWindow as unknown)) return;
    if (origin !== 'null' && event.origin !== origin) return;
    const message = parseStateMessage(event.data);
    if (!message) return;
    const first = state === null;
    state = { step: message.step, total: message.total, expr: message.expr };
    if (first) {
      win.clearInterval(poll);
      for (const command of queue.splice(0)) post(command);
    }
    for (const callback of callbacks) callback(state);
  };
  win.addEventListener('message', onMessage);

  // The embed answers get-state as soon as its view is mounted; ask until it does. Not only for
  // seconds: on a slow lecture-room PC (or a deck opened before the app's server answers) the view
  // can take longer, and an embed that never answered is never stepped by the deck's keys.
  let polls = 0;
  const maxPolls = options.maxPolls ?? 3000;
  const poll = win.setInterval(() => {
    if (++polls > maxPolls) win.clearInterval(poll);
    else post({ type: 'qlab:get-state' });
  }, options.pollMs ?? 100);
  post({ type: 'qlab:get-state' });

  return {
    next: () => send({ type: 'qlab:next' }),
    prev: () => send({ type: 'qlab:prev' }),
    goto: (step) => send({ type: 'qlab:goto', step }),
    reset: () => send({ type: 'qlab:reset' }),
    setExpression: (expr) => send({ type: 'qlab:set-expression', expr }),
    requestState: () => post({ type: 'qlab:get-state' }),
    onState(callback) {
      callbacks.add(callback);
      return () => callbacks.delete(callback);
    },
    get state() {
      return state;
    },
    disconnect() {
      win.clearInterval(poll);
      win.removeEventListener('message', onMessage);
      callbacks.clear();
    },
  };
}
