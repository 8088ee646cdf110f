import type { Bilingual, Lang } from './lang';

/** The S³ view (`?view=s3`): the unit quaternions by stereographic projection. Our own words. */
export const s3Strings = {
  title: { de: 'Die Einheitsquaternionen (S³)', en: 'The unit quaternions (S³)' },
  intro: {
    de:
      'Die Einheitsquaternionen bilden eine Kugel im vierdimensionalen Raum, die 3-Sphäre S³. ' +
      'Wie eine Landkarte die Erdkugel ins Flache bringt, bringt die stereografische Projektion S³ in unseren Raum: ' +
      'q = w + xi + yj + zk wird zum Punkt (x, y, z)/(1 + w), so wie im Explorable „Visualizing quaternions“ von Ben Eater und 3Blue1Brown.',
    en:
      'The unit quaternions form a sphere in four-dimensional space, the 3-sphere S³. ' +
      'As a map brings the globe onto a flat sheet, stereographic projection brings S³ into our space: ' +
      'q = w + xi + yj + zk becomes the point (x, y, z)/(1 + w), as in the explorable “Visualizing quaternions” by Ben Eater and 3Blue1Brown.',
  },
  sceneLabel: {
    de: 'Stereografische Projektion von S³: die Punkte q und −q, ihre Großkreise, die Einheitskugel und der Weg von a nach b mit Slerp- und Nlerp-Marken',
    en: 'Stereographic projection of S³: the points q and −q, their great circles, the unit sphere and the path from a to b with slerp and nlerp ticks',
  },
  planeLabel: {
    de: 'Das Flugzeug, gedreht von q und von −q: beide Male dieselbe Stellung',
    en: 'The aeroplane turned by q and by −q: the same attitude both times',
  },
  planeCaption: {
    de: 'Links von q gedreht, rechts von −q: dieselbe Drehung. Jede Drehung hat zwei Punkte auf S³.',
    en: 'Left turned by q, right by −q: the same rotation. Every rotation has two points on S³.',
  },
  qGroup: { de: 'Die Drehung q', en: 'The rotation q' },
  pathGroup: { de: 'Der Weg von a nach b', en: 'The path from a to b' },
  axis: { de: 'Drehachse n', en: 'Rotation axis n' },
  presets: { de: 'Achse wählen', en: 'Choose axis' },
  angle: { de: 'Winkel θ (Grad)', en: 'Angle θ (degrees)' },
  quatA: { de: 'a = w + xi + yj + zk', en: 'a = w + xi + yj + zk' },
  quatB: { de: 'b = w + xi + yj + zk', en: 'b = w + xi + yj + zk' },
  normalized: {
    de: 'a und b werden auf Länge 1 gebracht (durch ihren Betrag geteilt).',
    en: 'a and b are brought to length 1 (divided by their norm).',
  },
  zeroQuat: {
    de: 'Die Nullquaternion lässt sich nicht normieren; gezeigt wird der letzte gültige Wert.',
    en: 'The zero quaternion cannot be normalised; the last valid value is shown.',
  },
  play: { de: 'Slerp und Nlerp von a nach b laufen lassen', en: 'Run slerp and nlerp from a to b' },
  legend: { de: 'Legende', en: 'Legend' },
  legendQ: { de: 'q', en: 'q' },
  legendMinusQ: { de: '−q', en: '−q' },
  legendAxis: {
    de: 'Großkreis durch 1, q, −1, −q: alle Drehungen um n',
    en: 'Great circle through 1, q, −1, −q: every turn about n',
  },
  legendBody: {
    de: 'Großkreise durch q und −q: Drehen um die x-, y-, z-Achse des Flugzeugs',
    en: "Great circles through q and −q: turning about the aeroplane's x, y, z axes",
  },
  legendSphere: {
    de: 'Einheitskugel: die reinen Einheitsquaternionen (Halbdrehungen)',
    en: 'Unit sphere: the pure unit quaternions (half turns)',
  },
  legendSlerp: { de: 'Slerp-Marken bei t = 0; 0,1; …; 1', en: 'Slerp ticks at t = 0, 0.1, …, 1' },
  legendNlerp: { de: 'Nlerp-Marken bei t = 0; 0,1; …; 1', en: 'Nlerp ticks at t = 0, 0.1, …, 1' },
  guideTitle: { de: 'Was man sieht', en: 'What you see' },
  guideWhat: {
    de:
      'Der Ursprung ist die Quaternion 1 (keine Drehung). Die Einheitskugel besteht aus den reinen Quaternionen xi + yj + zk, den Drehungen um 180°. ' +
      'Eine Drehung um θ liegt bei tan(θ/4)·n: Je größer der Winkel, desto weiter draußen; −1 (eine volle Drehung um 360°) liegt im Unendlichen.',
    en:
      'The origin is the quaternion 1 (no rotation). The unit sphere consists of the pure quaternions xi + yj + zk, the turns by 180°. ' +
      'A turn by θ lies at tan(θ/4)·n: the larger the angle, the farther out; −1 (a full turn by 360°) lies at infinity.',
  },
  guideMinusQ: {
    de:
      'q und −q sind verschiedene Punkte von S³, drehen aber gleich: q·p·q* = (−q)·p·(−q)*. ' +
      'In der Projektion liegt −q bei −p/|p|², der Spiegelung von q an der Einheitskugel, durch den Ursprung hindurch. ' +
      'Dreht man den Winkel von 0° bis 720°, läuft q auf der Geraden durch den Ursprung hinaus, über das Unendliche und von der anderen Seite zurück.',
    en:
      'q and −q are different points of S³ but turn alike: q·p·q* = (−q)·p·(−q)*. ' +
      'In the projection −q lies at −p/|p|², the reflection of q in the unit sphere, through the origin. ' +
      'Turning the angle from 0° to 720° moves q out along the line through the origin, over infinity and back from the other side.',
  },
  guideSlerp: {
    de:
      'Slerp läuft auf dem Großkreis durch a und b, dem kürzesten Weg auf S³, mit gleichmäßiger Geschwindigkeit. ' +
      'Nlerp nimmt die gerade Sehne von a nach b im 4D-Raum und drückt sie auf die Sphäre: derselbe Bogen, aber in der Mitte schneller, an den Enden langsamer. ' +
      'Ist a·b < 0, laufen beide nach −b, dieselbe Drehung auf dem kürzeren Weg. Die Projektion verzerrt Längen (weit draußen wirkt alles größer): Aussagekräftig ist darum der Vergleich der Marken beider Verfahren miteinander.',
    en:
      'Slerp runs on the great circle through a and b, the shortest way on S³, at constant speed. ' +
      'Nlerp takes the straight chord from a to b in 4D space and pushes it onto the sphere: the same arc, but faster in the middle and slower at the ends. ' +
      'If a·b < 0, both run to −b, the same rotation the shorter way. The projection distorts lengths (far out everything looks larger): so compare the ticks of the two methods with each other.',
  },
  flipped: {
    de: 'a·b < 0: Slerp und Nlerp laufen nach −b (dieselbe Drehung wie b, der kürzere Weg).',
    en: 'a·b < 0: slerp and nlerp run to −b (the same rotation as b, the shorter way).',
  },
  links: { de: 'Weiter in anderen Ansichten', en: 'Continue in other views' },
  openRotation: { de: 'q in der Drehungs-Ansicht', en: 'q in the rotation view' },
  openInterpolation: {
    de: 'a → b in der Interpolations-Ansicht',
    en: 'a → b in the interpolation view',
  },
  openCalculator: { de: 'q im Rechner', en: 'q in the calculator' },
} satisfies Record<string, Bilingual>;

/** The note under the readouts when a point lies beyond the drawn region (or at infinity). */
export function farPointNote(name: string, distance: number | null, radius: number, lang: Lang): string {
  if (distance === null) {
    return lang === 'de'
      ? `${name} = −1 liegt im Unendlichen und wird nicht gezeichnet.`
      : `${name} = −1 lies at infinity and is not drawn.`;
  }
  const d = distance.toLocaleString(lang, { maximumFractionDigits: 1 });
  const r = radius.toLocaleString(lang);
  return lang === 'de'
    ? `${name} liegt weit draußen (Abstand ${d} vom Ursprung) und ist näher gezeichnet: in seiner Richtung im Abstand ${r}, als Gitterkugel.`
    : `${name} lies far out (distance ${d} from the origin) and is drawn nearer: in its direction at distance ${r}, as a wire ball.`;
}
