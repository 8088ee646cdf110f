// Every worked example and formula of the paper (§2.2 to §3.4) as a claim: what the paper prints,
// what the engine computes, and whether they agree. The verdict is computed, never written down:
// the printed value is parsed by our own parser and evaluated, the engine's value comes from
// calculate(), and `ok` is exact equality of the two values (component by component, with
// sin²u + cos²u = 1 applied). Rounded numbers are therefore not ok: the paper's 1,73 is not √3; the
// note says when a printed number agrees with the exact value after rounding to the printed digits.
import type { Scalar } from '../algebra';
import {
  ZERO,
  isZero,
  simplifyTrig,
  sub,
  toDecimal,
  toNumber,
  toText,
  toDegreesIfNice,
  rational,
} from '../algebra';
import type { Bilingual } from '../i18n/lang';
import type { Value } from '../symbolic';
import { calculate, polarParts, toQuat, valueComponents, valueToText } from '../symbolic';

export interface PaperClaim {
  readonly section: string;
  /** what the paper claims */
  readonly claim: Bilingual;
  /** what the paper prints (close to verbatim) */
  readonly printed: string;
  /** the engine's result, as plain text, computed when the claims are built */
  readonly computed: string;
  readonly ok: boolean;
  readonly note: Bilingual;
}

/** The value of an input, or null when it does not evaluate (which makes a claim fail visibly). */
function valueOf(input: string): Value | null {
  const c = calculate(input);
  return c.ok ? c.value : null;
}

function text(v: Value | null): string {
  return v === null ? '—' : valueToText(v, toText);
}

/** Components in a common frame: a scalar is [s, 0, 0, 0], a vector [0, v], a matrix row by row. */
function frame(v: Value): readonly Scalar[] {
  if (v.kind === 'matrix') return valueComponents(v);
  const q = toQuat(v)!;
  return [q.s, q.x, q.y, q.z];
}

/** Exact equality of two values (with the Pythagorean identity for trig atoms). */
export function sameValue(a: Value | null, b: Value | null): boolean {
  if (a === null || b === null) return false;
  if ((a.kind === 'matrix') !== (b.kind === 'matrix')) return false;
  const ca = frame(a);
  const cb = frame(b);
  return ca.length === cb.length && ca.every((x, n) => isZero(simplifyTrig(sub(x, cb[n]!))));
}

/** Do the printed decimals agree with the exact values rounded to as many digits as printed? */
function agreesWhenRounded(exact: Value | null, printed: Value | null, digits: number): boolean {
  if (exact === null || printed === null) return false;
  const a = frame(exact);
  const b = frame(printed);
  return a.length === b.length && a.every((x, n) => toDecimal(x, digits) === toDecimal(b[n]!, digits));
}

interface Comparison {
  readonly section: string;
  readonly claim: Bilingual;
  readonly printed: string;
  /** the printed value in our language */
  readonly printedInput: string;
  /** what the engine computes for the same thing */
  readonly engineInput: string;
  readonly note: (ok: boolean, engine: Value | null, printed: Value | null) => Bilingual;
}

function compare(c: Comparison): PaperClaim {
  const engine = valueOf(c.engineInput);
  const printed = valueOf(c.printedInput);
  const ok = sameValue(engine, printed);
  return {
    section: c.section,
    claim: c.claim,
    printed: c.printed,
    computed: text(engine),
    ok,
    note: c.note(ok, engine, printed),
  };
}

const RIGHT: Bilingual = { de: 'Nachgerechnet: stimmt.', en: 'Recomputed: right.' };
const right =
  (extra?: Bilingual) =>
  (ok: boolean): Bilingual =>
    ok ? (extra ?? RIGHT) : { de: 'Nachgerechnet: weicht ab.', en: 'Recomputed: differs.' };
