// Issue 17, class 1: both ends of a segment are equally accurate. References are exact
// rationals (hermite-exact.ts) and mirrored curves c(1 − τ); tolerances are the condition floor
// of evaluating about the nearer end: ε × Σ_j |D_j| j!/(j−k)! |u|^(j−k) / h^k, with D_j the
// exact Taylor coefficients there.
import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { runs } from "../runs";
import { QuinticSpline, type Knot, type Vec2 } from "../../../src/core/index";
import { exactDerivative, exactDerivativeDouble, taylorAbout } from "./hermite-exact";
import { abs, div, fromDouble, mul, q, sub, toDouble } from "./rational";

const EPS = Number.EPSILON;
const ulps = (x: number, n: number): number => n * EPS * Math.abs(x);

const data = fc.double({ min: -1e3, max: 1e3, noNaN: true, noDefaultInfinity: true });
const pair = fc.tuple(data, data);
/** A chain with widths 1e-6..1e6 (log-uniform) and a start offset up to 1e9. */
const wideChain = fc
  .record({
    t0: fc.double({ min: -1e9, max: 1e9, noNaN: true }),
    logs: fc.array(fc.double({ min: -6, max: 6, noNaN: true }), { minLength: 1, maxLength: 4 }),
    knots: fc.array(fc.tuple(pair, pair, pair), { minLength: 5, maxLength: 5 }),
  })
  .map(({ t0, logs, knots }) => {
    const ks: Knot[] = [];
    let t = t0;
    for (let i = 0; i <= logs.length; i++) {
      ks.push({ t, p: knots[i][0], v: knots[i][1], a: knots[i][2] });
      if (i < logs.length) t += 10 ** logs[i];
    }
    return ks;
  })
  .filter((ks) => ks.every((k, i) => i === 0 || k.t > ks[i - 1].t));

/** The mirrored chain: c_m(t) = c(−t), i.e. knots reversed with t → −t, v → −v, a → a. */
function mirror(ks: readonly Knot[]): Knot[] {
  return ks.slice().reverse().map((k) => ({ t: -k.t, p: k.p, v: [-k.v[0], -k.v[1]] as Vec2, a: k.a }));
}

describe("interpolation is exact at both ends", () => {
  it("derivative(knot.t, k) returns the knot's p exactly and v, a to 4 ulps, first and last knot alike", () => {
    fc.assert(
      fc.property(wideChain, (ks) => {
        const s = new QuinticSpline(ks);
        for (const k of ks) {
          const p = s.derivative(k.t, 0), c = s.point(k.t);
          expect(p[0] === k.p[0] && p[1] === k.p[1] && c[0] === k.p[0] && c[1] === k.p[1]).toBe(true);
          const v = s.derivative(k.t, 1), a = s.derivative(k.t, 2);
          // h of the segment that evaluates k.t; plus one subnormal step of v·h, a·h² (subnormal data)
          const i = Math.min(ks.indexOf(k), ks.length - 2);
          const h = ks[i + 1].t - ks[i].t;
          for (let d = 0; d < 2; d++) {
            expect(Math.abs(v[d] - k.v[d])).toBeLessThanOrEqual(ulps(k.v[d], 4) + Number.MIN_VALUE / h);
            expect(Math.abs(a[d] - k.a[d])).toBeLessThanOrEqual(ulps(k.a[d], 4) + (2 * Number.MIN_VALUE) / (h * h));
          }
        }
      }),
      runs(300),
    );
  });
});

/** A stop at the end (v1 = a1 = 0, p1 at the origin) with random other data; and its mirror, which starts at rest. */
const stopping = fc.record({ p0: fc.tuple(fc.integer({ min: -1e6, max: 1e6 }), fc.integer({ min: -1e6, max: 1e6 })), v0: fc.tuple(fc.integer({ min: -1e6, max: 1e6 }), fc.integer({ min: -1e6, max: 1e6 })), a0: fc.tuple(fc.integer({ min: -1e6, max: 1e6 }), fc.integer({ min: -1e6, max: 1e6 })), k: fc.integer({ min: -10, max: 10 }) }).map(
  ({ p0, v0, a0, k }): Knot[] => [
    { t: 0, p: [p0[0] / 1024, p0[1] / 1024], v: [v0[0] / 1024, v0[1] / 1024], a: [a0[0] / 1024, a0[1] / 1024] },
    { t: 2 ** k, p: [0, 0], v: [0, 0], a: [0, 0] },
  ],
).filter(([k0]) => Math.hypot(...k0.p) > 1e-3);

