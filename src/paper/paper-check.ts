// Every worked example and formula of the paper (§2.2 to §3.4) as a claim, in the paper's order:
// what the paper prints, the same value in the calculator's language, and what the engine computes
// for it. The verdicts are computed (./compare.ts), never written down. Rounded numbers are
// therefore not right: the paper's 1,73 is not √3; the note says when a printed number agrees with
// the exact value after rounding to the printed digits.
import type { Bilingual } from '../i18n/lang';
import type { Comparison, MatrixEntry, PaperClaim } from './compare';
import { compare, matrixClaim, text, valueOf } from './compare';
import type { CheckOptions } from './mutate';
import { onRight, onWrong } from './notes';
import { ROTATION, compositionClaim, inverseClaim, polarClaim, roundedResultClaim } from './worked-claims';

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

/**
 * What a misprinted entry should read, shown in the note only when it evaluates to the engine's
 * entry at the test quaternion (so a correction that is itself wrong is never shown).
 */
const ROTATION_MATRIX_CORRECTIONS: Readonly<Record<string, string>> = { '(1, 3)': '2(xz + sy)' };

/** One entry that differs: printed formula and value, and the right value (or a verified formula). */
function describeEntry(
  e: MatrixEntry,
  corrections: Readonly<Record<string, string>>,
  bindings: string,
): Bilingual {
  const correction = corrections[e.position];
  const verified =
    correction !== undefined &&
    text(valueOf(bindings === '' ? correction : `${bindings}; ${correction}`)) === e.computed;
  const right = verified ? `${correction} = ${e.computed}` : e.computed;
  return {
    de: `${e.position}: gedruckt ${e.printed} = ${e.printedValue}, richtig ${right}`,
    en: `${e.position}: printed ${e.printed} = ${e.printedValue}, right ${right}`,
  };
}

/** The paper's Euler matrix M = Rx(γ)·Ry(β)·Rz(α) (§3.4) as printed. */
const PRINTED_EULER_MATRIX: readonly (readonly string[])[] = [
  ['cos β cos α', '-cos β sin α', 'sin β'],
  ['sin γ sin β cos α + cos γ sin α', '-sin γ sin β sin α + cos γ cos α', '-sin γ cos β'],
  ['-cos γ sin β cos α + sin γ sin α', 'cos γ sin β sin α + sin γ cos α', 'cos γ cos β'],
];

/** A claim: a comparison given as data, or a function that works out a claim of several steps. */
type ClaimSource = Comparison | ((options: CheckOptions) => PaperClaim);

