/**
 * Plane vectors and points as a labelled tuple `[x, y]`.
 *
 * A point (a Hermite position) and a vector (a velocity or acceleration) share this type;
 * the names of fields and parameters say which is meant. The helpers are hot-path code:
 * they do not validate their arguments and always return a new tuple.
 */

/** A point or vector in the plane, `[x, y]`, in the curve's length units. */
export type Vec2 = readonly [x: number, y: number];

/** The tuple `[x, y]`. */
export function vec2(x: number, y: number): Vec2 {
  return [x, y];
}

/** `u + w`, componentwise. */
export function add(u: Vec2, w: Vec2): Vec2 {
  return [u[0] + w[0], u[1] + w[1]];
}

/** `u − w`, componentwise (the vector from `w` to `u`). */
export function sub(u: Vec2, w: Vec2): Vec2 {
  return [u[0] - w[0], u[1] - w[1]];
}

/** `s · u`. */
export function scale(u: Vec2, s: number): Vec2 {
  return [u[0] * s, u[1] * s];
}

/** Dot product `u · w`. */
export function dot(u: Vec2, w: Vec2): number {
  return u[0] * w[0] + u[1] * w[1];
}

/** The z component of the cross product, `u.x·w.y − u.y·w.x` (positive when `w` is counter-clockwise of `u`). */
export function cross(u: Vec2, w: Vec2): number {
  return u[0] * w[1] - u[1] * w[0];
}

/** Euclidean length `|u|`, via `Math.hypot` (no overflow or underflow in the squares). */
export function length(u: Vec2): number {
  return Math.hypot(u[0], u[1]);
}

/** Euclidean distance `|u − w|`. */
export function distance(u: Vec2, w: Vec2): number {
  return Math.hypot(u[0] - w[0], u[1] - w[1]);
}

/** Linear interpolation `u + s·(w − u)`: `u` at s = 0, `w` at s = 1; any finite s extrapolates. */
export function lerp(u: Vec2, w: Vec2, s: number): Vec2 {
  return [u[0] + s * (w[0] - u[0]), u[1] + s * (w[1] - u[1])];
}
