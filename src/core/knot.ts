/**
 * A Hermite knot: the position, velocity and acceleration a curve must have at one time.
 */

import { describe, requireFinite, requireList, requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

/**
 * Hermite data at time `t`: position `p = c(t)`, velocity `v = c′(t)` (length per unit t)
 * and acceleration `a = c″(t)` (length per unit t²). Derivatives are with respect to the
 * global time t, not the local segment parameter.
 */
export interface Knot {
  t: number;
  p: Vec2;
  v: Vec2;
  a: Vec2;
  /** Jerk c‴ (per unit t³), for the degree-7 and 9 Hermite segments (`HermiteSpline`); absent = [0, 0]; the quintic and cubic ignore it. */
  j?: Vec2;
  /** Snap c⁗ (per unit t⁴), for the degree-9 segments; absent = [0, 0]. */
  s?: Vec2;
}

/** A knot at time `t`; velocity and acceleration default to zero. No validation (see `checkKnot`). */
export function knot(t: number, p: Vec2, v: Vec2 = [0, 0], a: Vec2 = [0, 0]): Knot {
  return { t, p, v, a };
}

/** Whether two knots hold the same numbers (t, p, v, a, and j, s with absent as [0, 0], compared exactly, by value; one object always counts as the same). */
export function sameKnot(a: Knot, b: Knot): boolean {
  return a === b || a.t === b.t && a.p[0] === b.p[0] && a.p[1] === b.p[1] && a.v[0] === b.v[0] && a.v[1] === b.v[1] && a.a[0] === b.a[0] && a.a[1] === b.a[1] && sameHigher(a.j, b.j) && sameHigher(a.s, b.s);
}

/**
 * Whether `value` holds exactly `k`'s numbers (Object.is: −0 is not 0), in pairs p, v, a, and j,
 * s exactly where k has them: then checkKnot(value) would give a copy equal to k.
 */
function identical(value: unknown, k: Knot): boolean {
  if (typeof value !== "object" || value === null) return false;
  const o = value as Record<string, unknown>;
  return Object.is(o.t, k.t) && samePair(o.p, k.p) && samePair(o.v, k.v) && samePair(o.a, k.a) && samePair(o.j, k.j) && samePair(o.s, k.s);
}

/** `x` is absent where `mine` is, else a pair holding exactly its numbers. */
function samePair(x: unknown, mine: Vec2 | undefined): boolean {
  if (mine === undefined) return x === undefined;
  return Array.isArray(x) && x.length === 2 && Object.is(x[0], mine[0]) && Object.is(x[1], mine[1]);
}

/** Two optional higher derivatives equal by value, absent counting as [0, 0]. */
function sameHigher(a: Vec2 | undefined, b: Vec2 | undefined): boolean {
  return a === b || ((a?.[0] ?? 0) === (b?.[0] ?? 0) && (a?.[1] ?? 0) === (b?.[1] ?? 0));
}

/**
 * Checks that `value` is a knot with finite `t` and finite `[x, y]` pairs `p`, `v`, `a` (and `j`,
 * `s` when present), and returns a frozen copy (with `j`, `s` only when given). `field` names it
 * in messages (e.g. `knots[2]`), `where` names the caller.
 */
export function checkKnot(value: unknown, field: string, where: string): Readonly<Knot> {
  if (typeof value !== "object" || value === null) {
    throw new TypeError(`${where}: ${field} must be a knot {t, p, v, a} (got ${describe(value)})`);
  }
  const k = value as Record<string, unknown>;
  const t = requireFinite(k.t, `${field}.t`, where);
  const p = requireVec2(k.p, `${field}.p`, where);
  const v = requireVec2(k.v, `${field}.v`, where);
  const a = requireVec2(k.a, `${field}.a`, where);
  const out: Knot = { t, p, v, a };
  if (k.j !== undefined) out.j = requireVec2(k.j, `${field}.j`, where);
  if (k.s !== undefined) out.s = requireVec2(k.s, `${field}.s`, where);
  return Object.freeze(out);
}

/**
 * Checks a knot list: at least `minCount` knots, each valid (see `checkKnot`), times strictly
 * increasing. Returns a frozen array of frozen copies; where `reuse[i]` (an earlier result) holds
 * the same numbers as knot i, with the same fields present, it is that copy itself (no new one).
 */
export function checkKnots(value: unknown, where: string, minCount = 2, reuse: readonly Readonly<Knot>[] = []): readonly Readonly<Knot>[] {
  const list = requireList(value, "knots", where, minCount, false);
  const out: Readonly<Knot>[] = [];
  for (let i = 0; i < list.length; i++) {
    const k = i < reuse.length && identical(list[i], reuse[i]) ? reuse[i] : checkKnot(list[i], `knots[${i}]`, where);
    if (i > 0 && !(k.t > out[i - 1].t)) {
      throw new RangeError(
        `${where}: knots[${i}].t must be greater than knots[${i - 1}].t (got ${describe(k.t)} after ${describe(out[i - 1].t)})`,
      );
    }
    out.push(k);
  }
  return Object.freeze(out);
}
