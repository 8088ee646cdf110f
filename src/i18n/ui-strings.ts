import type { Bilingual } from './lang';

/** The welcome above the calculator. */
export const ui = {
  tagline: {
    de: 'Quaternionen Schritt für Schritt – exakt gerechnet, als Drehung gesehen.',
    en: 'Quaternions step by step – computed exactly, seen as rotations.',
  },
  intro: {
    de:
      'Quaternion Lab begleitet die Ausarbeitung „Quaternionen“ aus dem Fach Computergrafik: ' +
      'Hamilton-Regeln, Rechnen mit Quaternionen, Drehungen q·p·q*, die Rotationsmatrix und der Gimbal Lock. ' +
      'Für Studierende zum Nachrechnen und für Lehrende zum Zeigen in der Vorlesung.',
    en:
      'Quaternion Lab accompanies the computer-graphics course paper “Quaternionen”: ' +
      'the Hamilton rules, quaternion arithmetic, rotations q·p·q*, the rotation matrix and gimbal lock. ' +
      'For students to work through, and for lecturers to show in class.',
  },
} satisfies Record<string, Bilingual>;