/** One segment with short dyadic data (exact references stay small): p, v, a = n/1024, |n| ≤ 1e6; h = 2^k·(1 + m/1024). */
const dyadic = fc.integer({ min: -1e6, max: 1e6 }).map((n) => n / 1024);
const dyadicPair = fc.tuple(dyadic, dyadic);
const dyadicSegment = fc
  .record({ t0: fc.integer({ min: -1e6, max: 1e6 }), k: fc.integer({ min: -20, max: 20 }), m: fc.integer({ min: 0, max: 1023 }), d: fc.array(dyadicPair, { minLength: 6, maxLength: 6 }) })
  .map(({ t0, k, m, d }): Knot[] => [
    { t: t0 * 1024, p: d[0], v: d[1], a: d[2] },
    { t: t0 * 1024 + 2 ** k * (1 + m / 1024), p: d[3], v: d[4], a: d[5] },
  ]);

/** Condition floor of order-k evaluation at τ, about the nearer end (exact Taylor coefficients there). */
function floor(ks: readonly Knot[], tau: number, k: number, d: number): number {
  const [k0, k1] = ks;
  const h = k1.t - k0.t;
  const end = tau < 0.5 ? 0 : 1, u = Math.abs(tau - end);
  const D = taylorAbout(k0, k1, end, d);
  let s = 0;
  for (let j = k; j < 6; j++) {
    let f = 1;
    for (let r = 0; r < k; r++) f *= j - r;
    s += Math.abs(D[j]) * f * u ** (j - k);
  }
  return s / h ** k;
}

describe("the far end is as accurate as the near end", () => {
  it("point and derivatives 1–2 near τ = 1 and τ = 0 are within 64 ε of the nearer end's condition floor", () => {
    fc.assert(
      fc.property(fc.oneof(dyadicSegment, stopping), fc.double({ min: -12, max: -1, noNaN: true }), (ks, logDelta) => {
        for (const chain of [ks, mirror(ks)]) {
          const s = new QuinticSpline(chain);
          const [k0, k1] = chain;
          const h = k1.t - k0.t;
          for (const t of [k0.t + 10 ** logDelta * h, k1.t - 10 ** logDelta * h]) {
            if (!(t > k0.t && t < k1.t)) continue;
            const tau = (t - k0.t) / h;
            for (let k = 0; k <= 2; k++) {
              const got = s.derivative(t, k);
              for (let d = 0; d < 2; d++) {
                const want = exactDerivativeDouble(k0, k1, t, k, d);
                // + 2 ulps of the answer for its own rounding and for the rounding of τ itself
                const tol = 64 * EPS * floor(chain, tau, k, d) + ulps(want, 2) + 8 * EPS * Math.abs(exactDerivativeDouble(k0, k1, t, k + 1, d)) * Math.abs(t);
                expect(Math.abs(got[d] - want)).toBeLessThanOrEqual(tol);
              }
            }
          }
        }
      }),
      runs(100),
    );
  });

  it("sample() agrees with point() and derivative() at both ends (same expansions)", () => {
    fc.assert(
      fc.property(wideChain, (ks) => {
        const s = new QuinticSpline(ks);
        const ts = ks.flatMap((k, i) => (i + 1 < ks.length ? [k.t, k.t + 0.25 * (ks[i + 1].t - k.t), ks[i + 1].t - 1e-3 * (ks[i + 1].t - k.t)] : [k.t]));
        for (let order = 0; order <= 2; order++) {
          const out = s.sample(ts, new Float64Array(2 * ts.length), order);
          ts.forEach((t, j) => {
            const want = s.derivative(t, order);
            expect(Math.abs(out[2 * j] - want[0])).toBeLessThanOrEqual(ulps(want[0], 2));
            expect(Math.abs(out[2 * j + 1] - want[1])).toBeLessThanOrEqual(ulps(want[1], 2));
          });
        }
      }),
      runs(100),
    );
  });
});

