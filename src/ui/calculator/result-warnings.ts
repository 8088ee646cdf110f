// The engine's warnings beside the result (a letter never defined, read as a real number): one
// element per warning, in a live region, so a student sees why q·p came out as pq.
import type { Lang } from '../../i18n/lang';
import { warningStrings } from '../../i18n/warning-strings';
import type { Warning } from '../../symbolic';
import { h } from '../dom';

export interface ResultWarnings {
  readonly element: HTMLElement;
  show(warnings: readonly Warning[]): void;
}

export function createResultWarnings(lang: Lang): ResultWarnings {
  const element = h('ul', {
    class: 'result-warnings',
    role: 'status',
    'data-testid': 'warnings',
    hidden: true,
  });
  return {
    element,
    show(warnings) {
      element.replaceChildren(
        ...warnings.map((w) =>
          h(
            'p',
            { class: 'result-warning', 'data-testid': 'warning', 'data-code': w.code, 'data-name': w.name },
            h('strong', {}, `${warningStrings.label[lang]}: `),
            w[lang],
          ),
        ),
      );
      element.hidden = warnings.length === 0;
    },
  };
}
