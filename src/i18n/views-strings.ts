import type { Bilingual } from './lang';

/** Strings of the scene views and the Hamilton triangle (German and English, our own words). */
export const common = {
  // The refusals of the views' number fields (the last valid value stays).
  badNumber: {
    de: 'Bitte Zahlen eingeben; gezeigt wird der letzte gültige Wert.',
    en: 'Please enter numbers; the last valid value is shown.',
  },
  zeroAxis: {
    de: 'Die Achse darf nicht der Nullvektor sein; gezeigt wird die letzte gültige Achse.',
    en: 'The axis must not be the zero vector; the last valid axis is shown.',
  },
  exportPng: { de: 'Bild als PNG speichern', en: 'Save the picture as PNG' },
  exportFailed: { de: 'Das Bild konnte nicht erzeugt werden.', en: 'Could not make the picture.' },
  noWebgl: {
    de: 'Diese Ansicht braucht WebGL, das in diesem Browser nicht verfügbar ist. Der Rechner funktioniert trotzdem.',
    en: 'This view needs WebGL, which is not available in this browser. The calculator still works.',
  },
  contextLost: {
    de: 'Die Grafik (WebGL-Kontext) ist verloren gegangen und wird wiederhergestellt …',
    en: 'The graphics (WebGL context) were lost and are being restored …',
  },
  orbitHint: {
    de: 'Ziehen mit Maus oder Finger dreht die Kamera, Mausrad/Pinch zoomt; mit Fokus auf dem Bild: Pfeiltasten drehen, + und − zoomen.',
    en: 'Drag with mouse or finger to orbit, wheel or pinch to zoom; with the picture focused: arrow keys orbit, + and − zoom.',
  },
  play: { de: 'Abspielen', en: 'Play' },
  pause: { de: 'Pause', en: 'Pause' },
  degrees: { de: 'Grad', en: 'degrees' },
} satisfies Record<string, Bilingual>;

export const rotationStrings = {
  title: { de: 'Drehung q·p·q*', en: 'Rotation q·p·q*' },
  intro: {
    de:
      'Der Punkt p wird um die Achse n̂ um den Winkel θ gedreht: p′ = q·p·q* mit q = [cos(θ/2), sin(θ/2)·n̂]. ' +
      'Der Winkel zählt nach der Rechte-Hand-Regel: zeigt der Daumen in Richtung n̂, drehen die Finger positiv. ' +
      'Voreingestellt ist das Beispiel aus Abschnitt 3.3: P(0, 2, 6), 60° rechtsherum um z, also um (0, 0, −1).',
    en:
      'The point p is turned about the axis n̂ by the angle θ: p′ = q·p·q* with q = [cos(θ/2), sin(θ/2)·n̂]. ' +
      'The angle follows the right-hand rule: with the thumb along n̂, the fingers curl the positive way. ' +
      "The preset is the paper's example from section 3.3: P(0, 2, 6), 60° clockwise about z, i.e. about (0, 0, −1).",
  },
  sceneLabel: {
    de: 'Koordinatenachsen x, y, z mit Drehachse, dem Punkt p, seinem Bild p′ und dem Bogen dazwischen',
    en: 'Coordinate axes x, y, z with the rotation axis, the point p, its image p′ and the arc between them',
  },
  axis: { de: 'Drehachse n', en: 'Rotation axis n' },
  presets: { de: 'Achse wählen', en: 'Choose axis' },
  angle: { de: 'Winkel θ (Grad)', en: 'Angle θ (degrees)' },
  point: { de: 'Punkt p', en: 'Point p' },
  quaternion: { de: 'Quaternion', en: 'Quaternion' },
  image: { de: 'Bild', en: 'Image' },
  lengths: { de: 'Länge bleibt', en: 'Length kept' },
  playHint: {
    de: '„Abspielen“ dreht von 0 bis θ (Slerp von 1 nach q).',
    en: '“Play” turns from 0 to θ (slerp from 1 to q).',
  },
} satisfies Record<string, Bilingual>;

