// Playback timing, motion profile, curvature comb and figure 7 (src/core/motion.ts).
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test } from "vitest";
import {
  QuinticSpline,
  curvatureComb,
  motionProfile,
  parabolaAt,
  parabolaControls,
  playbackElapsed,
  playbackT,
  quadraticBezier,
  sampleTimes,
  type Knot,
  type Vec2,
} from "../../../src/core/index";
import { deCasteljau, knotsArb, vec } from "./helpers";

const k = (t: number, p: Vec2, v: Vec2, a: Vec2): Knot => ({ t, p, v, a });

describe("playbackT / playbackElapsed", () => {
  test("linear in elapsed time, done at the end without loop", () => {
    expect(playbackT(0, 0, 1, 4, false)).toEqual({ t: 0, done: false });
    expect(playbackT(1, 0, 1, 4, false)).toEqual({ t: 0.25, done: false });
    expect(playbackT(2, 2, 6, 4, false)).toEqual({ t: 4, done: false });
    expect(playbackT(4, 0, 1, 4, false)).toEqual({ t: 1, done: true });
    expect(playbackT(1e9, 0, 1, 4, false)).toEqual({ t: 1, done: true });
    expect(playbackT(Infinity, 0, 1, 4, false)).toEqual({ t: 1, done: true });
  });

  test("loop repeats and never finishes", () => {
    expect(playbackT(5, 0, 1, 4, true)).toEqual({ t: 0.25, done: false });
    expect(playbackT(8, 0, 2, 4, true)).toEqual({ t: 0, done: false });
    expect(playbackT(Infinity, 0, 2, 4, true)).toEqual({ t: 0, done: false });
  });

  test("negative and NaN elapsed count as 0; backwards ranges stay inside", () => {
    expect(playbackT(-3, 1, 2, 4, false)).toEqual({ t: 1, done: false });
    expect(playbackT(NaN, 1, 2, 4, true)).toEqual({ t: 1, done: false });
    expect(playbackT(1, 2, 0, 2, false)).toEqual({ t: 1, done: false });
  });

  test("rejects bad durations and ranges", () => {
    expect(() => playbackT(0, 0, 1, 0, false)).toThrow(RangeError);
    expect(() => playbackT(0, 0, 1, -1, false)).toThrow(RangeError);
    expect(() => playbackT(0, 0, 1, Infinity, false)).toThrow(RangeError);
    expect(() => playbackT(0, NaN, 1, 1, false)).toThrow(RangeError);
    expect(() => playbackElapsed(0, 0, 1, 0)).toThrow(RangeError);
  });

  test("property: playbackElapsed inverts playbackT; t stays in range", () => {
    fc.assert(
      fc.property(
        fc.double({ min: -100, max: 100, noNaN: true }),
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        fc.double({ min: 0.5, max: 120, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (start, len, duration, f) => {
          const end = start + len;
          const t = start + f * len;
          const e = playbackElapsed(t, start, end, duration);
          expect(e).toBeGreaterThanOrEqual(0);
          expect(e).toBeLessThanOrEqual(duration);
          const back = playbackT(e, start, end, duration, false);
          expect(Math.abs(back.t - t)).toBeLessThanOrEqual(1e-12 * (1 + Math.abs(start) + len));
          const looped = playbackT(e + 3 * duration, start, end, duration, true);
          expect(looped.t).toBeGreaterThanOrEqual(start);
          expect(looped.t).toBeLessThanOrEqual(end);
          // one full period later the loop is back at t (t = end wraps to start)
          // (modulo the period: rounding of e + 3·duration may land just before a wrap)
          const gap = Math.abs(looped.t - t);
          expect(Math.min(gap, Math.abs(len - gap))).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(start) + len));
        },
      ),
    );
  });
});

describe("motionProfile", () => {
  test("matches derivative() and curvature() at every sample", () => {
    // data rounded away from the subnormal/underflow range, where curvature is not comparable
    const tidy = (x: number): number => (Math.abs(x) < 1e-6 ? 0 : x);
    fc.assert(
      fc.property(knotsArb(4), (raw) => {
        const ks = raw.map((q) => ({ t: q.t, p: [tidy(q.p[0]), tidy(q.p[1])] as const, v: [tidy(q.v[0]), tidy(q.v[1])] as const, a: [tidy(q.a[0]), tidy(q.a[1])] as const }));
        const s = new QuinticSpline(ks);
        const m = motionProfile(s, 16);
        expect(Array.from(m.t)).toEqual(Array.from(sampleTimes(s, 16)));
        m.t.forEach((t, i) => {
          const rel = (a: number, b: number): void => expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(b)));
          rel(m.speed[i], Math.hypot(...s.derivative(t, 1)));
          rel(m.acceleration[i], Math.hypot(...s.derivative(t, 2)));
          rel(m.jerk[i], Math.hypot(...s.derivative(t, 3)));
          const kappa = s.curvature(t);
          // curvature compared where it is well conditioned (not at a near-stop or in subnormal data)
          if (m.speed[i] > 1e-6 && Number.isFinite(kappa) && Math.abs(kappa) < 1e6) rel(m.curvature[i], kappa);
        });
      }),
      runs(50),
    );
  });
});

