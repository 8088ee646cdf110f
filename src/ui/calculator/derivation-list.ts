// Draws a derivation's steps: each step is its line of working (typeset with KaTeX) and its
// explanation. Highlighting is data-driven: a step names the marks it touched, and the LaTeX
// renderer gives those marks the class `qlab-highlight`, which CSS shows for the current step.
import './lazy-steps.css';
import type { Lang } from '../../i18n/lang';
import { derivationStepLines } from '../../render/latex';
import type { RenderOptions } from '../../render/options';
import type { Derivation } from '../../symbolic';
import type { WrittenOutput } from '../engine/written-output';
import { h } from '../dom';
import { typesetLine, type LineTypesetter } from './derivation-typeset';

export interface ListOptions extends Omit<RenderOptions, 'marks'> {
  readonly lang: Lang;
  /** How many steps to show (1-based count); all when undefined. */
  readonly shown?: number;
  /**
   * Show only the current step and this many before it (projectors and small slide frames have no
   * room for the whole working); all shown steps when undefined.
   */
  readonly context?: number;
}

/**
 * The items of a list's last rendering by what they show, so that a re-rendering keeps the
 * unchanged ones in place: the browser then styles, lays out and paints only the new lines.
 */
const previousItems = new WeakMap<HTMLElement, Map<string, HTMLElement>>();

/** One item of a rendering: what it shows (`key`), and how to make an item show it. */
interface Entry {
  readonly key: string;
  readonly kind: 'stage' | 'step';
  /** What the item says of itself (class, rule, current step): set with the rendering, always. */
  mark(item: HTMLElement): void;
  /** What it shows: the costly part (removing the old math, putting the new in). */
  fill(item: HTMLElement): void;
}

/**
 * How a rendering fills its items: `typesetter` typesets their lines, and refills an item later
 * whose position `unseen` says was out of sight before this rendering (it keeps its old content,
 * `aria-busy`, until idle or near: see `LineTypesetter.refill`). Without, all now.
 */
export interface ListFilling {
  readonly typesetter: LineTypesetter;
  readonly unseen?: (position: number) => boolean;
}

/** Makes `list`'s children exactly `items`, touching only the positions that differ. */
function reconcile(list: HTMLElement, items: readonly HTMLElement[]): void {
  items.forEach((item, index) => {
    const at = list.children[index];
    if (at !== item) list.insertBefore(item, at ?? null);
  });
  while (list.children.length > items.length) list.lastElementChild!.remove();
}

/**
 * The items for `entries`: the last rendering's item that showed the same, else the old item at
 * the same position refilled (a changed coefficient changes the lines in place), else a new one.
 * A refilled item keeps what the browser knows of it: a new item under `content-visibility: auto`
 * (lazy-steps.css) costs its frame a second layout of the page, to find out that it is in sight.
 * An item reused at its position out of sight may be refilled later (`filling.unseen`).
 * Returns the items and those filled now.
 */
function placeItems(list: HTMLElement, entries: readonly Entry[], filling?: ListFilling) {
  const previous = previousItems.get(list) ?? new Map<string, HTMLElement>();
  const old = [...list.children] as HTMLElement[];
  const items: (HTMLElement | undefined)[] = entries.map((entry) => {
    const item = previous.get(entry.key);
    previous.delete(entry.key);
    return item;
  });
  const free = new Set(previous.values());
  const filled: HTMLElement[] = [];
  const kept = new Map<string, HTMLElement>();
  entries.forEach((entry, index) => {
    let item = items[index];
    if (!item) {
      const there = old[index];
      const same = there && free.has(there) && there.classList.contains('stage') === (entry.kind === 'stage');
      const reused: HTMLElement = same ? there : h('li');
      free.delete(reused);
      entry.mark(reused);
      // (A stage's title costs nothing to change: only a step's math is worth putting off.)
      const later = !!same && entry.kind === 'step' && filling?.unseen?.(index) === true;
      if (filling) filling.typesetter.refill(reused, () => entry.fill(reused), later);
      else entry.fill(reused);
      if (!later) filled.push(reused);
      item = reused;
    }
    kept.set(entry.key, item);
    items[index] = item;
  });
  previousItems.set(list, kept);
  return { items: items as HTMLElement[], filled };
}

/** Marks `item` as a step (`current`: the one-step reading's current one). */
function markStep(item: HTMLElement, rule: string, current: boolean) {
  item.className = current ? 'step current' : 'step';
  item.dataset.testid = 'step';
  item.dataset.rule = rule;
  if (current) item.setAttribute('aria-current', 'step');
  else item.removeAttribute('aria-current');
}

/**
 * Renders steps 1..shown of `derivation` into `list` (an <ol>), the last shown one marked current.
 * Returns the items filled in this rendering (the others were kept from the last one, or wait for
 * their refill). With `filling`, new lines other than the current one wait for its typesetter (call
 * its `flush` once the list is in the document); without, every line is typeset before this
 * returns. `written`: the lines and their formulas as the worker wrote them for these options (else
 * written here).
 */
export function renderDerivationList(
  list: HTMLElement,
  derivation: Derivation,
  options: ListOptions,
  filling?: ListFilling,
  written?: Pick<WrittenOutput, 'lines' | 'formulas'>,
): HTMLElement[] {
  const renderOptions: RenderOptions = { ...options, marks: 'html' };
  const shown = Math.min(options.shown ?? derivation.steps.length, derivation.steps.length);
  const entries: Entry[] = [];
  // The same lines as the exported aligned block (derivation-typeset.ts says how they are typeset).
  const lines = written?.lines ?? derivationStepLines(derivation, renderOptions);
  const first = options.context === undefined ? 0 : Math.max(0, shown - 1 - options.context);
  let stage: string | undefined;
  derivation.steps.slice(0, shown).forEach((step, index) => {
    const stageTitle = step.stage?.[options.lang];
    if (index < first) {
      stage = stageTitle ?? stage;
      return;
    }
    if (stageTitle && stageTitle !== stage) {
      entries.push({
        key: `stage ${index} ${stageTitle}`,
        kind: 'stage',
        mark: (item) => (item.className = 'stage'),
        fill: (item) => (item.textContent = stageTitle),
      });
    }
    stage = stageTitle ?? stage;
    const latex = lines[index] ?? '';
    const explanation = step.explanation[options.lang];
    // Only the one-step reading has a current step; the all-steps reading shows every step alike.
    const current = options.shown !== undefined && index === shown - 1;
    entries.push({
      key: `${current} ${step.rule} ${explanation} ${latex}`,
      kind: 'step',
      mark: (item) => markStep(item, step.rule, current),
      fill: (item) => {
        const math = h('div', { class: 'step-math' });
        const typesetter = filling?.typesetter;
        if (typesetter) typesetter.line(math, latex, options.lang, current, written?.formulas[index]);
        else typesetLine(math, latex, options.lang);
        item.replaceChildren(math, h('p', { class: 'step-explanation' }, explanation));
      },
    });
  });
  const { items, filled } = placeItems(list, entries, filling);
  reconcile(list, items);
  return filled;
}
