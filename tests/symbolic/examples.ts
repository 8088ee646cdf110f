// The paper's worked examples (§2.2–3.4) as typed into the calculator, shared by the tests and the
// benchmark. Expected values are NOT here: each test computes its own.
export const PAPER_EXAMPLES = {
  add: '[3, (3, 4, 5)] + [2, (4, 6, 8)]',
  multiply: '(1 + j + k)(1 + i)',
  multiplyBrackets: '[1, (0, 1, 1)] · [1, (1, 0, 0)]',
  multiplyGeneral: "(s + ix + jy + kz)(s' + ix' + jy' + kz')",
  conjugate: '[1, (2, 3, 4)]*',
  norm: '|[1, (2, 3, 4)]|',
  inverse: 'inv([1, (2, 3, 4)])',
  polar: 'polar(cos(30°) - 0,5k)',
  rotation: 'q = cos(30°) - 0,5k; p = 2j + 6k; q*p*conj(q)',
  rotationAsPrinted: '(cos(30°) - 0,5k) · (2j + 6k) · (cos(30°) + 0,5k)',
  rotationRot: 'q = rot((0, 0, -1), 60°); q * (2j + 6k) * q*',
  compose: 'rot(k, 90°) * rot(i, 90°)',
  matrix: 'matrix(cos(30°) - 0,5k)',
  euler: 'euler(α, β, γ)',
} as const;
