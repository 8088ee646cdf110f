// Which expressions the page's thread may calculate itself, judged by what the same kind of
// expression took before. The worker's round trip (two messages, the answer copied, a frame drawn
// in between) costs more than a small calculation, so a keystroke that changes only a coefficient
// is answered on the page, in the frame of the key. Everything else goes to the worker: an
// expression of a kind not seen yet, or one that was not cheap. A kind is no promise (`(5−5)(…)`
// is cheaper than `(5−4)(…)`), and the page's first derivation has no kind to go by, so the page's
// own run is bounded (`PAGE_RUN`) and handed to the worker when it needs more: in the algebra's
// work, in time (code not yet compiled, on a page just opened, takes several times longer per
// product), and in the input's length (parsing and deriving, which the algebra's meter does not
// see, grow with it).
import { tokenize, type TimeLimit, type Token } from '../../../symbolic';

/**
 * A calculation that took at most this long (ms) may run on the page's thread next time: a frame,
 * about what the worker's round trip costs the answer anyway. (Measured as wall time, it is longer
 * on a loaded machine, which only sends more to the worker.)
 */
export const CHEAP_MS = 16;

/**
 * Most term products of the exact algebra a calculation on the page's thread may take (about 10 ms
 * here; the §3.3 rotation takes 37, a product of four general quaternions 2,102).
 */
export const CHEAP_WORK = 4000;

/**
 * Most milliseconds a calculation on the page's thread may take before its next multiplication is
 * refused: half of the 100 ms in which a click must be answered. On a page just opened (code not yet
 * compiled) `matrix((a+bi+cj+dk)^8)` took 74 ms of CPU before its 4,000 products were spent.
 */
export const CHEAP_RUN_MS = 50;

/**
 * Term products a calculation on the page's thread spends before its time counts, so that a slow
 * or busy machine, whose wall time stretches, does not hand a small one to the worker: the first
 * derivation `(1 + j + k)(1 + i)` takes 37 (about 11 ms on a page just opened), a rotation q·p·q*
 * 66, a product of three general quaternions 519.
 */
export const UNTIMED_WORK = 1000;

/**
 * Longest input (characters) the page's thread calculates itself: the course's longest example has
 * 59. Reading and deriving, which the algebra's meter does not count, grow with the length: a
 * product of a thousand conjugates (2,000 characters, each product of one term by one) took
 * 122 ms of CPU on a page just opened before its 4,000th term product.
 */
export const CHEAP_LENGTH = 200;

/** What the page's thread may spend on a calculation of its own before the worker takes it. */
export interface ThreadBound {
  /** Term products of the exact algebra. */
  readonly work: number;
  /** Milliseconds, and the term products spent before they count: see `metered`. */
  readonly time: TimeLimit | undefined;
  /** The input's length, in characters: a longer one is not tried at all. */
  readonly length: number;
}

/** The bound of the page's first derivation and of a keystroke's calculation on its thread. */
export const PAGE_RUN: ThreadBound = {
  work: CHEAP_WORK,
  time: { ms: CHEAP_RUN_MS, after: UNTIMED_WORK },
  length: CHEAP_LENGTH,
};

/** No bound: for a hosting deck's command, which hears one state per command. */
export const UNBOUNDED: ThreadBound = { work: Infinity, time: undefined, length: Infinity };

/**
 * Numbers of up to this many digits are one kind (`7k` and `26k` cost the same); longer ones
 * keep their value, since exact arithmetic on them (a radicand to factor) costs more as they grow.
 */
const SHAPE_DIGITS = 3;

/** Kinds remembered; beyond, the memory starts afresh (a kind not known goes to the worker). */
const KINDS_LIMIT = 200;

/** A power's exponent (not `^*`, the conjugate), or a token that did not lex. */
const growsWithValue = (t: Token, i: number, tokens: readonly Token[]) => {
  const next = tokens[i + 1];
  const conjugate = next?.kind === 'op' && next.op === '*';
  return t.kind === 'superscript' || (t.kind === 'op' && t.op === '^' && !conjugate) || t.kind === 'error';
};

/** A short number's place in a kind; 0 keeps its value, since it makes a product vanish. */
const shapeOfNumber = (value: string, text: string) =>
  Number(value) === 0 ? '0' : value.length <= SHAPE_DIGITS ? '#' : text;

/**
 * The kind of `text`: its tokens, with short numbers as `#`; null for an input whose cost grows
 * with a number's value however short (a power: each unit of the exponent multiplies the work) or
 * that does not tokenize (its error message comes from the worker just as fast).
 */
export function shapeOf(text: string): string | null {
  const tokens = tokenize(text);
  if (tokens.some(growsWithValue)) return null;
  return tokens.map((t) => (t.kind === 'number' ? shapeOfNumber(t.value, t.text) : t.text)).join(' ');
}

export interface ThreadCost {
  /** Whether `text` is of a kind that took at most CHEAP_MS last time. */
  cheap(text: string): boolean;
  /** Remembers that calculating `text` took `ms` (on this thread, or the worker's round trip). */
  took(text: string, ms: number): void;
}

export function createThreadCost(): ThreadCost {
  const last = new Map<string, number>();
  return {
    cheap(text) {
      const shape = shapeOf(text);
      return shape !== null && (last.get(shape) ?? Infinity) <= CHEAP_MS;
    },
    took(text, ms) {
      const shape = shapeOf(text);
      if (shape === null) return;
      if (last.size >= KINDS_LIMIT) last.clear();
      last.set(shape, ms);
    },
  };
}