describe("a curve that stops: the last interval is as accurate as the first", () => {
  // A straight stop along (3, 4): c(t) = (3, 4)·f(t), so the arc length of [a, b] is 5·|f(b) − f(a)| exactly
  // when f is monotone there (it is, next to a stop with f‴ ≠ 0).
  const k0: Knot = { t: 0, p: [0, 0], v: [3 * 0.7, 4 * 0.7], a: [3 * 0.2, 4 * 0.2] };
  const k1: Knot = { t: 1.25, p: [3, 4], v: [0, 0], a: [0, 0] };
  const stopEnd = new QuinticSpline([k0, k1]);
  const stopStart = new QuinticSpline(mirror([k0, k1]));
  const exactLength = (ka: Knot, kb: Knot, a: number, b: number): number => {
    // along the x axis: 5/3·|x(b) − x(a)|
    const dx = sub(exactDerivative(ka, kb, b, 0, 0), exactDerivative(ka, kb, a, 0, 0));
    return toDouble(mul(abs(dx), q(5n, 3n)));
  };

  it("arc length of a short interval ending at the stop is exact to 1e-12 (arcLength promises ≲ 1e-9), as the mirrored one", () => {
    for (const delta of [1e-2, 1e-3, 1e-4, 1e-5]) {
      const a = k1.t - delta * k1.t;
      const want = exactLength(k0, k1, a, k1.t);
      expect(Math.abs(stopEnd.arcLength(a, k1.t) - want)).toBeLessThanOrEqual(1e-12 * want);
      const [m0, m1] = mirror([k0, k1]);
      const wantMirror = exactLength(m0, m1, m0.t, -a);
      expect(Math.abs(stopStart.arcLength(m0.t, -a) - wantMirror)).toBeLessThanOrEqual(1e-12 * wantMirror);
    }
  });

  // A curved stop: κ from exact rationals — cross(c′, c″) and |c′|² exact, then rounded: ~3 ulps.
  const c0: Knot = { t: 0, p: [1, -2], v: [2, 3], a: [-1, 4] };
  const c1: Knot = { t: 0.8, p: [0.5, 0.25], v: [0, 0], a: [0, 0] };
  const exactKappa = (ka: Knot, kb: Knot, t: number): number => {
    const dx = exactDerivative(ka, kb, t, 1, 0), dy = exactDerivative(ka, kb, t, 1, 1);
    const ddx = exactDerivative(ka, kb, t, 2, 0), ddy = exactDerivative(ka, kb, t, 2, 1);
    const cross = toDouble(sub(mul(dx, ddy), mul(dy, ddx)));
    const speed2 = toDouble(div(mul(dx, dx), q(1n)).n === 0n ? mul(dy, dy) : sub(mul(dx, dx), mul(q(-1n), mul(dy, dy))));
    return cross / speed2 ** 1.5;
  };

  it("curvature just before the stop matches the exact value to 1e-9 relative, as just after the mirrored start", () => {
    const s = new QuinticSpline([c0, c1]);
    const m = new QuinticSpline(mirror([c0, c1]));
    const [m0, m1] = mirror([c0, c1]);
    for (const delta of [1e-2, 1e-3, 1e-4]) {
      const t = c1.t - delta * c1.t;
      const want = exactKappa(c0, c1, t);
      expect(Math.abs(s.curvature(t) - want)).toBeLessThanOrEqual(1e-9 * Math.abs(want));
      const wantMirror = exactKappa(m0, m1, -t);
      expect(Math.abs(m.curvature(-t) - wantMirror)).toBeLessThanOrEqual(1e-9 * Math.abs(wantMirror));
      // the mirror traverses the same path backwards: same |κ|, opposite sign
      expect(Math.abs(wantMirror + want)).toBeLessThanOrEqual(1e-12 * Math.abs(want));
    }
  });

  it("fromDouble/toDouble round-trip (the reference's own check)", () => {
    for (const x of [0.1, -3e-310, 1.7976931348623157e308, 5e-324, 123.456]) expect(toDouble(fromDouble(x))).toBe(x);
  });
});
