// The registry: every function of the language, one definition per file. Adding a function is a
// new file and one line here; the grammar, the evaluator's table and the derivations follow.
import { grammarOf, type Grammar } from '../parse/grammar';
import type { FunctionImplementation } from '../evaluate/environment';
import type { DerivationRule } from '../derive/rule';
import { OPERATOR_DERIVATIONS } from '../derive/operators';
import type { FunctionDefinition } from './define';
import { angle } from './angle';
import { angles } from './angles';
import { axis } from './axis';
import { conj } from './conj';
import { cross } from './cross';
import { dot } from './dot';
import { arccos, cos, sin, sqrt, tan } from './elementary';
import { euler } from './euler';
import { exp } from './exp';
import { inv } from './inv';
import { log } from './log';
import { matrix } from './matrix';
import { norm } from './norm';
import { normalize } from './normalize';
import { polar } from './polar';
import { quat } from './quat';
import { rot } from './rot';
import { slerp, slerplong } from './slerp';

/** In this order "did you mean …?" looks for a function a mistyped word means. */
export const FUNCTIONS: readonly FunctionDefinition[] = [
  conj,
  inv,
  norm,
  normalize,
  sqrt,
  cos,
  sin,
  tan,
  arccos,
  rot,
  slerp,
  slerplong,
  exp,
  log,
  matrix,
  polar,
  euler,
  quat,
  angles,
  dot,
  cross,
  axis,
  angle,
];

export const GRAMMAR: Grammar = grammarOf(FUNCTIONS);

export const FUNCTION_TABLE: ReadonlyMap<string, FunctionImplementation> = new Map(
  FUNCTIONS.map((f) => [f.name, f]),
);

/** Operators first (a rotation before any product), then the functions' own derivations. */
export const DERIVATIONS: readonly DerivationRule[] = [
  ...OPERATOR_DERIVATIONS,
  ...FUNCTIONS.flatMap((f) => (f.derivation === undefined ? [] : [f.derivation])),
];
