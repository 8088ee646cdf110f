// Chapter 4 of the guided path: gimbal lock (paper §4), in our own words. The key identity,
// Ry(90°)·Rz(α) = Rx(α)·Ry(90°), holds because Ry(90°) turns the z axis onto the x axis; that no
// three-angle description of all rotations is free of such points is Stuelpnagel's theorem
// (J. Stuelpnagel, On the parametrization of the three-dimensional rotation group, SIAM Review 6, 1964).
import { example, exercise, formula, paragraph, scene } from './build';
import type { Chapter } from './types';

const r = String.raw;

export const chapter4: Chapter = {
  number: 4,
  title: { de: 'Gimbal Lock', en: 'Gimbal lock' },
  summary: {
    de: 'Warum drei Euler-Winkel an einer Stelle einen Freiheitsgrad verlieren, wo genau das passiert, und warum Quaternionen keine solche Stelle haben.',
    en: 'Why three Euler angles lose a degree of freedom at one position, exactly where that happens, and why quaternions have no such position.',
  },
  sections: [
    {
      number: '4',
      title: { de: 'Gimbal Lock', en: 'Gimbal lock' },
      blocks: [
        paragraph(
          r`Euler-Winkel beschreiben eine Orientierung durch drei Drehungen um Koordinatenachsen nacheinander, hier wie in 3.4 durch $M = R_x(\gamma)\,R_y(\beta)\,R_z(\alpha)$. Eine kardanische Aufhängung (ein Gimbal) baut das mechanisch nach: drei ineinander gelagerte Ringe, jeder dreht um eine Achse und trägt die inneren Ringe mit. Zu $M$ passt: Der äußere Ring dreht um die feste x-Achse ($\gamma$), der mittlere um die y-Achse des äußeren ($\beta$), der innere, der das Objekt trägt, um die z-Achse des mittleren ($\alpha$).`,
          r`Euler angles describe an orientation by three rotations about coordinate axes, one after the other; here, as in 3.4, by $M = R_x(\gamma)\,R_y(\beta)\,R_z(\alpha)$. A gimbal builds this mechanically: three nested rings, each turning about one axis and carrying the rings inside it. Matching $M$: the outer ring turns about the fixed x axis ($\gamma$), the middle ring about the outer ring's y axis ($\beta$), the inner ring, which carries the object, about the middle ring's z axis ($\alpha$).`,
        ),
        paragraph(
          r`Steht der mittlere Ring auf $\beta = \pm 90^\circ$, fallen die Achsen des inneren und des äußeren Rings zusammen. Dann drehen $\alpha$ und $\gamma$ das Objekt um dieselbe Gerade, und um die dritte Richtung kann es aus dieser Stellung heraus durch kleine Änderungen der Winkel nicht mehr gedreht werden. Ein Freiheitsgrad ist verloren: Das ist der Gimbal Lock.`,
          r`When the middle ring stands at $\beta = \pm 90^\circ$, the axes of the inner and the outer ring coincide. Then $\alpha$ and $\gamma$ turn the object about the same line, and from this position no small change of the angles can turn it about the third direction. One degree of freedom is lost: this is gimbal lock.`,
        ),
        paragraph(
          r`In Formeln: $R_y(90^\circ)$ dreht die z-Achse auf die x-Achse. Eine Drehung um $z$, gefolgt von $R_y(90^\circ)$, ist darum dasselbe wie $R_y(90^\circ)$, gefolgt von einer Drehung um $x$: $R_y(90^\circ)\,R_z(\alpha) = R_x(\alpha)\,R_y(90^\circ)$. Eingesetzt:`,
          r`In formulas: $R_y(90^\circ)$ turns the z axis onto the x axis. A rotation about $z$ followed by $R_y(90^\circ)$ is therefore the same as $R_y(90^\circ)$ followed by a rotation about $x$: $R_y(90^\circ)\,R_z(\alpha) = R_x(\alpha)\,R_y(90^\circ)$. Substituting:`,
        ),
        formula(
          r`\begin{aligned} M(\alpha, 90^\circ, \gamma) &= R_x(\gamma)\,R_x(\alpha)\,R_y(90^\circ) = R_x(\alpha + \gamma)\,R_y(90^\circ) \\ &= \begin{pmatrix} 0 & 0 & 1 \\ \sin(\alpha + \gamma) & \cos(\alpha + \gamma) & 0 \\ -\cos(\alpha + \gamma) & \sin(\alpha + \gamma) & 0 \end{pmatrix} \end{aligned}`,
        ),
        paragraph(
          r`Die Matrix hängt nur noch von der Summe $\alpha + \gamma$ ab, zwei Winkel wirken wie einer. Bei $\beta = -90^\circ$ geht die z-Achse auf $-x$, und es zählt nur noch die Differenz: $M(\alpha, -90^\circ, \gamma) = R_x(\gamma - \alpha)\,R_y(-90^\circ)$. Das gilt für alle $\alpha$ und $\gamma$; die Stellung der Ausarbeitung, $45^\circ$ um x und $90^\circ$ um y, ist einer dieser Fälle ($\alpha = 0^\circ$, $\beta = 90^\circ$, $\gamma = 45^\circ$). Sie ergibt dieselbe Matrix wie $\alpha = 45^\circ$, $\gamma = 0^\circ$:`,
          r`The matrix depends only on the sum $\alpha + \gamma$; two angles act as one. At $\beta = -90^\circ$ the z axis goes to $-x$, and only the difference counts: $M(\alpha, -90^\circ, \gamma) = R_x(\gamma - \alpha)\,R_y(-90^\circ)$. This holds for all $\alpha$ and $\gamma$; the paper's position, $45^\circ$ about x and $90^\circ$ about y, is one of these cases ($\alpha = 0^\circ$, $\beta = 90^\circ$, $\gamma = 45^\circ$). It gives the same matrix as $\alpha = 45^\circ$, $\gamma = 0^\circ$:`,
        ),
        example(
          r`euler(0°, 90°, 45°)`,
          {
            de: 'Die Stellung der Ausarbeitung: 45° um x, 90° um y.',
            en: "The paper's position: 45° about x, 90° about y.",
          },
          { expanded: true },
        ),
        example(r`euler(45°, 90°, 0°)`, {
          de: 'Andere Winkel, dieselbe Matrix: Nur α + γ = 45° zählt.',
          en: 'Other angles, the same matrix: only α + γ = 45° counts.',
        }),
        example(r`euler(α, 90°, γ)`, {
          de: 'Symbolisch: Mit den Additionstheoremen sind die Einträge sin(α + γ) und cos(α + γ).',
          en: 'Symbolic: by the angle-sum identities the entries are sin(α + γ) and cos(α + γ).',
        }),
        scene(
          'gimbal',
          { alpha: '0', beta: '90', gamma: '45' },
          {
            de: 'Den Gimbal in der Stellung der Ausarbeitung öffnen und α und γ bewegen: Beide drehen gleich.',
            en: "Open the gimbal in the paper's position and move α and γ: both turn the same way.",
          },
        ),
        paragraph(
          r`Wichtig ist, was der Gimbal Lock nicht ist: Die Drehung selbst ist nicht besonders, und das Objekt kann nach wie vor jede Orientierung erreichen. Besonders ist nur die Beschreibung durch drei Winkel. In der Nähe von $\beta = \pm 90^\circ$ verlangen kleine Drehungen große Sprünge in $\alpha$ und $\gamma$, und wer Winkel interpoliert, bekommt dort Schlenker. Das lässt sich nicht durch eine andere Achsenreihenfolge beheben, es verschiebt die Stelle nur: Jede Beschreibung aller Drehungen durch drei Winkel hat irgendwo eine solche Stelle (Stuelpnagel, 1964).`,
          r`It matters what gimbal lock is not: the rotation itself is nothing special, and the object can still reach every orientation. Only the description by three angles is special. Near $\beta = \pm 90^\circ$ small turns demand large jumps in $\alpha$ and $\gamma$, and interpolating the angles swerves there. Another order of axes does not cure this, it only moves the spot: every description of all rotations by three angles has such a spot somewhere (Stuelpnagel, 1964).`,
        ),
        paragraph(
          r`Eine Einheitsquaternion beschreibt die Orientierung als Ganzes: vier Zahlen mit der einen Bedingung $\|q\| = 1$, ohne Winkelkette. Eine weitere Drehung $\Delta q$ ist eine Multiplikation, $q \mapsto \Delta q\,q$, und die funktioniert in jeder Orientierung gleich; es gibt keine ausgezeichnete Stellung. Die Orientierung der Ausarbeitung ist als Quaternion $q_x(45^\circ)\,q_y(90^\circ)$, ein gewöhnlicher Punkt wie jeder andere. Dass sie mit $q_y(90^\circ)\,q_z(45^\circ)$ übereinstimmt, ist die Formel von oben, in Quaternionen gerechnet:`,
          r`A unit quaternion describes the orientation as a whole: four numbers with the one condition $\|q\| = 1$, and no chain of angles. A further rotation $\Delta q$ is a multiplication, $q \mapsto \Delta q\,q$, which works the same in every orientation; there is no distinguished position. The paper's orientation is the quaternion $q_x(45^\circ)\,q_y(90^\circ)$, an ordinary point like any other. That it equals $q_y(90^\circ)\,q_z(45^\circ)$ is the formula above, computed with quaternions:`,
        ),
        example(r`rot((1, 0, 0), 45°) · rot((0, 1, 0), 90°)`, {
          de: 'qx(45°)·qy(90°): die Orientierung der Ausarbeitung als Quaternion.',
          en: "qx(45°)·qy(90°): the paper's orientation as a quaternion.",
        }),
        example(r`rot((0, 1, 0), 90°) · rot((0, 0, 1), 45°)`, {
          de: 'qy(90°)·qz(45°): dieselbe Quaternion.',
          en: 'qy(90°)·qz(45°): the same quaternion.',
        }),
        paragraph(
          r`Quaternionen helfen allerdings nur, wenn man mit ihnen rechnet. Wer weiter drei Winkel speichert und bei jeder Änderung in eine Quaternion umrechnet, behält den Gimbal Lock, denn er steckt in den Winkeln.`,
          r`Quaternions only help if one computes with them, though. Whoever keeps storing three angles and converts them to a quaternion after every change keeps gimbal lock, because it lives in the angles.`,
        ),
        exercise(
          '4-1',
          0,
          [
            r`Schreibe die Drehung um die $y$-Achse um $90°$ als Quaternion $\cos 45° + \sin 45°\,j$ aus.`,
            r`Write the rotation about the $y$ axis by $90°$ out as the quaternion $\cos 45° + \sin 45°\,j$.`,
          ],
          'rot((0, 1, 0), 90°)',
          ['= cos(45°) + sin(45°) j', '= √2/2 + √2/2 j'],
        ),
        exercise(
          '4-2',
          1,
          [
            r`Gimbal Lock: Bei $\beta = 90°$ zählt nur noch $\alpha + \gamma$. Schreibe $R(45°, 90°, 0°)$ mit anderen Winkeln $\alpha$, $\gamma$.`,
            r`Gimbal lock: at $\beta = 90°$ only $\alpha + \gamma$ counts. Write $R(45°, 90°, 0°)$ with other angles $\alpha$, $\gamma$.`,
          ],
          'euler(45°, 90°, 0°)',
          ['= euler(0°, 90°, 45°)', '= euler(30°, 90°, 15°)'],
        ),
        exercise(
          '4-3',
          2,
          [
            r`Ohne Gimbal Lock: Verkette $90°$ um $z$ nach $90°$ um $x$ als Produkt der Quaternionen.`,
            r`Without gimbal lock: compose $90°$ about $z$ after $90°$ about $x$ as a product of quaternions.`,
          ],
          'rot((0, 0, 1), 90°) · rot((1, 0, 0), 90°)',
          [
            '= (√2/2 + √2/2 k)(√2/2 + √2/2 i)',
            '= 1/2 + 1/2 i + 1/2 k + 1/2 ki',
            '= 1/2 + 1/2 i + 1/2 j + 1/2 k',
          ],
        ),
      ],
    },
  ],
};
