// Chapter 2 of the guided path: the algebra of quaternions (paper §2.1–2.6), in our own words.
// Every result below was worked by hand; the examples are recomputed live by the engine.
import { example, exercise, formula, paperCheck, paragraph, scene } from './build';
import type { Chapter } from './types';

const r = String.raw;

export const chapter2: Chapter = {
  number: 2,
  title: { de: 'Mathematische Grundlagen', en: 'Mathematical foundations' },
  summary: {
    de: 'Was eine Quaternion ist und wie man mit ihr rechnet: addieren, multiplizieren, konjugieren, den Betrag bilden und invertieren.',
    en: 'What a quaternion is and how to compute with it: add, multiply, conjugate, take the norm and invert.',
  },
  sections: [
    {
      number: '2.1',
      title: { de: 'Definition und Konstruktion', en: 'Definition and construction' },
      blocks: [
        paragraph(
          r`Eine Quaternion ist ein Quadrupel reeller Zahlen $(s, x, y, z)$, geschrieben mit drei imaginären Einheiten $i$, $j$ und $k$:`,
          r`A quaternion is a quadruple of real numbers $(s, x, y, z)$, written with three imaginary units $i$, $j$ and $k$:`,
        ),
        formula(r`q = s + ix + jy + kz = s + xi + yj + zk`),
        paragraph(
          r`Die Zahl $s$ heißt Realteil (oder Skalarteil), $ix + jy + kz$ der Imaginärteil. Reelle Zahlen vertauschen mit den Einheiten, darum ist es gleich, ob man $ix$ oder $xi$ schreibt.`,
          r`The number $s$ is the real (or scalar) part, $ix + jy + kz$ the imaginary part. Real numbers commute with the units, so $ix$ and $xi$ mean the same.`,
        ),
        paragraph(
          r`Fasst man die drei Koeffizienten des Imaginärteils zu einem Vektor $\mathbf v = (x, y, z)$ zusammen, erhält man die Paarschreibweise. Sie macht sichtbar, dass im Imaginärteil ein gewöhnlicher Vektor des dreidimensionalen Raums steckt:`,
          r`Collecting the three coefficients of the imaginary part into a vector $\mathbf v = (x, y, z)$ gives the pair notation. It shows that the imaginary part is an ordinary vector of three-dimensional space:`,
        ),
        formula(r`q = [s, \mathbf v] = \left[ s, \begin{pmatrix} x \\ y \\ z \end{pmatrix} \right]`),
        paragraph(
          r`Gerechnet wird mit den Regeln, die Hamilton 1843 fand. Jede Einheit quadriert zu $-1$, und das Produkt aller drei in der Reihenfolge $i, j, k$ ist ebenfalls $-1$:`,
          r`The rules of computation are the ones Hamilton found in 1843. Each unit squares to $-1$, and the product of all three in the order $i, j, k$ is $-1$ as well:`,
        ),
        formula(r`i^2 = j^2 = k^2 = ijk = -1`),
        paragraph(
          r`Alle anderen Produkte folgen daraus. Multipliziert man $ijk = -1$ von rechts mit $k$, so wird $ij\,k^2 = -k$, also $-ij = -k$ und $ij = k$. Genauso erhält man $jk = i$ und $ki = j$. In umgekehrter Reihenfolge kehrt sich das Vorzeichen um:`,
          r`All other products follow. Multiplying $ijk = -1$ on the right by $k$ gives $ij\,k^2 = -k$, so $-ij = -k$ and $ij = k$. In the same way $jk = i$ and $ki = j$. In the reverse order the sign flips:`,
        ),
        formula(
          r`\begin{aligned} ij &= k, & jk &= i, & ki &= j, \\ ji &= -k, & kj &= -i, & ik &= -j. \end{aligned}`,
        ),
        paragraph(
          r`Das Hamilton-Dreieck fasst das zusammen: Die Einheiten stehen im Kreis $i \to j \to k \to i$. Ein Produkt zweier verschiedener Einheiten ist die dritte Einheit, positiv, wenn man dem Pfeil folgt, negativ, wenn man gegen ihn läuft.`,
          r`The Hamilton triangle sums this up: the units stand in a circle $i \to j \to k \to i$. The product of two different units is the third one, positive when you follow the arrow, negative when you go against it.`,
        ),
        scene(
          'hamilton',
          { a: 'j', b: 'i' },
          {
            de: 'Im Hamilton-Dreieck zwei Einheiten wählen und sehen, warum j·i = −k ist.',
            en: 'Pick two units in the Hamilton triangle and see why j·i = −k.',
          },
        ),
        paragraph(
          r`Die Multiplikation ist also nicht kommutativ: $ij = k$, aber $ji = -k$. Bis auf diese eine Eigenschaft verhalten sich Quaternionen wie ein Zahlkörper, insbesondere hat jede Quaternion $q \ne 0$ ein Inverses (Abschnitt 2.6). Eine solche Struktur heißt Schiefkörper; man schreibt $\mathbb H$ (nach Hamilton).`,
          r`So multiplication is not commutative: $ij = k$ but $ji = -k$. Apart from this one property quaternions behave like a field; in particular every quaternion $q \ne 0$ has an inverse (section 2.6). Such a structure is called a skew field or division ring, written $\mathbb H$ (after Hamilton).`,
        ),
        example(r`i·j - j·i`, {
          de: 'Der Unterschied zwischen ij und ji ist 2k, nicht 0.',
          en: 'The difference between ij and ji is 2k, not 0.',
        }),
      ],
    },
    {
      number: '2.2',
      title: { de: 'Addition', en: 'Addition' },
      blocks: [
        paragraph(
          r`Addiert wird wie bei Vektoren im $\mathbb R^4$: Komponente für Komponente. In der Paarschreibweise werden Realteile und Vektorteile getrennt addiert:`,
          r`Addition works as for vectors in $\mathbb R^4$: component by component. In pair notation the real parts and the vector parts are added separately:`,
        ),
        formula(r`q + q' = [s, \mathbf v] + [s', \mathbf v'] = [s + s', \mathbf v + \mathbf v']`),
        paragraph(
          r`In der Summenschreibweise sieht man, warum: Man fasst einfach gleiche Einheiten zusammen, $(s + ix + jy + kz) + (s' + ix' + jy' + kz') = (s + s') + i(x + x') + j(y + y') + k(z + z')$. Die Subtraktion geht genauso, $q - q' = [s - s', \mathbf v - \mathbf v']$. Die Addition ist kommutativ und assoziativ.`,
          r`Sum notation shows why: one simply collects equal units, $(s + ix + jy + kz) + (s' + ix' + jy' + kz') = (s + s') + i(x + x') + j(y + y') + k(z + z')$. Subtraction works the same way, $q - q' = [s - s', \mathbf v - \mathbf v']$. Addition is commutative and associative.`,
        ),
        example(
          r`[3, (3, 4, 5)] + [2, (4, 6, 8)]`,
          {
            de: 'Das Beispiel der Ausarbeitung: 3 + 2 = 5 und (3, 4, 5) + (4, 6, 8) = (7, 10, 13).',
            en: "The paper's example: 3 + 2 = 5 and (3, 4, 5) + (4, 6, 8) = (7, 10, 13).",
          },
          { notation: 'bracket', expanded: true },
        ),
        example(
          r`[3, (3, 4, 5)] - [2, (4, 6, 8)]`,
          { de: 'Dieselben Quaternionen subtrahiert.', en: 'The same quaternions subtracted.' },
          { notation: 'bracket' },
        ),
        paperCheck('2.2'),
      ],
    },
    {
      number: '2.3',
      title: { de: 'Multiplikation', en: 'Multiplication' },
      blocks: [
        paragraph(
          r`Zwei Quaternionen multipliziert man, indem man beide als Summen schreibt und jeden Term des ersten Faktors mit jedem Term des zweiten multipliziert: $4 \cdot 4 = 16$ Produkte. Die Produkte der Einheiten werden mit den Hamilton-Regeln ersetzt, dabei muss die Reihenfolge erhalten bleiben. Sortiert nach $1, i, j, k$ ergibt sich:`,
          r`To multiply two quaternions, write both as sums and multiply every term of the first factor by every term of the second: $4 \cdot 4 = 16$ products. The products of units are replaced using Hamilton's rules, keeping their order. Sorted by $1, i, j, k$ this gives:`,
        ),
        formula(
          r`\begin{aligned} q\,q' = {} & (ss' - xx' - yy' - zz') \\ & + i\,(sx' + s'x + yz' - zy') \\ & + j\,(sy' + s'y + zx' - xz') \\ & + k\,(sz' + s'z + xy' - yx') \end{aligned}`,
        ),
        paragraph(
          r`Die Terme gehören zu zwei bekannten Vektorprodukten: $xx' + yy' + zz'$ ist das Skalarprodukt $\mathbf v \cdot \mathbf v'$, und die Differenzen $yz' - zy'$, $zx' - xz'$, $xy' - yx'$ sind die Komponenten des Kreuzprodukts $\mathbf v \times \mathbf v'$. Damit lautet das Produkt kompakt:`,
          r`The terms belong to two familiar vector products: $xx' + yy' + zz'$ is the dot product $\mathbf v \cdot \mathbf v'$, and the differences $yz' - zy'$, $zx' - xz'$, $xy' - yx'$ are the components of the cross product $\mathbf v \times \mathbf v'$. So the product reads, compactly:`,
        ),
        formula(
          r`q\,q' = [\,ss' - \mathbf v \cdot \mathbf v',\; \mathbf v \times \mathbf v' + s\,\mathbf v' + s'\,\mathbf v\,]`,
        ),
        paragraph(
          r`Im Beispiel der Ausarbeitung ist $q = 1 + j + k = [1, (0, 1, 1)]$ und $q' = 1 + i = [1, (1, 0, 0)]$. Ausmultipliziert: $(1 + j + k)(1 + i) = 1 + i + j + ji + k + ki = 1 + i + j - k + k + j = 1 + i + 2j$. Mit der Formel: Realteil $1 \cdot 1 - 0 = 1$, Vektorteil $(0, 1, -1) + (1, 0, 0) + (0, 1, 1) = (1, 2, 0)$.`,
          r`In the paper's example $q = 1 + j + k = [1, (0, 1, 1)]$ and $q' = 1 + i = [1, (1, 0, 0)]$. Multiplied out: $(1 + j + k)(1 + i) = 1 + i + j + ji + k + ki = 1 + i + j - k + k + j = 1 + i + 2j$. With the formula: real part $1 \cdot 1 - 0 = 1$, vector part $(0, 1, -1) + (1, 0, 0) + (0, 1, 1) = (1, 2, 0)$.`,
        ),
        example(
          r`(1 + 0i + j + k)(1 + i + 0j + 0k)`,
          {
            de: 'Alle 16 Produkte, die Hamilton-Regeln, das Zusammenfassen: Ergebnis 1 + i + 2j.',
            en: 'All 16 products, the Hamilton rules, collecting terms: the result is 1 + i + 2j.',
          },
          { expanded: true },
        ),
        paperCheck('2.3'),
        paragraph(
          r`Vertauscht man die Faktoren, ändert sich nur das Kreuzprodukt, und zwar im Vorzeichen, denn $\mathbf v' \times \mathbf v = -\,\mathbf v \times \mathbf v'$. Deshalb ist $q\,q' - q'\,q = 2\,(\mathbf v \times \mathbf v')$: Zwei Quaternionen vertauschen genau dann, wenn ihre Vektorteile parallel sind. Hier ist $(1 + i)(1 + j + k) = 1 + i + 2k$.`,
          r`Swapping the factors changes only the cross product, and only its sign, because $\mathbf v' \times \mathbf v = -\,\mathbf v \times \mathbf v'$. Hence $q\,q' - q'\,q = 2\,(\mathbf v \times \mathbf v')$: two quaternions commute exactly when their vector parts are parallel. Here $(1 + i)(1 + j + k) = 1 + i + 2k$.`,
        ),
        example(r`(1 + i)(1 + j + k)`, {
          de: 'Dieselben Faktoren in umgekehrter Reihenfolge: 1 + i + 2k statt 1 + i + 2j.',
          en: 'The same factors in the other order: 1 + i + 2k instead of 1 + i + 2j.',
        }),
        paragraph(
          r`Ein Sonderfall wird in Kapitel 3 wichtig: Für zwei rein imaginäre Quaternionen ($s = s' = 0$) ist $[0, \mathbf v]\,[0, \mathbf v'] = [-\mathbf v \cdot \mathbf v', \mathbf v \times \mathbf v']$. Das Quaternionenprodukt enthält Skalar- und Kreuzprodukt zugleich.`,
          r`One special case matters in chapter 3: for two purely imaginary quaternions ($s = s' = 0$), $[0, \mathbf v]\,[0, \mathbf v'] = [-\mathbf v \cdot \mathbf v', \mathbf v \times \mathbf v']$. The quaternion product holds the dot and the cross product at once.`,
        ),
        example(r`(a + bi + cj + dk)(e + fi + gj + hk)`, {
          de: 'Das Produkt ganz symbolisch: die Formel oben, Term für Term.',
          en: 'The product fully symbolic: the formula above, term by term.',
        }),
      ],
    },
    {
      number: '2.4',
      title: { de: 'Konjugation', en: 'Conjugation' },
      blocks: [
        paragraph(
          r`Wie bei komplexen Zahlen kehrt die Konjugation das Vorzeichen des Imaginärteils um; der Realteil bleibt:`,
          r`As with complex numbers, conjugation flips the sign of the imaginary part and keeps the real part:`,
        ),
        formula(r`q^* = [s, -\mathbf v] = s - ix - jy - kz`),
        example(
          r`conj([1, (2, 3, 4)])`,
          {
            de: 'Das Beispiel der Ausarbeitung: [1, (2, 3, 4)]* = [1, (−2, −3, −4)].',
            en: "The paper's example: [1, (2, 3, 4)]* = [1, (−2, −3, −4)].",
          },
          { notation: 'bracket' },
        ),
        paperCheck('2.4'),
        paragraph(
          r`Drei Eigenschaften braucht man später. Zweimal konjugieren gibt $q$ zurück, $(q^*)^* = q$. Das Produkt einer Quaternion mit ihrer Konjugierten ist reell, nämlich die Summe der Quadrate: $q\,q^* = q^*\,q = s^2 + x^2 + y^2 + z^2$ (im Vektorteil heben sich $s\,\mathbf v$ und $-s\,\mathbf v$ auf, und $\mathbf v \times \mathbf v = 0$). Und die Konjugierte eines Produkts ist das Produkt der Konjugierten in umgekehrter Reihenfolge:`,
          r`Three properties are needed later. Conjugating twice gives $q$ back, $(q^*)^* = q$. The product of a quaternion with its conjugate is real, namely the sum of squares: $q\,q^* = q^*\,q = s^2 + x^2 + y^2 + z^2$ (in the vector part $s\,\mathbf v$ and $-s\,\mathbf v$ cancel, and $\mathbf v \times \mathbf v = 0$). And the conjugate of a product is the product of the conjugates in the reverse order:`,
        ),
        formula(r`(q\,q')^* = q'^*\, q^*`),
        example(r`[1, (2, 3, 4)] · conj([1, (2, 3, 4)])`, {
          de: 'q·q* ist reell: 1 + 4 + 9 + 16 = 30.',
          en: 'q·q* is real: 1 + 4 + 9 + 16 = 30.',
        }),
      ],
    },
    {
      number: '2.5',
      title: { de: 'Betrag', en: 'Norm' },
      blocks: [
        paragraph(
          r`Der Betrag (die Norm) einer Quaternion ist ihre euklidische Länge als Vektor im $\mathbb R^4$. Nach Abschnitt 2.4 ist er zugleich die Wurzel aus $q\,q^*$:`,
          r`The norm (absolute value) of a quaternion is its Euclidean length as a vector in $\mathbb R^4$. By section 2.4 it is also the square root of $q\,q^*$:`,
        ),
        formula(r`\|q\| = \sqrt{s^2 + x^2 + y^2 + z^2} = \sqrt{q\,q^*}`),
        paperCheck('2.5'),
        example(r`norm([1, (2, 3, 4)])`, {
          de: '‖[1, (2, 3, 4)]‖ = √30.',
          en: '‖[1, (2, 3, 4)]‖ = √30.',
        }),
        paragraph(
          r`Eine Quaternion mit $\|q\| = 1$ heißt Einheitsquaternion. Sie sind es, die in Kapitel 3 Drehungen beschreiben. Der Betrag ist multiplikativ, $\|q\,q'\| = \|q\|\,\|q'\|$; insbesondere ist das Produkt zweier Einheitsquaternionen wieder eine. Im Beispiel aus 2.3: $\|1 + j + k\| = \sqrt 3$, $\|1 + i\| = \sqrt 2$ und $\|1 + i + 2j\| = \sqrt 6$.`,
          r`A quaternion with $\|q\| = 1$ is a unit quaternion. These are the ones that describe rotations in chapter 3. The norm is multiplicative, $\|q\,q'\| = \|q\|\,\|q'\|$; in particular the product of two unit quaternions is again one. In the example of 2.3: $\|1 + j + k\| = \sqrt 3$, $\|1 + i\| = \sqrt 2$ and $\|1 + i + 2j\| = \sqrt 6$.`,
        ),
        example(r`norm((1 + j + k)(1 + i))`, {
          de: 'Der Betrag des Produkts: √6 = √3 · √2.',
          en: 'The norm of the product: √6 = √3 · √2.',
        }),
        example(r`norm(cos(30°) - 0,5k)`, {
          de: 'Die Quaternion aus Abschnitt 3.3 ist eine Einheitsquaternion: 3/4 + 1/4 = 1.',
          en: 'The quaternion of section 3.3 is a unit quaternion: 3/4 + 1/4 = 1.',
        }),
      ],
    },
    {
      number: '2.6',
      title: { de: 'Inverse', en: 'Inverse' },
      blocks: [
        paragraph(
          r`Weil $q\,q^* = \|q\|^2$ eine reelle Zahl ist, muss man nur noch durch sie teilen: Für jedes $q \ne 0$ ist`,
          r`Because $q\,q^* = \|q\|^2$ is a real number, one only has to divide by it: for every $q \ne 0$ the inverse is`,
        ),
        formula(r`q^{-1} = \frac{q^*}{\|q\|^2}, \qquad q\,q^{-1} = q^{-1}\,q = 1`),
        paragraph(
          r`Für eine Einheitsquaternion ist $\|q\| = 1$, das Inverse ist dann einfach die Konjugierte, $q^{-1} = q^*$. Das macht Drehungen in Kapitel 3 billig: Invertieren heißt nur, drei Vorzeichen umzudrehen.`,
          r`For a unit quaternion $\|q\| = 1$, and the inverse is simply the conjugate, $q^{-1} = q^*$. This is what makes rotations in chapter 3 cheap: inverting means flipping three signs.`,
        ),
        example(r`inv(1 + j + k)`, {
          de: '(1 + j + k)⁻¹ = (1 − j − k)/3, denn ‖1 + j + k‖² = 3.',
          en: '(1 + j + k)⁻¹ = (1 − j − k)/3, because ‖1 + j + k‖² = 3.',
        }),
        example(
          r`(1 + j + k) · inv(1 + j + k)`,
          {
            de: 'Die Probe: q·q⁻¹ = 1.',
            en: 'The check: q·q⁻¹ = 1.',
          },
          { expanded: true },
        ),
        paragraph(
          r`Im Schiefkörper gibt es keinen Bruchstrich zwischen Quaternionen: $q'\,q^{-1}$ und $q^{-1}\,q'$ sind im Allgemeinen verschieden. Beim Invertieren eines Produkts kehrt sich, wie beim Konjugieren, die Reihenfolge um: $(q\,q')^{-1} = q'^{-1}\,q^{-1}$.`,
          r`In a skew field there is no fraction bar between quaternions: $q'\,q^{-1}$ and $q^{-1}\,q'$ differ in general. Inverting a product reverses the order, as conjugating does: $(q\,q')^{-1} = q'^{-1}\,q^{-1}$.`,
        ),
        paperCheck('2.6'),
        exercise(
          '2-1',
          0,
          [
            r`Multipliziere $(1 + 2i)(3 - j)$ aus; achte auf die Reihenfolge in $i\,j$.`,
            r`Multiply out $(1 + 2i)(3 - j)$; mind the order in $i\,j$.`,
          ],
          '(1 + 2i)(3 - j)',
          ['= 3 - j + 6i - 2ij', '= 3 + 6i - j - 2k'],
        ),
        exercise(
          '2-2',
          1,
          [
            r`Berechne $q\,q^*$ für $q = 1 + i + j + k$: das Quadrat der Norm.`,
            r`Compute $q\,q^*$ for $q = 1 + i + j + k$: the square of the norm.`,
          ],
          '(1 + i + j + k) · conj(1 + i + j + k)',
          ['= (1 + i + j + k)(1 - i - j - k)', '= 1^2 + 1^2 + 1^2 + 1^2', '= 4'],
        ),
        exercise(
          '2-3',
          2,
          [
            r`Bestimme die Inverse $q^{-1} = q^*/\|q\|^2$ von $q = 1 + i + j + k$.`,
            r`Find the inverse $q^{-1} = q^*/\|q\|^2$ of $q = 1 + i + j + k$.`,
          ],
          'inv(1 + i + j + k)',
          [
            '= conj(1 + i + j + k) / norm(1 + i + j + k)^2',
            '= (1 - i - j - k)/4',
            '= 1/4 - 1/4 i - 1/4 j - 1/4 k',
          ],
        ),
      ],
    },
  ],
};
