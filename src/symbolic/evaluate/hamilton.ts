// The Hamilton rules (paper §2.1, figure 1): i² = j² = k² = −1; following the arrows of the
// triangle i → j → k → i gives i·j = k, j·k = i, k·i = j; against them the sign flips:
// j·i = −k, k·j = −i, i·k = −j. With 1 the product is the other factor.
/** The basis 1, i, j, k of the quaternions. */
export type Basis = '1' | 'i' | 'j' | 'k';

export interface UnitProduct {
  /** +1 or −1 */
  readonly sign: 1 | -1;
  readonly unit: Basis;
  /** the rule as written, e.g. 'j·i = −k', 'i² = −1'; null for a product with 1 */
  readonly rule: string | null;
}

const CYCLE: readonly Basis[] = ['i', 'j', 'k'];

export function unitProduct(a: Basis, b: Basis): UnitProduct {
  if (a === '1') return { sign: 1, unit: b, rule: null };
  if (b === '1') return { sign: 1, unit: a, rule: null };
  if (a === b) return { sign: -1, unit: '1', rule: `${a}² = −1` };
  const ia = CYCLE.indexOf(a);
  const ib = CYCLE.indexOf(b);
  const third = CYCLE[3 - ia - ib]!;
  const forward = (ia + 1) % 3 === ib; // along the arrows
  return forward
    ? { sign: 1, unit: third, rule: `${a}·${b} = ${third}` }
    : { sign: -1, unit: third, rule: `${a}·${b} = −${third}` };
}
