// "Share / embed": the link to the current state, and for a slide the embed link and a ready
// <iframe> snippet, made from the lecturer's choices with a live preview of what the slide will show.
// The dialog says itself how the snippet goes on a slide and how it steps.
import { h } from './dom';
import type { Lang } from '../i18n/lang';
import { lecture } from '../i18n/lecture-strings';
import { share } from '../i18n/share-strings';
import { viewTitles } from '../i18n/shell-strings';
import { segmented, type Choice } from './choice-group';
import {
  defaultChoices,
  embedUrl,
  FRAME_PRESETS,
  iframeSnippet,
  type EmbedChoices,
  type FramePreset,
} from './share-snippet';
import { currentUrl } from './current-url';
import type { ViewName } from './url-state';

export { iframeSnippet } from './share-snippet';
export { currentUrl } from './current-url';

interface CopyField {
  readonly element: HTMLElement;
  set(value: string): void;
}

function copyField(label: string, testId: string, multiline: boolean, lang: Lang): CopyField {
  const id = `share-${testId}`;
  const attrs = { id, class: 'share-field mono-field', readonly: true, 'data-testid': id };
  const field = multiline ? h('textarea', { ...attrs, rows: '3' }) : h('input', { ...attrs, type: 'text' });
  const status = h('span', { class: 'copy-status', role: 'status' });
  const copy = h('button', { type: 'button', class: 'copy' }, share.copy[lang]);
  copy.addEventListener('click', () => {
    field.select();
    navigator.clipboard.writeText(field.value).then(
      () => (status.textContent = share.copied[lang]),
      () => (status.textContent = share.copyFailed[lang]),
    );
  });
  const element = h(
    'div',
    { class: 'share-row' },
    h('label', { for: id }, label),
    field,
    h('div', {}, copy, ' ', status),
  );
  return { element, set: (value) => ((field.value = value), (status.textContent = '')) };
}

function picker<T extends string>(
  label: string,
  testId: string,
  options: readonly Choice<T>[],
  selected: T,
  changed: (value: T) => void,
): HTMLElement {
  const id = `share-${testId}`;
  const select = h(
    'select',
    { id, class: 'examples', 'data-testid': id },
    ...options.map((o) => h('option', { value: o.value, selected: o.value === selected }, o.label)),
  );
  select.addEventListener('change', () => changed(select.value as T));
  return h('div', { class: 'share-choice' }, h('label', { for: id }, label), select);
}

function toggleGroup<T extends string>(
  label: string,
  testId: string,
  options: readonly Choice<T>[],
  selected: T,
  changed: (value: T) => void,
): HTMLElement {
  const group = segmented(label, options, selected, changed).element;
  group.dataset.testid = `share-${testId}`;
  return h('div', { class: 'share-choice' }, group);
}

const VIEWS: readonly ViewName[] = ['calc', 'rotation', 'gimbal', 'interpolation', 'hamilton', 's3'];

/** The controls for every choice; `changed` runs after each change of `choices`. */
function choiceControls(choices: EmbedChoices, lang: Lang, changed: () => void): HTMLElement[] {
  const set =
    <K extends keyof EmbedChoices>(key: K) =>
    (value: EmbedChoices[K]) => {
      (choices as { -readonly [P in keyof EmbedChoices]: EmbedChoices[P] })[key] = value;
      changed();
    };
  const present = h('input', { type: 'checkbox', id: 'share-present', 'data-testid': 'share-present' });
  present.checked = choices.present;
  present.addEventListener('change', () => set('present')(present.checked));
  const frames: Choice<FramePreset>[] = [
    { value: '960x540', label: lecture.frame169[lang] },
    { value: '640x360', label: lecture.frame169small[lang] },
    { value: '800x600', label: lecture.frame43[lang] },
    { value: 'fill', label: lecture.frameFill[lang] },
  ];
  return [
    picker(
      lecture.view[lang],
      'view',
      VIEWS.map((v) => ({ value: v, label: viewTitles[v][lang] })),
      choices.view,
      set('view'),
    ),
    h(
      'div',
      { class: 'share-calc-only' },
      toggleGroup(
        lecture.reading[lang],
        'reading',
        [
          { value: 'step', label: lecture.stepByStep[lang] },
          { value: 'all', label: lecture.allSteps[lang] },
        ],
        choices.reading,
        set('reading'),
      ),
      toggleGroup(
        lecture.input[lang],
        'input',
        [
          { value: 'hidden', label: lecture.inputHidden[lang] },
          { value: 'compact', label: lecture.inputCompact[lang] },
          { value: 'full', label: lecture.inputFull[lang] },
        ],
        choices.input,
        set('input'),
      ),
    ),
    h(
      'div',
      { class: 'share-choice' },
      present,
      ' ',
      h('label', { for: 'share-present' }, lecture.present[lang]),
    ),
    toggleGroup(
      lecture.theme[lang],
      'theme',
      [
        { value: 'system', label: lecture.themeSystem[lang] },
        { value: 'light', label: lecture.themeLight[lang] },
        { value: 'dark', label: lecture.themeDark[lang] },
      ],
      choices.theme,
      set('theme'),
    ),
    toggleGroup(
      lecture.language[lang],
      'lang',
      [
        { value: 'de', label: 'Deutsch' },
        { value: 'en', label: 'English' },
      ],
      choices.lang,
      set('lang'),
    ),
    picker(lecture.frame[lang], 'frame', frames, choices.frame, set('frame')),
  ];
}

