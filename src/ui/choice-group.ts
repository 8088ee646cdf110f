// Form controls shared by the views: a labelled group of mutually exclusive buttons.
import { h } from './dom';

export interface Choice<T extends string> {
  readonly value: T;
  readonly label: string;
}

/**
 * A segmented control: a group of toggle buttons (aria-pressed), one of which is on. Returns the
 * element and a setter to change the selection from outside.
 */
export function segmented<T extends string>(
  label: string,
  choices: readonly Choice<T>[],
  selected: T,
  onChange: (value: T) => void,
): { element: HTMLElement; select(value: T): void } {
  const buttons = choices.map((choice) => {
    const button = h(
      'button',
      { type: 'button', class: 'segment', 'data-value': choice.value },
      choice.label,
    );
    button.addEventListener('click', () => {
      select(choice.value);
      onChange(choice.value);
    });
    return button;
  });
  const select = (value: T) => {
    buttons.forEach((button, index) =>
      button.setAttribute('aria-pressed', String(choices[index]?.value === value)),
    );
  };
  select(selected);
  const element = h(
    'div',
    { class: 'segmented', role: 'group', 'aria-label': label },
    h('span', { class: 'segmented-label', 'aria-hidden': 'true' }, label),
    ...buttons,
  );
  return { element, select };
}
