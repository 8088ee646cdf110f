// The claims that need more than one comparison: the polar form (a counter-example), the inverse
// (with the check q·q⁻¹ = 1), the rounded result of the rotation and the order of a composition.
import { ZERO, toDegreesIfNice, toNumber, toText, rational } from '../algebra';
import type { Bilingual } from '../i18n/lang';
import { polarParts, toQuat, valueFrame } from '../symbolic';
import type { PaperClaim } from './compare';
import { agreesWhenRounded, compare, judge, sameValue, text, valueOf } from './compare';
import type { CheckOptions } from './mutate';
import { printedValueOf } from './mutate';
import { noteFor } from './notes';

/** The paper's worked rotation (§3.3) in the calculator's language. */
export const ROTATION = 'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)';

export function polarClaim(options: CheckOptions): PaperClaim {
  // a counter-example: the paper's own q = cos 30° − 0,5k, with ‖q‖ and θ computed by the engine
  const input = 'cos(30°) - 0,5k';
  const q = valueOf(input);
  const quat = q === null ? null : toQuat(q);
  const parts = quat === null ? null : polarParts(quat, { start: 0, end: 0 });
  const degrees = parts === null ? null : toDegreesIfNice(parts.angle);
  const theta = degrees === null ? '0' : `${rational.toString(degrees)}°`;
  const norm = parts === null ? '1' : `(${toText(parts.norm)})`;
  const printedForm = printedValueOf(
    `${norm.replace('√', 'sqrt')}*(cos(${theta}) + i sin(${theta}) + j sin(${theta}) + k sin(${theta}))`,
    options,
  );
  const judged = judge(q, printedForm);
  const values = { engine: text(q), printed: text(printedForm) };
  const normText = parts === null ? '—' : toText(parts.norm);
  const axis = parts?.axis ? `(${parts.axis.map((c) => toText(c)).join(', ')})` : '—';
  return {
    id: 'polar-form',
    section: '3.1',
    claim: {
      de: 'Polarform q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)',
      en: 'Polar form q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)',
    },
    printed: 'q = ‖q‖ · (cos(θ) + i · sin(θ) + j · sin(θ) + k · sin(θ))',
    computed: `q = ${values.engine}: ‖q‖ = ${normText}, θ = ${theta}, n̂ = ${axis}; ‖q‖(cos θ + i sin θ + j sin θ + k sin θ) = ${values.printed}`,
    printedValue: values.printed,
    ok: judged.verdict === 'right',
    ...judged,
    note: noteFor(judged, values, {
      wrong: {
        de: `Falsch: jeder Imaginärteil bekäme sin θ, die Achse fehlt. Gegenbeispiel q = ${values.engine} (‖q‖ = ${normText}, θ = ${theta}): die gedruckte Form ergibt ${values.printed} ≠ q. Richtig ist q = ‖q‖(cos θ + n̂ sin θ) mit einem Einheitsvektor n̂, hier n̂ = ${axis}.`,
        en: `Wrong: every imaginary part would get sin θ and the axis is missing. Counter-example q = ${values.engine} (‖q‖ = ${normText}, θ = ${theta}): the printed form gives ${values.printed} ≠ q. Right is q = ‖q‖(cos θ + n̂ sin θ) with a unit vector n̂, here n̂ = ${axis}.`,
      },
    }),
  };
}

export function inverseClaim(options: CheckOptions): PaperClaim {
  const symbolic = compare(
    {
      id: 'inverse',
      section: '2.6',
      claim: { de: 'Inverse q⁻¹ = q*/‖q‖²', en: 'Inverse q⁻¹ = q*/‖q‖²' },
      printed: 'q^-1 = q* / ‖q‖²',
      printedInput: 'conj([s, (x, y, z)]) / (s^2 + x^2 + y^2 + z^2)',
      engineInput: 'inv([s, (x, y, z)])',
    },
    options,
  );
  // the defining check q·q⁻¹ = 1, computed for the general q
  const product = valueOf('q = [s, (x, y, z)]; q * (conj(q) / (s^2 + x^2 + y^2 + z^2))');
  const one = valueOf('1');
  const checked = sameValue(product, one);
  return {
    ...symbolic,
    computed: `${symbolic.computed}; q·q⁻¹ = ${text(product)}`,
    ok: symbolic.ok && checked,
    // the defining check is exact or nothing: a numeric lean of the first part does not carry over
    verdict:
      symbolic.ok && checked ? 'right' : symbolic.verdict === 'undecided' && checked ? 'undecided' : 'wrong',
    note:
      symbolic.ok && checked
        ? {
            de: 'Nachgerechnet, mit der Probe q·q⁻¹ = 1: stimmt.',
            en: 'Recomputed, with the check q·q⁻¹ = 1: right.',
          }
        : symbolic.ok
          ? {
              de: `Die Probe q·q⁻¹ = 1 scheitert: ${text(product)}.`,
              en: `The check q·q⁻¹ = 1 fails: ${text(product)}.`,
            }
          : symbolic.note,
  };
}

