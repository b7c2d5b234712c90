// Curve analyses (src/core/analysis.ts) against closed forms and brute-force dense sampling.
import fc from "fast-check";
import { propertyTimeout, runs } from "../runs";
import { describe, expect, test, vi } from "vitest";
import {
  QuinticSpline,
  chordDeviation,
  closestPoint,
  interiorMinSpeed,
  limitViolations,
  obstacleHits,
  sampleTimes,
  selfIntersection,
  selfIntersects,
  type Knot,
  type Rect,
  type TInterval,
  type Vec2,
} from "../../../src/core/index";
import { knotsArb } from "./helpers";

vi.setConfig({ testTimeout: propertyTimeout(60_000) });

const k = (t: number, p: Vec2, v: Vec2, a: Vec2): Knot => ({ t, p, v, a });
/** c(t) = (t², 0) on [0, 1]: speed 2t, acceleration 2 (the quintic reproduces the quadratic exactly). */
const square = new QuinticSpline([k(0, [0, 0], [0, 0], [2, 0]), k(1, [1, 0], [2, 0], [2, 0])]);
/** c(t) = (t³, 0): speed 3t², acceleration 6t. */
const cube = new QuinticSpline([k(0, [0, 0], [0, 0], [0, 0]), k(1, [1, 0], [3, 0], [6, 0])]);
/** The straight line c(t) = (4t, 2t). */
const line = new QuinticSpline([k(0, [0, 0], [4, 2], [0, 0]), k(1, [4, 2], [4, 2], [0, 0])]);

function expectIntervals(actual: TInterval[], expected: [number, number][], tol = 1e-12): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((iv, i) => {
    expect(Math.abs(iv.t0 - expected[i][0])).toBeLessThanOrEqual(tol);
    expect(Math.abs(iv.t1 - expected[i][1])).toBeLessThanOrEqual(tol);
  });
}

const inside = (list: readonly { t0: number; t1: number }[], t: number, slack = 0): boolean =>
  list.some((iv) => t >= iv.t0 - slack && t <= iv.t1 + slack);

/** Dense uniform sample times over [start, end]. */
function dense(s: QuinticSpline, n = 4000): number[] {
  return Array.from({ length: n + 1 }, (_, i) => s.start + ((s.end - s.start) * i) / n);
}
const speedAt = (s: QuinticSpline, t: number, order = 1): number => Math.hypot(...s.derivative(t, order));

