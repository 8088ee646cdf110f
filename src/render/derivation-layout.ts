/**
 * How the steps of a derivation become lines of working, decided once for LaTeX and text:
 * - a step with `lhs` starts a line: `lhs = expr`;
 * - a 'given' step without lhs is a new expression; it becomes the left side of the next step's
 *   row (`q·p = …`), or stands alone when nothing continues it;
 * - a relation aligns at its own sign (`‖q‖ = 1`); after `≠` nothing continues the line;
 * - any other step continues the current line: `= expr`;
 * - a 'result' step without lhs that cannot continue the line of its 'given' (a stage, another lhs
 *   or a check came between) is written as `given = result`, so the last row never claims that a
 *   check's right side equals the result;
 * - a stage heading is a row of its own.
 */
import type { Display } from '../symbolic';
import type { Derivation, Step } from '../symbolic';

export type Row =
  | { readonly kind: 'stage'; readonly step: Step }
  /** `left op right`; left null: a continuation `= right`; op null: `right` alone */
  | {
      readonly kind: 'line';
      readonly left: { readonly display: Display; readonly step: Step } | null;
      readonly op: '=' | '≠' | '≈' | null;
      readonly right: { readonly display: Display; readonly step: Step };
      /** the steps whose explanations belong to this row */
      readonly steps: readonly Step[];
    };

export function derivationLayout(der: Derivation): Row[] {
  const rows: Row[] = [];
  let pending: Step | null = null;
  let lineOpen = false;
  let given: Step | null = null;
  let onGivenLine = false;
  const flush = (): void => {
    if (pending !== null)
      rows.push({
        kind: 'line',
        left: null,
        op: null,
        right: { display: pending.expr, step: pending },
        steps: [pending],
      });
    pending = null;
  };
  for (const st of der.steps) {
    if (st.stage !== undefined) {
      flush();
      rows.push({ kind: 'stage', step: st });
      lineOpen = false;
      onGivenLine = false;
    }
    if (st.lhs !== undefined) {
      flush();
      rows.push({
        kind: 'line',
        left: { display: st.lhs, step: st },
        op: '=',
        right: { display: st.expr, step: st },
        steps: [st],
      });
      lineOpen = true;
      onGivenLine = false;
    } else if (st.expr.type === 'relation') {
      flush();
      const { left, op, right } = st.expr;
      rows.push({
        kind: 'line',
        left: { display: left, step: st },
        op,
        right: { display: right, step: st },
        steps: [st],
      });
      lineOpen = op !== '≠';
      onGivenLine = false;
    } else if (st.rule === 'given') {
      flush();
      pending = st;
      given = st;
      onGivenLine = true;
      lineOpen = false;
    } else if (pending !== null) {
      const first: Step = pending;
      pending = null;
      rows.push({
        kind: 'line',
        left: { display: first.expr, step: first },
        op: '=',
        right: { display: st.expr, step: st },
        steps: [first, st],
      });
      lineOpen = true;
    } else if (st.rule === 'result' && given !== null && !onGivenLine) {
      rows.push({
        kind: 'line',
        left: { display: given.expr, step: given },
        op: '=',
        right: { display: st.expr, step: st },
        steps: [st],
      });
      lineOpen = true;
    } else if (!lineOpen) {
      pending = st;
    } else {
      rows.push({ kind: 'line', left: null, op: '=', right: { display: st.expr, step: st }, steps: [st] });
    }
  }
  flush();
  return rows;
}
