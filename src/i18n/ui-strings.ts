import type { Bilingual } from './lang';

/** Strings of the page chrome. Explanations of derivations live with the derivations. */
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
  sceneCaption: {
    de: 'Live: die Orientierung wird mit Slerp zwischen zwei Drehungen interpoliert.',
    en: 'Live: the orientation is slerped between two rotations.',
  },
  sceneLabel: {
    de: 'Drehender Quader, dessen Orientierung eine Quaternion ist',
    en: 'A rotating box whose orientation is a quaternion',
  },
  noWebgl: {
    de: 'Diese Ansicht braucht WebGL, das in diesem Browser nicht verfügbar ist. Der Rechner funktioniert trotzdem.',
    en: 'This view needs WebGL, which is not available in this browser. The calculator still works.',
  },
  languageSwitch: { de: 'Sprache', en: 'Language' },
} satisfies Record<string, Bilingual>;
