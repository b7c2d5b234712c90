// Issue 17, class 4: every export of src/core/index.ts, given finite (well-typed) input, returns
// finite numbers or throws a RangeError — never NaN or ±Infinity (the one documented exception:
// a curvature of Infinity exactly where the velocity is [0, 0]). Inputs span the whole double
// range, subnormals included, and chains scaled by 2^±300.
import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { propertyTimeout, runs } from "../runs";
import * as core from "../../../src/core/index";
import type { Knot, PiecewiseCurve, Vec2 } from "../../../src/core/index";

const anyDouble = fc.double({ noNaN: true, noDefaultInfinity: true });
const small = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const num = fc.oneof(anyDouble, small);
const vec: fc.Arbitrary<Vec2> = fc.tuple(num, num);
const anyKnot: fc.Arbitrary<Knot> = fc.record({ t: num, p: vec, v: vec, a: vec });

/** 2–4 knots: a moderate chain scaled by 2^e in space and 2^f in time (exact), or raw extreme doubles. */
const knotList: fc.Arbitrary<Knot[]> = fc.oneof(
  fc
    .record({
      e: fc.integer({ min: -320, max: 320 }),
      f: fc.integer({ min: -160, max: 160 }),
      t0: small,
      gaps: fc.array(fc.double({ min: 0.1, max: 3, noNaN: true }), { minLength: 1, maxLength: 3 }),
      data: fc.array(fc.tuple(fc.tuple(small, small), fc.tuple(small, small), fc.tuple(small, small)), { minLength: 4, maxLength: 4 }),
    })
    .map(({ e, f, t0, gaps, data }) => {
      const s = 2 ** Math.trunc(e / 2) * 2 ** (e - Math.trunc(e / 2)), w = 2 ** f;
      const ks: Knot[] = [];
      let t = t0;
      for (let i = 0; i <= gaps.length; i++) {
        const [p, v, a] = data[i];
        // velocity scales by s/w, acceleration by s/w²
        ks.push({ t: t * w, p: [p[0] * s, p[1] * s], v: [(v[0] * s) / w, (v[1] * s) / w], a: [(a[0] * s) / w / w, (a[1] * s) / w / w] });
        if (i < gaps.length) t += gaps[i];
      }
      return ks.map((k) => ({ ...k, p: fin(k.p), v: fin(k.v), a: fin(k.a) }));
    }),
  fc.array(anyKnot, { minLength: 2, maxLength: 3 }).map((ks) => {
    const ts = [...new Set(ks.map((k) => k.t))].sort((x, y) => x - y);
    return ts.map((t, i) => ({ ...ks[i], t }));
  }).filter((ks) => ks.length >= 2),
);
/** Non-finite products (an overflow in the generator itself) become 0, so the input stays finite. */
const fin = (w: Vec2): Vec2 => [Number.isFinite(w[0]) ? w[0] : 0, Number.isFinite(w[1]) ? w[1] : 0];

/**
 * Whether every number reachable in `value` is finite (typed arrays, arrays, plain objects) —
 * a chain's through its public reads as well: its storage is #private, which Object.values
 * doesn't see, so every segment's coefficients about both ends are walked.
 */
function allFinite(value: unknown, seen = new Set<unknown>()): boolean {
  if (typeof value === "number") return Number.isFinite(value);
  if (value === null || typeof value !== "object" || seen.has(value)) return true;
  seen.add(value);
  if (ArrayBuffer.isView(value)) return Array.from(value as Float64Array).every(Number.isFinite);
  if (value instanceof core.PiecewiseCurve) {
    for (let i = 0; i < value.segmentCount; i++) {
      for (const c of [value.coefficients(i), value.endCoefficients(i)]) if (!allFinite(c.x, seen) || !allFinite(c.y, seen)) return false;
    }
  }
  return Object.values(value as Record<string, unknown>).every((v) => allFinite(v, seen));
}

/** Runs fn: it must return all-finite output or throw a RangeError. Returns the output (or undefined). */
function finiteOrRange<T>(fn: () => T, label: string): T | undefined {
  let out: T;
  try {
    out = fn();
  } catch (e) {
    if (!(e instanceof RangeError)) throw new Error(`${label}: threw ${String(e)} instead of a RangeError`);
    expect((e as Error).message.length).toBeGreaterThan(10);
    return undefined;
  }
  if (!allFinite(out)) throw new Error(`${label}: non-finite output ${JSON.stringify(out, (_, v) => (typeof v === "number" && !Number.isFinite(v) ? String(v) : v))}`);
  return out;
}

