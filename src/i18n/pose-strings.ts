// Strings of posing a keyframe by dragging an aeroplane in the interpolation view.
import type { Bilingual } from './lang';

export const poseStrings = {
  /** The toggle on each keyframe's row (short: it sits beside the symbol buttons). */
  pose: { de: 'Ausrichten', en: 'Pose' },
  poseLabel: { de: 'Mit dem Flugzeug ausrichten', en: 'Pose with the aeroplane' },
  /** Before the keyframe's number. */
  posingStart: { de: 'Schlüsselbild', en: 'Keyframe' },
  posing: {
    de: 'wird gezeigt. Ziehen an einem Flugzeug dreht es; α, β und γ folgen. Erneut „Ausrichten“ (oder Esc) beendet das.',
    en: 'is shown. Drag any aeroplane to turn it; α, β and γ follow. Press “Pose” again (or Esc) to finish.',
  },
  idle: {
    de: '„Ausrichten“ bei einem Schlüsselbild zeigt es; dann lässt es sich durch Ziehen am Flugzeug einstellen.',
    en: '“Pose” on a keyframe shows it; then drag an aeroplane to set it.',
  },
  lockedPlus: {
    de: 'β = 90°: Gimbal Lock. Nur α + γ bestimmt die Lage; γ bleibt, α nimmt den Rest.',
    en: 'β = 90°: gimbal lock. Only α + γ decides the pose; γ stays, α takes the rest.',
  },
  lockedMinus: {
    de: 'β = −90°: Gimbal Lock. Nur α − γ bestimmt die Lage; γ bleibt, α nimmt den Rest.',
    en: 'β = −90°: gimbal lock. Only α − γ decides the pose; γ stays, α takes the rest.',
  },
} satisfies Record<string, Bilingual>;