describe("limitViolations", () => {
  test("closed forms: c = (t², 0) exceeds speed 1 on [0.5, 1]; acceleration 2 everywhere", () => {
    const r = limitViolations(square, { speed: 1, acceleration: 1 });
    expectIntervals(r.speed, [[0.5, 1]]);
    expectIntervals(r.acceleration, [[0, 1]]);
    expect(r.worstSpeed.t).toBe(1);
    expect(r.worstSpeed.value).toBeCloseTo(2, 12);
    expect(r.worstAcceleration.value).toBeCloseTo(2, 12);
    const none = limitViolations(square, { speed: 3, acceleration: 3 });
    expect(none.speed).toEqual([]);
    expect(none.acceleration).toEqual([]);
  });

  test("closed forms: c = (t³, 0): speed 3t² > 0.75 for t > 0.5, acceleration 6t > 3 for t > 0.5", () => {
    const r = limitViolations(cube, { speed: 0.75, acceleration: 3 });
    expectIntervals(r.speed, [[0.5, 1]], 1e-12);
    expectIntervals(r.acceleration, [[0.5, 1]], 1e-12);
    expect(r.worstAcceleration).toEqual({ t: 1, value: expect.closeTo(6, 12) });
  });

  test("null limits give no intervals but still the worst values", () => {
    const r = limitViolations(cube, { speed: null, acceleration: null });
    expect(r.speed).toEqual([]);
    expect(r.acceleration).toEqual([]);
    expect(r.worstSpeed.value).toBeCloseTo(3, 12);
  });

  test("intervals merge across a knot: (t², 0) on [0, 2] as two segments exceeds speed 1 on [0.5, 2]", () => {
    const chain = new QuinticSpline([k(0, [0, 0], [0, 0], [2, 0]), k(1, [1, 0], [2, 0], [2, 0]), k(2, [4, 0], [4, 0], [2, 0])]);
    expectIntervals(limitViolations(chain, { speed: 1, acceleration: null }).speed, [[0.5, 2]], 1e-12);
  });

  test("a narrow speed peak is found (sampling at 64 per segment would miss it)", () => {
    // x(t) = t + 100·(bump of width ~1e-3 in speed): use p, v data that make speed peak sharply
    const s = new QuinticSpline([k(0, [0, 0], [1, 0], [0, 0]), k(1e-3, [1e-3, 1e-3], [1, 0], [0, 0]), k(1, [1, 1e-3], [1, 0], [0, 0])]);
    const r = limitViolations(s, { speed: 1.2, acceleration: null });
    // the middle of the short segment moves up at ~1.875/1e-3 per unit t
    expect(r.speed.length).toBeGreaterThan(0);
    expect(r.speed[0].t0).toBeGreaterThan(0);
    expect(r.speed[0].t1).toBeLessThan(1e-3);
  });

  test("property: agrees with dense sampling, crossing ends sit on the limit, worst ≥ every sample", () => {
    fc.assert(
      fc.property(knotsArb(4), fc.double({ min: 0.05, max: 0.95, noNaN: true }), fc.double({ min: 0.05, max: 0.95, noNaN: true }), (ks, fs, fa) => {
        const s = new QuinticSpline(ks);
        const base = limitViolations(s, { speed: null, acceleration: null });
        fc.pre(base.worstSpeed.value > 1e-6 && base.worstAcceleration.value > 1e-6);
        const L = { speed: fs * base.worstSpeed.value, acceleration: fa * base.worstAcceleration.value };
        const r = limitViolations(s, L);
        for (const [list, order, limit, worst] of [
          [r.speed, 1, L.speed, r.worstSpeed],
          [r.acceleration, 2, L.acceleration, r.worstAcceleration],
        ] as const) {
          const scale = worst.value;
          expect(speedAt(s, worst.t, order)).toBeCloseTo(worst.value, 6);
          for (let i = 0; i < list.length; i++) {
            expect(list[i].t0).toBeLessThanOrEqual(list[i].t1);
            if (i > 0) expect(list[i].t0).toBeGreaterThan(list[i - 1].t1);
            for (const t of [list[i].t0, list[i].t1]) {
              if (t !== s.start && t !== s.end) expect(Math.abs(speedAt(s, t, order) - limit)).toBeLessThanOrEqual(1e-7 * scale);
            }
          }
          for (const t of dense(s, 800)) {
            const v = speedAt(s, t, order);
            expect(v).toBeLessThanOrEqual(worst.value * (1 + 1e-9) + 1e-12);
            if (v > limit * (1 + 1e-6)) expect(inside(list, t, 1e-9 * (s.end - s.start))).toBe(true);
            if (v < limit * (1 - 1e-6)) expect(inside(list, t, -1e-9 * (s.end - s.start))).toBe(false);
          }
        }
      }),
      runs(40),
    );
  });

  test("rejects bad limits", () => {
    expect(() => limitViolations(square, { speed: -1, acceleration: null })).toThrow(RangeError);
    expect(() => limitViolations(square, { speed: NaN, acceleration: null })).toThrow(RangeError);
    expect(() => limitViolations(square, null as never)).toThrow(TypeError);
  });
});

