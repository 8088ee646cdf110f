// The interpolation view's keyframe editor: one row per keyframe with its Euler angles α, β, γ as
// number fields and buttons to add one after it, remove it (never below two), and move it up or
// down. Beside it stays the text form `a,b,g;a,b,g;…` (`data-testid="keys"`), the import/export
// field: every change in the list rewrites the text, valid text rebuilds the list. With posing on,
// each row also has a "Pose" toggle (`keyframe-pose`, aria-pressed): the view shows that keyframe
// and lets the student drag the aeroplane into it; the row's fields follow (`setPosed`).
import './keyframes.css';
import type { Lang } from '../../i18n/lang';
import { keyframeStrings as k } from '../../i18n/drag-strings';
import { hardening } from '../../i18n/hardening-strings';
import { poseStrings as ps } from '../../i18n/pose-strings';
import { KEY_ANGLE_LIMIT, formatKeys, parseKeys, type EulerDegrees } from '../../scene/view-params';
import { h } from '../dom';
import { button, nextId } from './controls';

/** As many keyframes as the URL's `keys` holds at least and at most (view-params.ts parseKeys). */
export const MIN_KEYS = 2;
export const MAX_KEYS = 8;

const ANGLES = [
  ['alpha', 'α'],
  ['beta', 'β'],
  ['gamma', 'γ'],
] as const;

/** What the buttons do to the list, pure: the new list, or null when it may not. */
export const keyframeEdits = {
  /** A new keyframe after `i`: halfway to the next one, or a copy of the last. */
  add(keys: readonly EulerDegrees[], i: number): EulerDegrees[] | null {
    if (keys.length >= MAX_KEYS) return null;
    const here = keys[i]!;
    const next = keys[i + 1];
    const half = (a: number, b: number) => Math.round(((a + b) / 2) * 100) / 100;
    const added = next
      ? {
          alpha: half(here.alpha, next.alpha),
          beta: half(here.beta, next.beta),
          gamma: half(here.gamma, next.gamma),
        }
      : { ...here };
    return [...keys.slice(0, i + 1), added, ...keys.slice(i + 1)];
  },
  remove(keys: readonly EulerDegrees[], i: number): EulerDegrees[] | null {
    return keys.length <= MIN_KEYS ? null : keys.filter((_, j) => j !== i);
  },
  /** Swaps keyframe `i` with its neighbour `i + by` (by = −1: up, +1: down). */
  move(keys: readonly EulerDegrees[], i: number, by: -1 | 1): EulerDegrees[] | null {
    const j = i + by;
    if (j < 0 || j >= keys.length) return null;
    const out = [...keys];
    [out[i], out[j]] = [out[j]!, out[i]!];
    return out;
  },
};

type Control = 'add' | 'remove' | 'up' | 'down' | 'pose';

/** What a row's fields and buttons do to the editor. */
interface RowEdits {
  keys(): readonly EulerDegrees[];
  setAngle(i: number, angle: keyof EulerDegrees, degrees: number): void;
  commit(next: EulerDegrees[], focus: { index: number; control: Control }): void;
  say(message: string): void;
  /** The keyframe being posed, null for none; absent: the editor has no posing. */
  posed?: () => number | null;
  togglePose?: (i: number) => void;
}

/** The row's "Pose" toggle, pressed while its keyframe is being posed. */
function poseToggle(i: number, name: string, lang: Lang, edit: RowEdits): HTMLButtonElement | null {
  if (!edit.togglePose || !edit.posed) return null;
  const toggle = edit.togglePose;
  return button(ps.pose[lang], () => toggle(i), {
    'aria-label': `${name}: ${ps.poseLabel[lang]}`,
    'aria-pressed': String(edit.posed() === i),
    title: ps.poseLabel[lang],
    'data-testid': 'keyframe-pose',
    'data-control': 'pose',
    class: 'btn keyframe-pose',
  });
}