const CLAIMS: readonly ClaimSource[] = [
  {
    id: 'addition-example',
    section: '2.2',
    claim: { de: 'Beispiel der Addition', en: 'Example of the addition' },
    printed: '[3, (3, 4, 5)] + [2, (4, 6, 8)] = [5, (7, 10, 13)]',
    printedInput: '[5, (7, 10, 13)]',
    engineInput: '[3, (3, 4, 5)] + [2, (4, 6, 8)]',
  },
  {
    id: 'subtraction',
    section: '2.2',
    claim: { de: 'Subtraktion: q − q′ = [s − s′, v − v′]', en: 'Subtraction: q − q′ = [s − s′, v − v′]' },
    printed: "q - q' = [s, v] - [s', v'] = [s - s', v - v']",
    printedInput: "[s - s', (x - x', y - y', z - z')]",
    engineInput: "[s, (x, y, z)] - [s', (x', y', z')]",
  },
  {
    id: 'product-expanded',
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
  },
  {
    id: 'product-vector-form',
    section: '2.3',
    claim: {
      de: "Formel q·q' = [ss' − v·v', v × v' + s v' + s' v]",
      en: "Formula q·q' = [ss' − v·v', v × v' + s v' + s' v]",
    },
    printed: "q · q' = [s · s' - v · v', v × v' + s · v' + s' · v]",
    printedInput: "v = (x, y, z); w = (x', y', z'); [s s' - dot(v, w), cross(v, w) + s w + s' v]",
    engineInput: "[s, (x, y, z)] * [s', (x', y', z')]",
  },
  {
    id: 'product-example',
    section: '2.3',
    claim: { de: 'Beispiel der Multiplikation', en: 'Example of the multiplication' },
    printed: '[1, (0, 1, 1)] · [1, (1, 0, 0)] = … = 1 + i + j = [1, (1, 1, 0)]',
    printedInput: '1 + i + j',
    engineInput: '[1, (0, 1, 1)] * [1, (1, 0, 0)]',
    notes: onWrong(({ engine }) => ({
      de: `Falsch: die zweite Zeile 1 + i + j·i + k·i lässt die Produkte j·1 und k·1 weg. Mit allen 16 Produkten: 1 + i + j − k + k + j = ${engine}.`,
      en: `Wrong: the second line 1 + i + j·i + k·i drops the products j·1 and k·1. With all 16 products: 1 + i + j − k + k + j = ${engine}.`,
    })),
  },
  {
    id: 'conjugate-example',
    section: '2.4',
    claim: { de: 'Beispiel der Konjugation', en: 'Example of the conjugate' },
    printed: 'q = [1, (2, 3, 4)], q* = [s, -v] = [1, (-2, -3, -4)]',
    printedInput: '[1, (-2, -3, -4)]',
    engineInput: 'conj([1, (2, 3, 4)])',
  },
  {
    id: 'norm',
    section: '2.5',
    claim: { de: 'Betrag ‖q‖ = √(s² + x² + y² + z²)', en: 'Norm ‖q‖ = √(s² + x² + y² + z²)' },
    printed: '‖q‖ = √(s² + x² + y² + z²)',
    printedInput: 'sqrt(s^2 + x^2 + y^2 + z^2)',
    engineInput: 'norm([s, (x, y, z)])',
  },
  inverseClaim,
  {
    id: 'unit-inverse',
    section: '2.6',
    claim: { de: 'Für Einheitsquaternionen q⁻¹ = q*', en: 'For unit quaternions q⁻¹ = q*' },
    printed: 'q^-1 = q*',
    printedInput: 'conj(cos(30°) - 0,5k)',
    engineInput: 'inv(cos(30°) - 0,5k)',
    notes: onRight({
      de: 'Nachgerechnet am Einheitsquaternion cos 30° − 0,5k: stimmt.',
      en: 'Recomputed on the unit quaternion cos 30° − 0.5k: right.',
    }),
  },
  polarClaim,
  {
    id: 'unit-form',
    section: '3.1',
    claim: { de: 'Einheitsform q = [cos θ, n̂ sin θ]', en: 'Unit form q = [cos θ, n̂ sin θ]' },
    printed: 'q = [cos(θ), n · sin(θ)]',
    printedInput: '[cos(30°), sin(30°)*(0, 0, -1)]',
    engineInput: 'cos(30°) - 0,5k',
    notes: onRight({
      de: 'Nachgerechnet an q = cos 30° − 0,5k (θ = 30°, n̂ = (0, 0, −1)): stimmt.',
      en: 'Recomputed on q = cos 30° − 0.5k (θ = 30°, n̂ = (0, 0, −1)): right.',
    }),
  },
  {
    id: 'rotation-quaternion',
    section: '3.3',
    claim: {
      de: 'Quaternion der Drehung um 60° um (0, 0, −1)',
      en: 'Quaternion of the rotation by 60° about (0, 0, −1)',
    },
    printed: 'q = [cos(30°), (0, 0, -1)]',
    printedInput: '[cos(30°), (0, 0, -1)]',
    engineInput: 'rot((0, 0, -1), 60°)',
    notes: onWrong(({ engine }) => ({
      de: `Falsch: dem Vektorteil fehlt der Faktor sin 30°; so wäre ‖q‖ = √(3/4 + 1) ≠ 1. Richtig: q = [cos 30°, sin 30°·(0, 0, −1)] = ${engine} (vergleiche die zweite Form, Aussage „rotation-quaternion-second-form“).`,
      en: `Wrong: the vector part lacks the factor sin 30°; then ‖q‖ = √(3/4 + 1) ≠ 1. Right: q = [cos 30°, sin 30°·(0, 0, −1)] = ${engine} (compare the second form, claim “rotation-quaternion-second-form”).`,
    })),
  },
  {
    id: 'rotation-quaternion-second-form',
    section: '3.3',
    claim: { de: 'Zweite Form von q', en: 'Second form of q' },
    printed: 'q = [cos(30°) - 0,5k]',
    printedInput: 'cos(30°) - 0.5k',
    engineInput: 'rot((0, 0, -1), 60°)',
  },
  {
    id: 'working-line-2',
    section: '3.3',
    claim: { de: 'Zweite Zeile der Rechnung (q·p)', en: 'Second line of the working (q·p)' },
    printed: '(cos(30°) + 6k · cos(30°) - 0,5k · 2j - 0,5k · 6k)',
    printedInput: 'cos(30°) + 6k*cos(30°) - 0.5k*2j - 0.5k*6k',
    engineInput: '(cos(30°) - 0,5k)*(2j + 6k)',
    notes: onWrong({
      de: 'Falsch: statt cos 30° muss 2j·cos 30° stehen (cos 30° · 2j); die dritte Zeile hat es wieder.',
      en: 'Wrong: instead of cos 30° it must read 2j·cos 30° (cos 30° · 2j); the third line has it again.',
    }),
  },
  {
    id: 'working-line-3',
    section: '3.3',
    claim: { de: 'Dritte Zeile der Rechnung (q·p)', en: 'Third line of the working (q·p)' },
    printed: '(2j · cos(30°) + 6k · cos(30°) + i + 3)',
    printedInput: '2j*cos(30°) + 6k*cos(30°) + i + 3',
    engineInput: '(cos(30°) - 0,5k)*(2j + 6k)',
  },
  {
    id: 'working-last-but-one',
    section: '3.3',
    claim: { de: 'Vorletzte Zeile der Rechnung', en: 'Last but one line of the working' },
    printed: 'i · (2 cos(30°)) + j · (2 cos²(30°) - 0,5) + k · (6 cos²(30°) + 1,5)',
    printedInput: 'i*(2cos(30°)) + j*(2cos²(30°) - 0.5) + k*(6cos²(30°) + 1.5)',
    engineInput: ROTATION,
    notes: onRight({
      de: 'Stimmt, obwohl die Zeilen davor das Produkt verstümmeln (ein verirrtes „i ·(“, „i·0,5k“).',
      en: 'Right, although the lines before garble the product (a stray "i ·(", "i·0.5k").',
    }),
  },
  roundedResultClaim,
  {
    id: 'length-of-p',
    section: '3.3',
    claim: { de: 'Probe: Länge von p', en: 'Check: length of p' },
    printed: '‖p‖ = √(0 + 4 + 36) = √40',
    printedInput: 'sqrt(40)',
    engineInput: 'norm(2j + 6k)',
  },
  {
    id: 'length-of-rotated-point',
    section: '3.3',
    claim: { de: 'Probe: Länge des gedrehten Punkts', en: 'Check: length of the rotated point' },
    printed: '‖p_neu‖ = √40 = √(1,73 + 1 + 6)',
    printedInput: 'sqrt(1.73 + 1 + 6)',
    engineInput: 'norm((cos(30°) - 0,5k)*(2j + 6k)*(cos(30°) + 0,5k))',
    notes: onWrong(({ engine, printed }) => ({
      de: `Falsch: die Quadrate fehlen (gedruckt ergibt ${printed}). Richtig: √(√3² + 1² + 6²) = √(3 + 1 + 36) = ${engine}.`,
      en: `Wrong: the squares are missing (as printed it gives ${printed}). Right: √(√3² + 1² + 6²) = √(3 + 1 + 36) = ${engine}.`,
    })),
  },
  compositionClaim,
  {
    id: 'composition-proof',
    section: '3.4',
    claim: { de: 'Beweis der Verkettung, zweite Zeile', en: 'Proof of the composition, second line' },
    printed: '= (q2 · q1) · (q2 · q1)*',
    printedInput: 'q_1 = rot(i, 90°); q_2 = rot(k, 90°); (q_2*q_1)*conj(q_2*q_1)',
    engineInput: 'q_1 = rot(i, 90°); q_2 = rot(k, 90°); p = i + 2j + 3k; q_2*(q_1*p*conj(q_1))*conj(q_2)',
    notes: onWrong({
      de: 'Falsch: in der zweiten Zeile fehlt p; richtig (q₂·q₁)·p·(q₂·q₁)*, mit (q₁*·q₂*) = (q₂·q₁)*. Nachgerechnet mit q₁ = rot(i, 90°), q₂ = rot(k, 90°), p = i + 2j + 3k.',
      en: 'Wrong: the second line drops p; right is (q₂·q₁)·p·(q₂·q₁)*, using (q₁*·q₂*) = (q₂·q₁)*. Recomputed with q₁ = rot(i, 90°), q₂ = rot(k, 90°), p = i + 2j + 3k.',
    }),
  },
  (options) =>
    matrixClaim(
      {
        id: 'rotation-matrix',
        section: '3.4',
        claim: { de: 'Rotationsmatrix einer Quaternion', en: 'Rotation matrix of a quaternion' },
        printed:
          '(1 - 2(y² + z²), 2(xy - sz), s(xz - sy); 2(xy + sz), 1 - 2(x² + z²), 2(yz - sx); 2(xz - sy), 2(yz + sx), 1 - 2(x² + y²))',
        entries: PRINTED_ROTATION_MATRIX,
        bindings: TEST_Q_BINDINGS,
        engineInput: `matrix(${TEST_Q_INPUT})`,
        wrongNote: (bad) => {
          const entries = bad.map((e) => describeEntry(e, ROTATION_MATRIX_CORRECTIONS, TEST_Q_BINDINGS));
          const rest = bad.length < PRINTED_ROTATION_MATRIX.flat().length;
          return {
            de: `Abweichung in Eintrag ${entries.map((e) => e.de).join('; ')} (nachgerechnet am Einheitsquaternion ${TEST_Q_INPUT}).${rest ? ' Die übrigen Einträge stimmen.' : ''}`,
            en: `Differs in entry ${entries.map((e) => e.en).join('; ')} (recomputed on the unit quaternion ${TEST_Q_INPUT}).${rest ? ' The other entries are right.' : ''}`,
          };
        },
      },
      options,
    ),
  (options) =>
    matrixClaim(
      {
        id: 'euler-matrix',
        section: '3.4',
        claim: { de: 'Euler-Matrix M = Rx(γ)·Ry(β)·Rz(α)', en: 'Euler matrix M = Rx(γ)·Ry(β)·Rz(α)' },
        printed: PRINTED_EULER_MATRIX.map((row) => row.join(', ')).join('; '),
        entries: PRINTED_EULER_MATRIX,
        bindings: '',
        engineInput: 'euler(α, β, γ)',
        rightNote: {
          de: 'Nachgerechnet als Produkt Rx(γ)·Ry(β)·Rz(α): stimmt. Für Spaltenvektoren wirkt zuerst Rz(α), dann Ry(β), dann Rx(γ), wie das Papier sagt.',
          en: 'Recomputed as the product Rx(γ)·Ry(β)·Rz(α): right. For column vectors Rz(α) acts first, then Ry(β), then Rx(γ), as the paper says.',
        },
        wrongNote: (bad) => {
          const entries = bad.map((e) => describeEntry(e, {}, ''));
          return {
            de: `Abweichung in ${entries.map((e) => e.de).join('; ')}.`,
            en: `Differs in ${entries.map((e) => e.en).join('; ')}.`,
          };
        },
      },
      options,
    ),
];

function judge(source: ClaimSource, options: CheckOptions): PaperClaim {
  return typeof source === 'function' ? source(options) : compare(source, options);
}

export type { PaperClaim } from './compare';
export { sameValue } from './compare';

let cache: readonly PaperClaim[] | null = null;

/**
 * All claims, computed afresh (each verdict comes from calculate()); `options.mutatePrinted` breaks
 * every printed value on purpose (the mutation test, ./mutate.ts).
 */
export function computePaperCheck(options: CheckOptions = {}): readonly PaperClaim[] {
  return CLAIMS.map((source) => judge(source, options));
}

/** All claims, computed once per process. */
export function paperCheck(): readonly PaperClaim[] {
  cache ??= computePaperCheck();
  return cache;
}