const wrong =
  (why: Bilingual) =>
  (ok: boolean): Bilingual =>
    ok ? { de: `Entgegen der Erwartung stimmt es. ${why.de}`, en: `Unexpectedly right. ${why.en}` } : why;

/** A unit quaternion with no zero component (2² + 4² + 5² + 6² = 81 = 9²), to test the matrix entries. */
const TEST_Q = { s: '2/9', x: '4/9', y: '5/9', z: '6/9' };
const TEST_Q_INPUT = `[${TEST_Q.s}, (${TEST_Q.x}, ${TEST_Q.y}, ${TEST_Q.z})]`;
const TEST_Q_BINDINGS = `s = ${TEST_Q.s}; x = ${TEST_Q.x}; y = ${TEST_Q.y}; z = ${TEST_Q.z}`;

/** The paper's rotation matrix (§3.4) as printed, entry by entry (row 1, column 3 is the misprint). */
const PRINTED_ROTATION_MATRIX: readonly (readonly string[])[] = [
  ['1 - 2(y^2 + z^2)', '2(xy - sz)', 's(xz - sy)'],
  ['2(xy + sz)', '1 - 2(x^2 + z^2)', '2(yz - sx)'],
  ['2(xz - sy)', '2(yz + sx)', '1 - 2(x^2 + y^2)'],
];

/** The paper's Euler matrix M = Rx(γ)·Ry(β)·Rz(α) (§3.4) as printed. */
const PRINTED_EULER_MATRIX: readonly (readonly string[])[] = [
  ['cos β cos α', '-cos β sin α', 'sin β'],
  ['sin γ sin β cos α + cos γ sin α', '-sin γ sin β sin α + cos γ cos α', '-sin γ cos β'],
  ['-cos γ sin β cos α + sin γ sin α', 'cos γ sin β sin α + sin γ cos α', 'cos γ cos β'],
];

function matrixClaim(
  section: string,
  claim: Bilingual,
  printed: string,
  entries: readonly (readonly string[])[],
  bindings: string,
  engineInput: string,
  note: (ok: boolean, bad: string[]) => Bilingual,
): PaperClaim {
  const engine = valueOf(engineInput);
  const bad: string[] = [];
  entries.forEach((row, r) =>
    row.forEach((entry, c) => {
      const printedValue = valueOf(bindings === '' ? entry : `${bindings}; ${entry}`);
      const exact = engine?.kind === 'matrix' ? engine.rows[r]?.[c] : undefined;
      const same =
        printedValue !== null &&
        exact !== undefined &&
        printedValue.kind === 'scalar' &&
        isZero(simplifyTrig(sub(printedValue.value, exact)));
      if (!same) bad.push(`(${r + 1}, ${c + 1})`);
    }),
  );
  const ok = engine !== null && bad.length === 0;
  return { section, claim, printed, computed: text(engine), ok, note: note(ok, bad) };
}

