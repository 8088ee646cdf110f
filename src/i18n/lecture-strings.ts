// Strings of the lecture tools: an embed's folded control panel and the Share dialog's choices,
// preview and explanations (how to put the snippet on a slide).
import type { Bilingual } from './lang';

export const lecture = {
  controls: { de: 'Einstellungen', en: 'Controls' },
  choices: { de: 'Was die Folie zeigt', en: 'What the slide shows' },
  view: { de: 'Ansicht', en: 'View' },
  reading: { de: 'Lesart', en: 'Reading' },
  stepByStep: { de: 'Schritt für Schritt', en: 'Step by step' },
  allSteps: { de: 'Alle Schritte', en: 'All steps' },
  input: { de: 'Eingabe', en: 'Input' },
  inputHidden: { de: 'Nur die Herleitung', en: 'Derivation only' },
  inputCompact: { de: 'Eine Zeile', en: 'One line' },
  inputFull: { de: 'Vollständig', en: 'Full' },
  present: { de: 'Präsentationsmodus (große Schrift)', en: 'Present mode (large type)' },
  theme: { de: 'Farben', en: 'Colours' },
  themeSystem: { de: 'Wie das System', en: 'As the system' },
  themeLight: { de: 'Hell', en: 'Light' },
  themeDark: { de: 'Dunkel', en: 'Dark' },
  language: { de: 'Sprache', en: 'Language' },
  frame: { de: 'Rahmengröße', en: 'Frame size' },
  frame169: { de: '16:9-Folie (960 × 540)', en: '16:9 slide (960 × 540)' },
  frame169small: { de: '16:9 klein (640 × 360)', en: '16:9 small (640 × 360)' },
  frame43: { de: '4:3-Folie (800 × 600)', en: '4:3 slide (800 × 600)' },
  frameFill: { de: 'Folie füllen (100 % × 100 %)', en: 'Fill the slide (100% × 100%)' },
  preview: { de: 'Vorschau (verkleinert, lebendig)', en: 'Preview (reduced, live)' },
  howTitle: { de: 'So kommt es auf die Folie', en: 'How to put it on a slide' },
  howPaste: {
    de: 'Den iframe-Code in eine HTML-Folie kopieren: in reveal.js in ein <section>, sonst an die Stelle der Seite, an der die Ansicht stehen soll. „Folie füllen“ nimmt die ganze Größe des umgebenden Elements ein.',
    en: 'Paste the iframe code into an HTML slide: in reveal.js inside a <section>, elsewhere where the view should appear. "Fill the slide" takes the whole size of the surrounding element.',
  },
  howKeys: {
    de: 'Nach einem Klick in den Rahmen: → / Leertaste / Bild ↓ zeigen den nächsten Schritt, ← / Bild ↑ den vorigen, Pos1 / Ende den ersten und letzten.',
    en: 'After a click into the frame: → / Space / PageDown show the next step, ← / PageUp the previous one, Home / End the first and the last.',
  },
  howReveal: {
    de: 'Mit dem reveal.js-Plugin (dist/quaternion-lab-reveal.js neben die Folien legen und in Reveal({ plugins: [QuaternionLab] }) eintragen) schalten die Tasten der Präsentation, auch die eines Presenters, zuerst die Schritte und danach die Folien weiter – ohne Klick in den Rahmen.',
    en: 'With the reveal.js plugin (put dist/quaternion-lab-reveal.js next to the deck and add it to Reveal({ plugins: [QuaternionLab] })) the deck’s keys, a presenter remote’s too, step the embed first and then the slides, without a click into the frame.',
  },
  howMessages: {
    de: 'Andere Folienprogramme steuern den Rahmen per postMessage: {type: "qlab:next"}, "qlab:prev", "qlab:goto" mit step, "qlab:reset"; der Rahmen antwortet mit "qlab:state" (Schritt und Anzahl).',
    en: 'Other slide tools drive the frame with postMessage: {type: "qlab:next"}, "qlab:prev", "qlab:goto" with step, "qlab:reset"; the frame answers with "qlab:state" (step and total).',
  },
} satisfies Record<string, Bilingual>;
