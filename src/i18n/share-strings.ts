import type { Bilingual } from './lang';

export const share = {
  button: { de: 'Teilen / einbetten', en: 'Share / embed' },
  present: { de: 'Präsentieren', en: 'Present' },
  endPresent: { de: 'Präsentation beenden', en: 'End presentation' },
  title: { de: 'Teilen und einbetten', en: 'Share and embed' },
  link: { de: 'Link zu genau dieser Ansicht', en: 'Link to exactly this view' },
  embedLink: { de: 'Link für eine Folie (ohne Kopfzeile)', en: 'Link for a slide (no page header)' },
  snippet: { de: 'iframe für HTML-Folien (reveal.js …)', en: 'iframe for HTML slides (reveal.js …)' },
  snippetHint: {
    de: 'Im Rahmen: → / Leertaste / Bild ↓ nächster Schritt, ← / Bild ↑ zurück. Die Folie kann die Schritte auch per postMessage steuern (siehe README).',
    en: 'In the frame: → / Space / PageDown next step, ← / PageUp back. The slide can also drive the steps via postMessage (see the README).',
  },
  copy: { de: 'Kopieren', en: 'Copy' },
  copied: { de: 'Kopiert.', en: 'Copied.' },
  copyFailed: {
    de: 'Kopieren nicht möglich – bitte markieren und kopieren.',
    en: 'Could not copy – please select and copy.',
  },
  close: { de: 'Schließen', en: 'Close' },
} satisfies Record<string, Bilingual>;
