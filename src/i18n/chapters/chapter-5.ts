// Chapter 5 of the guided path: advantages and disadvantages of quaternions (paper §5), in our own
// words. Operation counts are counted from the formulas: the product of 2.3 takes 16 multiplications
// and 12 additions, a 3×3 matrix product 27 and 18, a matrix times a vector 9 and 6. Slerp: Shoemake,
// "Animating rotation with quaternion curves", SIGGRAPH 1985.
import { example, exercise, formula, paragraph, scene } from './build';
import type { Chapter } from './types';

const r = String.raw;

export const chapter5: Chapter = {
  number: 5,
  title: { de: 'Vor- und Nachteile', en: 'Advantages and disadvantages' },
  summary: {
    de: 'Wofür Quaternionen gut sind, wo sie Mühe machen, und wie man sie in der Praxis mit Matrizen zusammen einsetzt.',
    en: 'What quaternions are good at, where they take effort, and how they are used together with matrices in practice.',
  },
  sections: [
    {
      number: '5.1',
      title: { de: 'Vorteile', en: 'Advantages' },
      blocks: [
        paragraph(
          r`Kein Gimbal Lock. Eine Einheitsquaternion beschreibt die Orientierung als Ganzes, Drehungen werden durch Multiplikation verkettet, und keine Stellung ist ausgezeichnet (Kapitel 4).`,
          r`No gimbal lock. A unit quaternion describes the orientation as a whole, rotations are chained by multiplication, and no position is distinguished (chapter 4).`,
        ),
        paragraph(
          r`Keine Achsenreihenfolge. Für Euler-Winkel muss man festlegen, um welche Achsen in welcher Reihenfolge gedreht wird (zwölf Folgen wie $xyz$, $zyx$ oder $zxz$) und ob um feste oder mitgedrehte Achsen. Eine Quaternion ist Achse und Winkel, ohne Reihenfolge. Ein paar Konventionen bleiben trotzdem, etwa ob eine Bibliothek die Komponenten als $(s, x, y, z)$ oder $(x, y, z, s)$ speichert.`,
          r`No order of axes. Euler angles require a choice of the axes and their order (twelve sequences such as $xyz$, $zyx$ or $zxz$) and of fixed or moving axes. A quaternion is an axis and an angle, with no order. A few conventions remain all the same, such as whether a library stores the components as $(s, x, y, z)$ or $(x, y, z, s)$.`,
        ),
        paragraph(
          r`Kompakt und leicht zu reparieren. Eine Drehung hat drei Freiheitsgrade: Nach dem Satz von Euler ist jede Drehung eine Drehung um eine Achse. Eine Rotationsmatrix speichert dafür neun Zahlen mit sechs Bedingungen (drei Spalten der Länge 1, paarweise senkrecht), eine Quaternion vier Zahlen mit einer Bedingung, $\|q\| = 1$. Rundungsfehler vieler Rechenschritte verletzen diese Bedingungen nach und nach; bei der Quaternion genügt es, durch den Betrag zu teilen, bei der Matrix muss man neu orthonormieren.`,
          r`Compact and easy to repair. A rotation has three degrees of freedom: by Euler's theorem every rotation is a rotation about an axis. A rotation matrix stores nine numbers with six conditions (three columns of length 1, pairwise perpendicular), a quaternion four numbers with one condition, $\|q\| = 1$. Rounding errors from many steps break these conditions bit by bit; a quaternion is repaired by dividing by its norm, a matrix has to be orthonormalised again.`,
        ),
        example(r`normalize(1 + i + j + k)`, {
          de: 'Normieren heißt durch den Betrag teilen: (1 + i + j + k)/2.',
          en: 'Normalising means dividing by the norm: (1 + i + j + k)/2.',
        }),
        paragraph(
          r`Ablesbare Geometrie. Achse und Winkel stehen in $q = [\cos\frac{\theta}{2}, \sin\frac{\theta}{2}\,\hat{\mathbf n}]$ direkt da. Bei $q = \tfrac12 (1 + i + j + k)$ ist $\cos\frac{\theta}{2} = \tfrac12$, also $\theta = 120^\circ$, um die Achse $(1, 1, 1)/\sqrt 3$. Aus drei Euler-Winkeln sieht man die Drehachse nicht.`,
          r`Readable geometry. Axis and angle stand right there in $q = [\cos\frac{\theta}{2}, \sin\frac{\theta}{2}\,\hat{\mathbf n}]$. For $q = \tfrac12 (1 + i + j + k)$, $\cos\frac{\theta}{2} = \tfrac12$, so $\theta = 120^\circ$ about the axis $(1, 1, 1)/\sqrt 3$. Three Euler angles do not show the axis of rotation.`,
        ),
        example(r`polar((1 + i + j + k)/2)`, {
          de: 'Polarform: halber Winkel 60°, also eine Drehung um 120° um (1, 1, 1)/√3.',
          en: 'Polar form: half angle 60°, so a rotation by 120° about (1, 1, 1)/√3.',
        }),
        paragraph(
          r`Glatte Interpolation. Zwischen zwei Orientierungen $q_0$ und $q_1$ läuft die sphärische lineare Interpolation (Slerp) auf dem kürzesten Bogen der Einheitskugel, mit gleichmäßiger Winkelgeschwindigkeit:`,
          r`Smooth interpolation. Between two orientations $q_0$ and $q_1$, spherical linear interpolation (slerp) runs along the shortest arc of the unit sphere, at constant angular speed:`,
        ),
        formula(
          r`\operatorname{slerp}(q_0, q_1; t) = \frac{\sin\bigl((1 - t)\,\Omega\bigr)}{\sin\Omega}\,q_0 + \frac{\sin(t\,\Omega)}{\sin\Omega}\,q_1, \qquad \cos\Omega = s_0 s_1 + \mathbf v_0 \cdot \mathbf v_1`,
        ),
        paragraph(
          r`Ist $\cos\Omega < 0$, nimmt man $-q_1$ statt $q_1$: dieselbe Drehung, aber der kürzere Weg. Interpoliert man dagegen die drei Euler-Winkel einzeln, dreht sich das Objekt auf Umwegen und mit wechselnder Geschwindigkeit. Mehrere Schlüsselorientierungen verbindet Squad glatt, ohne Knick an den Schlüsseln.`,
          r`If $\cos\Omega < 0$, use $-q_1$ instead of $q_1$: the same rotation, but the shorter way. Interpolating the three Euler angles one by one instead makes the object turn along detours and at varying speed. Squad joins several key orientations smoothly, without a kink at the keys.`,
        ),
        example(r`slerp(1, rot((0, 0, 1), 90°), 1/2)`, {
          de: 'Halbwegs zwischen keiner Drehung und 90° um z: 45° um z.',
          en: 'Halfway between no rotation and 90° about z: 45° about z.',
        }),
        scene(
          's3',
          { a: '1,0,0,0', b: '0.7071,0,0,0.7071' },
          {
            de: 'Dasselbe Beispiel auf der 3-Sphäre S³: Slerp und Nlerp von 1 nach 90° um z, auf demselben Großkreis, mit Marken bei t = 0; 0,1; …; 1.',
            en: 'The same example on the 3-sphere S³: slerp and nlerp from 1 to 90° about z, on the same great circle, with ticks at t = 0, 0.1, …, 1.',
          },
        ),
        scene(
          'interpolation',
          {},
          {
            de: 'Euler-Winkel, Nlerp, Slerp und Squad nebeneinander ablaufen lassen und die Bahnen vergleichen.',
            en: 'Run Euler angles, nlerp, slerp and squad side by side and compare their paths.',
          },
        ),
        paragraph(
          r`Weniger Rechenaufwand beim Verketten. Zwei Drehungen als Quaternionen zu verketten kostet mit der Formel aus 2.3 16 Multiplikationen und 12 Additionen, zwei 3×3-Matrizen zu multiplizieren 27 Multiplikationen und 18 Additionen. Die Ausarbeitung nennt nach ihrer Quelle [7] noch kleinere Zahlen für einen besonderen Algorithmus; solche Zählungen hängen stark vom Verfahren ab.`,
          r`Less work for chaining. Chaining two rotations as quaternions costs, with the formula of 2.3, 16 multiplications and 12 additions; multiplying two 3×3 matrices costs 27 multiplications and 18 additions. The paper quotes smaller numbers for a special algorithm from its source [7]; such counts depend heavily on the method.`,
        ),
      ],
    },
    {
      number: '5.2',
      title: { de: 'Nachteile', en: 'Disadvantages' },
      blocks: [
        paragraph(
          r`Quaternionen sind ungewohnt. Sie stehen selten im Lehrplan, und vier Zahlen mit halben Winkeln sind weniger anschaulich als drei Winkel. Wer mit Vektoren und Matrizen rechnen kann, braucht allerdings nur die Hamilton-Regeln und die Produktformel aus 2.3.`,
          r`Quaternions are unfamiliar. They rarely appear in the curriculum, and four numbers with half angles are less vivid than three angles. Anyone who can compute with vectors and matrices, though, needs only Hamilton's rules and the product formula of 2.3.`,
        ),
        paragraph(
          r`Jede Drehung hat zwei Quaternionen, $q$ und $-q$. Beim Vergleichen von Orientierungen muss man das Vorzeichen außer Acht lassen, und beim Interpolieren den kürzeren der beiden Wege wählen (5.1).`,
          r`Every rotation has two quaternions, $q$ and $-q$. Comparing orientations has to ignore the sign, and interpolating has to choose the shorter of the two ways (5.1).`,
        ),
        example(r`q = rot((0, 0, 1), 90°); p = 2j + 6k; (-q) · p · conj(-q)`, {
          de: '−q dreht genauso wie q: (0, 2, 6) geht auf (−2, 0, 6).',
          en: '−q turns just like q: (0, 2, 6) goes to (−2, 0, 6).',
        }),
        paragraph(
          r`Sehen kann man das auf der 3-Sphäre $S^3$, der Kugel der Einheitsquaternionen im vierdimensionalen Raum. Die stereografische Projektion $w + xi + yj + zk \mapsto (x, y, z)/(1 + w)$ bringt sie in unseren Raum: $1$ liegt im Ursprung, $-1$ im Unendlichen, und $-q$ liegt $q$ gegenüber, durch den Ursprung hindurch. Das Flugzeug daneben drehen beide gleich.`,
          r`This can be seen on the 3-sphere $S^3$, the sphere of unit quaternions in four-dimensional space. Stereographic projection $w + xi + yj + zk \mapsto (x, y, z)/(1 + w)$ brings it into our space: $1$ lies at the origin, $-1$ at infinity, and $-q$ lies opposite $q$, through the origin. Both turn the aeroplane beside it alike.`,
        ),
        scene(
          's3',
          { axis: '0,0,1', angle: '90' },
          {
            de: 'q = rot((0, 0, 1), 90°) und −q als zwei Punkte von S³, und das Flugzeug, das beide gleich drehen.',
            en: 'q = rot((0, 0, 1), 90°) and −q as two points of S³, and the aeroplane both turn alike.',
          },
        ),
        paragraph(
          r`Grafikhardware rechnet mit Matrizen. Die Grafik-Pipeline fasst Drehung, Verschiebung und Projektion in 4×4-Matrizen zusammen, und um viele Punkte zu drehen, ist eine Matrix auch schneller: 9 Multiplikationen und 6 Additionen pro Punkt, deutlich weniger als $q\,p\,q^*$ als zwei Quaternionenprodukte. Man braucht also Umrechnungen: von der Quaternion zur Matrix mit der Formel aus 3.4, und manchmal zurück.`,
          r`Graphics hardware computes with matrices. The graphics pipeline combines rotation, translation and projection in 4×4 matrices, and for turning many points a matrix is faster too: 9 multiplications and 6 additions per point, far fewer than $q\,p\,q^*$ as two quaternion products. So conversions are needed: from quaternion to matrix with the formula of 3.4, and sometimes back.`,
        ),
        example(r`matrix(rot((0, 0, 1), 90°))`, {
          de: 'Von der Quaternion zur Matrix: 90° um z.',
          en: 'From quaternion to matrix: 90° about z.',
        }),
        paragraph(
          r`Nur Drehungen. Eine Quaternion beschreibt keine Verschiebung; dafür braucht man zusätzlich einen Vektor (oder duale Quaternionen, die hier nicht behandelt werden). Mit $q\,p\,q^*$ dreht eine Quaternion mit $\|q\| \ne 1$ und streckt zugleich um den Faktor $\|q\|^2$; $q\,p\,q^{-1}$ dreht nur.`,
          r`Rotations only. A quaternion describes no translation; that needs an extra vector (or dual quaternions, not covered here). With $q\,p\,q^*$ a quaternion with $\|q\| \ne 1$ rotates and at the same time scales by the factor $\|q\|^2$; $q\,p\,q^{-1}$ only rotates.`,
        ),
        paragraph(
          r`In der Praxis ergänzen sich beide: Orientierungen speichert, verkettet und interpoliert man als Quaternionen, und erst zum Zeichnen rechnet man einmal in eine Matrix um.`,
          r`In practice the two complement each other: orientations are stored, chained and interpolated as quaternions, and converted once to a matrix for drawing.`,
        ),
        exercise(
          '5-1',
          0,
          [
            r`Normiere $1 + i + j + k$: teile durch die Norm.`,
            r`Normalize $1 + i + j + k$: divide by the norm.`,
          ],
          'normalize(1 + i + j + k)',
          ['= (1 + i + j + k)/norm(1 + i + j + k)', '= (1 + i + j + k)/2', '= 1/2 + 1/2 i + 1/2 j + 1/2 k'],
        ),
        exercise(
          '5-2',
          1,
          [
            r`Doppelte Überdeckung: $-q$ dreht wie $q$. Rechne $(-q)\,i\,\overline{(-q)}$ für $q$ = $90°$ um $z$.`,
            r`Double cover: $-q$ rotates as $q$ does. Compute $(-q)\,i\,\overline{(-q)}$ for $q$ = $90°$ about $z$.`,
          ],
          'q = rot((0, 0, 1), 90°); p = i; (-q) · p · conj(-q)',
          ['= q · p · conj(q)', '= j'],
        ),
        exercise(
          '5-3',
          2,
          [
            r`Slerp auf halbem Weg von $1$ zur Drehung um $90°$ um $z$: welche Drehung ist das?`,
            r`Slerp halfway from $1$ to the rotation by $90°$ about $z$: which rotation is that?`,
          ],
          'slerp(1, rot((0, 0, 1), 90°), 1/2)',
          ['= rot((0, 0, 1), 45°)', '= cos(22.5°) + sin(22.5°) k'],
        ),
      ],
    },
  ],
};
