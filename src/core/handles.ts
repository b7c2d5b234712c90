/**
 * The notes' geometric handles (§9.2): six points q0..q5 standing for the Hermite data of one
 * unit segment, v0 = q1 − q0, a0 = q2 − q0, v1 = q4 − q3, a1 = q5 − q3.
 */

import { checkKnot, type Knot } from "./knot";
import { describe, requireList, requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

/** a + sign·b per axis; RangeError naming `field` if it leaves the double range. */
function combine(a: Vec2, b: Vec2, sign: number, field: string, where: string): Vec2 {
  const x = a[0] + sign * b[0], y = a[1] + sign * b[1];
  if (!(Number.isFinite(x) && Number.isFinite(y))) {
    throw new RangeError(`${where}: ${field} must be within ±${describe(Number.MAX_VALUE)} (got [${describe(x)}, ${describe(y)}])`);
  }
  return [x, y];
}

/**
 * The two knots (t = 0 and t = 1) of six handle points: p0 = q0, v0 = q1 − q0, a0 = q2 − q0,
 * p1 = q3, v1 = q4 − q3, a1 = q5 − q3. Exactly six finite points, else RangeError/TypeError;
 * RangeError naming the difference (e.g. `q[1] − q[0]`) if it exceeds the double range.
 */
export function knotsFromHandles(q: readonly Vec2[]): [Knot, Knot] {
  const where = "knotsFromHandles";
  const list = requireList(q, "q", where, 6, true);
  const [q0, q1, q2, q3, q4, q5] = Array.from({ length: 6 }, (_, i) => requireVec2(list[i], `q[${i}]`, where));
  return [
    { t: 0, p: q0, v: combine(q1, q0, -1, "q[1] − q[0]", where), a: combine(q2, q0, -1, "q[2] − q[0]", where) },
    { t: 1, p: q3, v: combine(q4, q3, -1, "q[4] − q[3]", where), a: combine(q5, q3, -1, "q[5] − q[3]", where) },
  ];
}

/**
 * The six handle points of two knots, the inverse of `knotsFromHandles`: q0 = p0,
 * q1 = p0 + v0, q2 = p0 + a0, q3 = p1, q4 = p1 + v1, q5 = p1 + a1. The vectors are used as
 * given (derivatives per unit t); the knots' times are not encoded. Round trip exact up to
 * one rounding per coordinate. RangeError naming the sum (e.g. `k0.p + k0.v`) if it exceeds
 * the double range.
 */
export function handlesFromKnots(k0: Knot, k1: Knot): Vec2[] {
  const where = "handlesFromKnots";
  const a = checkKnot(k0, "k0", where);
  const b = checkKnot(k1, "k1", where);
  return [
    a.p, combine(a.p, a.v, 1, "k0.p + k0.v", where), combine(a.p, a.a, 1, "k0.p + k0.a", where),
    b.p, combine(b.p, b.v, 1, "k1.p + k1.v", where), combine(b.p, b.a, 1, "k1.p + k1.a", where),
  ];
}
