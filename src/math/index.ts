/**
 * Quaternion Lab's floating-point quaternion module: pure TypeScript functions over immutable
 * plain data, no DOM, no three.js (the adapter lives in `src/scene/three-adapter.ts`).
 * Conventions: q = [s, (x, y, z)] scalar first (the paper's order); matrices row-major acting on
 * column vectors; angles in radians; rotations counter-clockwise by the right-hand rule.
 */
export {
  DEFAULT_EPSILON,
  IDENTITY,
  ZERO,
  add,
  angleBetween,
  conj,
  createQuat,
  dot,
  equals,
  exactEquals,
  exp,
  inverse,
  log,
  mul,
  mulTo,
  negate,
  norm,
  normSq,
  normalize,
  pow,
  quat,
  sameRotation,
  scale,
  sub,
} from './quat';
export type { MutableQuat, Quat } from './quat';
export {
  addVec3,
  createVec3,
  cross,
  dotVec3,
  equalsVec3,
  lengthVec3,
  normalizeVec3,
  scaleVec3,
  subVec3,
  vec3,
} from './vec3';
export type { MutableVec3, Vec3 } from './vec3';
export {
  IDENTITY_MAT3,
  axisRotationMat3,
  createMat3,
  createMat4,
  detMat3,
  entry3,
  isOrthonormal,
  mat3FromMat4,
  mat4FromMat3,
  mulMat3,
  mulMat3Vec3,
  mulMat4,
  orthonormalityError,
  transposeMat3,
  transposeMat4,
} from './mat3';
export type { AxisName, Mat3, Mat4, MutableMat3, MutableMat4 } from './mat3';
export { DEFAULT_AXIS, degToRad, fromAxisAngle, fromPolar, radToDeg, toAxisAngle, toPolar } from './polar';
export type { AxisAngle, PolarForm } from './polar';
export { fromUnitVectors, rotateVector, rotateVectorFast, rotateVectorFastTo } from './rotate';
export {
  DEFAULT_MATRIX_TOLERANCE,
  fromMat3,
  fromMat3To,
  fromMat4,
  toMat3,
  toMat3To,
  toMat4,
  toMat4To,
} from './matrix';
export type { FromMatrixResult, NotRotationReason } from './matrix';
export {
  DEFAULT_SINGULARITY_TOLERANCE,
  EULER_SEQUENCES,
  PROPER_EULER_SEQUENCES,
  TAIT_BRYAN_SEQUENCES,
  createEulerResult,
  eulerToMat3,
  fromEuler,
  fromEulerTo,
  fromPaperEuler,
  paperEuler,
  toEuler,
  toEulerTo,
  toPaperEuler,
} from './euler';
export type {
  EulerAngles,
  EulerConvention,
  EulerResult,
  EulerSequence,
  EulerTriple,
  MutableEulerResult,
  PaperEulerResult,
  ProperEulerSequence,
  TaitBryanSequence,
} from './euler';
export {
  evaluateSquadSpline,
  evaluateSquadSplineTo,
  nlerp,
  nlerpTo,
  slerp,
  slerpNoFlip,
  slerpTo,
  squad,
  squadTo,
  squadControlPoint,
  squadSpline,
} from './interpolate';
export type { SquadSpline } from './interpolate';
export { arcballPoint, arcballRotation, frameTurnToWorld } from './arcball';
export type { Frame } from './arcball';
export { randomUnit } from './random';
export type { RandomSource } from './random';
