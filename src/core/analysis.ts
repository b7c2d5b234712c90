/**
 * Questions about a whole curve that motion planning asks (notes §9.2, "Motion and exercises"):
 * where does it exceed a speed or acceleration limit, where is it inside an obstacle, does it
 * cross itself, how close does it pass a point, how straight is it.
 *
 * Algorithm throughout: on every segment the quantity is a polynomial in the local τ ∈ [0, 1]
 * (e.g. |dc/dτ|² has degree 8 for a quintic), so crossings and extrema are that polynomial's
 * real roots (`polynomialRoots`: monotone pieces + safeguarded Newton to ~1 ulp in τ) instead of
 * sampled guesses: no crossing is missed however short, and times are accurate to ~1e-15·h
 * (well below the required 1e-9 in t; a tangential crossing — a double root — is
 * ill-conditioned and accurate to ~sqrt(ε)·h ≈ 1e-8·h). Accepts a `QuinticSpline` or a
 * `CubicHermiteSpline`; considers only t ∈ [start, end] (no extrapolation).
 */

export { closestPoint, chordDeviation, type ChordDeviation, type ClosestPoint } from "./closest";
export type { TInterval, TValue } from "./intervals";
export { interiorMinSpeed, limitViolations, type LimitReport, type MotionLimits } from "./limits";
export { obstacleHits, type ObstacleHit, type Rect } from "./obstacles";
export { sampleTimes, selfIntersection, selfIntersects, type SelfCrossing } from "./self-intersection";