function polarClaim(): PaperClaim {
  // a counter-example: the paper's own q = cos 30° − 0,5k, with ‖q‖ and θ computed by the engine
  const input = 'cos(30°) - 0,5k';
  const q = valueOf(input);
  const quat = q === null ? null : toQuat(q);
  const parts = quat === null ? null : polarParts(quat, { start: 0, end: 0 });
  const degrees = parts === null ? null : toDegreesIfNice(parts.angle);
  const theta = degrees === null ? '0' : `${rational.toString(degrees)}°`;
  const norm = parts === null ? '1' : `(${toText(parts.norm)})`;
  const printedForm = valueOf(
    `${norm.replace('√', 'sqrt')}*(cos(${theta}) + i sin(${theta}) + j sin(${theta}) + k sin(${theta}))`,
  );
  const ok = sameValue(q, printedForm);
  return {
    section: '3.1',
    claim: {
      de: 'Polarform q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)',
      en: 'Polar form q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)',
    },
    printed: 'q = ‖q‖ · (cos(θ) + i · sin(θ) + j · sin(θ) + k · sin(θ))',
    computed: `q = ${text(q)}: ‖q‖ = ${parts === null ? '—' : toText(parts.norm)}, θ = ${theta}, n̂ = ${parts?.axis ? `(${parts.axis.map((c) => toText(c)).join(', ')})` : '—'}; ‖q‖(cos θ + i sin θ + j sin θ + k sin θ) = ${text(printedForm)}`,
    ok,
    note: ok
      ? RIGHT
      : {
          de: `Falsch: jeder Imaginärteil bekäme sin θ, die Achse fehlt. Gegenbeispiel q = cos 30° − 0,5k (‖q‖ = 1, θ = ${theta}): die gedruckte Form ergibt ${text(printedForm)} ≠ q. Richtig ist q = ‖q‖(cos θ + n̂ sin θ) mit einem Einheitsvektor n̂, hier n̂ = (0, 0, −1).`,
          en: `Wrong: every imaginary part would get sin θ and the axis is missing. Counter-example q = cos 30° − 0.5k (‖q‖ = 1, θ = ${theta}): the printed form gives ${text(printedForm)} ≠ q. Right is q = ‖q‖(cos θ + n̂ sin θ) with a unit vector n̂, here n̂ = (0, 0, −1).`,
        },
  };
}

const ROTATION = 'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)';

