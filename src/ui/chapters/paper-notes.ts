// The aside "Note on the paper" beside a corrected working. For one section of the paper it shows
// each claim the paper gets wrong (src/paper/paper-check.ts: what the paper prints, what the
// engine computes, and the note), and names the claims of the section that were recomputed and hold.
// A section whose claims all hold gets one quiet line instead of an aside.
import { chapterStrings as str } from '../../i18n/chapters';
import type { Lang } from '../../i18n/lang';
import { paperCheck, type PaperClaim } from '../../paper/paper-check';
import { h } from '../dom';

function renderWrongClaim(claim: PaperClaim, lang: Lang): HTMLElement {
  return h(
    'div',
    { class: 'paper-note-claim' },
    h('p', { class: 'paper-note-title' }, h('strong', {}, claim.claim[lang])),
    h(
      'dl',
      {},
      h('dt', {}, str.paperPrints[lang]),
      h('dd', {}, h('code', { class: 'paper-printed' }, claim.printed)),
      h('dt', {}, str.correct[lang]),
      h('dd', {}, h('code', { class: 'paper-computed' }, claim.computed)),
    ),
    h('p', { class: 'paper-note-text' }, claim.note[lang]),
  );
}

function checkedLine(claims: readonly PaperClaim[], lang: Lang): string {
  return `${str.paperCheckedClaims[lang]} ${claims.map((c) => c.claim[lang]).join('; ')}.`;
}

export function renderPaperNotes(section: string, lang: Lang): HTMLElement {
  const claims = paperCheck().filter((c) => c.section === section);
  const wrong = claims.filter((c) => !c.ok);
  const right = claims.filter((c) => c.ok);
  if (wrong.length === 0) {
    return h(
      'p',
      { class: 'paper-checked', 'data-testid': 'paper-checked', 'data-section': section },
      right.length > 0 ? checkedLine(right, lang) : str.paperChecked[lang],
    );
  }
  const headingId = `paper-note-${section.replace(/\./g, '-')}`;
  return h(
    'aside',
    {
      class: 'paper-note',
      'data-testid': 'paper-note',
      'data-section': section,
      'aria-labelledby': headingId,
    },
    h('h4', { id: headingId }, str.paperNote[lang]),
    ...wrong.map((claim) => renderWrongClaim(claim, lang)),
    right.length > 0 ? h('p', { class: 'paper-checked' }, checkedLine(right, lang)) : null,
  );
}
