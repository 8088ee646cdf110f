// The step that brings the coefficients of a product into the trig normal form and says why: the
// products of cosines and sines become cosines and sines of sums of angles (angle addition),
// shown with the angles added (cos(20° + 25°) shown as cos(45°)), then their exact values; or, where
// the shorter form comes from sin²u + cos²u = 1, that identity.
import type { Scalar } from '../../algebra';
import { equals, harmonicsOf, isOne, isZero, linearize, simplifyTrig } from '../../algebra';
import type { Harmonic } from '../../algebra';
import type { Bilingual } from '../../i18n/lang';
import type { Display } from '../display/display';
import {
  BASIS,
  callD,
  exact,
  groupD,
  mark,
  negD,
  productD,
  signed,
  sumD,
  unit,
} from '../display/display-build';
import type { Quat4 } from '../evaluate/quaternion-exact';
import { qComponents, qEquals, qMap } from '../evaluate/quaternion-exact';
import type { StepRecorder } from './derivation';
import { quatDisplay } from './multiply';
import { angleDisplay } from './rotation';

function harmonicTerm(h: Harmonic): Display {
  if (isZero(h.angle)) return signed(h.coef);
  const call = callD(h.fn, [angleDisplay(h.angle)]);
  if (isOne(h.coef)) return call;
  const negative = signed(h.coef);
  if (negative.type === 'neg' && negative.arg.type === 'exact' && isOne(negative.arg.value))
    return negD(call);
  return productD([groupD(exact(h.coef)), call]);
}

/** The component as a sum of cos and sin of added angles, when that is the form chosen, else null. */
function harmonicDisplay(c: Scalar, normal: Scalar): Display | null {
  if (c.den.length !== 1 || equals(c, normal)) return null;
  let linear: Scalar;
  try {
    linear = linearize(c);
  } catch {
    return null; // a limit: the step is shown without the intermediate form
  }
  if (!equals(linear, normal)) return null;
  return sumD(harmonicsOf(c.num).map(harmonicTerm));
}

/** Σ coefficient·unit with each coefficient shown as given. */
function basisSum(shown: readonly (Display | null)[], id: string): Display {
  const terms = shown.flatMap((d, n) => {
    if (d === null) return [];
    const u = BASIS[n]!;
    const grouped = d.type === 'sum' ? groupD(d) : d;
    return [mark(`${id}${n}`, u === '1' ? d : productD([grouped, unit(u)], false))];
  });
  return sumD(terms);
}

/** Records the normal form of q's coefficients (when it differs) and returns it. */
export function showTrigNormalForm(rec: StepRecorder, q: Quat4, prefix: string): Quat4 {
  const normal = qMap(q, simplifyTrig);
  if (qEquals(normal, q)) return q;
  const raw = qComponents(q);
  const done = qComponents(normal);
  const harmonic = raw.map((c, n) => harmonicDisplay(c, done[n]!));
  const ids = raw.map((_, n) => `${prefix}t${n}`);
  if (harmonic.some((d) => d !== null)) {
    const shown = raw.map((c, n) =>
      isZero(done[n]!) && harmonic[n] === null ? null : (harmonic[n] ?? exact(c)),
    );
    rec.push('angle-sum', basisSum(shown, `${prefix}t`), ANGLE_SUM, {
      touched: ids.filter((_, n) => harmonic[n] !== null),
    });
    rec.pushIfChanged('simplify', quatDisplay(normal), EXACT_VALUES);
  } else rec.push('trig-identity', quatDisplay(normal), PYTHAGORAS);
  return normal;
}

const ANGLE_SUM: Bilingual = {
  de: 'Additionstheoreme: cos a cos b − sin a sin b = cos(a + b), sin a cos b + cos a sin b = sin(a + b) (auch cos²x − sin²x = cos 2x, 2 sin x cos x = sin 2x): die Winkel addieren sich',
  en: 'Angle addition: cos a cos b − sin a sin b = cos(a + b), sin a cos b + cos a sin b = sin(a + b) (also cos²x − sin²x = cos 2x, 2 sin x cos x = sin 2x): the angles add',
};
const EXACT_VALUES: Bilingual = {
  de: 'Kosinus und Sinus ausgerechnet (exakt bei Vielfachen von 15°)',
  en: 'Cosine and sine worked out (exact at multiples of 15°)',
};
const PYTHAGORAS: Bilingual = {
  de: 'Mit sin²u + cos²u = 1 vereinfacht',
  en: 'Simplified with sin²u + cos²u = 1',
};