function buildClaims(): PaperClaim[] {
  const claims: PaperClaim[] = [
    compare({
      section: '2.2',
      claim: { de: 'Beispiel der Addition', en: 'Example of the addition' },
      printed: '[3, (3, 4, 5)] + [2, (4, 6, 8)] = [5, (7, 10, 13)]',
      printedInput: '[5, (7, 10, 13)]',
      engineInput: '[3, (3, 4, 5)] + [2, (4, 6, 8)]',
      note: right(),
    }),
    compare({
      section: '2.2',
      claim: { de: 'Subtraktion: q − q′ = [s − s′, v − v′]', en: 'Subtraction: q − q′ = [s − s′, v − v′]' },
      printed: "q - q' = [s, v] - [s', v'] = [s - s', v - v']",
      printedInput: "[s - s', (x - x', y - y', z - z')]",
      engineInput: "[s, (x, y, z)] - [s', (x', y', z')]",
      note: right(),
    }),
    compare({
      section: '2.3',
      claim: {
        de: 'Formel der Multiplikation (ausmultipliziert)',
        en: 'Formula of the multiplication (expanded)',
      },
      printed:
        "q · q' = s·s' - (xx' + yy' + zz') + i(sx' + s'x + yz' - zy') + j(sy' + s'y + zx' - xz') + k(sz' + s'z + xy' - yx')",
      printedInput:
        "s s' - (x x' + y y' + z z') + i(s x' + s' x + y z' - z y') + j(s y' + s' y + z x' - x z') + k(s z' + s' z + x y' - y x')",
      engineInput: "(s + i x + j y + k z)(s' + i x' + j y' + k z')",
      note: right(),
    }),
    compare({
      section: '2.3',
      claim: {
        de: "Formel q·q' = [ss' − v·v', v × v' + s v' + s' v]",
        en: "Formula q·q' = [ss' − v·v', v × v' + s v' + s' v]",
      },
      printed: "q · q' = [s · s' - v · v', v × v' + s · v' + s' · v]",
      printedInput: "v = (x, y, z); w = (x', y', z'); [s s' - dot(v, w), cross(v, w) + s w + s' v]",
      engineInput: "[s, (x, y, z)] * [s', (x', y', z')]",
      note: right(),
    }),
    compare({
      section: '2.3',
      claim: { de: 'Beispiel der Multiplikation', en: 'Example of the multiplication' },
      printed: '[1, (0, 1, 1)] · [1, (1, 0, 0)] = … = 1 + i + j = [1, (1, 1, 0)]',
      printedInput: '1 + i + j',
      engineInput: '[1, (0, 1, 1)] * [1, (1, 0, 0)]',
      note: wrong({
        de: 'Falsch: die zweite Zeile 1 + i + j·i + k·i lässt die Produkte j·1 und k·1 weg. Mit allen 16 Produkten: 1 + i + j − k + k + j = 1 + i + 2j = [1, (1, 2, 0)].',
        en: 'Wrong: the second line 1 + i + j·i + k·i drops the products j·1 and k·1. With all 16 products: 1 + i + j − k + k + j = 1 + i + 2j = [1, (1, 2, 0)].',
      }),
    }),
    compare({
      section: '2.4',
      claim: { de: 'Beispiel der Konjugation', en: 'Example of the conjugate' },
      printed: 'q = [1, (2, 3, 4)], q* = [s, -v] = [1, (-2, -3, -4)]',
      printedInput: '[1, (-2, -3, -4)]',
      engineInput: 'conj([1, (2, 3, 4)])',
      note: right(),
    }),
    compare({
      section: '2.5',
      claim: { de: 'Betrag ‖q‖ = √(s² + x² + y² + z²)', en: 'Norm ‖q‖ = √(s² + x² + y² + z²)' },
      printed: '‖q‖ = √(s² + x² + y² + z²)',
      printedInput: 'sqrt(s^2 + x^2 + y^2 + z^2)',
      engineInput: 'norm([s, (x, y, z)])',
      note: right(),
    }),
    inverseClaim(),
    compare({
      section: '2.6',
      claim: { de: 'Für Einheitsquaternionen q⁻¹ = q*', en: 'For unit quaternions q⁻¹ = q*' },
      printed: 'q^-1 = q*',
      printedInput: 'conj(cos(30°) - 0,5k)',
      engineInput: 'inv(cos(30°) - 0,5k)',
      note: right({
        de: 'Nachgerechnet am Einheitsquaternion cos 30° − 0,5k: stimmt.',
        en: 'Recomputed on the unit quaternion cos 30° − 0.5k: right.',
      }),
    }),
    polarClaim(),
    compare({
      section: '3.1',
      claim: { de: 'Einheitsform q = [cos θ, n̂ sin θ]', en: 'Unit form q = [cos θ, n̂ sin θ]' },
      printed: 'q = [cos(θ), n · sin(θ)]',
      printedInput: '[cos(30°), sin(30°)*(0, 0, -1)]',
      engineInput: 'cos(30°) - 0,5k',
      note: right({
        de: 'Nachgerechnet an q = cos 30° − 0,5k (θ = 30°, n̂ = (0, 0, −1)): stimmt.',
        en: 'Recomputed on q = cos 30° − 0.5k (θ = 30°, n̂ = (0, 0, −1)): right.',
      }),
    }),
    compare({
      section: '3.3',
      claim: {
        de: 'Quaternion der Drehung um 60° um (0, 0, −1)',
        en: 'Quaternion of the rotation by 60° about (0, 0, −1)',
      },
      printed: 'q = [cos(30°), (0, 0, -1)]',
      printedInput: '[cos(30°), (0, 0, -1)]',
      engineInput: 'rot((0, 0, -1), 60°)',
      note: wrong({
        de: 'Falsch: dem Vektorteil fehlt der Faktor sin 30°; so wäre ‖q‖ = √(3/4 + 1) ≠ 1. Richtig: q = [cos 30°, sin 30°·(0, 0, −1)] = cos 30° − 0,5k, wie die zweite Form des Papiers.',
        en: "Wrong: the vector part lacks the factor sin 30°; then ‖q‖ = √(3/4 + 1) ≠ 1. Right: q = [cos 30°, sin 30°·(0, 0, −1)] = cos 30° − 0.5k, as in the paper's second form.",
      }),
    }),
    compare({
      section: '3.3',
      claim: { de: 'Zweite Form von q', en: 'Second form of q' },
      printed: 'q = [cos(30°) - 0,5k]',
      printedInput: 'cos(30°) - 0.5k',
      engineInput: 'rot((0, 0, -1), 60°)',
      note: right(),
    }),
    compare({
      section: '3.3',
      claim: { de: 'Zweite Zeile der Rechnung (q·p)', en: 'Second line of the working (q·p)' },
      printed: '(cos(30°) + 6k · cos(30°) - 0,5k · 2j - 0,5k · 6k)',
      printedInput: 'cos(30°) + 6k*cos(30°) - 0.5k*2j - 0.5k*6k',
      engineInput: '(cos(30°) - 0,5k)*(2j + 6k)',
      note: wrong({
        de: 'Falsch: statt cos 30° muss 2j·cos 30° stehen (cos 30° · 2j); die dritte Zeile hat es wieder.',
        en: 'Wrong: instead of cos 30° it must read 2j·cos 30° (cos 30° · 2j); the third line has it again.',
      }),
    }),
    compare({
      section: '3.3',
      claim: { de: 'Dritte Zeile der Rechnung (q·p)', en: 'Third line of the working (q·p)' },
      printed: '(2j · cos(30°) + 6k · cos(30°) + i + 3)',
      printedInput: '2j*cos(30°) + 6k*cos(30°) + i + 3',
      engineInput: '(cos(30°) - 0,5k)*(2j + 6k)',
      note: right(),
    }),
    compare({
      section: '3.3',
      claim: { de: 'Vorletzte Zeile der Rechnung', en: 'Last but one line of the working' },
      printed: 'i · (2 cos(30°)) + j · (2 cos²(30°) - 0,5) + k · (6 cos²(30°) + 1,5)',
      printedInput: 'i*(2cos(30°)) + j*(2cos²(30°) - 0.5) + k*(6cos²(30°) + 1.5)',
      engineInput: ROTATION,
      note: right({
        de: 'Stimmt, obwohl die Zeilen davor das Produkt verstümmeln (ein verirrtes „i ·(“, „i·0,5k“).',
        en: 'Right, although the lines before garble the product (a stray "i ·(", "i·0.5k").',
      }),
    }),
    roundedResultClaim(),
    compare({
      section: '3.3',
      claim: { de: 'Probe: Länge von p', en: 'Check: length of p' },
      printed: '‖p‖ = √(0 + 4 + 36) = √40',
      printedInput: 'sqrt(40)',
      engineInput: 'norm(2j + 6k)',
      note: right(),
    }),
    compare({
      section: '3.3',
      claim: { de: 'Probe: Länge des gedrehten Punkts', en: 'Check: length of the rotated point' },
      printed: '‖p_neu‖ = √40 = √(1,73 + 1 + 6)',
      printedInput: 'sqrt(1.73 + 1 + 6)',
      engineInput: 'norm((cos(30°) - 0,5k)*(2j + 6k)*(cos(30°) + 0,5k))',
      note: wrong({
        de: 'Falsch: die Quadrate fehlen. Richtig: √(√3² + 1² + 6²) = √(3 + 1 + 36) = √40.',
        en: 'Wrong: the squares are missing. Right: √(√3² + 1² + 6²) = √(3 + 1 + 36) = √40.',
      }),
    }),
    compositionClaim(),
    compare({
      section: '3.4',
      claim: { de: 'Beweis der Verkettung, zweite Zeile', en: 'Proof of the composition, second line' },
      printed: '= (q2 · q1) · (q2 · q1)*',
      printedInput: 'q_1 = rot(i, 90°); q_2 = rot(k, 90°); (q_2*q_1)*conj(q_2*q_1)',
      engineInput: 'q_1 = rot(i, 90°); q_2 = rot(k, 90°); p = i + 2j + 3k; q_2*(q_1*p*conj(q_1))*conj(q_2)',
      note: wrong({
        de: 'Falsch: in der zweiten Zeile fehlt p; richtig (q₂·q₁)·p·(q₂·q₁)*, mit (q₁*·q₂*) = (q₂·q₁)*. Nachgerechnet mit q₁ = rot(i, 90°), q₂ = rot(k, 90°), p = i + 2j + 3k.',
        en: 'Wrong: the second line drops p; right is (q₂·q₁)·p·(q₂·q₁)*, using (q₁*·q₂*) = (q₂·q₁)*. Recomputed with q₁ = rot(i, 90°), q₂ = rot(k, 90°), p = i + 2j + 3k.',
      }),
    }),
    matrixClaim(
      '3.4',
      { de: 'Rotationsmatrix eines Quaternions', en: 'Rotation matrix of a quaternion' },
      '(1 - 2(y² + z²), 2(xy - sz), s(xz - sy); 2(xy + sz), 1 - 2(x² + z²), 2(yz - sx); 2(xz - sy), 2(yz + sx), 1 - 2(x² + y²))',
      PRINTED_ROTATION_MATRIX,
      TEST_Q_BINDINGS,
      `matrix(${TEST_Q_INPUT})`,
      (ok, bad) =>
        ok
          ? RIGHT
          : {
              de: `Abweichung in Eintrag ${bad.join(', ')} (nachgerechnet am Einheitsquaternion [2/9, (4/9, 5/9, 6/9)]): gedruckt s(xz − sy), richtig 2(xz + sy). Die übrigen Einträge stimmen.`,
              en: `Differs in entry ${bad.join(', ')} (recomputed on the unit quaternion [2/9, (4/9, 5/9, 6/9)]): printed s(xz − sy), right 2(xz + sy). The other entries are right.`,
            },
    ),
    matrixClaim(
      '3.4',
      { de: 'Euler-Matrix M = Rx(γ)·Ry(β)·Rz(α)', en: 'Euler matrix M = Rx(γ)·Ry(β)·Rz(α)' },
      PRINTED_EULER_MATRIX.map((row) => row.join(', ')).join('; '),
      PRINTED_EULER_MATRIX,
      '',
      'euler(α, β, γ)',
      (ok, bad) =>
        ok
          ? {
              de: 'Nachgerechnet als Produkt Rx(γ)·Ry(β)·Rz(α): stimmt. Für Spaltenvektoren wirkt zuerst Rz(α), dann Ry(β), dann Rx(γ), wie das Papier sagt.',
              en: 'Recomputed as the product Rx(γ)·Ry(β)·Rz(α): right. For column vectors Rz(α) acts first, then Ry(β), then Rx(γ), as the paper says.',
            }
          : { de: `Abweichung in ${bad.join(', ')}.`, en: `Differs in ${bad.join(', ')}.` },
    ),
  ];
  return claims;
}