function keyframeRow(key: EulerDegrees, i: number, lang: Lang, edit: RowEdits): HTMLElement {
  const count = edit.keys().length; // the buttons read the list when pressed: a field may change it first
  const name = `${k.keyframe[lang]} ${i + 1}`;
  const fields = ANGLES.map(([angle, symbol]) => {
    const input = h('input', {
      type: 'number',
      step: 'any',
      min: String(-KEY_ANGLE_LIMIT),
      max: String(KEY_ANGLE_LIMIT),
      value: String(key[angle]),
      'aria-label': `${name}: ${symbol}`,
      'data-testid': `keyframe-${angle}`,
    });
    input.addEventListener('input', () => {
      const v = input.valueAsNumber;
      // what is typed stays in the box; only a valid angle reaches the list
      if (!Number.isFinite(v) || Math.abs(v) > KEY_ANGLE_LIMIT) {
        return edit.say(`${name}, ${symbol}: ${k.badAngle[lang]} (±${KEY_ANGLE_LIMIT}°)`);
      }
      edit.setAngle(i, angle, v);
    });
    return h('label', { class: 'keyframe-angle' }, h('span', { class: 'coord' }, symbol), input);
  });
  const control = (
    which: Control,
    label: string,
    symbol: string,
    apply: () => EulerDegrees[] | null,
    target: number,
  ) => {
    const b = button(
      symbol,
      () => {
        const next = apply();
        if (next) edit.commit(next, { index: target, control: which });
        else if (which === 'remove') edit.say(k.minimum[lang]);
      },
      {
        'aria-label': `${name}: ${label}`,
        title: label,
        'data-testid': `keyframe-${which}`,
        'data-control': which,
      },
    );
    return b;
  };
  const controls = [
    control('add', k.add[lang], '+', () => keyframeEdits.add(edit.keys(), i), i + 1),
    control('remove', k.remove[lang], '×', () => keyframeEdits.remove(edit.keys(), i), Math.max(0, i - 1)),
    control('up', k.up[lang], '↑', () => keyframeEdits.move(edit.keys(), i, -1), i - 1),
    control('down', k.down[lang], '↓', () => keyframeEdits.move(edit.keys(), i, 1), i + 1),
  ];
  const [add, remove, up, down] = controls;
  add!.disabled = count >= MAX_KEYS;
  // stays focusable and says why when pressed (the keyboard skips disabled buttons)
  if (count <= MIN_KEYS) remove!.setAttribute('aria-disabled', 'true');
  up!.disabled = i === 0;
  down!.disabled = i === count - 1;
  const posing = edit.posed?.() === i;
  return h(
    'li',
    { class: posing ? 'keyframe posing' : 'keyframe', 'data-testid': 'keyframe', 'aria-label': name },
    h('span', { class: 'keyframe-name' }, String(i + 1)),
    h('div', { class: 'keyframe-angles' }, ...fields),
    h('div', { class: 'keyframe-controls' }, ...controls, poseToggle(i, name, lang, edit)),
  );
}

export interface KeyframeEditor {
  readonly element: HTMLElement;
  /** The index of the keyframe being posed, or null. */
  readonly posed: number | null;
  /** Starts posing keyframe `index`, or ends posing (null). */
  pose(index: number | null): void;
  /** New angles for the posed keyframe (from a drag): its fields and the text follow, `changed` runs. */
  setPosed(key: EulerDegrees): void;
}

/**
 * Posing: `posed` hears which keyframe is posed whenever that or its index changes (also when a
 * reorder moves it), null when posing ends.
 */
export interface KeyframePosing {
  posed(index: number | null): void;
}

/** The text form `a,b,g;…` with its label and error line; `imported` gets each valid text's keyframes. */
function keysTextForm(value: string, lang: Lang, imported: (keys: EulerDegrees[]) => void) {
  const textId = nextId('keys');
  const input = h('input', {
    id: textId,
    type: 'text',
    value,
    spellcheck: 'false',
    'data-testid': 'keys',
    class: 'keys-input mono-field',
  });
  const error = h('p', {
    class: 'field-error',
    role: 'status',
    'aria-live': 'polite',
    'data-testid': 'keys-error',
  });
  input.addEventListener('change', () => {
    const parsed = parseKeys(input.value);
    error.textContent = parsed ? '' : hardening.badKeys[lang];
    if (parsed) imported(parsed);
  });
  return {
    element: h(
      'div',
      { class: 'field' },
      h('label', { for: textId, class: 'field-label' }, k.textForm[lang]),
      input,
      error,
    ),
    set value(text: string) {
      input.value = text;
    },
  };
}