const covered = new Set<string>();
/** A property for one or more exports. */
function prop<T extends unknown[]>(names: string[], arbs: { [K in keyof T]: fc.Arbitrary<T[K]> }, body: (...args: T) => void, numRuns = 150): void {
  for (const n of names) covered.add(n);
  it(`${names.join(", ")}: finite in → finite out or RangeError`, () => {
    fc.assert(fc.property(...(arbs as unknown as [fc.Arbitrary<unknown>]), (...args: unknown[]) => body(...(args as T))), runs(numRuns));
  }, propertyTimeout(60_000));
}

const build = (Kind: "QuinticSpline" | "CubicHermiteSpline", ks: Knot[]): PiecewiseCurve | undefined =>
  finiteOrRange(() => (Kind === "QuinticSpline" ? new core.QuinticSpline(ks) : new core.CubicHermiteSpline(ks)), Kind);

describe("finite in → finite out or RangeError, for every export", () => {
  prop(["vec2", "add", "sub", "scale", "dot", "cross", "length", "distance", "lerp"], [vec, vec, num], (u, w, s) => {
    finiteOrRange(() => core.vec2(u[0], u[1]), "vec2");
    for (const [name, f] of [["add", () => core.add(u, w)], ["sub", () => core.sub(u, w)], ["scale", () => core.scale(u, s)], ["dot", () => core.dot(u, w)], ["cross", () => core.cross(u, w)], ["length", () => core.length(u)], ["distance", () => core.distance(u, w)], ["lerp", () => core.lerp(u, w, s)]] as const) {
      finiteOrRange(f as () => unknown, name);
    }
  }, 500);

  prop(["knot", "sameKnot", "checkKnot", "checkKnots"], [anyKnot, anyKnot], (a, b) => {
    finiteOrRange(() => core.knot(a.t, a.p, a.v, a.a), "knot");
    finiteOrRange(() => core.sameKnot(a, b), "sameKnot");
    finiteOrRange(() => core.checkKnot(a, "k", "test"), "checkKnot");
    finiteOrRange(() => core.checkKnots([a, b], "test"), "checkKnots");
  });

  prop(["CUBIC_BASIS", "QUINTIC_BASIS", "ARC_LENGTH_TOLERANCE", "cubicBasis", "quinticBasis"], [num, fc.integer({ min: 0, max: 6 })], (t, d) => {
    expect(allFinite([core.CUBIC_BASIS, core.QUINTIC_BASIS, core.ARC_LENGTH_TOLERANCE])).toBe(true);
    finiteOrRange(() => core.cubicBasis(t, d), "cubicBasis");
    finiteOrRange(() => core.quinticBasis(t, d), "quinticBasis");
  }, 500);

  prop(["handlesFromKnots", "knotsFromHandles", "quinticBezier", "writeQuinticCoefficients", "writeCubicCoefficients"], [anyKnot, anyKnot, fc.array(vec, { minLength: 6, maxLength: 6 })], (a, b, q6) => {
    finiteOrRange(() => core.handlesFromKnots(a, b), "handlesFromKnots");
    finiteOrRange(() => core.knotsFromHandles(q6), "knotsFromHandles");
    finiteOrRange(() => core.quinticBezier(a, b), "quinticBezier");
    finiteOrRange(() => { const out = new Float64Array(12); core.writeQuinticCoefficients(a, b, out, 0); return out; }, "writeQuinticCoefficients");
    finiteOrRange(() => { const out = new Float64Array(8); core.writeCubicCoefficients(a, b, out, 0); return out; }, "writeCubicCoefficients");
  }, 500);

  prop(["hornerDerivative", "polynomialRoots", "signedCurvature", "gaussLegendre"], [fc.array(num, { minLength: 1, maxLength: 6 }), num, num, fc.integer({ min: 0, max: 6 }), fc.tuple(num, num, num, num), fc.integer({ min: -2, max: 300 })], (c, x, y, order, [dx, dy, ddx, ddy], n) => {
    finiteOrRange(() => core.hornerDerivative(c, 0, c.length - 1, x, order), "hornerDerivative");
    finiteOrRange(() => core.polynomialRoots(c, 0, c.length - 1, Math.min(x, y), Math.max(x, y)), "polynomialRoots");
    const k = finiteOrRange(() => { const v = core.signedCurvature(dx, dy, ddx, ddy); return dx === 0 && dy === 0 && v === Infinity ? 0 : v; }, "signedCurvature");
    if (k !== undefined && !(dx === 0 && dy === 0)) expect(Number.isFinite(core.signedCurvature(dx, dy, ddx, ddy))).toBe(true);
    finiteOrRange(() => core.gaussLegendre(n), "gaussLegendre");
  }, 300);

  prop(["uniformTimes", "playbackElapsed", "playbackT", "quadraticBezier"], [num, num, num, fc.integer({ min: 2, max: 50 }), fc.oneof(num, fc.constant(Infinity)), fc.boolean(), vec, vec, vec], (a, b, d, count, e, loop, p0, p1, p2) => {
    finiteOrRange(() => core.uniformTimes(a, b, count), "uniformTimes");
    finiteOrRange(() => core.playbackElapsed(e, a, b, Math.abs(d)), "playbackElapsed");
    finiteOrRange(() => core.playbackT(e, a, b, Math.abs(d), loop), "playbackT");
    finiteOrRange(() => core.quadraticBezier(p0, p1, p2, d), "quadraticBezier");
  }, 500);

  prop(["interpolateSixPoints"], [fc.array(vec, { minLength: 6, maxLength: 6 }), fc.array(num, { minLength: 6, maxLength: 6 })], (pts, ts) => {
    const times = [...new Set(ts)].sort((x, y) => x - y);
    if (times.length < 6) return;
    finiteOrRange(() => core.interpolateSixPoints(pts, times), "interpolateSixPoints");
    finiteOrRange(() => core.interpolateSixPoints(pts), "interpolateSixPoints (default times)");
  }, 300);

  prop(["shortestAcceleration"], [knotList, fc.constantFrom("a0" as const, "a1" as const)], (ks, which) => {
    finiteOrRange(() => core.shortestAcceleration(ks[0], ks[1], which), "shortestAcceleration");
  }, 40);

  prop(["AccelerationLength"], [knotList, fc.constantFrom("a0" as const, "a1" as const), vec], (ks, which, a) => {
    const f = finiteOrRange(() => new core.AccelerationLength(ks[0], ks[1], which), "AccelerationLength");
    if (f) finiteOrRange(() => f.length(a[0], a[1]), "AccelerationLength.length");
  }, 100);

  prop(["QuinticSpline", "CubicHermiteSpline", "PiecewiseCurve"], [knotList, fc.constantFrom("QuinticSpline" as const, "CubicHermiteSpline" as const), num, num, fc.integer({ min: 0, max: 6 })], (ks, Kind, t, t2, order) => {
    const c = build(Kind, ks);
    if (c === undefined) return;
    expect(c).toBeInstanceOf(core.PiecewiseCurve);
    const inside = c.start + 0.37 * (c.end - c.start);
    for (const u of [t, inside, c.start, c.end]) {
      finiteOrRange(() => c.point(u), "point");
      finiteOrRange(() => c.derivative(u, order), "derivative");
      finiteOrRange(() => c.segmentIndex(u), "segmentIndex");
      const k = finiteOrRange(() => {
        const v = c.curvature(u);
        if (v === Infinity) {
          // allowed only at a true zero velocity
          const d = c.derivative(u, 1);
          expect(d[0] === 0 && d[1] === 0).toBe(true);
          return 0;
        }
        return v;
      }, "curvature");
      void k;
    }
    finiteOrRange(() => c.sample([t, inside, c.end], new Float64Array(6), order), "sample");
    finiteOrRange(() => c.arcLength(Math.min(t, t2), Math.max(t, t2)), "arcLength(t, t2)");
    finiteOrRange(() => c.arcLength(), "arcLength()");
    finiteOrRange(() => c.bounds(), "bounds");
    finiteOrRange(() => c.coefficients(0), "coefficients");
    finiteOrRange(() => c.endCoefficients(0), "endCoefficients");
    finiteOrRange(() => (c as core.QuinticSpline).bezier(), "bezier");
  }, 200);

  prop(["HermiteSpline", "hermiteWriter", "hermiteBasisTable", "hermiteBasis"], [knotList, fc.integer({ min: 1, max: 4 }), fc.array(fc.tuple(vec, vec), { minLength: 4, maxLength: 4 }), num, fc.integer({ min: 0, max: 10 })], (ks, k, higher, t, order) => {
    const withHigher = ks.map((kn, i) => ({ ...kn, j: higher[i][0], s: higher[i][1] }));
    expect(allFinite(core.hermiteBasisTable(k))).toBe(true);
    finiteOrRange(() => core.hermiteBasis(k, t, order), "hermiteBasis");
    finiteOrRange(() => { const out = new Float64Array(4 * k + 4); core.hermiteWriter(k)(withHigher[0], withHigher[1], out, 0); return out; }, "hermiteWriter");
    const c = finiteOrRange(() => new core.HermiteSpline(withHigher, k), "HermiteSpline");
    if (c === undefined) return;
    for (const u of [t, c.start + 0.37 * (c.end - c.start), c.start, c.end]) {
      finiteOrRange(() => c.point(u), "point");
      finiteOrRange(() => c.derivative(u, order), "derivative");
      finiteOrRange(() => { const v = c.curvature(u); return v === Infinity ? 0 : v; }, "curvature");
    }
    finiteOrRange(() => c.sample([t, c.end], new Float64Array(4), order), "sample");
    finiteOrRange(() => c.arcLength(), "arcLength()");
    finiteOrRange(() => c.bounds(), "bounds");
  }, 150);

  prop(["chordDeviation", "closestPoint", "interiorMinSpeed", "limitViolations", "obstacleHits"], [knotList, vec, fc.tuple(fc.option(fc.double({ min: 1e-300, max: 1e300, noNaN: true })), fc.option(fc.double({ min: 1e-300, max: 1e300, noNaN: true }))), fc.tuple(num, num, num, num)], (ks, p, [ls, la], [x0, x1, y0, y1]) => {
    const c = build("QuinticSpline", ks);
    if (c === undefined) return;
    finiteOrRange(() => core.chordDeviation(c), "chordDeviation");
    finiteOrRange(() => core.closestPoint(c, p), "closestPoint");
    finiteOrRange(() => core.interiorMinSpeed(c), "interiorMinSpeed");
    finiteOrRange(() => core.limitViolations(c, { speed: ls, acceleration: la }), "limitViolations");
    const rect = { xmin: Math.min(x0, x1), xmax: Math.max(x0, x1), ymin: Math.min(y0, y1), ymax: Math.max(y0, y1) };
    finiteOrRange(() => core.obstacleHits(c, [rect]), "obstacleHits");
  }, 150);

  prop(["describeCurve", "CUSP_SPEED_SHARE", "reversesAt", "loopSamples"], [knotList, num, fc.integer({ min: 0, max: 1e7 })], (ks, t, n) => {
    const c = build("QuinticSpline", ks);
    if (c === undefined) return;
    expect(core.CUSP_SPEED_SHARE).toBe(1e-2);
    finiteOrRange(() => core.describeCurve(c), "describeCurve");
    expect(typeof finiteOrRange(() => core.reversesAt(c, t), "reversesAt")).toMatch(/boolean|undefined/);
    const samples = finiteOrRange(() => core.loopSamples(n), "loopSamples");
    expect(samples !== undefined && samples >= 16 && samples <= 128 && Number.isInteger(samples)).toBe(true);
  }, 100);

  prop(["sampleTimes", "selfIntersection", "selfIntersects", "curvatureComb", "motionProfile", "parabolaAt", "parabolaControls"], [knotList, fc.integer({ min: 1, max: 16 }), num, fc.oneof(fc.constant(Infinity), fc.double({ min: 0, max: 1e300, noNaN: true })), num], (ks, n, scale, maxLength, t) => {
    const c = build("QuinticSpline", ks);
    if (c === undefined) return;
    finiteOrRange(() => core.sampleTimes(c, n), "sampleTimes");
    finiteOrRange(() => core.selfIntersection(c, n), "selfIntersection");
    finiteOrRange(() => core.selfIntersects(c, n), "selfIntersects");
    finiteOrRange(() => core.curvatureComb(c, n, scale, maxLength), "curvatureComb");
    finiteOrRange(() => {
      const m = core.motionProfile(c, n);
      // Infinity curvature only at an exact stop
      m.curvature.forEach((k, i) => {
        if (k === Infinity) expect(m.speed[i]).toBe(0);
      });
      return { ...m, curvature: m.curvature.map((k) => (k === Infinity ? 0 : k)) };
    }, "motionProfile");
    finiteOrRange(() => core.parabolaControls([c, c, c], t), "parabolaControls");
    finiteOrRange(() => core.parabolaAt([c, c, c], t, n + 1), "parabolaAt");
  }, 100);

  const ratio = fc.tuple(fc.bigInt({ min: -(10n ** 400n), max: 10n ** 400n }), fc.bigInt({ min: 1n, max: 10n ** 400n }));
  prop(["ZERO", "rational", "rationalInteger", "rationalFromDouble", "simplestRational", "rationalToNumber", "addRational", "subRational", "mulRational", "divRational", "equalRational", "formatRational", "parseRational"], [num, ratio, ratio, fc.string()], (x, [n1, d1], [n2, d2], text) => {
    const a = core.rational(n1, d1), b = core.rational(n2, d2);
    finiteOrRange(() => core.rationalToNumber(core.rationalFromDouble(x)), "rationalFromDouble");
    finiteOrRange(() => core.rationalToNumber(core.simplestRational(x)), "simplestRational");
    for (const [name, f] of [["addRational", core.addRational], ["subRational", core.subRational], ["mulRational", core.mulRational], ["divRational", core.divRational]] as const) {
      finiteOrRange(() => core.rationalToNumber(f(a, b)), name);
    }
    finiteOrRange(() => core.rationalToNumber(core.rationalInteger(Math.trunc(Math.max(-1e15, Math.min(1e15, x))))), "rationalInteger");
    finiteOrRange(() => core.equalRational(a, core.ZERO), "equalRational");
    finiteOrRange(() => core.formatRational(a).length, "formatRational");
    finiteOrRange(() => { const p = core.parseRational(text); return p === null ? 0 : core.rationalToNumber(p); }, "parseRational");
  }, 100);

  prop(["hermiteConditions", "hermiteEndValues", "hermiteBasisMatrix", "exactPowerForm", "invertRational", "exactSixPoints"], [fc.integer({ min: 0, max: 5 }), fc.array(fc.integer({ min: -1000, max: 1000 }), { minLength: 6, maxLength: 6 }), fc.uniqueArray(fc.integer({ min: -50, max: 50 }), { minLength: 6, maxLength: 6 })], (k, data, times) => {
    const toNum = (m: readonly (readonly core.Rational[])[]): number[][] => m.map((row) => row.map(core.rationalToNumber));
    finiteOrRange(() => core.hermiteConditions(k), "hermiteConditions");
    finiteOrRange(() => toNum(core.hermiteBasisMatrix(k)), "hermiteBasisMatrix");
    finiteOrRange(() => toNum(core.hermiteEndValues(k)), "hermiteEndValues");
    finiteOrRange(() => core.exactPowerForm(data.slice(0, 2 * k + 2).map(core.rationalInteger), k).map(core.rationalToNumber), "exactPowerForm");
    finiteOrRange(() => toNum(core.invertRational([[core.rationalInteger(data[0]), core.rationalInteger(data[1])], [core.rationalInteger(data[2]), core.rationalInteger(data[3])]])), "invertRational");
    finiteOrRange(() => core.exactSixPoints(data.map(core.rationalInteger), times.map((t) => core.rational(BigInt(t), 7n))).map((e) => [e.p, e.v, e.a].map(core.rationalToNumber)), "exactSixPoints");
  }, 50);

  prop(["quinticToCubics", "splitBezier"], [fc.array(vec, { minLength: 6, maxLength: 6 }), fc.oneof(fc.double({ min: 0, max: 1e300, noNaN: true }), small.map(Math.abs))], (q, tol) => {
    finiteOrRange(() => core.quinticToCubics(q, tol, 4), "quinticToCubics");
    finiteOrRange(() => core.splitBezier(q), "splitBezier");
  }, 300);

  it("covers every runtime export of src/core/index.ts", () => {
    expect(Object.keys(core).filter((k) => !covered.has(k))).toEqual([]);
  });
});

describe("regressions found by the fuzz script (npm run test:fuzz)", () => {
  it("seed −1923366712: AccelerationLength with a0 = (0, 1.8e308) on a zero segment throws a RangeError instead of returning Infinity", () => {
    const k0: Knot = { t: 0, p: [0, 0], v: [0, 0], a: [0, 0] }, k1: Knot = { t: 0.4082482904638634, p: [0, 0], v: [0, 0], a: [0, 0] };
    const L = new core.AccelerationLength(k0, k1, "a0");
    expect(() => L.length(0, 1.7976931348623123e308)).toThrow(RangeError);
    expect(L.length(0, 1)).toBeGreaterThan(0); // and an ordinary a0 still measures
  });

  it("seed −1684745979: describeCurve of a chain whose end velocity has a speed past the double range throws a RangeError instead of reporting speed Infinity", () => {
    const knots: Knot[] = [
      { t: -5e-324, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 0, p: [0, 0], v: [0, 0], a: [0, 0] },
      { t: 5e-324, p: [0, 0], v: [9.084156192120258e300, 1.7976931348623135e308], a: [0, 0] },
    ];
    expect(() => core.describeCurve(new core.QuinticSpline(knots))).toThrow(RangeError);
  });
});