describe("obstacleHits", () => {
  const rect = (xmin: number, ymin: number, xmax: number, ymax: number): Rect => ({ xmin, ymin, xmax, ymax });

  test("closed forms on the line (4t, 2t): entry and exit times are x/4 or y/2 at the edges", () => {
    const hits = obstacleHits(line, [rect(1, 0, 3, 10), rect(1, 0, 3, 1), rect(5, 5, 6, 6), rect(-1, -1, 0.4, 0.1)]);
    expect(hits).toHaveLength(3);
    expect(hits[0].index).toBe(0);
    expect(hits[0].t0).toBeCloseTo(0.25, 14);
    expect(hits[0].t1).toBeCloseTo(0.75, 14);
    expect(hits[1]).toEqual({ index: 1, t0: expect.closeTo(0.25, 14), t1: expect.closeTo(0.5, 14) });
    expect(hits[2]).toEqual({ index: 3, t0: 0, t1: expect.closeTo(0.05, 14) });
  });

  test("touching only the boundary counts: through a corner, and tangent to an edge (t0 = t1)", () => {
    const corner = obstacleHits(line, [rect(2, -5, 3, 1)]);
    expect(corner).toHaveLength(1);
    expect(corner[0].t0).toBeCloseTo(0.5, 12);
    expect(corner[0].t1).toBeCloseTo(0.5, 12);
    // the parabola (2t, (2t − 1)²) touches y = 0 at t = 0.5 from above
    const parabola = new QuinticSpline([k(0, [0, 1], [2, -4], [0, 8]), k(1, [2, 1], [2, 4], [0, 8])]);
    const touch = obstacleHits(parabola, [rect(0, -1, 2, 0)]);
    expect(touch).toHaveLength(1);
    expect(touch[0].t0).toBeCloseTo(0.5, 7);
    expect(touch[0].t1).toBeCloseTo(0.5, 7);
    expect(obstacleHits(parabola, [rect(0, -1, 2, -1e-6)])).toEqual([]);
  });

  test("a curve running along an edge is inside there", () => {
    const vertical = new QuinticSpline([k(0, [1, -0.5], [0, 2], [0, 0]), k(1, [1, 1.5], [0, 2], [0, 0])]);
    const hits = obstacleHits(vertical, [rect(1, 0, 2, 1)]);
    expect(hits).toHaveLength(1);
    expect(hits[0].t0).toBeCloseTo(0.25, 14);
    expect(hits[0].t1).toBeCloseTo(0.75, 14);
  });

  test("property: agrees with brute-force dense sampling on random curves and rectangles", () => {
    fc.assert(
      fc.property(
        knotsArb(3),
        fc.array(fc.tuple(fc.double({ min: -12, max: 12, noNaN: true }), fc.double({ min: -12, max: 12, noNaN: true }), fc.double({ min: 0.1, max: 10, noNaN: true }), fc.double({ min: 0.1, max: 10, noNaN: true })), { minLength: 1, maxLength: 3 }),
        (ks, rs) => {
          const s = new QuinticSpline(ks);
          const rects = rs.map(([x, y, w, h]) => rect(x, y, x + w, y + h));
          const hits = obstacleHits(s, rects);
          const span = s.end - s.start;
          for (let i = 1; i < hits.length; i++) {
            expect(hits[i].index > hits[i - 1].index || hits[i].t0 > hits[i - 1].t1).toBe(true);
          }
          for (const t of dense(s, 2000)) {
            const [x, y] = s.point(t);
            rects.forEach((r, index) => {
              const mine = hits.filter((h) => h.index === index);
              const margin = Math.min(x - r.xmin, r.xmax - x, y - r.ymin, r.ymax - y);
              if (margin > 1e-9) expect(inside(mine, t, 1e-9 * span)).toBe(true);
              if (margin < -1e-9) expect(inside(mine, t, -1e-9 * span)).toBe(false);
            });
          }
        },
      ),
      runs(80),
    );
  });

  test("rejects malformed rectangles", () => {
    expect(() => obstacleHits(line, [rect(1, 0, 0, 1)])).toThrow(RangeError);
    expect(() => obstacleHits(line, [{ xmin: 0, ymin: 0, xmax: "1", ymax: 1 } as never])).toThrow(TypeError);
    expect(() => obstacleHits(line, null as never)).toThrow(TypeError);
  });
});

