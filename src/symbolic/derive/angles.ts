// The working of angles(q) (../evaluate/quaternion-angles.ts): M = matrix(q), sin β = m₁₃, then α
// and γ from the first row and the last column, or, in gimbal lock (β = ±90°), α ± γ from the
// middle row with γ = 0; finally euler(α, β, γ) = M as the check.
import type { Scalar } from '../../algebra';
import { neg, toText } from '../../algebra';
import type { CallNode } from '../parse/ast';
import { callD, exact, matD, nameD, rel, vecD } from '../display/display-build';
import { anglesOf, type PaperAngles } from '../evaluate/quaternion-angles';
import type { Matrix3 } from '../evaluate/matrix-quaternion';
import { vectorValue, type Value } from '../evaluate/value';
import { requireQuat } from '../evaluate/value-ops';
import type { DeriveContext } from './context';
import { givenDisplay, introduceOperand } from './context';
import type { StepRecorder } from './derivation';
import { GIVEN, RESULT } from './generic';
import { angleDisplay } from './rotation';

const ALPHA = nameD('α');
const BETA = nameD('β');
const GAMMA = nameD('γ');
const text = (s: Scalar): string => toText(s, { angles: 'degrees' });
const entry = (m: Matrix3, r: number, c: number): Scalar => m[r - 1]![c - 1]!;

export function deriveAngles(call: CallNode, ctx: DeriveContext): Value {
  const { rec } = ctx;
  rec.push('given', givenDisplay(call, ctx), GIVEN);
  const arg = call.args[0]!;
  const operand = introduceOperand(arg, ctx, 'q');
  const { matrix, angles } = anglesOf(requireQuat(operand.value, arg, 'angles'), arg);
  rec.push('formula', matD(matrix.map((row) => row.map(exact))), MATRIX, {
    lhs: callD('matrix', [operand.name]),
  });
  rec.push('angle', exact(entry(matrix, 1, 3)), SIN_BETA, { lhs: callD('sin', [BETA]) });
  rec.push('angle', angleDisplay(angles.beta), BETA_RANGE, { lhs: BETA });
  if (angles.lock === 'none') showFree(rec, matrix, angles);
  else showLock(rec, matrix, angles);
  const shown = [angles.alpha, angles.beta, angles.gamma].map(angleDisplay);
  rec.push(
    'rotation-check',
    rel(callD('euler', shown), '=', callD('matrix', [operand.name])),
    CHECK[angles.check],
  );
  rec.push('result', vecD(shown), RESULT, { lhs: vecD([ALPHA, BETA, GAMMA]) });
  return vectorValue(angles.alpha, angles.beta, angles.gamma);
}

function showFree(rec: StepRecorder, m: Matrix3, a: PaperAngles): void {
  const point = (x: Scalar, y: Scalar): string => `(${text(x)}, ${text(y)})`;
  rec.push(
    'angle',
    angleDisplay(a.alpha),
    {
      de: `cos β > 0, also ist α der Winkel des Punktes (m₁₁, −m₁₂) = cos β·(cos α, sin α) = ${point(entry(m, 1, 1), neg(entry(m, 1, 2)))}`,
      en: `cos β > 0, so α is the angle of the point (m₁₁, −m₁₂) = cos β·(cos α, sin α) = ${point(entry(m, 1, 1), neg(entry(m, 1, 2)))}`,
    },
    { lhs: ALPHA },
  );
  rec.push(
    'angle',
    angleDisplay(a.gamma),
    {
      de: `ebenso γ aus der letzten Spalte: (m₃₃, −m₂₃) = cos β·(cos γ, sin γ) = ${point(entry(m, 3, 3), neg(entry(m, 2, 3)))}`,
      en: `likewise γ from the last column: (m₃₃, −m₂₃) = cos β·(cos γ, sin γ) = ${point(entry(m, 3, 3), neg(entry(m, 2, 3)))}`,
    },
    { lhs: GAMMA },
  );
}

function showLock(rec: StepRecorder, m: Matrix3, a: PaperAngles): void {
  const sign = a.lock === 'plus' ? '+' : '−';
  const beta = a.lock === 'plus' ? '90°' : '−90°';
  rec.push(
    'angle',
    exact(a.gamma),
    {
      de: `Gimbal Lock (§4): bei β = ${beta} ist cos β = 0; die erste Zeile und die letzte Spalte enthalten keine Winkel mehr, und aus m₂₁ = sin(α ${sign} γ), m₂₂ = cos(α ${sign} γ) folgt nur α ${sign} γ. α und γ drehen um dieselbe Achse; festgelegt wird γ = 0`,
      en: `Gimbal lock (§4): at β = ${beta}, cos β = 0; the first row and the last column hold no angles, and m₂₁ = sin(α ${sign} γ), m₂₂ = cos(α ${sign} γ) determine only α ${sign} γ. α and γ turn about the same axis; by convention γ = 0`,
    },
    { lhs: GAMMA },
  );
  rec.push(
    'angle',
    angleDisplay(a.alpha),
    {
      de: `α ${sign} γ = α ist der Winkel des Punktes (m₂₂, m₂₁) = (${text(entry(m, 2, 2))}, ${text(entry(m, 2, 1))})`,
      en: `α ${sign} γ = α is the angle of the point (m₂₂, m₂₁) = (${text(entry(m, 2, 2))}, ${text(entry(m, 2, 1))})`,
    },
    { lhs: ALPHA },
  );
}

const MATRIX = {
  de: 'Die Drehmatrix von q (§3.4); für die Euler-Winkel gilt M = Rx(γ)·Ry(β)·Rz(α), ausmultipliziert m₁₃ = sin β, m₁₁ = cos β cos α, m₁₂ = −cos β sin α, m₂₃ = −sin γ cos β, m₃₃ = cos γ cos β',
  en: 'The rotation matrix of q (§3.4); for the Euler angles M = Rx(γ)·Ry(β)·Rz(α), multiplied out m₁₃ = sin β, m₁₁ = cos β cos α, m₁₂ = −cos β sin α, m₂₃ = −sin γ cos β, m₃₃ = cos γ cos β',
};
const SIN_BETA = { de: 'sin β steht in Zeile 1, Spalte 3', en: 'sin β is the entry in row 1, column 3' };
const BETA_RANGE = {
  de: 'β ∈ [−90°, 90°], so ist cos β ≥ 0 (α, γ ∈ (−180°, 180°])',
  en: 'β ∈ [−90°, 90°], so that cos β ≥ 0 (α, γ ∈ (−180°, 180°])',
};
const CHECK = {
  exact: {
    de: 'Probe: die Euler-Matrix dieser Winkel ist exakt M',
    en: 'Check: the Euler matrix of these angles is exactly M',
  },
  numeric: {
    de: 'Probe: die Euler-Matrix dieser Winkel stimmt mit M überein, numerisch geprüft (M enthält Halbwinkel wie cos²(22,5°) − sin²(22,5°), die die exakte Algebra nicht zu cos 45° zusammenfasst)',
    en: 'Check: the Euler matrix of these angles agrees with M, checked numerically (M holds half angles such as cos²(22.5°) − sin²(22.5°), which the exact algebra does not combine into cos 45°)',
  },
  arccos: {
    de: 'Die Winkel sind keine Vielfachen von 15°: exakt als ±arccos(x/√(x² + y²)) geschrieben; die Probe stimmt numerisch (diese arccos-Formen kann die exakte Algebra nicht kürzen)',
    en: 'The angles are not multiples of 15°: written exactly as ±arccos(x/√(x² + y²)); the check holds numerically (the exact algebra cannot cancel these arccos forms)',
  },
};
