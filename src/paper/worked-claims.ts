// The claims that need more than one comparison: the polar form (a counter-example), the inverse
// (with the check q·q⁻¹ = 1), the rounded result of the rotation and the order of a composition.
import { ZERO, toDegreesIfNice, toNumber, toText, rational } from '../algebra';
import { polarParts, toQuat, valueFrame } from '../symbolic';
import type { PaperClaim } from './compare';
import { RIGHT, agreesWhenRounded, compare, judge, right, sameValue, text, valueOf } from './compare';

/** The paper's worked rotation (§3.3) in the calculator's language. */
export const ROTATION = 'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)';

export function polarClaim(): PaperClaim {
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
  const judged = judge(q, printedForm);
  const ok = judged.verdict === 'right';
  return {
    section: '3.1',
    claim: {
      de: 'Polarform q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)',
      en: 'Polar form q = ‖q‖(cos θ + i sin θ + j sin θ + k sin θ)',
    },
    printed: 'q = ‖q‖ · (cos(θ) + i · sin(θ) + j · sin(θ) + k · sin(θ))',
    computed: `q = ${text(q)}: ‖q‖ = ${parts === null ? '—' : toText(parts.norm)}, θ = ${theta}, n̂ = ${parts?.axis ? `(${parts.axis.map((c) => toText(c)).join(', ')})` : '—'}; ‖q‖(cos θ + i sin θ + j sin θ + k sin θ) = ${text(printedForm)}`,
    ok,
    ...judged,
    note: ok
      ? RIGHT
      : {
          de: `Falsch: jeder Imaginärteil bekäme sin θ, die Achse fehlt. Gegenbeispiel q = cos 30° − 0,5k (‖q‖ = 1, θ = ${theta}): die gedruckte Form ergibt ${text(printedForm)} ≠ q. Richtig ist q = ‖q‖(cos θ + n̂ sin θ) mit einem Einheitsvektor n̂, hier n̂ = (0, 0, −1).`,
          en: `Wrong: every imaginary part would get sin θ and the axis is missing. Counter-example q = cos 30° − 0.5k (‖q‖ = 1, θ = ${theta}): the printed form gives ${text(printedForm)} ≠ q. Right is q = ‖q‖(cos θ + n̂ sin θ) with a unit vector n̂, here n̂ = (0, 0, −1).`,
        },
  };
}

export function inverseClaim(): PaperClaim {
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
    // the defining check is exact or nothing: a numeric lean of the first part does not carry over
    verdict:
      symbolic.ok && checked ? 'right' : symbolic.verdict === 'undecided' && checked ? 'undecided' : 'wrong',
    note:
      symbolic.ok && checked
        ? {
            de: 'Nachgerechnet, mit der Probe q·q⁻¹ = 1: stimmt.',
            en: 'Recomputed, with the check q·q⁻¹ = 1: right.',
          }
        : symbolic.note,
  };
}

export function roundedResultClaim(): PaperClaim {
  const engine = valueOf(ROTATION);
  const printed = valueOf('(1.73, 1, 6)');
  const judged = judge(engine, printed);
  const ok = judged.verdict === 'right';
  const rounded = agreesWhenRounded(engine, printed, 2);
  const x = engine === null ? null : (valueFrame(engine)[1] ?? ZERO);
  const decimal = x === null ? '—' : (toNumber(x) ?? NaN).toFixed(7);
  return {
    section: '3.3',
    claim: { de: 'Ergebnis der Drehung', en: 'Result of the rotation' },
    printed: 'p_neu = (1,73; 1; 6)',
    computed: text(engine),
    ok,
    ...judged,
    note: {
      de: `Gerundet: exakt ist x = 2 cos 30° = √3 ≈ ${decimal.replace('.', ',')}; 1,73 ${rounded ? 'stimmt auf zwei Stellen' : 'stimmt nicht einmal gerundet'}. Als exakter Wert nicht richtig (Regel dieser Prüfung: nur exakte Gleichheit zählt).`,
      en: `Rounded: exactly x = 2 cos 30° = √3 ≈ ${decimal}; 1.73 ${rounded ? 'agrees to two decimals' : 'does not agree even when rounded'}. Not right as an exact value (the rule of this check: only exact equality counts).`,
    },
  };
}

export function compositionClaim(): PaperClaim {
  // q = q₂·q₁ against the matrices; column vectors (v' = R v) as everywhere in this engine
  const setup = 'q_1 = rot(i, 90°); q_2 = rot(k, 90°)';
  const quaternion = valueOf(`${setup}; matrix(q_2*q_1)`);
  const paperOrder = valueOf(`${setup}; matrix(q_1)*matrix(q_2)`);
  const columnOrder = valueOf(`${setup}; matrix(q_2)*matrix(q_1)`);
  const judged = judge(quaternion, paperOrder);
  const ok = judged.verdict === 'right';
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
    ...judged,
    note: {
      de: `Mit Spaltenvektoren (v′ = R v, wie hier) ist matrix(q₂·q₁) = R₂·R₁ ${columns ? '(nachgerechnet)' : '(nicht bestätigt)'}: erst R₁, dann R₂. Die Aussage R = R₁·R₂ des Papiers gilt für Zeilenvektoren (v′ = v R). q₂·q₁ wendet q₁ zuerst an. Nachgerechnet mit q₁ = rot(i, 90°), q₂ = rot(k, 90°).`,
      en: `With column vectors (v′ = R v, as here) matrix(q₂·q₁) = R₂·R₁ ${columns ? '(recomputed)' : '(not confirmed)'}: first R₁, then R₂. The paper's R = R₁·R₂ holds for row vectors (v′ = v R). q₂·q₁ applies q₁ first. Recomputed with q₁ = rot(i, 90°), q₂ = rot(k, 90°).`,
    },
  };
}