describe("closestPoint, chordDeviation, interiorMinSpeed", () => {
  test("closest point on the line (4t, 2t) to (0, 5) is its projection", () => {
    const c = closestPoint(line, [0, 5]);
    // projection parameter: ((0,5)·(4,2)) / |(4,2)|² = 10/20 = 0.5
    expect(c.t).toBeCloseTo(0.5, 12);
    expect(c.distance).toBeCloseTo(Math.hypot(2, -4), 12);
  });

  test("property: no dense sample is closer than closestPoint", () => {
    fc.assert(
      fc.property(knotsArb(3), fc.tuple(fc.double({ min: -15, max: 15, noNaN: true }), fc.double({ min: -15, max: 15, noNaN: true })), (ks, p) => {
        const s = new QuinticSpline(ks);
        const c = closestPoint(s, p);
        expect(Math.hypot(s.point(c.t)[0] - p[0], s.point(c.t)[1] - p[1])).toBeCloseTo(c.distance, 9);
        // Promised: exact up to rounding, about 1e-8 of the curve's size near a repeated root
        // (found by fast-check: a segment stopping with v = a = 0 just past p).
        const size = Math.max(1, ...ks.flatMap((kn) => [...kn.p, ...kn.v, ...kn.a].map(Math.abs)));
        for (const t of dense(s, 1000)) {
          const q = s.point(t);
          expect(Math.hypot(q[0] - p[0], q[1] - p[1])).toBeGreaterThanOrEqual(c.distance * (1 - 1e-12) - 1e-8 * size);
        }
      }),
      {
        ...runs(80),
        examples: [[[{ t: 0, p: [7.350197083695674, 0], v: [0, 0], a: [0, 0] }, { t: 0.1, p: [-4.766822891966172e-8, 0], v: [0, 0], a: [0, 0] }], [0, 0]]],
      },
    );
  });

  test("chord deviation: 0 for a straight curve; the parabola (t, t² − t) is 1/4/√2 off its chord", () => {
    const straight = new QuinticSpline([k(0, [0, 0], [2, 1], [4, 2]), k(1, [4, 2], [2, 1], [-4, -2])]);
    const d = chordDeviation(straight);
    expect(d.chord).toBeCloseTo(Math.hypot(4, 2), 14);
    expect(d.maxOffset).toBeLessThan(1e-14);
    expect(d.along[0]).toBeCloseTo(0, 14);
    expect(d.along[1]).toBeCloseTo(d.chord, 14);
    // (t, t² − t): chord from (0,0) to (1,0); farthest at t = 1/2, 1/4 below
    const p = new QuinticSpline([k(0, [0, 0], [1, -1], [0, 2]), k(1, [1, 0], [1, 1], [0, 2])]);
    expect(chordDeviation(p).maxOffset).toBeCloseTo(0.25, 14);
  });

  test("chord deviation: overshoot along the line shows in `along`; a closed curve has chord 0", () => {
    // x(t) = 3t² − 2t³ + 2·(t − t²)… use c(t) = (t(2 − t)·… ): v0 = 3 along x: overshoot past 0? use backwards start
    const back = new QuinticSpline([k(0, [0, 0], [-3, 0], [0, 0]), k(1, [1, 0], [1, 0], [0, 0])]);
    const d = chordDeviation(back);
    expect(d.along[0]).toBeLessThan(-0.1);
    const samples = dense(back, 4000).map((t) => back.point(t)[0]);
    expect(d.along[0]).toBeCloseTo(Math.min(...samples), 6);
    const closed = new QuinticSpline([k(0, [0, 0], [1, 1], [0, 0]), k(1, [0, 0], [1, -1], [0, 0])]);
    const c = chordDeviation(closed);
    expect(c.chord).toBe(0);
    expect(c.maxOffset).toBeCloseTo(Math.max(...dense(closed, 4000).map((t) => Math.hypot(...closed.point(t)))), 6);
  });

  test("interiorMinSpeed: 0 at the cusp of mirror-symmetric data; null when the speed is monotone", () => {
    const cusp = new QuinticSpline([k(0, [0, 0], [3, 4], [18, 0]), k(1, [2, 0], [3, -4], [-18, 0])]);
    const m = interiorMinSpeed(cusp);
    expect(m).not.toBeNull();
    expect(m!.t).toBeCloseTo(0.5, 6);
    expect(m!.value).toBeLessThan(1e-6);
    expect(interiorMinSpeed(line)).toBeNull();
    expect(interiorMinSpeed(cube)).toBeNull(); // speed 3t² grows: its minimum is at the start
  });
});