export const gimbalStrings = {
  title: { de: 'Gimbal Lock', en: 'Gimbal lock' },
  intro: {
    de:
      'Links drei ineinander gelagerte Ringe für die Euler-Winkel der Ausarbeitung, M = Rx(γ)·Ry(β)·Rz(α). ' +
      'Jeder Ring trägt alle inneren Ringe mit, darum gehört der äußerste Faktor zum äußeren Ring: ' +
      'außen γ um x (rot), in der Mitte β um y (grün), innen α um z (blau), darin das Flugzeug. ' +
      '(Die Abbildung der Ausarbeitung nennt innen x und außen z; so ein Gyroskop rechnet Rz·Ry·Rx, die umgekehrte Reihenfolge. ' +
      'Gesperrt wird beides, wenn der mittlere Ring auf ±90° steht.) Die Pfeile zeigen, um welche Achse jeder Regler gerade dreht.',
    en:
      "On the left, three nested rings for the paper's Euler angles, M = Rx(γ)·Ry(β)·Rz(α). " +
      'Each ring carries all rings inside it, so the outermost factor belongs to the outer ring: ' +
      'outer γ about x (red), middle β about y (green), inner α about z (blue), with the aeroplane inside. ' +
      "(The paper's figure names inner x and outer z; such a gyroscope computes Rz·Ry·Rx, the reverse order. " +
      'Both lock when the middle ring stands at ±90°.) The arrows show the axis each slider turns about right now.',
  },
  quatIntro: {
    de:
      'Rechts dieselbe Orientierung als Quaternion q. Die Knöpfe drehen q schrittweise um 15° um eine Achse der Welt (q ← r·q) ' +
      'oder des Flugzeugs (q ← q·r). Eine Quaternion hat keine solche Stellung: Um jede Achse kann sie jederzeit weiterdrehen.',
    en:
      'On the right the same orientation as a quaternion q. The buttons turn q in steps of 15° about an axis of the world (q ← r·q) ' +
      'or of the aeroplane (q ← q·r). A quaternion has no such position: it can always turn further about any axis.',
  },
  eulerLabel: {
    de: 'Gyroskop mit drei Ringen und einem Flugzeug, gedreht mit Euler-Winkeln',
    en: 'Gyroscope with three rings and an aeroplane, turned with Euler angles',
  },
  quatLabel: {
    de: 'Dasselbe Flugzeug, gedreht mit einer Quaternion',
    en: 'The same aeroplane, turned with a quaternion',
  },
  alpha: { de: 'α (innen, um z)', en: 'α (inner, about z)' },
  beta: { de: 'β (Mitte, um y)', en: 'β (middle, about y)' },
  gamma: { de: 'γ (außen, um x)', en: 'γ (outer, about x)' },
  free: {
    de: 'Alle drei Regler drehen um verschiedene Achsen: drei Freiheitsgrade.',
    en: 'All three sliders turn about different axes: three degrees of freedom.',
  },
  nearLock: {
    de: 'Achtung: β nähert sich ±90°, die Achsen von α und γ rücken zusammen.',
    en: 'Careful: β approaches ±90°, the axes of α and γ draw together.',
  },
  locked: {
    de: 'Gimbal Lock: α und γ drehen jetzt um dieselbe Achse – ein Freiheitsgrad ist verloren.',
    en: 'Gimbal lock: α and γ now turn about the same axis – one degree of freedom is lost.',
  },
  lockHow: {
    de: 'Tipp: β auf 90° stellen (oder die Taste „Gimbal Lock“) und dann α und γ bewegen.',
    en: 'Try it: set β to 90° (or press “Gimbal lock”) and then move α and γ.',
  },
  makeLock: { de: 'Gimbal Lock (β = 90°)', en: 'Gimbal lock (β = 90°)' },
  world: { de: 'Weltachsen', en: 'World axes' },
  object: { de: 'Flugzeugachsen', en: 'Aeroplane axes' },
  frame: { de: 'Drehen um', en: 'Turn about' },
  fromEuler: { de: 'q = Euler-Winkel übernehmen', en: 'q = take the Euler angles' },
  turn: { de: 'Drehe q um', en: 'Turn q about' },
  eulerOfQ: { de: 'Euler-Winkel von q', en: 'Euler angles of q' },
  singular: {
    de: '(im Gimbal Lock: nur α ± γ ist bestimmt, γ wird 0 gesetzt)',
    en: '(in gimbal lock: only α ± γ is determined, γ is set to 0)',
  },
} satisfies Record<string, Bilingual>;

