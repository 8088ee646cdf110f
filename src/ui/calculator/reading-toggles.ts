// How the derivation reads: notation (s + ix + … or [s, v]), exact or decimal numbers, all steps or
// one at a time.
import { calc } from '../../i18n/calc-strings';
import type { Lang } from '../../i18n/lang';
import { segmented } from '../choice-group';
import { h } from '../dom';
import type { Notation, NumberMode, ReadingMode } from '../url-state';

export interface Reading {
  notation: Notation;
  numbers: NumberMode;
  mode: ReadingMode;
}

/** The three toggles over `reading`; `changed` names what the user changed after it changed. */
export function createReadingToggles(
  reading: Reading,
  lang: Lang,
  changed: (what: keyof Reading) => void,
): HTMLElement {
  return h(
    'div',
    { class: 'toggles' },
    segmented<Notation>(
      calc.notation[lang],
      [
        { value: 'sum', label: calc.notationSum[lang] },
        { value: 'bracket', label: calc.notationBracket[lang] },
      ],
      reading.notation,
      (value) => ((reading.notation = value), changed('notation')),
    ).element,
    segmented<NumberMode>(
      calc.numbers[lang],
      [
        { value: 'exact', label: calc.exact[lang] },
        { value: 'decimal', label: calc.decimal[lang] },
      ],
      reading.numbers,
      (value) => ((reading.numbers = value), changed('numbers')),
    ).element,
    segmented<ReadingMode>(
      calc.reading[lang],
      [
        { value: 'all', label: calc.allSteps[lang] },
        { value: 'step', label: calc.oneStep[lang] },
      ],
      reading.mode,
      (value) => ((reading.mode = value), changed('mode')),
    ).element,
  );
}
