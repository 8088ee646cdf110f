// What a student or lecturer takes away: the derivation as LaTeX (an align* block for Beamer), as an
// SVG or PNG picture for slides, the share/embed dialog, and the presentation mode.
import { calc } from '../../i18n/calc-strings';
import type { Lang } from '../../i18n/lang';
import { share } from '../../i18n/share-strings';
import { shell } from '../../i18n/shell-strings';
import type { RenderOptions } from '../../render/options';
import type { Derivation } from '../../symbolic';
import { h } from '../dom';
import { currentUrl } from '../current-url';
import { checkQuery, stateChanges } from '../url-state';

export interface ActionSource {
  /** The derivation on screen, or null when there is none. */
  derivation(): Derivation | null;
  expression(): string;
  render(): RenderOptions;
}

/** The statement whose derivation is shown (the last of `a; b; c`), for a short file name. */
export function lastStatement(expression: string): string {
  const statements = expression.split(/[;\n]/).filter((part) => part.trim() !== '');
  return statements.at(-1) ?? '';
}

/** The row of buttons under the working. `presenting`: the link leads out of present mode instead. */
export function createOutputActions(lang: Lang, presenting: boolean, source: ActionSource): HTMLElement {
  const status = h('span', { class: 'copy-status', role: 'status' });
  const action = (text: string, attrs: Record<string, string>, run: (derivation: Derivation) => void) => {
    const b = h('button', { type: 'button', class: 'copy', ...attrs }, text);
    b.addEventListener('click', () => {
      const derivation = source.derivation();
      if (derivation) run(derivation);
    });
    return b;
  };
  // The derivation as a picture for slides (PowerPoint, Keynote): SVG scales, PNG at 2× for projectors.
  // The export code is loaded on the first click, not before the first derivation.
  const exportImage = (derivation: Derivation, kind: 'svg' | 'png') => {
    const render = source.render();
    import('../../export')
      .then(async (exporter) => {
        const image = await (kind === 'svg'
          ? exporter.derivationToSvg(derivation, render)
          : exporter.derivationToPng(derivation, render));
        exporter.downloadBlob(
          image,
          exporter.shortFileName(['calc', lastStatement(source.expression())], kind),
        );
      })
      .catch(() => (status.textContent = calc.exportFailed[lang]));
  };
  const copyLatex = (derivation: Derivation) => {
    // An align* block: pastes into a Beamer frame (or any LaTeX document) as it is.
    const render = source.render();
    const latex = import('../../render/beamer').then((beamer) =>
      beamer.derivationToBeamer(derivation, { ...render, layout: 'align' }),
    );
    latex
      .then((text) => navigator.clipboard.writeText(text))
      .then(
        () => (status.textContent = calc.copied[lang]),
        () => (status.textContent = calc.copyFailed[lang]),
      );
  };
  const shareButton = h(
    'button',
    { type: 'button', class: 'copy', 'data-testid': 'share' },
    share.button[lang],
  );
  // The dialog's code is loaded on the first click, not before the first derivation.
  shareButton.addEventListener('click', () => {
    import('../share-dialog')
      .then((dialog) => dialog.openShareDialog(lang, `Quaternion Lab: ${source.expression()}`))
      .catch(() => (status.textContent = shell.loadFailed[lang]));
  });
  const presentLink = h(
    'a',
    {
      class: 'copy present-link',
      href: currentUrl(
        presenting
          ? stateChanges({ present: false })
          : { ...stateChanges({ present: true }), ...stateChanges({ mode: 'step' }) },
      ),
    },
    presenting ? share.endPresent[lang] : share.present[lang],
  );
  // "Check my working" on the expression in the input (its link follows the input when used)
  const checkLink = h(
    'a',
    { class: 'copy check-link', 'data-testid': 'calc-check' },
    calc.checkWorking[lang],
  );
  const pointCheck = () => checkLink.setAttribute('href', `?${checkQuery(source.expression(), lang)}`);
  for (const event of ['pointerenter', 'focus', 'click', 'auxclick'])
    checkLink.addEventListener(event, pointCheck);
  pointCheck();
  return h(
    'div',
    { class: 'output-actions' },
    checkLink,
    action(calc.copyLatex[lang], {}, copyLatex),
    action('SVG', { title: calc.exportSvg[lang] }, (d) => exportImage(d, 'svg')),
    action('PNG', { title: calc.exportPng[lang] }, (d) => exportImage(d, 'png')),
    shareButton,
    presentLink,
    status,
  );
}