export function roundedResultClaim(options: CheckOptions): PaperClaim {
  const engine = valueOf(ROTATION);
  const printed = printedValueOf('(1.73, 1, 6)', options);
  const judged = judge(engine, printed);
  const values = { engine: text(engine), printed: text(printed) };
  const rounded = agreesWhenRounded(engine, printed, 2);
  const x = engine === null ? null : (valueFrame(engine)[1] ?? ZERO);
  const decimal = x === null ? '—' : (toNumber(x) ?? NaN).toFixed(7);
  const exactX = x === null ? '—' : toText(x);
  const printedX = printed === null ? null : (valueFrame(printed)[1] ?? ZERO);
  const shownX = printedX === null ? '—' : String(toNumber(printedX) ?? toText(printedX));
  return {
    id: 'rotation-result',
    section: '3.3',
    claim: { de: 'Ergebnis der Drehung', en: 'Result of the rotation' },
    printed: 'p_neu = (1,73; 1; 6)',
    computed: values.engine,
    printedValue: values.printed,
    ok: judged.verdict === 'right',
    ...judged,
    note: noteFor(judged, values, {
      wrong: {
        de: `Gerundet: exakt ist x = 2 cos 30° = ${exactX} ≈ ${decimal.replace('.', ',')}; ${shownX.replace('.', ',')} ${rounded ? 'stimmt auf zwei Stellen' : 'stimmt nicht einmal gerundet'}. Als exakter Wert nicht richtig (Regel dieser Prüfung: nur exakte Gleichheit zählt).`,
        en: `Rounded: exactly x = 2 cos 30° = ${exactX} ≈ ${decimal}; ${shownX} ${rounded ? 'agrees to two decimals' : 'does not agree even when rounded'}. Not right as an exact value (the rule of this check: only exact equality counts).`,
      },
    }),
  };
}

export function compositionClaim(options: CheckOptions): PaperClaim {
  // q = q₂·q₁ against the matrices; column vectors (v' = R v) as everywhere in this engine
  const setup = 'q_1 = rot(i, 90°); q_2 = rot(k, 90°)';
  const quaternion = valueOf(`${setup}; matrix(q_2*q_1)`);
  const paperOrder = printedValueOf(`${setup}; matrix(q_1)*matrix(q_2)`, options);
  const columnOrder = valueOf(`${setup}; matrix(q_2)*matrix(q_1)`);
  const judged = judge(quaternion, paperOrder);
  const values = { engine: text(quaternion), printed: text(paperOrder) };
  const columns = sameValue(quaternion, columnOrder);
  // for row vectors (v′ = v Rᵀ) a rotation's matrix is Rᵀ = R⁻¹ = matrix(q*): does R₁ᵀ·R₂ᵀ fit?
  const rows = sameValue(
    valueOf(`${setup}; matrix(conj(q_2*q_1))`),
    valueOf(`${setup}; matrix(conj(q_1))*matrix(conj(q_2))`),
  );
  return {
    id: 'composition-order',
    section: '3.4',
    claim: {
      de: 'q = q₂·q₁ stellt die Drehung R = R₁·R₂ dar',
      en: 'q = q₂·q₁ represents the rotation R = R₁·R₂',
    },
    printed: 'q = q2 · q1 repräsentiert die Rotation R = R1 · R2',
    computed: `matrix(q₂·q₁) = ${text(quaternion)}; R₁·R₂ = ${text(paperOrder)}; R₂·R₁ = ${text(columnOrder)}`,
    printedValue: values.printed,
    ok: judged.verdict === 'right',
    ...judged,
    note: noteFor(judged, values, {
      wrong: columnsNote(columns, rows),
    }),
  };
}

/** Why R₁·R₂ is the wrong order here, with the column- and row-vector orders confirmed or not. */
function columnsNote(columns: boolean, rows: boolean): Bilingual {
  const rowsDe = rows
    ? 'Die Aussage R = R₁·R₂ des Papiers gilt für Zeilenvektoren (v′ = v R; nachgerechnet mit den transponierten Matrizen Rᵀ = matrix(q*)).'
    : 'Auch für Zeilenvektoren (v′ = v R) bestätigt die Rechnung R = R₁·R₂ nicht.';
  const rowsEn = rows
    ? "The paper's R = R₁·R₂ holds for row vectors (v′ = v R; recomputed with the transposed matrices Rᵀ = matrix(q*))."
    : 'For row vectors (v′ = v R) the computation does not confirm R = R₁·R₂ either.';
  return {
    de: `Mit Spaltenvektoren (v′ = R v, wie hier) ist matrix(q₂·q₁) = R₂·R₁ ${columns ? '(nachgerechnet)' : '(nicht bestätigt)'}: erst R₁, dann R₂. ${rowsDe} q₂·q₁ wendet q₁ zuerst an. Nachgerechnet mit q₁ = rot(i, 90°), q₂ = rot(k, 90°).`,
    en: `With column vectors (v′ = R v, as here) matrix(q₂·q₁) = R₂·R₁ ${columns ? '(recomputed)' : '(not confirmed)'}: first R₁, then R₂. ${rowsEn} q₂·q₁ applies q₁ first. Recomputed with q₁ = rot(i, 90°), q₂ = rot(k, 90°).`,
  };
}
