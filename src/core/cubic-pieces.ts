import type { Vec2 } from "./vec";

/** Cubic Bézier pieces standing in for a quintic, and how far they may be from it. */
export interface CubicPieces {
  /** Control points [B0, B1, B2, B3] of each piece, in order along the curve; B3 of one is B0 of the next. */
  pieces: Vec2[][];
  /** Each piece's parameter interval [s0, s1] ⊆ [0, 1] of the quintic. */
  spans: [number, number][];
  /** The largest bound over the pieces: no point of a piece is farther than this from the quintic's point at the same parameter. */
  bound: number;
}

/** The midpoint, halved first so it cannot overflow (exact but for subnormals). */
const mid = (a: Vec2, b: Vec2): Vec2 => [a[0] / 2 + b[0] / 2, a[1] / 2 + b[1] / 2];

/** Throws RangeError unless every coordinate of `points` is finite (`what` overflowed the double range). */
function finitePoints(points: readonly Vec2[], what: string): void {
  for (const p of points) if (p[0] - p[0] !== 0 || p[1] - p[1] !== 0) throw new RangeError(`${what}: control points must be finite and their cubic's within ±${Number.MAX_VALUE} (the curve is too large)`);
}

/** de Casteljau at s = ½: the control points of both halves of a Bézier curve of any degree (finite points in, finite out: midpoints never overflow). */
export function splitBezier(points: readonly Vec2[]): [Vec2[], Vec2[]] {
  const left: Vec2[] = [points[0]];
  const right: Vec2[] = [points[points.length - 1]];
  let row = [...points];
  while (row.length > 1) {
    row = row.slice(1).map((p, i) => mid(row[i], p));
    left.push(row[0]);
    right.unshift(row[row.length - 1]);
  }
  return [left, right];
}

/**
 * The cubic with the quintic Bézier `q`'s (6 control points, s ∈ [0, 1]) end points and end
 * derivatives, and the bound on their distance at equal s: the cubic raised to degree 5 differs
 * from `q` only in its third and fourth control points, and a Bézier curve lies in the convex hull
 * of its control points, so |q(s) − c(s)| ≤ max |Δ2|, |Δ3| for every s.
 */
function hermiteCubic(q: readonly Vec2[]): { cubic: Vec2[]; bound: number } {
  const at = (a: Vec2, b: Vec2, f: number): Vec2 => [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
  // c′(0) = 3(C1 − C0) = q′(0) = 5(Q1 − Q0), and likewise at s = 1.
  const c: Vec2[] = [q[0], at(q[0], q[1], 5 / 3), at(q[5], q[4], 5 / 3), q[5]];
  finitePoints(c, "quinticToCubics");
  // Degree 3 → 4 → 5: E_i = (i/n) C_{i−1} + (1 − i/n) C_i.
  const raise = (p: readonly Vec2[]): Vec2[] => {
    const n = p.length;
    return Array.from({ length: n + 1 }, (_, i): Vec2 => (i === 0 ? p[0] : i === n ? p[n - 1] : at(p[i], p[i - 1], i / n)));
  };
  const e = raise(raise(c));
  // Halved before the differences, so a bound near the double range stays finite (then doubled).
  const gap = (a: Vec2, b: Vec2): number => 2 * Math.hypot(a[0] / 2 - b[0] / 2, a[1] / 2 - b[1] / 2);
  const bound = Math.max(gap(q[2], e[2]), gap(q[3], e[3]));
  return { cubic: c, bound };
}

/**
 * Cubic Bézier pieces within `tolerance` of a quintic Bézier curve `q` (its 6 control points,
 * parameter s ∈ [0, 1]): on each parameter interval the piece is the cubic with the quintic's end
 * points and end derivatives there, so the pieces join with matching tangents (C¹); an interval
 * whose bound (see hermiteCubic: the convex-hull bound, an upper bound, not an estimate from
 * samples) exceeds `tolerance` is halved, at most `maxDepth` times (2^maxDepth pieces at most).
 * The error of such a piece falls as the 4th power of its length, so a few pieces per segment
 * reach 1e-4 of the curve's size. `bound` reports what was reached (above `tolerance` only when
 * maxDepth stopped the halving). Rounding in the arithmetic is not counted (relative 1e-15).
 * Finite points in, finite out, or a RangeError where a cubic's control point or the bound would
 * leave the double range.
 */
export function quinticToCubics(q: readonly Vec2[], tolerance: number, maxDepth = 12): CubicPieces {
  if (q.length !== 6) throw new RangeError(`quinticToCubics: expected 6 control points, got ${q.length}`);
  finitePoints(q, "quinticToCubics");
  const pieces: Vec2[][] = [];
  const spans: [number, number][] = [];
  let worst = 0;
  const visit = (part: readonly Vec2[], depth: number, s0: number, s1: number): void => {
    const { cubic, bound } = hermiteCubic(part);
    if (bound - bound !== 0) throw new RangeError(`quinticToCubics: the error bound must be within ±${Number.MAX_VALUE} (the curve is too large)`);
    if (bound <= tolerance || depth >= maxDepth) {
      pieces.push(cubic);
      spans.push([s0, s1]);
      worst = Math.max(worst, bound);
      return;
    }
    const [left, right] = splitBezier(part);
    const sm = (s0 + s1) / 2;
    visit(left, depth + 1, s0, sm);
    visit(right, depth + 1, sm, s1);
  };
  visit(q, 0, 0, 1);
  return { pieces, spans, bound: worst };
}