/** The slide as it will look: the embed at its frame size, scaled down into the dialog. */
function createPreview(lang: Lang) {
  const frame = h('iframe', { class: 'share-preview-frame', 'data-testid': 'share-preview', tabindex: '-1' });
  frame.title = lecture.preview[lang];
  const box = h('div', { class: 'share-preview-box' }, frame);
  const element = h('figure', { class: 'share-preview' }, box, h('figcaption', {}, lecture.preview[lang]));
  return {
    element,
    show(src: string, preset: FramePreset) {
      // "Fill the slide" previews a 16:9 slide; the width the preview has is 20rem.
      const size = FRAME_PRESETS[preset === 'fill' ? '960x540' : preset];
      const scale = Math.min(1, 320 / size.width);
      Object.assign(frame.style, {
        width: `${size.width}px`,
        height: `${size.height}px`,
        transform: `scale(${scale})`,
      });
      Object.assign(box.style, { width: `${size.width * scale}px`, height: `${size.height * scale}px` });
      if (frame.getAttribute('src') !== src) frame.src = src;
    },
  };
}

/** Opens the dialog (a native <dialog>: Escape closes it, focus is trapped and returned). */
export function openShareDialog(lang: Lang, title: string): void {
  const choices = defaultChoices(location.href, lang);
  const link = copyField(share.link[lang], 'link', false, lang);
  const embedLink = copyField(share.embedLink[lang], 'embed-link', false, lang);
  const snippet = copyField(share.snippet[lang], 'snippet', true, lang);
  const preview = createPreview(lang);
  link.set(currentUrl());
  const controls = choiceControls(choices, lang, update);
  const calcOnly = controls.find((c) => c.classList.contains('share-calc-only'));
  function update(): void {
    const src = embedUrl(location.href, choices);
    embedLink.set(src);
    snippet.set(iframeSnippet(src, title, FRAME_PRESETS[choices.frame]));
    preview.show(src, choices.frame);
    if (calcOnly) calcOnly.hidden = choices.view !== 'calc';
  }
  const close = h(
    'button',
    { type: 'button', class: 'copy', 'data-testid': 'share-close' },
    share.close[lang],
  );
  const how = (text: string) => h('p', { class: 'hint' }, text);
  const dialog = h(
    'dialog',
    { class: 'share-dialog', 'aria-labelledby': 'share-title', 'data-testid': 'share-dialog' },
    h('h2', { id: 'share-title' }, share.title[lang]),
    link.element,
    h(
      'div',
      { class: 'share-embed' },
      h('fieldset', { class: 'share-choices' }, h('legend', {}, lecture.choices[lang]), ...controls),
      preview.element,
    ),
    embedLink.element,
    snippet.element,
    h(
      'section',
      { class: 'share-how', 'data-testid': 'share-how' },
      h('h3', {}, lecture.howTitle[lang]),
      how(lecture.howPaste[lang]),
      how(lecture.howKeys[lang]),
      how(lecture.howReveal[lang]),
      how(lecture.howMessages[lang]),
    ),
    close,
  );
  update();
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  document.body.append(dialog);
  dialog.showModal();
}
