import { exactSixPoints } from "../core/exact-hermite";
import { simplestRational, toNumber, type Rational } from "../core/rational";
import type { SixPointsState } from "./state";

/**
 * The rational a stored double stands for: `typed` (the rational the student typed) when the
 * double is its rounding, else the simplest rational that rounds to the double (0.2 → 1/5).
 */
export function standsFor(stored: number, typed?: Rational): Rational {
  return typed !== undefined && toNumber(typed) === stored ? typed : simplestRational(stored);
}

/** Exercise 1's Hermite data exactly, in the notes' order p0, v0, a0, p1, v1, a1, each [x, y]. */
export type ExactSixPointData = [Rational, Rational][];

/**
 * Exercise 1 exactly: the Hermite data (derivatives with respect to t) of the quintic through the
 * six points at their times, each coordinate and time the rational `exact(kind, i, stored)` says
 * it stands for (kind "x", "y" or "t"; see standsFor). Null when two times stand for the same
 * rational (the system is singular). Gauss–Jordan in BigInt rationals: exact, no rounding.
 */
export function exactSixPointData(six: SixPointsState, exact: (kind: "x" | "y" | "t", i: number, stored: number) => Rational): ExactSixPointData | null {
  const times = six.times.map((t, i) => exact("t", i, t));
  const xs = six.points.map((p, i) => exact("x", i, p[0]));
  const ys = six.points.map((p, i) => exact("y", i, p[1]));
  let x: ReturnType<typeof exactSixPoints>, y: ReturnType<typeof exactSixPoints>;
  try {
    x = exactSixPoints(xs, times);
    y = exactSixPoints(ys, times);
  } catch {
    return null;
  }
  return [
    [x[0].p, y[0].p],
    [x[0].v, y[0].v],
    [x[0].a, y[0].a],
    [x[1].p, y[1].p],
    [x[1].v, y[1].v],
    [x[1].a, y[1].a],
  ];
}