function inverseClaim(): PaperClaim {
  const symbolic = compare({
    section: '2.6',
    claim: { de: 'Inverse q⁻¹ = q*/‖q‖²', en: 'Inverse q⁻¹ = q*/‖q‖²' },
    printed: 'q^-1 = q* / ‖q‖²',
    printedInput: 'conj([s, (x, y, z)]) / (s^2 + x^2 + y^2 + z^2)',
    engineInput: 'inv([s, (x, y, z)])',
    note: right(),
  });
  // the defining check q·q⁻¹ = 1, computed for the general q
  const product = valueOf('q = [s, (x, y, z)]; q * (conj(q) / (s^2 + x^2 + y^2 + z^2))');
  const one = valueOf('1');
  const checked = sameValue(product, one);
  return {
    ...symbolic,
    computed: `${symbolic.computed}; q·q⁻¹ = ${text(product)}`,
    ok: symbolic.ok && checked,
    note:
      symbolic.ok && checked
        ? {
            de: 'Nachgerechnet, mit der Probe q·q⁻¹ = 1: stimmt.',
            en: 'Recomputed, with the check q·q⁻¹ = 1: right.',
          }
        : symbolic.note,
  };
}

function roundedResultClaim(): PaperClaim {
  const engine = valueOf(ROTATION);
  const printed = valueOf('(1.73, 1, 6)');
  const ok = sameValue(engine, printed);
  const rounded = agreesWhenRounded(engine, printed, 2);
  const x = engine === null ? null : (frame(engine)[1] ?? ZERO);
  const decimal = x === null ? '—' : (toNumber(x) ?? NaN).toFixed(7);
  return {
    section: '3.3',
    claim: { de: 'Ergebnis der Drehung', en: 'Result of the rotation' },
    printed: 'p_neu = (1,73; 1; 6)',
    computed: text(engine),
    ok,
    note: {
      de: `Gerundet: exakt ist x = 2 cos 30° = √3 ≈ ${decimal.replace('.', ',')}; 1,73 ${rounded ? 'stimmt auf zwei Stellen' : 'stimmt nicht einmal gerundet'}. Als exakter Wert nicht richtig (Regel dieser Prüfung: nur exakte Gleichheit zählt).`,
      en: `Rounded: exactly x = 2 cos 30° = √3 ≈ ${decimal}; 1.73 ${rounded ? 'agrees to two decimals' : 'does not agree even when rounded'}. Not right as an exact value (the rule of this check: only exact equality counts).`,
    },
  };
}

