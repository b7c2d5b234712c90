import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { describeCurve, QuinticSpline, type Knot, type Vec2 } from "../../../src/core/index";
import { presetById } from "../../../src/model/presets";
import { runs } from "../runs";
import { expectClose, expectVecClose, knotsArb } from "./helpers";

// The oracle: the quintic Hermite basis written out (power coefficients, t^0..t^5), evaluated
// term by term with its derivatives, and dense sampling for what the core finds by roots.
const H: number[][] = [
  [1, 0, 0, -10, 15, -6],
  [0, 1, 0, -6, 8, -3],
  [0, 0, 0.5, -1.5, 1.5, -0.5],
  [0, 0, 0, 0.5, -1, 0.5],
  [0, 0, 0, -4, 7, -3],
  [0, 0, 0, 10, -15, 6],
];
const derivCoef = (c: number[], m: number): number[] => {
  let d = c;
  for (let k = 0; k < m; k++) d = d.slice(1).map((v, j) => v * (j + 1));
  return d;
};
const evalPoly = (c: number[], x: number): number => c.reduce((s, v, j) => s + v * x ** j, 0);

/** c^(m)(t) of the chain `ks`, by the basis above, per segment (t in the segment of the knot at or before it). */
function oracle(ks: readonly Knot[], t: number, m = 0): Vec2 {
  let i = 0;
  while (i < ks.length - 2 && t >= ks[i + 1].t) i++;
  const k0 = ks[i], k1 = ks[i + 1], h = k1.t - k0.t, tau = (t - k0.t) / h;
  const data: [Vec2, number][] = [[k0.p, 1], [k0.v, h], [k0.a, h * h], [k1.a, h * h], [k1.v, h], [k1.p, 1]];
  const out: [number, number] = [0, 0];
  data.forEach(([w, f], j) => {
    const b = evalPoly(derivCoef(H[j], m), tau) * f;
    out[0] += w[0] * b;
    out[1] += w[1] * b;
  });
  return [out[0] / h ** m, out[1] / h ** m];
}

/** n + 1 equally spaced times per segment. */
function grid(ks: readonly Knot[], n: number): number[] {
  const ts: number[] = [];
  for (let i = 0; i + 1 < ks.length; i++) for (let j = 0; j < n; j++) ts.push(ks[i].t + ((ks[i + 1].t - ks[i].t) * j) / n);
  ts.push(ks[ks.length - 1].t);
  return ts;
}

/** Times where f changes sign between samples (midway), ignoring exact zeros. */
function sampledSignChanges(ts: number[], f: (t: number) => number): number[] {
  const out: number[] = [];
  let prev = 0, prevT = ts[0];
  for (const t of ts) {
    const s = Math.sign(f(t));
    if (s === 0) continue;
    if (prev !== 0 && s !== prev) out.push((prevT + t) / 2);
    prev = s;
    prevT = t;
  }
  return out;
}

/** ∫ |c′| by composite Simpson, n intervals per segment. */
function simpsonLength(ks: readonly Knot[], a: number, b: number, n = 20000): number {
  const speed = (t: number): number => Math.hypot(...oracle(ks, t, 1));
  const hh = (b - a) / n;
  let s = speed(a) + speed(b);
  for (let j = 1; j < n; j++) s += (j % 2 ? 4 : 2) * speed(a + j * hh);
  return (s * hh) / 3;
}

