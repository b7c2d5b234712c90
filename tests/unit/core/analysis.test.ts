// Curve analyses (src/core/analysis.ts) against closed forms and brute-force dense sampling.
import fc from "fast-check";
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

vi.setConfig({ testTimeout: 60_000 });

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
      { numRuns: 40 },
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
      { numRuns: 80 },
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
        numRuns: 80,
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

  test("property: same answer as an O(n²) brute-force test on the same polyline", () => {
    fc.assert(
      fc.property(knotsArb(4), (ks) => {
        const s = new QuinticSpline(ks);
        const n = 12;
        const ts = sampleTimes(s, n);
        // crossing is scale invariant: brute force on the polyline scaled by a power of two to
        // coordinates ~1, so that tiny or huge curves are judged by their shape, not by underflow
        const raw = Array.from(ts, (t) => s.point(t));
        const m = Math.max(...raw.map((p) => Math.max(Math.abs(p[0]), Math.abs(p[1]))));
        const e = m > 0 ? Math.floor(Math.log2(m)) : 0, e1 = Math.trunc(e / 2);
        const pts = raw.map((p): Vec2 => [p[0] * 2 ** -e1 * 2 ** -(e - e1), p[1] * 2 ** -e1 * 2 ** -(e - e1)]);
        const o = (a: Vec2, b: Vec2, c: Vec2): number => (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        // A pair of segments whose boxes meet and with a point (nearly) on the other's line is
        // judged by rounding alone (e.g. a path that runs back along itself): such polylines
        // have no answer to compare, so they are skipped unless a clear crossing exists elsewhere.
        const TOL = 1e-12;
        const meet = (a: Vec2, b: Vec2, c: Vec2, d: Vec2): boolean =>
          Math.min(a[0], b[0]) <= Math.max(c[0], d[0]) && Math.min(c[0], d[0]) <= Math.max(a[0], b[0]) &&
          Math.min(a[1], b[1]) <= Math.max(c[1], d[1]) && Math.min(c[1], d[1]) <= Math.max(a[1], b[1]);
        let brute = false, ambiguous = false;
        for (let i = 0; i + 1 < pts.length; i++) {
          for (let j = i + 2; j + 1 < pts.length; j++) {
            const [a, b, c, d] = [pts[i], pts[i + 1], pts[j], pts[j + 1]];
            const os = [o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b)];
            if (os[0] * os[1] < 0 && os[2] * os[3] < 0 && os.every((x) => Math.abs(x) > TOL)) brute = true;
            else if (meet(a, b, c, d) && os.some((x) => Math.abs(x) <= TOL)) ambiguous = true;
          }
        }
        if (!brute) fc.pre(!ambiguous);
        expect(selfIntersects(s, n)).toBe(brute);
      }),
      { numRuns: 200 },
    );
  });

  test("a 999-segment chain is checked quickly", () => {
    const ks = Array.from({ length: 1000 }, (_, i) => k(i, [i, Math.sin(i)], [1, Math.cos(i)], [0, -Math.sin(i)]));
    const s = new QuinticSpline(ks);
    const t0 = performance.now();
    expect(selfIntersects(s, 32)).toBe(false);
    expect(performance.now() - t0).toBeLessThan(5000);
  });
});