function compositionClaim(): PaperClaim {
  // q = q₂·q₁ against the matrices; column vectors (v' = R v) as everywhere in this engine
  const setup = 'q_1 = rot(i, 90°); q_2 = rot(k, 90°)';
  const quaternion = valueOf(`${setup}; matrix(q_2*q_1)`);
  const paperOrder = valueOf(`${setup}; matrix(q_1)*matrix(q_2)`);
  const columnOrder = valueOf(`${setup}; matrix(q_2)*matrix(q_1)`);
  const ok = sameValue(quaternion, paperOrder);
  const columns = sameValue(quaternion, columnOrder);
  return {
    section: '3.4',
    claim: {
      de: 'q = q₂·q₁ stellt die Drehung R = R₁·R₂ dar',
      en: 'q = q₂·q₁ represents the rotation R = R₁·R₂',
    },
    printed: 'q = q2 · q1 repräsentiert die Rotation R = R1 · R2',
    computed: `matrix(q₂·q₁) = ${text(quaternion)}; R₁·R₂ = ${text(paperOrder)}; R₂·R₁ = ${text(columnOrder)}`,
    ok,
    note: {
      de: `Mit Spaltenvektoren (v′ = R v, wie hier) ist matrix(q₂·q₁) = R₂·R₁ ${columns ? '(nachgerechnet)' : '(nicht bestätigt)'}: erst R₁, dann R₂. Die Aussage R = R₁·R₂ des Papiers gilt für Zeilenvektoren (v′ = v R). q₂·q₁ wendet q₁ zuerst an. Nachgerechnet mit q₁ = rot(i, 90°), q₂ = rot(k, 90°).`,
      en: `With column vectors (v′ = R v, as here) matrix(q₂·q₁) = R₂·R₁ ${columns ? '(recomputed)' : '(not confirmed)'}: first R₁, then R₂. The paper's R = R₁·R₂ holds for row vectors (v′ = v R). q₂·q₁ applies q₁ first. Recomputed with q₁ = rot(i, 90°), q₂ = rot(k, 90°).`,
    },
  };
}

let cache: readonly PaperClaim[] | null = null;

/** All claims, computed afresh (each verdict comes from calculate()). */
export function computePaperCheck(): readonly PaperClaim[] {
  return buildClaims();
}

/** All claims, computed once per process. */
export function paperCheck(): readonly PaperClaim[] {
  cache ??= buildClaims();
  return cache;
}