/** Checks the description of `ks` against the oracle: ends, extent, turns, inflections, length, segments. */
function checkAgainstOracle(ks: Knot[], n = 4000): ReturnType<typeof describeCurve> {
  const d = describeCurve(new QuinticSpline(ks));
  const size = Math.max(1, ...ks.map((k) => Math.max(Math.abs(k.p[0]), Math.abs(k.p[1]))));
  expect(d.start.point).toEqual(ks[0].p);
  expect(d.end.point).toEqual(ks[ks.length - 1].p);
  const ts = grid(ks, n);
  const pts = ts.map((t) => oracle(ks, t));
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  // exact extremes: never beaten by a sample, and no more than the sampling error beyond them
  const tol = 1e-6 * size;
  expectClose(d.extent.left.point[0], Math.min(...xs), tol, "left");
  expectClose(d.extent.right.point[0], Math.max(...xs), tol, "right");
  expectClose(d.extent.bottom.point[1], Math.min(...ys), tol, "bottom");
  expectClose(d.extent.top.point[1], Math.max(...ys), tol, "top");
  expect(d.extent.left.point[0]).toBeLessThanOrEqual(Math.min(...xs) + 1e-12 * size);
  expect(d.extent.top.point[1]).toBeGreaterThanOrEqual(Math.max(...ys) - 1e-12 * size);
  for (const [axis, j] of [["x", 0], ["y", 1]] as const) {
    const sampled = sampledSignChanges(ts, (t) => oracle(ks, t, 1)[j]);
    const found = d.turns.filter((p) => p.axis === axis);
    expect(found.map((p) => p.t).length, `turns in ${axis}`).toBe(sampled.length);
    found.forEach((p, k) => expectClose(p.t, sampled[k], 2 / n, `turn ${axis} ${k}`));
  }
  const cross = (t: number): number => {
    const [dx, dy] = oracle(ks, t, 1), [ddx, ddy] = oracle(ks, t, 2);
    return dx * ddy - dy * ddx;
  };
  const sampledInflections = sampledSignChanges(ts, cross);
  expect(d.inflections.length, "inflections").toBe(sampledInflections.length);
  d.inflections.forEach((p, k) => expectClose(p.t, sampledInflections[k], 2 / n, `inflection ${k}`));
  expectClose(d.length, simpsonLength(ks, ks[0].t, ks[ks.length - 1].t), 1e-7 * d.length, "length");
  if (ks.length > 2) {
    expect(d.segments).toHaveLength(ks.length - 1);
    d.segments.forEach((s, i) => expectClose(s.length, simpsonLength(ks, ks[i].t, ks[i + 1].t), 1e-7 * d.length, `segment ${i}`));
  } else {
    expect(d.segments).toEqual([]);
  }
  return d;
}

const knotsOf = (id: string): Knot[] => presetById(id)!.state().knots;
const k = (t: number, p: Vec2, v: Vec2, a: Vec2): Knot => ({ t, p, v, a });

