// quinticToCubics (src/core/cubic-pieces.ts): cubic Bézier pieces within a tolerance of a quintic
// segment, checked against the quintic evaluated by QuinticSpline (power form, Horner) and the
// pieces evaluated by Bernstein's formula written out here; the bound against a closed form.
import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { QuinticSpline, quinticBezier, quinticToCubics, splitBezier, type Vec2 } from "../../../src/core/index";
import { runs } from "../runs";
import { knotsArb } from "./helpers";

/** A cubic Bézier at u ∈ [0, 1], by the Bernstein polynomials. */
function cubicAt(b: readonly Vec2[], u: number): Vec2 {
  const w = [(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3];
  return [w.reduce((s, wi, i) => s + wi * b[i][0], 0), w.reduce((s, wi, i) => s + wi * b[i][1], 0)];
}

/** Largest distance, over `n` + 1 samples of each piece, between a piece and the quintic segment `i` of `spline` at the same parameter. */
function worstDistance(spline: QuinticSpline, i: number, pieces: readonly Vec2[][], spans: readonly [number, number][], n = 40): number {
  const [t0, t1] = [spline.knots[i].t, spline.knots[i + 1].t];
  let worst = 0;
  pieces.forEach((b, k) => {
    const [s0, s1] = spans[k];
    for (let j = 0; j <= n; j++) {
      const s = s0 + ((s1 - s0) * j) / n;
      const c = cubicAt(b, j / n);
      const q = spline.point(t0 + s * (t1 - t0));
      worst = Math.max(worst, Math.hypot(c[0] - q[0], c[1] - q[1]));
    }
  });
  return worst;
}

const size = (pts: readonly Vec2[]): number => Math.max(1e-300, ...pts.flatMap((p) => p.map(Math.abs)));

describe("quinticToCubics", () => {
  it("y = s⁵ (x = s): one piece, the Hermite cubic 3s³ − 2s², with the convex-hull bound 3/10 ≥ the true error max s²(1 − s)²(s + 2)", () => {
    const q: Vec2[] = [0, 1, 2, 3, 4, 5].map((i) => [i / 5, i === 5 ? 1 : 0]);
    const r = quinticToCubics(q, 1);
    expect(r.pieces).toHaveLength(1);
    expect(r.bound).toBeCloseTo(3 / 10, 14);
    const [c] = r.pieces;
    for (const s of [0, 0.2, 0.5, 0.9, 1]) {
      const [x, y] = cubicAt(c, s);
      expect(x).toBeCloseTo(s, 14);
      expect(y).toBeCloseTo(3 * s ** 3 - 2 * s ** 2, 14);
    }
    let trueMax = 0;
    for (let k = 0; k <= 1000; k++) trueMax = Math.max(trueMax, (k / 1000) ** 2 * (1 - k / 1000) ** 2 * (k / 1000 + 2));
    expect(trueMax).toBeLessThanOrEqual(r.bound);
    expect(trueMax).toBeGreaterThan(0.15);
    // Halving: each half's bound is about 1/16 of the whole's (the error falls as the 4th power).
    const halves = quinticToCubics(q, 0.29);
    expect(halves.pieces).toHaveLength(2);
    expect(halves.bound).toBeLessThan(r.bound / 8);
  });

  it("a quintic that is a cubic raised to degree 5 is that cubic, with bound 0", () => {
    const c: Vec2[] = [[0, 0], [1, 2], [3, -1], [4, 1]];
    const at = (a: Vec2, b: Vec2, f: number): Vec2 => [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
    const d = [c[0], at(c[1], c[0], 1 / 4), at(c[2], c[1], 2 / 4), at(c[3], c[2], 3 / 4), c[3]];
    const q = [d[0], at(d[1], d[0], 1 / 5), at(d[2], d[1], 2 / 5), at(d[3], d[2], 3 / 5), at(d[4], d[3], 4 / 5), d[4]];
    const r = quinticToCubics(q, 1e-12);
    expect(r.pieces).toHaveLength(1);
    expect(r.bound).toBeLessThan(1e-14);
    r.pieces[0].forEach((p, i) => expect(Math.hypot(p[0] - c[i][0], p[1] - c[i][1])).toBeLessThan(1e-14));
  });

  it("every piece is within its bound of the quintic at the same parameter, the bound within the tolerance; the pieces join with equal derivatives (C¹) from q0 to q5", () => {
    fc.assert(
      fc.property(knotsArb(4), fc.double({ min: 1e-6, max: 1e-2, noNaN: true }), (ks, rel) => {
        const spline = new QuinticSpline(ks);
        for (let i = 0; i < spline.segmentCount; i++) {
          const q = quinticBezier(ks[i], ks[i + 1]);
          const scale = size(q);
          const tol = rel * scale;
          const r = quinticToCubics(q, tol, 20);
          expect(r.bound).toBeLessThanOrEqual(tol);
          // rounding in both evaluations: far below 1e-10 of the size
          expect(worstDistance(spline, i, r.pieces, r.spans)).toBeLessThanOrEqual(r.bound + 1e-10 * scale);
          expect(r.pieces[0][0]).toEqual(q[0]);
          expect(r.pieces[r.pieces.length - 1][3]).toEqual(q[5]);
          expect(r.spans[0][0]).toBe(0);
          expect(r.spans[r.spans.length - 1][1]).toBe(1);
          for (let k = 1; k < r.pieces.length; k++) {
            const [a, b] = [r.pieces[k - 1], r.pieces[k]];
            expect(b[0]).toEqual(a[3]);
            expect(r.spans[k][0]).toBe(r.spans[k - 1][1]);
            // derivative in the quintic's own parameter: 3(B1 − B0)/(its span), the same from both sides
            const wa = r.spans[k - 1][1] - r.spans[k - 1][0], wb = r.spans[k][1] - r.spans[k][0];
            for (const d of [0, 1]) expect(Math.abs((3 * (a[3][d] - a[2][d])) / wa - (3 * (b[1][d] - b[0][d])) / wb)).toBeLessThanOrEqual(1e-9 * scale / Math.min(wa, wb));
          }
        }
      }),
      runs(60),
    );
  });

  it("stops at maxDepth and reports the bound it reached", () => {
    const q: Vec2[] = [[0, 0], [1, 10], [2, -10], [3, 10], [4, -10], [5, 0]];
    const r = quinticToCubics(q, 1e-9, 3);
    expect(r.pieces).toHaveLength(8);
    expect(r.bound).toBeGreaterThan(1e-9);
    expect(quinticToCubics(q, 1e-3, 3).bound).toBeLessThanOrEqual(r.bound);
    expect(() => quinticToCubics(q.slice(0, 4), 1)).toThrow(/6 control points/);
  });
});

describe("splitBezier", () => {
  it("the halves trace the curve: left at u is the whole at u/2, right at u is the whole at (1 + u)/2", () => {
    const b: Vec2[] = [[0, 0], [1, 3], [4, -2], [5, 1]];
    const [l, r] = splitBezier(b);
    for (const u of [0, 0.3, 0.7, 1]) {
      const [a, w] = [cubicAt(l, u), cubicAt(b, u / 2)];
      expect(Math.hypot(a[0] - w[0], a[1] - w[1])).toBeLessThan(1e-14);
      const [c, z] = [cubicAt(r, u), cubicAt(b, (1 + u) / 2)];
      expect(Math.hypot(c[0] - z[0], c[1] - z[1])).toBeLessThan(1e-14);
    }
  });
});