/** The list and the text form; `changed` gets every new valid list of keyframes. */
export function keyframeEditor(
  initial: readonly EulerDegrees[],
  lang: Lang,
  changed: (keys: EulerDegrees[]) => void,
  posing?: KeyframePosing,
): KeyframeEditor {
  let keys = [...initial];
  /** The posed keyframe itself: its index follows it through adds, removes and moves. */
  let posedKey: EulerDegrees | null = null;
  const posedIndex = () => {
    const i = posedKey ? keys.indexOf(posedKey) : -1;
    return i < 0 ? null : i;
  };
  let reported: number | null = null;
  /** Tells the view where the posed keyframe is now (after every change of the list). */
  const report = () => {
    const now = posedIndex();
    if (now === null) posedKey = null;
    if (now !== reported || now !== null) posing?.posed(now);
    reported = now;
  };
  const list = h('ol', { class: 'keyframes', 'aria-label': k.editor[lang] });
  const message = h('p', {
    class: 'field-error',
    role: 'status',
    'aria-live': 'polite',
    'data-testid': 'keyframe-message',
  });
  const text = keysTextForm(formatKeys(keys), lang, (parsed) => {
    message.textContent = '';
    keys = parsed;
    render();
    changed(keys);
    report();
  });

  const commit = (next: EulerDegrees[], focus?: { index: number; control: Control }) => {
    keys = next;
    text.value = formatKeys(keys);
    message.textContent = '';
    render(focus);
    changed(keys);
    report();
  };

  const edits: RowEdits = {
    keys: () => keys,
    setAngle(i, angle, degrees) {
      const posedAt = posedIndex();
      keys = keys.map((old, j) => (j === i ? { ...old, [angle]: degrees } : old));
      if (posedAt !== null) posedKey = keys[posedAt]!;
      text.value = formatKeys(keys);
      message.textContent = '';
      changed(keys);
    },
    commit,
    say: (said) => void (message.textContent = said),
    ...(posing && {
      posed: posedIndex,
      togglePose: (i: number) => pose(posedIndex() === i ? null : i, i),
    }),
  };
  /** Starts or ends posing; with `focusRow`, the keyboard goes to (stays on) that row's toggle. */
  function pose(index: number | null, focusRow?: number | null) {
    posedKey = index === null ? null : (keys[index] ?? null);
    render(focusRow === undefined || focusRow === null ? undefined : { index: focusRow, control: 'pose' });
    report();
  }
  function render(focus?: { index: number; control: Control }) {
    list.replaceChildren(...keys.map((key, i) => keyframeRow(key, i, lang, edits)));
    if (!focus) return;
    // keep the keyboard where it was: on the same control of the moved or new keyframe
    const item = list.children[Math.min(focus.index, keys.length - 1)];
    const target = item?.querySelector<HTMLButtonElement>(`[data-control="${focus.control}"]:not(:disabled)`);
    (target ?? item?.querySelector<HTMLButtonElement>('button:not(:disabled)'))?.focus();
  }

  render();

  /** The posed keyframe's fields show `key` (a drag), the rest of the row stays as it is. */
  const setPosed = (key: EulerDegrees) => {
    const i = posedIndex();
    if (i === null) return;
    posedKey = key;
    keys = keys.map((old, j) => (j === i ? key : old));
    for (const [angle] of ANGLES) {
      const input = list.children[i]?.querySelector<HTMLInputElement>(`[data-testid="keyframe-${angle}"]`);
      if (input) input.value = String(key[angle]);
    }
    text.value = formatKeys(keys);
    message.textContent = '';
    changed(keys);
  };

  const element = h(
    'div',
    { class: 'keyframe-editor' },
    h('h3', { class: 'field-label' }, k.heading[lang]),
    list,
    message,
    text.element,
  );
  // Esc in the editor ends posing (the fields stay where the drag left them)
  element.addEventListener('keydown', (event) => {
    if (event.key === 'Escape' && posedIndex() !== null) pose(null, posedIndex());
  });
  return {
    element,
    get posed() {
      return posedIndex();
    },
    pose: (index) => pose(index),
    setPosed,
  };
}
