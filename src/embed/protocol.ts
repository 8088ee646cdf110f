/**
 * The messages between a hosting page (a slide deck) and an embedded Quaternion Lab (`?embed=1`),
 * sent with `postMessage`. Both sides validate what they receive with these functions, so the set
 * of accepted messages is written down once. A message is plain data; nothing in it is ever run.
 * See README.md beside this file.
 */
import { MAX_INPUT_LENGTH } from '../symbolic/parse/limits';

/** What the hosting page may ask the embed to do. */
export type EmbedCommand =
  | { readonly type: 'qlab:next' }
  | { readonly type: 'qlab:prev' }
  | { readonly type: 'qlab:reset' }
  | { readonly type: 'qlab:get-state' }
  | { readonly type: 'qlab:goto'; readonly step: number }
  | { readonly type: 'qlab:set-expression'; readonly expr: string };

/** Where the embed's derivation stands: step shown (1-based) of total, and the expression. */
export interface EmbedState {
  readonly step: number;
  readonly total: number;
  readonly expr: string;
}

/** The embed's one reply, after every command and whenever its state changes. */
export interface StateMessage extends EmbedState {
  readonly type: 'qlab:state';
}

/**
 * The embed's note that a presenter's key went past its last step (or before its first): the host
 * may move on, as if the key had been pressed on the deck. Sent only to origins that may hear the
 * state.
 */
export interface PassKeyMessage {
  readonly type: 'qlab:pass-key';
  readonly direction: 'next' | 'prev';
}

/** The pass-key note in `data`, or null when it is not one. */
export function parsePassKeyMessage(data: unknown): PassKeyMessage | null {
  if (!hasExactKeys(data, ['type', 'direction']) || data.type !== 'qlab:pass-key') return null;
  return data.direction === 'next' || data.direction === 'prev'
    ? { type: 'qlab:pass-key', direction: data.direction }
    : null;
}

const BARE_COMMANDS: ReadonlySet<string> = new Set([
  'qlab:next',
  'qlab:prev',
  'qlab:reset',
  'qlab:get-state',
]);

/** A plain object (not null, not an array) whose own keys are exactly `keys`. */
function hasExactKeys(data: unknown, keys: readonly string[]): data is Record<string, unknown> {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return false;
  const own = Object.keys(data);
  return own.length === keys.length && keys.every((key) => Object.prototype.hasOwnProperty.call(data, key));
}

/** A step number: a safe integer from 1 on. */
export function isStepNumber(value: unknown): value is number {
  return typeof value === 'number' && Number.isSafeInteger(value) && value >= 1;
}

/** An expression as the parser takes it: a string no longer than the parser reads. */
export function isExpressionText(value: unknown): value is string {
  return typeof value === 'string' && value.length <= MAX_INPUT_LENGTH;
}

/**
 * The command in `data`, or null for anything else (wrong shape, unknown type, extra keys, a step
 * that is not a positive integer, an expression that is not a string or too long).
 */
export function parseCommand(data: unknown): EmbedCommand | null {
  if (typeof data !== 'object' || data === null) return null;
  const type = (data as { type?: unknown }).type;
  if (typeof type !== 'string') return null;
  if (BARE_COMMANDS.has(type)) return hasExactKeys(data, ['type']) ? ({ type } as EmbedCommand) : null;
  if (type === 'qlab:goto')
    return hasExactKeys(data, ['type', 'step']) && isStepNumber(data.step) ? { type, step: data.step } : null;
  if (type === 'qlab:set-expression')
    return hasExactKeys(data, ['type', 'expr']) && isExpressionText(data.expr)
      ? { type, expr: data.expr }
      : null;
  return null;
}

/** The state reply in `data`, or null when it is not one (the host's side of the check). */
export function parseStateMessage(data: unknown): StateMessage | null {
  if (!hasExactKeys(data, ['type', 'step', 'total', 'expr']) || data.type !== 'qlab:state') return null;
  const { step, total, expr } = data;
  const count = (n: unknown): n is number => typeof n === 'number' && Number.isSafeInteger(n) && n >= 0;
  if (!count(step) || !count(total) || !isExpressionText(expr)) return null;
  return { type: 'qlab:state', step, total, expr };
}

/**
 * The `targetOrigin` for a postMessage to a page of `origin`. Pages opened from `file://` (or in a
 * sandboxed frame) have the opaque origin "null", which postMessage cannot name; such a page can only
 * be reached with "*".
 */
export function targetOriginFor(origin: string): string {
  return origin === 'null' ? '*' : origin;
}
