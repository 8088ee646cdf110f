// Chapter 3 of the guided path: rotations with quaternions (paper §3.1–3.4), in our own words.
// The §3.3 working was redone by hand: q·p = 3 + i + √3 j + 3√3 k, then ·q* gives √3 i + j + 6k.
import { example, exercise, formula, list, paperCheck, paragraph, scene } from './build';
import type { Chapter } from './types';

const r = String.raw;

export const chapter3: Chapter = {
  number: 3,
  title: { de: 'Rotation', en: 'Rotation' },
  summary: {
    de: 'Wie eine Einheitsquaternion eine Drehung im Raum beschreibt, ein vollständig durchgerechnetes Beispiel und die Rotationsmatrix, die zu ihr gehört.',
    en: 'How a unit quaternion describes a rotation in space, one example worked in full, and the rotation matrix that belongs to it.',
  },
  sections: [
    {
      number: '3.1',
      title: { de: 'Polarform', en: 'Polar form' },
      blocks: [
        paragraph(
          r`Eine komplexe Zahl lässt sich als $r(\cos\varphi + i \sin\varphi)$ schreiben: Länge mal Richtung. Bei Quaternionen tritt an die Stelle des einen $i$ ein Einheitsvektor $\hat{\mathbf n} = (n_x, n_y, n_z)$, gelesen als rein imaginäre Quaternion $n_x i + n_y j + n_z k$. Jede Quaternion $q \ne 0$ hat die Polarform`,
          r`A complex number can be written as $r(\cos\varphi + i \sin\varphi)$: length times direction. For quaternions the single $i$ is replaced by a unit vector $\hat{\mathbf n} = (n_x, n_y, n_z)$, read as the purely imaginary quaternion $n_x i + n_y j + n_z k$. Every quaternion $q \ne 0$ has the polar form`,
        ),
        formula(
          r`q = \|q\|\,\bigl(\cos\theta + \hat{\mathbf n}\,\sin\theta\bigr), \qquad \|\hat{\mathbf n}\| = 1,\; 0 \le \theta \le \pi`,
        ),
        paragraph(
          r`Man liest sie direkt ab: $\cos\theta = s / \|q\|$, $\sin\theta = \|\mathbf v\| / \|q\|$ und $\hat{\mathbf n} = \mathbf v / \|\mathbf v\|$ (für $\mathbf v \ne 0$; ist $q$ reell, ist jede Richtung recht). Warum das funktioniert: Nach 2.3 ist $\hat{\mathbf n}^2 = [-\hat{\mathbf n} \cdot \hat{\mathbf n}, \hat{\mathbf n} \times \hat{\mathbf n}] = -1$. Jeder Einheitsvektor verhält sich also wie eine imaginäre Einheit, und es gibt nicht eine, sondern eine ganze Kugel davon.`,
          r`It is read off directly: $\cos\theta = s / \|q\|$, $\sin\theta = \|\mathbf v\| / \|q\|$ and $\hat{\mathbf n} = \mathbf v / \|\mathbf v\|$ (for $\mathbf v \ne 0$; if $q$ is real, any direction will do). Why this works: by 2.3, $\hat{\mathbf n}^2 = [-\hat{\mathbf n} \cdot \hat{\mathbf n}, \hat{\mathbf n} \times \hat{\mathbf n}] = -1$. Every unit vector behaves like an imaginary unit, and there is not one of them but a whole sphere.`,
        ),
        paragraph(
          r`Für eine Einheitsquaternion fällt der Faktor $\|q\| = 1$ weg:`,
          r`For a unit quaternion the factor $\|q\| = 1$ drops out:`,
        ),
        formula(r`q = [\cos\theta,\; \hat{\mathbf n}\,\sin\theta]`),
        paragraph(
          r`Ein Beispiel: $q = 1 + i + j + k$ hat $\|q\| = 2$, also $\cos\theta = \tfrac12$, $\theta = 60^\circ$, und $\hat{\mathbf n} = (1, 1, 1)/\sqrt 3$. Probe: $2\,\bigl(\tfrac12 + \tfrac{i + j + k}{\sqrt 3} \cdot \tfrac{\sqrt 3}{2}\bigr) = 1 + i + j + k$.`,
          r`An example: $q = 1 + i + j + k$ has $\|q\| = 2$, so $\cos\theta = \tfrac12$, $\theta = 60^\circ$, and $\hat{\mathbf n} = (1, 1, 1)/\sqrt 3$. Check: $2\,\bigl(\tfrac12 + \tfrac{i + j + k}{\sqrt 3} \cdot \tfrac{\sqrt 3}{2}\bigr) = 1 + i + j + k$.`,
        ),
        example(r`polar(1 + i + j + k)`, {
          de: 'Betrag, Winkel und Achse von 1 + i + j + k.',
          en: 'Norm, angle and axis of 1 + i + j + k.',
        }),
        paperCheck('3.1'),
      ],
    },
    {
      number: '3.2',
      title: { de: 'Definition einer Rotation', en: 'Definition of a rotation' },
      blocks: [
        paragraph(
          r`Ein Punkt oder Vektor $\mathbf p = (x, y, z)$ wird zur rein imaginären Quaternion $p = [0, \mathbf p] = xi + yj + zk$. Eine Quaternion $q \ne 0$ dreht ihn durch das Sandwich-Produkt`,
          r`A point or vector $\mathbf p = (x, y, z)$ becomes the purely imaginary quaternion $p = [0, \mathbf p] = xi + yj + zk$. A quaternion $q \ne 0$ rotates it by the sandwich product`,
        ),
        formula(r`p' = q\,p\,q^{-1}, \qquad \|q\| = 1 \;\Rightarrow\; p' = q\,p\,q^*`),
        paragraph(
          r`Welche Drehung das ist, sagt die Polarform. Für die Drehung um den Winkel $\theta$ um die Achse $\hat{\mathbf n}$ nimmt man den halben Winkel:`,
          r`The polar form tells which rotation this is. For the rotation by the angle $\theta$ about the axis $\hat{\mathbf n}$, take half the angle:`,
        ),
        formula(r`q = \Bigl[\cos\frac{\theta}{2},\; \sin\frac{\theta}{2}\,\hat{\mathbf n}\Bigr]`),
        paragraph(
          r`Der halbe Winkel kommt daher, dass $q$ zweimal im Produkt steht, einmal links und einmal (konjugiert) rechts; anschaulich trägt jede Seite $\theta/2$ bei. Der Winkel $\theta$ der Polarform aus 3.1 ist also der halbe Drehwinkel. Gedreht wird nach der Rechte-Hand-Regel: Zeigt der Daumen der rechten Hand in Richtung $\hat{\mathbf n}$, zeigen die gekrümmten Finger die Drehrichtung für positives $\theta$. Ausgeschrieben ist das die Formel von Rodrigues:`,
          r`The half angle appears because $q$ stands twice in the product, once on the left and once (conjugated) on the right; roughly speaking, each side contributes $\theta/2$. So the angle $\theta$ of the polar form in 3.1 is half the angle of rotation. The sense of rotation follows the right-hand rule: with the right thumb along $\hat{\mathbf n}$, the curled fingers show the direction for positive $\theta$. Written out, this is Rodrigues' formula:`,
        ),
        formula(
          r`q\,p\,q^* = \mathbf p \cos\theta + (\hat{\mathbf n} \times \mathbf p) \sin\theta + \hat{\mathbf n}\,(\hat{\mathbf n} \cdot \mathbf p)(1 - \cos\theta)`,
        ),
        paragraph(
          r`Ein kurzes Beispiel: $90^\circ$ um die z-Achse ist $q = \cos 45^\circ + k \sin 45^\circ = (1 + k)/\sqrt 2$, und $q\,i\,q^* = \tfrac12 (1 + k)\,i\,(1 - k) = \tfrac12 (i + j)(1 - k) = j$. Die x-Achse geht auf die y-Achse, wie es sein soll.`,
          r`A short example: $90^\circ$ about the z axis is $q = \cos 45^\circ + k \sin 45^\circ = (1 + k)/\sqrt 2$, and $q\,i\,q^* = \tfrac12 (1 + k)\,i\,(1 - k) = \tfrac12 (i + j)(1 - k) = j$. The x axis goes to the y axis, as it should.`,
        ),
        example(
          r`q = rot((0, 0, 1), 90°); q · i · q*`,
          {
            de: 'rot(Achse, Winkel) baut q mit dem halben Winkel; q·i·q* = j.',
            en: 'rot(axis, angle) builds q with the half angle; q·i·q* = j.',
          },
          { expanded: true },
        ),
        scene(
          'rotation',
          { axis: '0,0,1', angle: '90', point: '1,0,0' },
          { de: 'Die Drehung von (1, 0, 0) um 90° um z ansehen.', en: 'See (1, 0, 0) turned 90° about z.' },
        ),
        paragraph(
          r`Zwei Dinge sind gut zu wissen. Erstens ist das Ergebnis wieder rein imaginär, also wieder ein Punkt. Zweitens beschreiben $q$ und $-q$ dieselbe Drehung, denn die beiden Vorzeichen heben sich auf: $(-q)\,p\,(-q)^* = q\,p\,q^*$. Zu jeder Drehung gehören genau zwei Einheitsquaternionen.`,
          r`Two things are good to know. First, the result is again purely imaginary, so again a point. Second, $q$ and $-q$ describe the same rotation, since the two signs cancel: $(-q)\,p\,(-q)^* = q\,p\,q^*$. Every rotation has exactly two unit quaternions.`,
        ),
      ],
    },
    {
      number: '3.3',
      title: { de: 'Beispiel einer Rotation', en: 'Example of a rotation' },
      blocks: [
        paragraph(
          r`Der Punkt $P(0, 2, 6)$ soll um $60^\circ$ rechtsherum um die z-Achse gedreht werden, also im Uhrzeigersinn, wenn man von oben (von $+z$) auf die xy-Ebene schaut. Nach der Rechte-Hand-Regel ist das eine positive Drehung um die Achse $\hat{\mathbf n} = (0, 0, -1)$, mit $\theta = 60^\circ$.`,
          r`The point $P(0, 2, 6)$ is to be turned $60^\circ$ clockwise about the z axis, clockwise as seen from above (from $+z$) onto the xy plane. By the right-hand rule this is a positive rotation about the axis $\hat{\mathbf n} = (0, 0, -1)$, with $\theta = 60^\circ$.`,
        ),
        paragraph(
          r`Mit dem halben Winkel $30^\circ$ und $\sin 30^\circ = \tfrac12$ ist`,
          r`With the half angle $30^\circ$ and $\sin 30^\circ = \tfrac12$,`,
        ),
        formula(
          r`q = \left[\cos 30^\circ,\; \sin 30^\circ \begin{pmatrix} 0 \\ 0 \\ -1 \end{pmatrix}\right] = \cos 30^\circ - \tfrac12 k, \qquad p = \left[0, \begin{pmatrix} 0 \\ 2 \\ 6 \end{pmatrix}\right] = 2j + 6k`,
        ),
        paragraph(
          r`Man rechnet in zwei Schritten, erst $q\,p$, dann mal $q^* = \cos 30^\circ + \tfrac12 k$. Kurz $c = \cos 30^\circ$. Im ersten Schritt ist $-\tfrac12 k \cdot 2j = -kj = i$ und $-\tfrac12 k \cdot 6k = -3k^2 = 3$:`,
          r`The computation takes two stages, first $q\,p$, then times $q^* = \cos 30^\circ + \tfrac12 k$. Write $c = \cos 30^\circ$. In the first stage $-\tfrac12 k \cdot 2j = -kj = i$ and $-\tfrac12 k \cdot 6k = -3k^2 = 3$:`,
        ),
        formula(
          r`\begin{aligned} q\,p\,q^* &= \bigl(c - \tfrac12 k\bigr)(2j + 6k)\bigl(c + \tfrac12 k\bigr) \\ &= \bigl(3 + i + 2c\,j + 6c\,k\bigr)\bigl(c + \tfrac12 k\bigr) \\ &= (3c - 3c) + i\,(c + c) + j\,\bigl(2c^2 - \tfrac12\bigr) + k\,\bigl(6c^2 + \tfrac32\bigr) \\ &= i \cdot 2c + j\,\bigl(2c^2 - \tfrac12\bigr) + k\,\bigl(6c^2 + \tfrac32\bigr) \end{aligned}`,
        ),
        paragraph(
          r`Mit $c = \tfrac{\sqrt 3}{2}$ und $c^2 = \tfrac34$ wird daraus exakt`,
          r`With $c = \tfrac{\sqrt 3}{2}$ and $c^2 = \tfrac34$ this is exactly`,
        ),
        formula(r`q\,p\,q^* = \sqrt 3\, i + j + 6k, \qquad \mathbf p' = (\sqrt 3, 1, 6)`),
        paragraph(
          r`Dezimal ist $\sqrt 3$ ≈ 1,732; die Angabe 1,73 ist also ein gerundeter Wert. Der Rechner behält $\sqrt 3$ exakt, bis man auf Dezimalzahlen umschaltet.`,
          r`As a decimal $\sqrt 3$ ≈ 1.732, so the value 1.73 is rounded. The calculator keeps $\sqrt 3$ exact until you switch to decimals.`,
        ),
        example(
          r`q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)`,
          {
            de: 'Das Beispiel der Ausarbeitung, so geschrieben wie dort, exakt gerechnet.',
            en: "The paper's example, written as there, computed exactly.",
          },
          { expanded: true },
        ),
        paperCheck('3.3'),
        paragraph(
          r`Drei Proben bestätigen das Ergebnis, alle mit exakten Zahlen:`,
          r`Three checks confirm the result, all with exact numbers:`,
        ),
        list(
          [
            r`Der Realteil ist wieder $0$: Das Ergebnis ist ein Punkt.`,
            r`The real part is $0$ again: the result is a point.`,
          ],
          [
            r`Die Komponente entlang der Drehachse bleibt: $z = 6$ vorher und nachher.`,
            r`The component along the axis is kept: $z = 6$ before and after.`,
          ],
          [
            r`Die Länge bleibt: $\|\mathbf p\|^2 = 0 + 4 + 36 = 40$ und $\|\mathbf p'\|^2 = 3 + 1 + 36 = 40$. Beim Vergleich müssen die Komponenten quadriert werden, $(\sqrt 3)^2 = 3$.`,
            r`The length is kept: $\|\mathbf p\|^2 = 0 + 4 + 36 = 40$ and $\|\mathbf p'\|^2 = 3 + 1 + 36 = 40$. The comparison needs the squares of the components, $(\sqrt 3)^2 = 3$.`,
          ],
        ),
        paragraph(
          r`Auch die Geometrie stimmt: In der xy-Ebene liegt $(0, 2)$ bei $90^\circ$; $60^\circ$ im Uhrzeigersinn führen auf $30^\circ$, also auf $2(\cos 30^\circ, \sin 30^\circ) = (\sqrt 3, 1)$.`,
          r`The geometry agrees too: in the xy plane $(0, 2)$ lies at $90^\circ$; $60^\circ$ clockwise lead to $30^\circ$, that is to $2(\cos 30^\circ, \sin 30^\circ) = (\sqrt 3, 1)$.`,
        ),
        example(r`q = rot((0, 0, -1), 60°); p = 2j + 6k; q · p · q*`, {
          de: 'Dasselbe mit rot(Achse, Winkel): Den halben Winkel bildet der Rechner selbst.',
          en: 'The same with rot(axis, angle): the calculator takes the half angle itself.',
        }),
        scene(
          'rotation',
          { axis: '0,0,-1', angle: '60', point: '0,2,6' },
          {
            de: 'Die Drehung von P(0, 2, 6) um 60° um (0, 0, −1) ansehen.',
            en: 'See P(0, 2, 6) turned 60° about (0, 0, −1).',
          },
        ),
      ],
    },
    {
      number: '3.4',
      title: { de: 'Die Rotationsmatrix', en: 'The rotation matrix' },
      blocks: [
        paragraph(
          r`Zuerst: Wie verkettet man zwei Drehungen? Dreht man erst mit $q_1$ und dann mit $q_2$, so ist`,
          r`First: how are two rotations chained? Rotating first by $q_1$ and then by $q_2$ gives`,
        ),
        formula(
          r`\begin{aligned} q_2\,\bigl(q_1\,p\,q_1^*\bigr)\,q_2^* &= (q_2\,q_1)\,p\,(q_1^*\,q_2^*) \\ &= (q_2\,q_1)\,p\,(q_2\,q_1)^* \\ &= q\,p\,q^* \qquad (q = q_2\,q_1) \end{aligned}`,
        ),
        paragraph(
          r`Der erste Schritt ist nur die Assoziativität; im zweiten steckt die Regel $(q_2\,q_1)^* = q_1^*\,q_2^*$ aus 2.4. Die Verkettung ist also das Produkt, und der rechte Faktor wirkt zuerst.`,
          r`The first step is just associativity; the second uses the rule $(q_2\,q_1)^* = q_1^*\,q_2^*$ from 2.4. Chaining is the product, and the right-hand factor acts first.`,
        ),
        paragraph(
          r`Bei Matrizen hängt die Reihenfolge davon ab, wie man Vektoren schreibt. Mit Spaltenvektoren, $\mathbf v' = R\,\mathbf v$, wie in diesem Rechner, gehört zu „erst $R_1$, dann $R_2$“ die Matrix $R_2\,R_1$, in derselben Reihenfolge wie $q_2\,q_1$. Die Ausarbeitung schreibt $R = R_1 \cdot R_2$; das stimmt für Zeilenvektoren, $\mathbf v' = \mathbf v\,R$, bei denen sich die Reihenfolge umkehrt.`,
          r`For matrices the order depends on how vectors are written. With column vectors, $\mathbf v' = R\,\mathbf v$, as in this calculator, "first $R_1$, then $R_2$" is the matrix $R_2\,R_1$, in the same order as $q_2\,q_1$. The paper writes $R = R_1 \cdot R_2$; that holds for row vectors, $\mathbf v' = \mathbf v\,R$, where the order is reversed.`,
        ),
        paragraph(
          r`Ein Beispiel: erst $90^\circ$ um x, dann $90^\circ$ um z. Das Produkt $\tfrac{1}{\sqrt 2}(1 + k) \cdot \tfrac{1}{\sqrt 2}(1 + i) = \tfrac12 (1 + i + j + k)$ ist nach 3.1 eine Drehung um $120^\circ$ um die Raumdiagonale $(1, 1, 1)$.`,
          r`An example: first $90^\circ$ about x, then $90^\circ$ about z. The product $\tfrac{1}{\sqrt 2}(1 + k) \cdot \tfrac{1}{\sqrt 2}(1 + i) = \tfrac12 (1 + i + j + k)$ is, by 3.1, a rotation by $120^\circ$ about the space diagonal $(1, 1, 1)$.`,
        ),
        example(
          r`q1 = rot((1, 0, 0), 90°); q2 = rot((0, 0, 1), 90°); q2 · q1`,
          {
            de: 'Erst q1, dann q2: das Produkt q2·q1 = (1 + i + j + k)/2.',
            en: 'First q1, then q2: the product q2·q1 = (1 + i + j + k)/2.',
          },
          { expanded: true },
        ),
        paragraph(
          r`Nun die Matrix. Schreibt man $q = [s, (x, y, z)]$ mit $\|q\| = 1$ und rechnet $q\,p\,q^*$ für einen symbolischen Punkt aus, so ist jede Komponente des Ergebnisses linear in den Koordinaten des Punktes. Die Koeffizienten bilden die Rotationsmatrix:`,
          r`Now the matrix. Writing $q = [s, (x, y, z)]$ with $\|q\| = 1$ and working out $q\,p\,q^*$ for a symbolic point, every component of the result is linear in the point's coordinates. The coefficients form the rotation matrix:`,
        ),
        formula(
          r`R(q) = \begin{pmatrix} 1 - 2(y^2 + z^2) & 2(xy - sz) & 2(xz + sy) \\ 2(xy + sz) & 1 - 2(x^2 + z^2) & 2(yz - sx) \\ 2(xz - sy) & 2(yz + sx) & 1 - 2(x^2 + y^2) \end{pmatrix}`,
        ),
        paragraph(
          r`Die Diagonale entsteht zunächst als $s^2 + x^2 - y^2 - z^2$ usw.; mit $s^2 + x^2 + y^2 + z^2 = 1$ wird daraus $1 - 2(y^2 + z^2)$. Die Matrix ist aus quadratischen Ausdrücken in $s, x, y, z$ gebaut und braucht selbst keine Winkelfunktion; Sinus und Kosinus stecken nur in $q$, wenn man es aus Achse und Winkel aufstellt.`,
          r`The diagonal first comes out as $s^2 + x^2 - y^2 - z^2$ and so on; with $s^2 + x^2 + y^2 + z^2 = 1$ it becomes $1 - 2(y^2 + z^2)$. The matrix is built from quadratic expressions in $s, x, y, z$ and needs no trigonometric function itself; sine and cosine only appear in $q$, when it is built from an axis and an angle.`,
        ),
        paperCheck('3.4'),
        example(r`matrix(s + xi + yj + zk)`, {
          de: 'Für ein allgemeines q rechnet der Rechner q·p·q⁻¹, darum steht unter jedem Eintrag ‖q‖² = s² + x² + y² + z²; für eine Einheitsquaternion ist das 1.',
          en: 'For a general q the calculator computes q·p·q⁻¹, so every entry is divided by ‖q‖² = s² + x² + y² + z²; for a unit quaternion that is 1.',
        }),
        paragraph(
          r`Zur Probe mit dem Beispiel aus 3.3: Für $q = \cos 30^\circ - \tfrac12 k$ ist $s = \tfrac{\sqrt 3}{2}$, $z = -\tfrac12$ und $x = y = 0$. Die Matrix hat die Spalten $(\tfrac12, -\tfrac{\sqrt 3}{2}, 0)$, $(\tfrac{\sqrt 3}{2}, \tfrac12, 0)$, $(0, 0, 1)$ und bildet $(0, 2, 6)$ auf $(\sqrt 3, 1, 6)$ ab.`,
          r`As a check with the example of 3.3: for $q = \cos 30^\circ - \tfrac12 k$ we have $s = \tfrac{\sqrt 3}{2}$, $z = -\tfrac12$ and $x = y = 0$. The matrix has the columns $(\tfrac12, -\tfrac{\sqrt 3}{2}, 0)$, $(\tfrac{\sqrt 3}{2}, \tfrac12, 0)$, $(0, 0, 1)$ and maps $(0, 2, 6)$ to $(\sqrt 3, 1, 6)$.`,
        ),
        example(r`matrix(cos(30°) - 0,5k)`, {
          de: 'Die Matrix der Drehung aus 3.3.',
          en: 'The matrix of the rotation in 3.3.',
        }),
        paragraph(
          r`Zum Vergleich die Euler-Winkel. Mit den Drehungen um die Koordinatenachsen`,
          r`For comparison, Euler angles. With the rotations about the coordinate axes`,
        ),
        formula(
          r`R_x(\gamma) = \begin{pmatrix} 1 & 0 & 0 \\ 0 & \cos\gamma & -\sin\gamma \\ 0 & \sin\gamma & \cos\gamma \end{pmatrix},\; R_y(\beta) = \begin{pmatrix} \cos\beta & 0 & \sin\beta \\ 0 & 1 & 0 \\ -\sin\beta & 0 & \cos\beta \end{pmatrix},\; R_z(\alpha) = \begin{pmatrix} \cos\alpha & -\sin\alpha & 0 \\ \sin\alpha & \cos\alpha & 0 \\ 0 & 0 & 1 \end{pmatrix}`,
        ),
        paragraph(
          r`setzt die Ausarbeitung $M = R_x(\gamma)\,R_y(\beta)\,R_z(\alpha)$. Ausmultipliziert:`,
          r`the paper sets $M = R_x(\gamma)\,R_y(\beta)\,R_z(\alpha)$. Multiplied out:`,
        ),
        formula(
          r`M = \begin{pmatrix} \cos\beta\cos\alpha & -\cos\beta\sin\alpha & \sin\beta \\ \sin\gamma\sin\beta\cos\alpha + \cos\gamma\sin\alpha & -\sin\gamma\sin\beta\sin\alpha + \cos\gamma\cos\alpha & -\sin\gamma\cos\beta \\ -\cos\gamma\sin\beta\cos\alpha + \sin\gamma\sin\alpha & \cos\gamma\sin\beta\sin\alpha + \sin\gamma\cos\alpha & \cos\gamma\cos\beta \end{pmatrix}`,
        ),
        paragraph(
          r`Mit Spaltenvektoren ist $M\,\mathbf v = R_x(\gamma)\bigl(R_y(\beta)\bigl(R_z(\alpha)\,\mathbf v\bigr)\bigr)$: zuerst um $z$, dann um $y$, zuletzt um $x$, jeweils um die festen Achsen des Raums. Diese Matrix stimmt in der Ausarbeitung.`,
          r`With column vectors $M\,\mathbf v = R_x(\gamma)\bigl(R_y(\beta)\bigl(R_z(\alpha)\,\mathbf v\bigr)\bigr)$: first about $z$, then about $y$, last about $x$, each about the fixed axes of space. The paper has this matrix right.`,
        ),
        example(r`euler(α, β, γ)`, {
          de: 'Das Produkt Rx(γ)·Ry(β)·Rz(α), symbolisch ausgerechnet.',
          en: 'The product Rx(γ)·Ry(β)·Rz(α), worked out symbolically.',
        }),
        exercise(
          '3-1',
          0,
          [
            r`Die Probe vor jeder Drehung: Ist $q = \cos 30° - \sin 30°\,k$ eine Einheitsquaternion?`,
            r`The check before any rotation: is $q = \cos 30° - \sin 30°\,k$ a unit quaternion?`,
          ],
          'norm(cos(30°) - sin(30°)k)',
          ['= sqrt(cos(30°)^2 + sin(30°)^2)', '= sqrt(1)', '= 1'],
        ),
        exercise(
          '3-2',
          1,
          [
            r`Drehe $p = 2j + 6k$ mit $q = \cos 30° - \sin 30°\,k$: berechne $q\,p\,q^*$ (erst $q\,p$, dann mal $q^*$).`,
            r`Rotate $p = 2j + 6k$ by $q = \cos 30° - \sin 30°\,k$: compute $q\,p\,q^*$ (first $q\,p$, then times $q^*$).`,
          ],
          'q = cos(30°) - sin(30°)k; p = 2j + 6k; q · p · q*',
          [
            '= (cos(30°) - sin(30°)k)(2j + 6k)(cos(30°) + sin(30°)k)',
            '= (3 + i + √3 j + 3√3 k)(√3/2 + 1/2 k)',
            '= √3 i + j + 6k',
          ],
        ),
        exercise(
          '3-3',
          2,
          [
            r`Ein Eintrag der Rotationsmatrix: $r_{12} = 2(xy - sz)$ für $q = \cos 30° - \sin 30°\,k$, also $s = \cos 30°$, $x = y = 0$, $z = -\sin 30°$.`,
            r`One entry of the rotation matrix: $r_{12} = 2(xy - sz)$ for $q = \cos 30° - \sin 30°\,k$, so $s = \cos 30°$, $x = y = 0$, $z = -\sin 30°$.`,
          ],
          '2·(0·0 - cos(30°)·(-sin(30°)))',
          ['= 2·cos(30°)·sin(30°)', '= sin(60°)', '= √3/2'],
        ),
      ],
    },
  ],
};