describe("describeCurve on known curves", () => {
  it("a straight segment: on its chord, no turns, length = chord, heading along it at both ends", () => {
    const d = checkAgainstOracle(knotsOf("straight"));
    expect(d.straight).toBe(true);
    expect(d.turns).toEqual([]);
    expect(d.inflections).toEqual([]);
    expect(d.cusps).toEqual([]);
    expect(d.crossing).toBeNull();
    expectClose(d.length, Math.sqrt(20), 1e-12, "length");
    expectVecClose(d.start.heading!, [2 / Math.sqrt(5), 1 / Math.sqrt(5)], 1e-15, "start heading");
    expectVecClose(d.end.heading!, [2 / Math.sqrt(5), 1 / Math.sqrt(5)], 1e-15, "end heading");
    expect(d.extent.left.point).toEqual([0, 0]);
    expect(d.extent.top.point).toEqual([4, 2]);
  });

  it("an S: x and y only grow (x′ = 6 − 90t²(1 − t)² > 0, y′ = 60t²(1 − t)²), one inflection at its centre", () => {
    const d = checkAgainstOracle(knotsOf("s-curve"));
    expect(d.straight).toBe(false);
    expect(d.turns).toEqual([]);
    expect(d.inflections).toHaveLength(1);
    expectClose(d.inflections[0].t, 0.5, 1e-12, "inflection t");
    expectVecClose(d.inflections[0].point, [1.5, 1], 1e-12, "inflection point");
    expectVecClose(d.start.heading!, [1, 0], 0, "start heading");
    expectVecClose(d.end.heading!, [1, 0], 0, "end heading");
    expect(d.crossing).toBeNull();
  });

  it("a loop: crosses itself on its mirror line x = 1/2 at t0 + t1 = 1; x turns at t(1 − t) = √(8/210); its top at t = 1/2", () => {
    const ks = knotsOf("loop");
    const d = checkAgainstOracle(ks);
    // x(t) = 8H1 + 8H4 + H5; x = 1/2 first at t0 (bisection on the oracle)
    let lo = 0.001, hi = 0.2;
    for (let i = 0; i < 80; i++) {
      const m = (lo + hi) / 2;
      if (oracle(ks, m)[0] < 0.5) lo = m;
      else hi = m;
    }
    expect(d.crossing).not.toBeNull();
    // the polyline's crossing, polished by Newton: to rounding
    expectClose(d.crossing!.t0, lo, 1e-12, "t0");
    expectClose(d.crossing!.t1, 1 - lo, 1e-12, "t1");
    expectClose(d.crossing!.point[0], 0.5, 1e-12, "crossing x");
    expectClose(d.crossing!.point[1], oracle(ks, lo)[1], 1e-12, "crossing y");
    const r = Math.sqrt(8 / 210), root = Math.sqrt(1 - 4 * r);
    const xs = d.turns.filter((p) => p.axis === "x");
    expect(xs.map((p) => p.kind)).toEqual(["max", "min"]);
    expectClose(xs[0].t, (1 - root) / 2, 1e-12, "rightmost turn");
    expectClose(xs[1].t, (1 + root) / 2, 1e-12, "leftmost turn");
    const ys = d.turns.filter((p) => p.axis === "y");
    expect(ys.map((p) => p.kind)).toEqual(["max"]);
    expectClose(ys[0].t, 0.5, 1e-12, "top turn");
    expect(d.extent.top.t).toBeCloseTo(0.5, 12);
  });

  it("a cusp: the speed vanishes at t = 1/2 (c′(1/2) = 0 by the data's mirror symmetry) and the direction reverses", () => {
    const ks = knotsOf("cusp");
    const d = checkAgainstOracle(ks);
    expect(Math.hypot(...oracle(ks, 0.5, 1))).toBeLessThan(1e-12);
    expect(d.cusps).toHaveLength(1);
    expectClose(d.cusps[0].t, 0.5, 1e-6, "cusp t");
    expectVecClose(d.cusps[0].point, oracle(ks, 0.5), 1e-9, "cusp point");
  });

  it("the S without its cusp test: a smooth curve has no cusps", () => {
    expect(describeCurve(new QuinticSpline(knotsOf("default"))).cusps).toEqual([]);
  });

  it("exercise 1: through its six points (start [1, 0], end [4, 1]), checked against the oracle", () => {
    const d = checkAgainstOracle(knotsOf("exercise-1"));
    expect(d.start.point).toEqual([1, 0]);
    expect(d.end.point).toEqual([4, 1]);
    expect(d.extent.left.point[0]).toBeLessThanOrEqual(1);
    expect(d.extent.right.point[0]).toBeGreaterThanOrEqual(4);
  });

  it("exercise 5: c(0) = [1, 0] heading (1, 1)/√2, c(1) = [2, 2] heading (1, −1)/√2", () => {
    const d = checkAgainstOracle(knotsOf("exercise-5"));
    expectVecClose(d.start.heading!, [Math.SQRT1_2, Math.SQRT1_2], 1e-15, "start heading");
    expectVecClose(d.end.heading!, [Math.SQRT1_2, -Math.SQRT1_2], 1e-15, "end heading");
    expect(d.crossing).toBeNull();
  });

  it("figure 7: each control point's path, checked against the oracle", () => {
    for (const path of presetById("figure-7")!.state().figure7!.paths) checkAgainstOracle(path.map((q) => ({ ...q })));
  });

  it("the figure-eight chain: closed, crossing itself at the origin at t = 4, eight segment briefs", () => {
    const d = checkAgainstOracle(knotsOf("figure-8"), 1000);
    expect(d.closed).toBe(true);
    expect(d.crossing).not.toBeNull();
    expectVecClose(d.crossing!.point, [0, 0], 1e-9, "crossing");
    expect(d.crossing!.t1).toBeCloseTo(4, 6);
    expect(d.segments).toHaveLength(8);
    // x = 2 sin θ turns twice (θ = π/2, 3π/2: t = 2, 6), y = sin 2θ four times (t = 1, 3, 5, 7)
    expect(d.turns.filter((p) => p.axis === "x").map((p) => Math.round(p.t * 1e6) / 1e6)).toEqual([2, 6]);
    expect(d.turns.filter((p) => p.axis === "y").map((p) => Math.round(p.t * 1e6) / 1e6)).toEqual([1, 3, 5, 7]);
    expect(d.segments.map((s) => s.turnsY)).toEqual([0, 1, 0, 1, 0, 1, 0, 1]);
  });

  it("ends at rest: the heading is the first derivative that isn't zero, signed for travel", () => {
    // starts at rest with a0 = (0, 3): leaves upwards; arrives at rest with a1 = (0, 3): the curve
    // comes down onto its end (c(t) − c(1) ≈ a1 (t − 1)²/2 lies above it)
    const d = describeCurve(new QuinticSpline([k(0, [0, 0], [0, 0], [0, 3]), k(1, [4, 0], [0, 0], [0, 3])]));
    expectVecClose(d.start.heading!, [0, 1], 1e-15, "start");
    expectVecClose(d.end.heading!, [0, -1], 1e-15, "end");
    expect(d.start.speed).toBe(0);
  });

  it("a point: no heading, no extent to speak of", () => {
    const d = describeCurve(new QuinticSpline([k(0, [1, 2], [0, 0], [0, 0]), k(1, [1, 2], [0, 0], [0, 0])]));
    expect(d.point).toBe(true);
    expect(d.start.heading).toBeNull();
    expect(d.turns).toEqual([]);
    expect(d.length).toBe(0);
  });
});

