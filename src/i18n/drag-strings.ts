// Strings of direct manipulation in the 3D views (dragging the arcball, p, the axis, the gimbal's
// rings) and of the interpolation view's keyframe editor.
import type { Bilingual } from './lang';

export const dragStrings = {
  rotationHint: {
    de: 'Ziehen an der Kugel dreht q; p und die Spitze von n lassen sich ebenfalls ziehen. Ziehen daneben dreht die Kamera.',
    en: 'Drag the ball to turn q; p and the tip of n can be dragged too. Drag beside them to orbit the camera.',
  },
  calculatorLink: { de: 'Im Rechner nachrechnen: q·p·q*', en: 'Work it out in the calculator: q·p·q*' },
  gimbalHint: {
    de: 'Ziehen an einem Ring dreht seinen Winkel (äußerer γ, mittlerer β, innerer α).',
    en: 'Drag a ring to turn its angle (outer γ, middle β, inner α).',
  },
} satisfies Record<string, Bilingual>;

export const keyframeStrings = {
  editor: { de: 'Schlüsselbilder', en: 'Keyframes' },
  heading: { de: 'Schlüsselbilder (α, β, γ in Grad)', en: 'Keyframes (α, β, γ in degrees)' },
  keyframe: { de: 'Schlüsselbild', en: 'Keyframe' },
  add: { de: 'Dahinter einfügen', en: 'Add after' },
  remove: { de: 'Entfernen', en: 'Remove' },
  up: { de: 'Nach oben', en: 'Move up' },
  down: { de: 'Nach unten', en: 'Move down' },
  fromPlane: { de: 'Aus dem Flugzeug übernehmen', en: 'Set from the aeroplane' },
  minimum: { de: 'Es bleiben mindestens zwei Schlüsselbilder.', en: 'At least two keyframes remain.' },
  badAngle: { de: 'Bitte eine Zahl eingeben.', en: 'Please enter a number.' },
  textForm: {
    de: 'Als Text (zum Kopieren und Einfügen)',
    en: 'As text (to copy and paste)',
  },
} satisfies Record<string, Bilingual>;
