// The navigation behind a menu button on narrow screens (styles.css, "Compact header"): on a phone
// the six links would stack and take a third of the screen. Wide screens show the links and no
// button; the CSS decides which, this module only opens and closes the menu.
import { h } from '../dom';

/** The menu button for `nav` (which must have an id); open, it shows the links under the header. */
export function createMenuButton(nav: HTMLElement, header: HTMLElement, label: string): HTMLButtonElement {
  const button = h(
    'button',
    {
      type: 'button',
      class: 'menu-button',
      'aria-expanded': 'false',
      'aria-controls': nav.id,
      'data-testid': 'menu-button',
    },
    h('span', { class: 'menu-icon', 'aria-hidden': 'true' }),
    h('span', { class: 'menu-label' }, label),
  );
  const setOpen = (open: boolean) => {
    button.setAttribute('aria-expanded', String(open));
    header.classList.toggle('menu-open', open);
  };
  const isOpen = () => button.getAttribute('aria-expanded') === 'true';
  button.addEventListener('click', (event) => {
    setOpen(!isOpen());
    // Enter or Space (a click with no pointer, detail 0) goes on to the first link; a tap leaves the
    // focus where the finger was.
    if (isOpen() && event.detail === 0) nav.querySelector<HTMLElement>('a')?.focus();
  });
  header.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || !isOpen()) return;
    setOpen(false);
    button.focus();
  });
  // A tap elsewhere or the focus leaving the header closes the menu, as a menu does. The capture
  // phase sees the tap first, also on a 3D view whose drag handles stop it from bubbling.
  const closeOutside = (event: Event) => {
    // The header is replaced on every navigation; its listener goes with the next tap.
    if (!header.isConnected) return document.removeEventListener('pointerdown', closeOutside, true);
    if (isOpen() && !header.contains(event.target as Node)) setOpen(false);
  };
  document.addEventListener('pointerdown', closeOutside, true);
  header.addEventListener('focusout', (event) => {
    const next = event.relatedTarget as Node | null;
    if (isOpen() && next && !header.contains(next)) setOpen(false);
  });
  return button;
}
