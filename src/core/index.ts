/**
 * Public API of the Quintic Hermite core: pure math, no DOM. Re-exports only.
 */

export { add, cross, distance, dot, length, lerp, scale, sub, vec2, type Vec2 } from "./vec";
export { checkKnot, checkKnots, knot, sameKnot, type Knot } from "./knot";
export { CUBIC_BASIS, QUINTIC_BASIS, cubicBasis, hermiteBasis, quinticBasis } from "./basis";
export { HermiteSpline, hermiteBasisTable, hermiteWriter } from "./hermite";
export { handlesFromKnots, knotsFromHandles } from "./handles";
export { hornerDerivative, quinticBezier, writeQuinticCoefficients } from "./segment";
export { PiecewiseCurve, type Bounds, type SegmentCoefficients } from "./piecewise";
export { QuinticSpline } from "./spline";
export { CubicHermiteSpline, writeCubicCoefficients } from "./cubic";
export { quinticToCubics, splitBezier, type CubicPieces } from "./cubic-pieces";
export { ARC_LENGTH_TOLERANCE, polynomialRoots } from "./measure";
export { signedCurvature } from "./curvature";
export { gaussLegendre, type QuadratureRule } from "./quadrature";
export { interpolateSixPoints, shortestAcceleration } from "./exercises";
export { AccelerationLength } from "./length-landscape";
export { uniformTimes } from "./times";
export { CUSP_SPEED_SHARE, describeCurve, loopSamples, reversesAt, type CurveDescription, type CurveEnd, type CurveSpot, type SegmentBrief, type Turn } from "./describe-curve";
export {
  chordDeviation,
  closestPoint,
  interiorMinSpeed,
  limitViolations,
  obstacleHits,
  sampleTimes,
  selfIntersection,
  selfIntersects,
  type ChordDeviation,
  type ClosestPoint,
  type LimitReport,
  type MotionLimits,
  type ObstacleHit,
  type Rect,
  type SelfCrossing,
  type TInterval,
  type TValue,
} from "./analysis";
export {
  curvatureComb,
  motionProfile,
  parabolaAt,
  parabolaControls,
  playbackElapsed,
  playbackT,
  quadraticBezier,
  type MotionProfile,
  type PlaybackPosition,
} from "./motion";
export {
  ZERO,
  add as addRational,
  div as divRational,
  equal as equalRational,
  formatRational,
  fromDouble as rationalFromDouble,
  integer as rationalInteger,
  mul as mulRational,
  parseRational,
  rational,
  simplestRational,
  sub as subRational,
  toNumber as rationalToNumber,
  type Rational,
} from "./rational";
export {
  exactPowerForm,
  exactSixPoints,
  hermiteBasisMatrix,
  hermiteConditions,
  hermiteEndValues,
  invert as invertRational,
  type ExactEnd,
  type RationalMatrix,
} from "./exact-hermite";