export const interpolationStrings = {
  title: { de: 'Interpolation', en: 'Interpolation' },
  intro: {
    de:
      'Vier Flugzeuge fliegen durch dieselben Schlüssel-Orientierungen, jedes mit einem anderen Verfahren. ' +
      'Die Spur zeigt, wo die Nase hinzeigt (ein Weg auf der Kugel), die Punkte auf der Spur liegen in gleichen Zeitabständen.',
    en:
      'Four aeroplanes pass through the same key orientations, each with another method. ' +
      'The trace shows where the nose points (a path on the sphere); the dots on the trace are equal steps in time.',
  },
  whatToSee: {
    de:
      'Euler-Winkel linear: ein Umweg, die Spur ist kein Großkreisbogen. Nlerp: derselbe Weg wie Slerp, aber in der Mitte schneller als an den Enden (ungleiche Punktabstände). ' +
      'Slerp: gleichmäßig auf dem kürzesten Bogen, aber mit einem Knick an jedem Schlüssel. Squad: glatt durch alle Schlüssel.',
    en:
      'Euler angles, linear: a detour, the trace is no great arc. Nlerp: the same way as slerp, but faster in the middle than at the ends (uneven dot spacing). ' +
      'Slerp: even speed on the shortest arc, but a corner at every key. Squad: smooth through all keys.',
  },
  sceneLabel: {
    de: 'Vier Flugzeuge mit den Spuren von Euler-Interpolation, Nlerp, Slerp und Squad',
    en: 'Four aeroplanes with the traces of Euler interpolation, nlerp, slerp and squad',
  },
  euler: { de: 'Euler-Winkel linear', en: 'Euler angles, linear' },
  nlerp: { de: 'Nlerp', en: 'Nlerp' },
  slerp: { de: 'Slerp', en: 'Slerp' },
  squad: { de: 'Squad', en: 'Squad' },
  t: { de: 'Zeit t', en: 'Time t' },
  keys: { de: 'Schlüssel (α, β, γ in Grad)', en: 'Keys (α, β, γ in degrees)' },
  legend: { de: 'Legende', en: 'Legend' },
} satisfies Record<string, Bilingual>;

export const hamiltonStrings = {
  title: { de: 'Hamilton-Dreieck', en: 'Hamilton triangle' },
  intro: {
    de:
      'Die Pfeile laufen i → j → k → i. Multipliziert man zwei verschiedene Einheiten in Pfeilrichtung, ist das Ergebnis die dritte, positiv; ' +
      'gegen die Pfeilrichtung die dritte, negativ. Jede Einheit mit sich selbst ergibt −1. Wähle die beiden Faktoren:',
    en:
      'The arrows run i → j → k → i. Multiplying two different units along the arrows gives the third one, positive; ' +
      'against the arrows, the third one, negative. Each unit times itself gives −1. Choose the two factors:',
  },
  diagramLabel: {
    de: 'Hamilton-Dreieck: i, j, k im Kreis mit Pfeilen von i nach j, j nach k und k nach i',
    en: 'Hamilton triangle: i, j, k on a circle with arrows from i to j, j to k and k to i',
  },
  first: { de: 'Erster Faktor', en: 'First factor' },
  second: { de: 'Zweiter Faktor', en: 'Second factor' },
  negative: { de: 'mit Minus', en: 'negative' },
  withArrow: {
    de: 'in Pfeilrichtung ({a} → {b}): das Ergebnis ist die dritte Einheit {c}, positiv.',
    en: 'along the arrow ({a} → {b}): the result is the third unit {c}, positive.',
  },
  againstArrow: {
    de: 'gegen die Pfeilrichtung ({a} → {b}): das Ergebnis ist die dritte Einheit {c}, mit Minus.',
    en: 'against the arrow ({a} → {b}): the result is the third unit {c}, negative.',
  },
  square: {
    de: 'dieselbe Einheit zweimal: {a}² = −1.',
    en: 'the same unit twice: {a}² = −1.',
  },
  identity: {
    de: 'mit 1 ändert sich nichts: 1 ist das neutrale Element.',
    en: 'multiplying by 1 changes nothing: 1 is the neutral element.',
  },
  signs: {
    de: 'Die Vorzeichen der Faktoren multiplizieren sich dazu.',
    en: 'The signs of the factors multiply on top of that.',
  },
  notCommutative: {
    de: 'Vertauscht: {ba} = {rev} – die Multiplikation ist nicht kommutativ.',
    en: 'Swapped: {ba} = {rev} – multiplication is not commutative.',
  },
  because: { de: 'Denn', en: 'Because' },
} satisfies Record<string, Bilingual>;

/** Fills `{name}` placeholders of a string. */
export function fill(template: string, values: Record<string, string>): string {
  return template.replace(/\{(\w+)\}/g, (match, name: string) => values[name] ?? match);
}
