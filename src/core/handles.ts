/**
 * The notes' geometric handles (§9.2): six points q0..q5 standing for the Hermite data of one
 * unit segment, v0 = q1 − q0, a0 = q2 − q0, v1 = q4 − q3, a1 = q5 − q3.
 */

import { checkKnot, type Knot } from "./knot";
import { requireList, requireVec2 } from "./validate";
import { add, sub, type Vec2 } from "./vec";

/**
 * The two knots (t = 0 and t = 1) of six handle points: p0 = q0, v0 = q1 − q0, a0 = q2 − q0,
 * p1 = q3, v1 = q4 − q3, a1 = q5 − q3. Exactly six finite points, else RangeError/TypeError.
 */
export function knotsFromHandles(q: readonly Vec2[]): [Knot, Knot] {
  const where = "knotsFromHandles";
  const list = requireList(q, "q", where, 6, true);
  const [q0, q1, q2, q3, q4, q5] = Array.from({ length: 6 }, (_, i) => requireVec2(list[i], `q[${i}]`, where));
  return [
    { t: 0, p: q0, v: sub(q1, q0), a: sub(q2, q0) },
    { t: 1, p: q3, v: sub(q4, q3), a: sub(q5, q3) },
  ];
}

/**
 * The six handle points of two knots, the inverse of `knotsFromHandles`: q0 = p0,
 * q1 = p0 + v0, q2 = p0 + a0, q3 = p1, q4 = p1 + v1, q5 = p1 + a1. The vectors are used as
 * given (derivatives per unit t); the knots' times are not encoded. Round trip exact up to
 * one rounding per coordinate.
 */
export function handlesFromKnots(k0: Knot, k1: Knot): Vec2[] {
  const a = checkKnot(k0, "k0", "handlesFromKnots");
  const b = checkKnot(k1, "k1", "handlesFromKnots");
  return [a.p, add(a.p, a.v), add(a.p, a.a), b.p, add(b.p, b.v), add(b.p, b.a)];
}
