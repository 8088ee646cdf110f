/**
 * The embed's side of the message API: a hosting page (a slide deck) steps the derivation and sets
 * the expression with `postMessage`, and hears back where it stands. Only messages from the frame's
 * own parent are read, only from allowed origins, and only the commands of protocol.ts; the
 * expression goes to `setExpression` as text and nothing else sent here is ever evaluated.
 *
 * Commands are not run as they arrive but gathered and run a moment later: a few one by one, each
 * answered; a longer burst together, the last state winning: only its last expression is
 * calculated, and the moves after it become one jump. So a flood of messages costs one update, not
 * thousands, and the embed keeps answering its user.
 */
import {
  parseCommand,
  targetOriginFor,
  type EmbedCommand,
  type EmbedState,
  type PassKeyMessage,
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
  /**
   * Runs the gathered commands after `delayMs` (setTimeout by default; tests run them at once).
   * The delay is as long as the last batch took, so a stream of costly commands leaves at least
   * half of the time to the page.
   */
  readonly schedule?: (run: () => void, delayMs: number) => void;
}

export interface MessageApi {
  /** Stops listening. */
  detach(): void;
  /** Tells the host the current state (call it after the user stepped or typed in the embed). */
  notify(): void;
  /** Tells the host that a step key went past the first or last step, so the deck may move on. */
  passKey(direction: 'next' | 'prev'): void;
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

/** Up to this many commands arriving together are run and answered one by one. */
const ONE_BY_ONE = 8;

type Move = Exclude<EmbedCommand, { type: 'qlab:set-expression' } | { type: 'qlab:get-state' }>;

/** The step a move leads to from `step` of `total`, by the calculator's rules (clamped to 1…total). */
function stepAfterMove(move: Move, step: number, total: number): number {
  const target =
    move.type === 'qlab:next'
      ? step + 1
      : move.type === 'qlab:prev'
        ? step - 1
        : move.type === 'qlab:goto'
          ? move.step
          : 1;
  return Math.max(1, Math.min(target, total));
}

/**
 * Runs a batch of commands as one: the last expression set (the ones before it are overwritten
 * anyway), then the moves after it, folded into a single jump to where they would have led.
 */
function runBatch(target: EmbedTarget, commands: readonly EmbedCommand[]): void {
  let lastSet = commands.length - 1;
  while (lastSet >= 0 && commands[lastSet]?.type !== 'qlab:set-expression') lastSet--;
  const set = commands[lastSet];
  if (set?.type === 'qlab:set-expression') target.setExpression(set.expr);
  const moves = commands.slice(lastSet + 1).filter((c): c is Move => c.type !== 'qlab:get-state');
  const last = moves.at(-1);
  if (!last) return;
  const { step, total } = target.state();
  // One move as it is; with no step on screen (all steps shown, or an error) moves change nothing
  // a host can see, and the last one stands for all.
  if (moves.length === 1 || step === 0 || total === 0) return run(target, last);
  target.goto(moves.reduce((at, move) => stepAfterMove(move, at, total), step));
}

/**
 * Listens for the host's commands on `window` and answers each batch of them with
 * `{ type: 'qlab:state', … }`, once to every origin that sent one.
 * @example const api = attachMessageApi(view, { allowedOrigins: ['*'] }); … api.notify(); … api.detach();
 */
export function attachMessageApi(target: EmbedTarget, options: MessageApiOptions): MessageApi {
  // the real window has every member MessageWindow names (a test passes a fake)
  const realWindow: unknown = typeof window === 'undefined' ? undefined : window;
  const win = options.window ?? (realWindow as MessageWindow);
  const schedule = options.schedule ?? ((run, delayMs) => void setTimeout(run, delayMs));
  const allowed = options.allowedOrigins;
  const anyOrigin = allowed.includes('*');
  // Whom notify() may tell: the origins that have sent a command, and the ones named explicitly
  // (a postMessage to a named origin is dropped by the browser unless the parent has that origin).
  const listeners = new Set(allowed.filter((origin) => origin !== '*'));
  // While commands run, the view's own notify() is held back: the batch's answer follows, and a host
  // hears exactly one state per batch.
  let running = false;
  let attached = true;
  /** Commands received and not yet run, with their senders. */
  const pending: { command: EmbedCommand; origin: string }[] = [];
  let scheduled = false;
  let lastBatchMs = 0;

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
    pending.push({ command, origin: event.origin });
    if (scheduled) return;
    scheduled = true;
    schedule(runPending, Math.min(lastBatchMs, 100));
  };

  function runPending(): void {
    scheduled = false;
    const batch = pending.splice(0);
    if (!attached || batch.length === 0) return;
    const started = performance.now();
    // A few commands (a deck's fragment steps) each run and get their own answer; a longer burst
    // runs as one, and each sender hears the state after all of it.
    const steps =
      batch.length <= ONE_BY_ONE
        ? batch.map((p) => ({ commands: [p.command], origins: [p.origin] }))
        : [{ commands: batch.map((p) => p.command), origins: [...new Set(batch.map((p) => p.origin))] }];
    for (const { commands, origins } of steps) {
      running = true;
      try {
        runBatch(target, commands);
      } finally {
        running = false;
      }
      for (const origin of origins) reply(origin);
    }
    lastBatchMs = performance.now() - started;
  }

  win.addEventListener('message', onMessage);
  return {
    detach() {
      attached = false;
      win.removeEventListener('message', onMessage);
    },
    notify() {
      if (!attached || running) return;
      for (const origin of listeners) reply(origin);
    },
    passKey(direction) {
      if (!attached) return;
      const message: PassKeyMessage = { type: 'qlab:pass-key', direction };
      for (const origin of listeners) win.parent.postMessage(message, targetOriginFor(origin));
    },
  };
}