describe("curvatureComb", () => {
  // the parabola (t, t²): κ = 2 / (1 + 4t²)^(3/2), turning counter-clockwise
  const parabola = new QuinticSpline([k(0, [0, 0], [1, 0], [0, 2]), k(1, [1, 1], [1, 2], [0, 2])]);

  test("closed form on the parabola (t, t²): teeth of length κ·scale along the right normal", () => {
    const n = 10, scale = 0.5;
    const comb = curvatureComb(parabola, n, scale);
    expect(comb).toHaveLength(4 * (n + 1));
    for (let j = 0; j <= n; j++) {
      const t = j / n;
      const speed = Math.hypot(1, 2 * t);
      const kappa = 2 / Math.pow(1 + 4 * t * t, 1.5);
      const nx = (2 * t) / speed, ny = -1 / speed; // (c′y, −c′x)/|c′|
      const want = [t, t * t, t + nx * kappa * scale, t * t + ny * kappa * scale];
      for (let q = 0; q < 4; q++) expect(comb[4 * j + q]).toBeCloseTo(want[q], 12);
    }
    // the first tooth points straight down, away from the centre of curvature (0, 1/2)
    expect(comb[3]).toBeCloseTo(-1, 12);
  });

  test("zero teeth on a straight line, cut to maxLength, zero at an exact cusp, deterministic", () => {
    const line = new QuinticSpline([k(0, [0, 0], [4, 2], [0, 0]), k(1, [4, 2], [4, 2], [0, 0])]);
    const c = curvatureComb(line, 8, 3);
    for (let j = 0; j < c.length; j += 4) {
      expect(c[j + 2]).toBeCloseTo(c[j], 14);
      expect(c[j + 3]).toBeCloseTo(c[j + 1], 14);
    }
    const cut = curvatureComb(parabola, 10, 100, 0.25);
    for (let j = 0; j < cut.length; j += 4) {
      expect(Math.hypot(cut[j + 2] - cut[j], cut[j + 3] - cut[j + 1])).toBeLessThanOrEqual(0.25 + 1e-12);
    }
    // (t², 0)·… at rest at t = 0: c′(0) = 0 exactly → tooth of length 0
    const rest = new QuinticSpline([k(0, [0, 0], [0, 0], [2, 1]), k(1, [1, 1], [2, 1], [2, 1])]);
    const r = curvatureComb(rest, 4, 1);
    expect([r[2], r[3]]).toEqual([r[0], r[1]]);
    expect(Array.from(curvatureComb(parabola, 7, 1))).toEqual(Array.from(curvatureComb(parabola, 7, 1)));
  });

  test("every number finite on random curves, with a cap", () => {
    fc.assert(
      fc.property(knotsArb(4), fc.double({ min: -10, max: 10, noNaN: true }), (ks, scale) => {
        const c = curvatureComb(new QuinticSpline(ks), 12, scale, 1e6);
        for (const x of c) expect(Number.isFinite(x)).toBe(true);
      }),
      runs(100),
    );
  });

  test("rejects bad arguments", () => {
    expect(() => curvatureComb(parabola, 0, 1)).toThrow(RangeError);
    expect(() => curvatureComb(parabola, 1.5, 1)).toThrow(RangeError);
    expect(() => curvatureComb(parabola, 4, NaN)).toThrow(RangeError);
  });
});

describe("figure 7: quadraticBezier, parabolaAt", () => {
  test("quadraticBezier: ends, midpoint (p0 + 2p1 + p2)/4, and de Casteljau", () => {
    const p0: Vec2 = [0, 0], p1: Vec2 = [1, 2], p2: Vec2 = [3, 0];
    expect(quadraticBezier(p0, p1, p2, 0)).toEqual(p0);
    expect(quadraticBezier(p0, p1, p2, 1)).toEqual(p2);
    expect(quadraticBezier(p0, p1, p2, 0.5)).toEqual([1.25, 1]);
    fc.assert(
      fc.property(vec(), vec(), vec(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, c, s) => {
        const q = quadraticBezier(a, b, c, s), r = deCasteljau([a, b, c], s);
        expect(q[0]).toBeCloseTo(r[0], 10);
        expect(q[1]).toBeCloseTo(r[1], 10);
      }),
    );
  });

  test("parabolaAt: the Bézier of the three paths' points at time t", () => {
    const paths = [
      new QuinticSpline([k(0, [0, 0], [4, 2], [0, -4]), k(1, [4, 1], [4, -1], [0, 0])]),
      new QuinticSpline([k(0, [1.5, 3], [3, 0], [0, -6]), k(1, [5.5, -2], [3, 0], [0, 6])]),
      new QuinticSpline([k(0, [3, 0], [4, -2], [0, 4]), k(1, [7, 1], [4, 1], [0, 0])]),
    ];
    for (const t of [0, 0.3, 1]) {
      const pts = parabolaAt(paths, t, 21);
      expect(pts).toHaveLength(42);
      const ctl = parabolaControls(paths, t);
      expect(ctl).toEqual(paths.map((p) => p.point(t)));
      for (let j = 0; j <= 20; j++) {
        const q = quadraticBezier(ctl[0], ctl[1], ctl[2], j / 20);
        expect(pts[2 * j]).toBeCloseTo(q[0], 14);
        expect(pts[2 * j + 1]).toBeCloseTo(q[1], 14);
      }
      expect([pts[0], pts[1]]).toEqual([...ctl[0]]);
      expect([pts[40], pts[41]]).toEqual([...ctl[2]]);
    }
    // at t = 0 the parabola's middle is (p0 + 2p1 + p2)/4 = (1.5, 1.5)
    const mid = parabolaAt(paths, 0, 3);
    expect([mid[2], mid[3]]).toEqual([1.5, 1.5]);
    expect(() => parabolaAt(paths.slice(0, 2), 0, 10)).toThrow(RangeError);
    expect(() => parabolaAt(paths, 0, 1)).toThrow(RangeError);
    expect(() => parabolaAt(paths, NaN, 10)).toThrow(RangeError);
  });
});