describe("selfIntersection", () => {
  const loop = new QuinticSpline([k(0, [0, 0], [8, 8], [0, 0]), k(1, [1, 0], [8, -8], [0, 0])]);

  test("a loop crosses itself; by symmetry at x = 1/2 with t1 = 1 − t0", () => {
    const x = selfIntersection(loop);
    expect(x).not.toBeNull();
    expect(x!.t0).toBeLessThan(x!.t1);
    expect(x!.point[0]).toBeCloseTo(0.5, 3);
    expect(x!.t0 + x!.t1).toBeCloseTo(1, 3);
    const a = loop.point(x!.t0), b = loop.point(x!.t1);
    expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeLessThan(1e-3);
    expect(selfIntersects(loop)).toBe(true);
  });

  test("no crossing: a line, a cusp, the S, and a closed curve meeting its start", () => {
    const cusp = new QuinticSpline([k(0, [0, 0], [3, 4], [18, 0]), k(1, [2, 0], [3, -4], [-18, 0])]);
    const s = new QuinticSpline([k(0, [0, 0], [6, 0], [0, 0]), k(1, [3, 2], [6, 0], [0, 0])]);
    const closed = new QuinticSpline([k(0, [0, 0], [1, 1], [0, 0]), k(1, [0, 0], [1, -1], [0, 0])]);
    for (const c of [line, cusp, s, closed]) expect(selfIntersects(c)).toBe(false);
  });

  // The oracle: the definition in selfIntersection's doc, brute force over every pair, written
  // apart from the code under test. Sides within a factor 4 of the margin δ either way are
  // "rounding decides": such polylines are skipped unless a clear crossing exists elsewhere.
  type Verdict = "crosses" | "no crossing" | "rounding decides";
  function bruteCrossing(s: QuinticSpline, n: number): Verdict {
    const raw = Array.from(sampleTimes(s, n), (t) => s.point(t));
    const big = Math.max(...raw.map((p) => Math.max(Math.abs(p[0]), Math.abs(p[1]))));
    if (big === 0) return "no crossing";
    // scaled by a power of two to coordinates ~1: tiny or huge curves are judged by their shape
    const e = Math.floor(Math.log2(big)), e1 = Math.trunc(e / 2);
    const pts = raw.map((p): Vec2 => [p[0] * 2 ** -e1 * 2 ** -(e - e1), p[1] * 2 ** -e1 * 2 ** -(e - e1)]);
    const m = Math.max(...pts.map((p) => Math.max(Math.abs(p[0]), Math.abs(p[1]))));
    const delta = 2 ** -40 * m, lo = delta / 4, hi = delta * 4;
    const sub = (a: Vec2, b: Vec2): Vec2 => [a[0] - b[0], a[1] - b[1]];
    const len = (a: Vec2): number => Math.hypot(a[0], a[1]);
    /** Signed distance of c from the line through a and b. */
    const side = (a: Vec2, b: Vec2, c: Vec2): number => {
      const u = sub(b, a), w = sub(c, a);
      return (u[0] * w[1] - u[1] * w[0]) / len(u);
    };
    /** Distance of c from the segment ab. */
    const toSegment = (a: Vec2, b: Vec2, c: Vec2): number => {
      const u = sub(b, a), w = sub(c, a), uu = u[0] * u[0] + u[1] * u[1];
      const f = uu > 0 ? Math.min(1, Math.max(0, (u[0] * w[0] + u[1] * w[1]) / uu)) : 0;
      return len(sub(c, [a[0] + f * u[0], a[1] + f * u[1]]));
    };
    let crosses = false, unsure = false;
    const last = pts.length - 1;
    for (let i = 0; i < last; i++) {
      for (let j = i + 2; j < last; j++) {
        const [a, b, c, d] = [pts[i], pts[i + 1], pts[j], pts[j + 1]];
        if (len(sub(b, a)) <= hi || len(sub(d, c)) <= hi) {
          // a piece about as short as the margin: a contact is decided by rounding
          if (Math.min(toSegment(a, b, c), toSegment(a, b, d), toSegment(c, d, a), toSegment(c, d, b)) <= hi) unsure = true;
          continue;
        }
        const ds = [side(a, b, c), side(a, b, d), side(c, d, a), side(c, d, b)];
        const opposite = ds[0] * ds[1] < 0 && ds[2] * ds[3] < 0;
        if (opposite && ds.every((x) => Math.abs(x) > hi)) crosses = true;
        else if (opposite && ds.some((x) => Math.abs(x) > lo)) unsure = true; // a crossing by a margin within 4× of δ
        // an end of one piece touching the other (within the margin band or closer): the polyline
        // passes through its own vertex, touches, or retraces; only a vertex passage clearly from
        // one side to the other, with both pieces' other ends well clear, is a crossing
        for (const [p, q, r, vp] of [[c, a, b, j], [d, a, b, j + 1], [a, c, d, i], [b, c, d, i + 1]] as const) {
          if (toSegment(q, r, p) > hi) continue;
          const inside = toSegment(q, r, p) <= lo && Math.min(len(sub(p, q)), len(sub(p, r))) > hi;
          const s1 = vp > 0 && vp < last ? side(q, r, pts[vp - 1]) : 0, s2 = vp > 0 && vp < last ? side(q, r, pts[vp + 1]) : 0;
          if (inside && Math.abs(s1) > hi && Math.abs(s2) > hi) {
            if (s1 * s2 < 0) crosses = true; // through the other piece from one side to the other
          } else {
            unsure = true;
          }
        }
      }
    }
    return crosses ? "crosses" : unsure ? "rounding decides" : "no crossing";
  }

  test("property: same answer as an O(n²) brute-force test of its definition on the same polyline", () => {
    let judged = 0;
    fc.assert(
      fc.property(knotsArb(4), (ks) => {
        const s = new QuinticSpline(ks);
        const verdict = bruteCrossing(s, 12);
        fc.pre(verdict !== "rounding decides");
        judged++;
        expect(selfIntersects(s, 12)).toBe(verdict === "crosses");
      }),
      runs(200),
    );
    // a skip is a polyline with a contact within the margin band: rare in random data
    expect(judged).toBeGreaterThan(runs(200).numRuns / 2);
  });

  test("property: the answer and its times are the same for the curve scaled by any power of two", () => {
    // scaling is exact while every number formed on the way stays a normal double: data of 0 or
    // ≥ 2^-300 in size, scaled by 2^k, |k| ≤ 600
    const flush = (u: Vec2): Vec2 => [Math.abs(u[0]) < 2 ** -300 ? 0 : u[0], Math.abs(u[1]) < 2 ** -300 ? 0 : u[1]];
    const knots = knotsArb(4).map((ks) => ks.map((kn) => ({ t: kn.t, p: flush(kn.p), v: flush(kn.v), a: flush(kn.a) })));
    fc.assert(
      fc.property(knots, fc.integer({ min: -600, max: 600 }), (ks, k) => {
        const scale = (u: Vec2): Vec2 => [u[0] * 2 ** k, u[1] * 2 ** k];
        const scaled = ks.map((kn) => ({ t: kn.t, p: scale(kn.p), v: scale(kn.v), a: scale(kn.a) }));
        const a = selfIntersection(new QuinticSpline(ks), 12), b = selfIntersection(new QuinticSpline(scaled), 12);
        expect(b === null).toBe(a === null);
        if (a !== null && b !== null) {
          expect(b.t0).toBe(a.t0);
          expect(b.t1).toBe(a.t1);
        }
      }),
      runs(100),
    );
  });

  test("a curve that runs back along itself does not cross itself: a line out and back, at any scale", () => {
    const d: Vec2 = [Math.cos(0.5), Math.sin(0.5)]; // a direction whose multiples round
    for (const f of [1, 2 ** -1000, 2 ** 1000, 1e-200, 1e200, 3.7]) {
      const p = (x: number): Vec2 => [d[0] * x * f, d[1] * x * f];
      // one segment out and back (p0 = p1), and a chain out and back with rests at the knots
      const segment = new QuinticSpline([k(0, p(0), p(3), p(0)), k(1, p(0), p(-3), p(0))]);
      const chain = new QuinticSpline([k(0, p(0), p(0), p(0)), k(1, p(2), p(0), p(0)), k(1.7, p(0.5), p(0), p(0)), k(2, p(1.5), p(0), p(0))]);
      expect(selfIntersects(segment)).toBe(false);
      expect(selfIntersects(chain)).toBe(false);
    }
  });

  test("a curve that touches itself at a point does not cross itself; one that passes through does", () => {
    // a straight run along y = 0, then a hook that comes back down and ends on it at (0, 0)
    const run = k(-1, [-1, 0], [2, 0], [0, 0]);
    const ends = new QuinticSpline([run, k(0, [1, 0], [2, 0], [0, 0]), k(1, [0, 0], [0, -3], [0, 0])]);
    expect(selfIntersects(ends)).toBe(false);
    // the same hook tangent to the run from above at (0, 0), going on to the left
    const tangent = new QuinticSpline([run, k(0, [1, 0], [2, 0], [0, 0]), k(1, [0, 0], [-2, 0], [0, 0]), k(2, [-0.5, 1], [-1, 0], [0, 0])]);
    expect(selfIntersects(tangent)).toBe(false);
    // the hook going on through the run: a crossing at (0, 0), exactly at a sample of the run
    const through = new QuinticSpline([run, k(0, [1, 0], [2, 0], [0, 0]), k(1, [0, 0], [0, -3], [0, 0]), k(2, [0, -1], [0, -1], [0, 0])]);
    const x = selfIntersection(through);
    expect(x).not.toBeNull();
    expect(Math.hypot(x!.point[0], x!.point[1])).toBeLessThan(1e-12);
  });

  test("a degenerate curve (every sample within rounding of one point) does not cross itself", () => {
    const u = 2 ** -52;
    const c = new QuinticSpline([k(0, [1, 1], [u, -u], [u, u]), k(1, [1 + u, 1], [-u, u], [u, -u]), k(2, [1, 1 + u], [u, u], [-u, u])]);
    expect(selfIntersects(c)).toBe(false);
    expect(selfIntersects(new QuinticSpline([k(0, [0, 0], [0, 0], [0, 0]), k(1, [0, 0], [0, 0], [0, 0])]))).toBe(false);
  });

  test("a loop crosses itself at any scale: scaled by 2^±1000, 1e±200 and 3.7, shifted by 10", () => {
    for (const f of [2 ** -1000, 2 ** 1000, 1e-200, 1e200, 3.7]) {
      const sc = (u: Vec2): Vec2 => [u[0] * f, u[1] * f];
      const c = new QuinticSpline([k(0, sc([0, 0]), sc([8, 8]), [0, 0]), k(1, sc([1, 0]), sc([8, -8]), [0, 0])]);
      const x = selfIntersection(c);
      expect(x).not.toBeNull();
      expect(x!.point[0] / f).toBeCloseTo(0.5, 3);
    }
    const shifted = new QuinticSpline([k(0, [10, 10], [8, 8], [0, 0]), k(1, [11, 10], [8, -8], [0, 0])]);
    expect(selfIntersects(shifted)).toBe(true);
  });

  // Every seed that ever failed in CI or a random run, as the counterexample it shrank to.
  test("seed 338309490: a three-knot chain running back along the line x ≈ 0 at 1e-9 (rounding, not a crossing)", () => {
    const c = new QuinticSpline([
      { t: 0, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 1.3610587030490406, p: [7.46717795140223e-60, -1.3330403492745654e-9], v: [0, 0], a: [0, 0] },
      { t: 1.4610587030490407, p: [3.799128442674263e-62, 0], v: [-1.9528147810335586e-58, 0], a: [0, 0] },
    ]);
    expect(selfIntersects(c, 12)).toBe(false);
    expect(selfIntersects(c)).toBe(false);
  });

  test("seed -583862812: out to (−1.7e-17, −10) and back to the start along one line (rounding, not a crossing)", () => {
    const c = new QuinticSpline([
      { t: 0, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 0.1, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 0.3185527037649454, p: [-1.6917200165035416e-17, -9.999999999999991], v: [0, 0], a: [0, 0] },
      { t: 0.42918743875152376, p: [0, 0], v: [0, 0], a: [0, 0] },
    ]);
    expect(selfIntersects(c, 12)).toBe(false);
    expect(selfIntersects(c)).toBe(false);
  });

  test("seed 20261222 (found while the margin was written): down and up through the start along x ≈ 0 at 1e-25, whose closing ray is shorter than the margin", () => {
    const c = new QuinticSpline([
      { t: 0, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 0.1, p: [3.7714351552844235e-129, 0], v: [0, 6.878295422967834e-24], a: [0, 0] },
      { t: 0.2, p: [0, 1.3282089424466637e-102], v: [0, 0], a: [0, 0] },
      { t: 0.30000000000000004, p: [0, 5e-324], v: [1.4031025901580715e-113, 0], a: [0, -8.044828724407754e-104] },
    ]);
    expect(selfIntersects(c, 12)).toBe(false);
  });

  // How its time grows with the chain (about linearly: the grid) is in the core bench's growth table.
  test("a 999-segment wave does not cross itself; with one knot pulled back across it, it does", () => {
    const ks = Array.from({ length: 1000 }, (_, i) => k(i, [i, Math.sin(i)], [1, Math.cos(i)], [0, -Math.sin(i)]));
    expect(selfIntersects(new QuinticSpline(ks), 32)).toBe(false);
    ks[600] = k(600, [598.5, Math.sin(600)], [-1, 3], [0, 0]);
    const x = selfIntersection(new QuinticSpline(ks), 32);
    expect(x).not.toBeNull();
    expect(x!.t0).toBeGreaterThan(595);
    expect(x!.t1).toBeLessThan(602);
  });
});