describe("describeCurve properties", () => {
  it("extremes bound every point and are attained; turns alternate max/min per axis where the derivative vanishes", () => {
    fc.assert(
      fc.property(knotsArb(4), (ks) => {
        const c = new QuinticSpline(ks);
        const d = describeCurve(c);
        const b = c.bounds();
        const size = Math.max(1, b.xmax - b.xmin, b.ymax - b.ymin);
        // the same candidates as bounds(), evaluated about the nearer end: equal to a few ulps of the data
        const ulps = 1e-13 * Math.max(...ks.map((q) => Math.max(Math.abs(q.p[0]), Math.abs(q.p[1]), Math.hypot(...q.v), Math.hypot(...q.a))), Number.MIN_VALUE);
        expectClose(d.extent.left.point[0], b.xmin, ulps, "xmin");
        expectClose(d.extent.right.point[0], b.xmax, ulps, "xmax");
        expectClose(d.extent.bottom.point[1], b.ymin, ulps, "ymin");
        expectClose(d.extent.top.point[1], b.ymax, ulps, "ymax");
        for (const e of Object.values(d.extent)) expect(e.point).toEqual(c.point(e.t));
        for (const [axis, j] of [["x", 0], ["y", 1]] as const) {
          const turns = d.turns.filter((p) => p.axis === axis);
          turns.forEach((p, i) => {
            if (i > 0) expect(p.kind).not.toBe(turns[i - 1].kind);
            const dv = c.derivative(p.t, 1)[j];
            const speedScale = Math.max(...ks.map((q) => Math.hypot(...q.v)), size);
            expect(Math.abs(dv)).toBeLessThanOrEqual(1e-6 * speedScale * 10);
          });
        }
        expect(d.segments).toHaveLength(ks.length > 2 ? ks.length - 1 : 0);
        if (ks.length > 2) {
          const total = d.segments.reduce((s, g) => s + g.length, 0);
          expect(Math.abs(total - d.length)).toBeLessThanOrEqual(1e-8 * Math.max(1, d.length));
        }
      }),
      runs(60),
    );
  });
});
