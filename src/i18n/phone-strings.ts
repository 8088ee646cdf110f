import type { Bilingual } from './lang';

/** The compact header's menu button (narrow screens) and the sign of life while a view loads. */
export const phone = {
  menu: { de: 'Menü', en: 'Menu' },
  loading: { de: 'Ansicht wird geladen …', en: 'Loading the view …' },
} satisfies Record<string, Bilingual>;

/** The calculator's 3D preview beside a rotation q·p·q*: it shows q, not the rotated point. */
export const preview = {
  rotationQ: { de: 'Die Drehung q (q/‖q‖):', en: 'The rotation q (q/‖q‖):' },
  rotationQLabel: {
    de: 'Flugzeug, gedreht um die Drehung q der Rechnung',
    en: 'An aeroplane turned by the rotation q of the calculation',
  },
} satisfies Record<string, Bilingual>;
