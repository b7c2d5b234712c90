/**
 * Plane vectors and points as a labelled tuple `[x, y]`.
 *
 * A point (a Hermite position) and a vector (a velocity or acceleration) share this type;
 * the names of fields and parameters say which is meant. The helpers are hot-path code:
 * they do not validate their arguments and always return a new tuple. Domain: finite inputs
 * whose result is within the double range; a result beyond it throws RangeError (one cheap
 * check of the output), never a silent ±Infinity.
 */

import { exponentOf, hypot, ldexp } from "./float";

/** u·w (kind 0) or u × w (kind 1) with u and w scaled to [1, 2) first: overflows only if the answer does. */
function scaledProduct(u: Vec2, w: Vec2, kind: number): number {
  const eu = exponentOf(Math.max(Math.abs(u[0]), Math.abs(u[1])));
  const ew = exponentOf(Math.max(Math.abs(w[0]), Math.abs(w[1])));
  const ux = ldexp(u[0], -eu), uy = ldexp(u[1], -eu), wx = ldexp(w[0], -ew), wy = ldexp(w[1], -ew);
  return ldexp(kind === 0 ? ux * wx + uy * wy : ux * wy - uy * wx, eu + ew);
}

/** Throws RangeError unless x is finite: `what` overflowed the double range. */
function finite(x: number, what: string): number {
  if (x - x !== 0) throw new RangeError(`${what}: the result must be within ±${Number.MAX_VALUE} (got ${x}; the inputs are too large or not finite)`);
  return x;
}

/** A point or vector in the plane, `[x, y]`, in the curve's length units. */
export type Vec2 = readonly [x: number, y: number];

/** The tuple `[x, y]`. */
export function vec2(x: number, y: number): Vec2 {
  return [x, y];
}

/** `u + w`, componentwise. */
export function add(u: Vec2, w: Vec2): Vec2 {
  const x = u[0] + w[0], y = u[1] + w[1];
  if (x - x !== 0 || y - y !== 0) finite(x - x !== 0 ? x : y, "add");
  return [x, y];
}

/** `u − w`, componentwise (the vector from `w` to `u`). */
export function sub(u: Vec2, w: Vec2): Vec2 {
  const x = u[0] - w[0], y = u[1] - w[1];
  if (x - x !== 0 || y - y !== 0) finite(x - x !== 0 ? x : y, "sub");
  return [x, y];
}

/** `s · u`. */
export function scale(u: Vec2, s: number): Vec2 {
  const x = u[0] * s, y = u[1] * s;
  if (x - x !== 0 || y - y !== 0) finite(x - x !== 0 ? x : y, "scale");
  return [x, y];
}

/** Dot product `u · w`. */
export function dot(u: Vec2, w: Vec2): number {
  const d = u[0] * w[0] + u[1] * w[1];
  return d - d === 0 ? d : finite(scaledProduct(u, w, 0), "dot");
}

/** The z component of the cross product, `u.x·w.y − u.y·w.x` (positive when `w` is counter-clockwise of `u`). */
export function cross(u: Vec2, w: Vec2): number {
  const c = u[0] * w[1] - u[1] * w[0];
  return c - c === 0 ? c : finite(scaledProduct(u, w, 1), "cross");
}

/** Euclidean length `|u|`, via `Math.hypot` (no overflow or underflow in the squares). */
export function length(u: Vec2): number {
  return finite(hypot(u[0], u[1]), "length");
}

/** Euclidean distance `|u − w|`. */
export function distance(u: Vec2, w: Vec2): number {
  const d = hypot(u[0] - w[0], u[1] - w[1]);
  return d - d === 0 ? d : finite(2 * hypot(0.5 * u[0] - 0.5 * w[0], 0.5 * u[1] - 0.5 * w[1]), "distance");
}

/**
 * Linear interpolation `u + s·(w − u)`: `u` at s = 0, `w` at s = 1; any finite s extrapolates.
 * Where w − u overflows, `u·(1 − s) + w·s` instead.
 */
export function lerp(u: Vec2, w: Vec2, s: number): Vec2 {
  let x = u[0] + s * (w[0] - u[0]), y = u[1] + s * (w[1] - u[1]);
  if (x - x !== 0 || y - y !== 0) {
    x = finite(u[0] * (1 - s) + w[0] * s, "lerp");
    y = finite(u[1] * (1 - s) + w[1] * s, "lerp");
  }
  return [x, y];
}
