import { describe, expect, it } from "vitest";
import {
  CubicHermiteSpline,
  cubicBasis,
  handlesFromKnots,
  interpolateSixPoints,
  knotsFromHandles,
  QuinticSpline,
  quinticBasis,
  shortestAcceleration,
  uniformTimes,
  type Knot,
  type Vec2,
} from "../../../src/core/index";

const good = (): Knot[] => [
  { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
  { t: 0.7, p: [1, 1], v: [0, 1], a: [0, 0] },
  { t: 2, p: [2, 0], v: [1, 0], a: [0, 0] },
];
const six: Vec2[] = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];

/** Asserts `fn` throws `type` with a message containing every fragment. */
function throwsWith(fn: () => unknown, type: ErrorConstructor | RangeErrorConstructor | TypeErrorConstructor, ...fragments: string[]): void {
  let caught: unknown;
  try {
    fn();
  } catch (e) {
    caught = e;
  }
  expect(caught).toBeInstanceOf(type);
  for (const f of fragments) expect((caught as Error).message).toContain(f);
}

describe("bad input: knots", () => {
  it("non-finite numbers in any knot field name the field and the value", () => {
    const cases: [(k: Knot[]) => void, string, string][] = [
      [(k) => { k[1] = { ...k[1], t: NaN }; }, "knots[1].t", "NaN"],
      [(k) => { k[0] = { ...k[0], p: [Infinity, 0] }; }, "knots[0].p[0]", "Infinity"],
      [(k) => { k[2] = { ...k[2], v: [0, NaN] }; }, "knots[2].v[1]", "NaN"],
      [(k) => { k[1] = { ...k[1], a: [-Infinity, 0] }; }, "knots[1].a[0]", "-Infinity"],
    ];
    for (const [mutate, field, value] of cases) {
      const ks = good();
      mutate(ks);
      throwsWith(() => new QuinticSpline(ks), RangeError, "QuinticSpline", field, value);
      throwsWith(() => new CubicHermiteSpline(ks), RangeError, "CubicHermiteSpline", field, value);
    }
  });

  it("wrong types are TypeErrors naming the field", () => {
    throwsWith(() => new QuinticSpline([good()[0], null as unknown as Knot]), TypeError, "knots[1]");
    throwsWith(() => new QuinticSpline([good()[0], { ...good()[1], p: "1,2" as unknown as Vec2 }]), TypeError, "knots[1].p");
    throwsWith(() => new QuinticSpline([good()[0], { ...good()[1], t: "1" as unknown as number }]), TypeError, "knots[1].t", '"1"');
    throwsWith(() => new QuinticSpline([good()[0], { ...good()[1], v: [1, 2, 3] as unknown as Vec2 }]), RangeError, "knots[1].v", "3 items");
    throwsWith(() => new QuinticSpline("knots" as unknown as Knot[]), TypeError, "knots");
  });

  it("fewer than two knots", () => {
    throwsWith(() => new QuinticSpline([]), RangeError, "knots", "at least 2", "got 0");
    throwsWith(() => new QuinticSpline([good()[0]]), RangeError, "knots", "got 1");
    throwsWith(() => new CubicHermiteSpline([good()[0]]), RangeError, "knots");
  });

  it("times not strictly increasing", () => {
    const ks = good();
    ks[2] = { ...ks[2], t: 0.5 };
    throwsWith(() => new QuinticSpline(ks), RangeError, "knots[2].t must be greater than knots[1].t (got 0.5 after 0.7)");
    const eq = good();
    eq[1] = { ...eq[1], t: 0 };
    throwsWith(() => new QuinticSpline(eq), RangeError, "knots[1].t", "got 0 after 0");
  });

  it("a segment whose v·h or a·h² overflows", () => {
    const ks: Knot[] = [
      { t: 0, p: [0, 0], v: [1e300, 0], a: [0, 0] },
      { t: 1e10, p: [1, 1], v: [0, 1], a: [0, 0] },
    ];
    throwsWith(() => new QuinticSpline(ks), RangeError, "segment 0");
  });
});

describe("bad input: time arguments", () => {
  const s = new QuinticSpline(good());
  it("non-finite t in point, derivative, curvature, segmentIndex, arcLength, sample", () => {
    throwsWith(() => s.point(NaN), RangeError, "QuinticSpline.point: t must be a finite number (got NaN)");
    throwsWith(() => s.derivative(Infinity, 1), RangeError, "QuinticSpline.derivative", "t", "Infinity");
    throwsWith(() => s.curvature(NaN), RangeError, "QuinticSpline.curvature", "t");
    throwsWith(() => s.segmentIndex(NaN), RangeError, "QuinticSpline.segmentIndex", "t");
    throwsWith(() => s.arcLength(NaN), RangeError, "QuinticSpline.arcLength", "from", "NaN");
    throwsWith(() => s.arcLength(0, -Infinity), RangeError, "QuinticSpline.arcLength", "to", "-Infinity");
    throwsWith(() => s.sample([0, NaN], new Float64Array(4)), RangeError, "QuinticSpline.sample", "ts[1]", "NaN");
    throwsWith(() => s.point("0.5" as unknown as number), TypeError, "t", '"0.5"');
    throwsWith(() => quinticBasis(NaN), RangeError, "quinticBasis", "t");
    throwsWith(() => cubicBasis(Infinity), RangeError, "cubicBasis", "t");
  });

  it("sample with an out array that is too short or not a Float64Array", () => {
    throwsWith(() => s.sample([0, 1], new Float64Array(3)), RangeError, "out", "4", "3");
    throwsWith(() => s.sample([0], [0, 0] as unknown as Float64Array), TypeError, "out");
  });

  it("coefficients(i) out of range", () => {
    throwsWith(() => s.coefficients(2), RangeError, "coefficients", "i", "got 2");
    throwsWith(() => s.coefficients(0.5), RangeError, "coefficients", "0.5");
  });

  it("uniformTimes with a bad count", () => {
    throwsWith(() => uniformTimes(0, 1, 1), RangeError, "count");
    expect(Array.from(uniformTimes(0, 1, 3))).toEqual([0, 0.5, 1]);
  });
});

describe("bad input: derivative orders", () => {
  const s = new QuinticSpline(good());
  it("not a whole number ≥ 0", () => {
    for (const order of [1.5, -1, NaN, Infinity]) {
      throwsWith(() => s.derivative(0.3, order), RangeError, "QuinticSpline.derivative", "order", String(order));
      throwsWith(() => s.sample([0.3], new Float64Array(2), order), RangeError, "order");
      throwsWith(() => quinticBasis(0.3, order), RangeError, "quinticBasis", "derivative", String(order));
      throwsWith(() => cubicBasis(0.3, order), RangeError, "cubicBasis", "derivative");
    }
    throwsWith(() => s.derivative(0.3, "2" as unknown as number), TypeError, "order", '"2"');
  });
});

describe("bad input: handles", () => {
  it("a handle list that is not six points", () => {
    throwsWith(() => knotsFromHandles(six.slice(0, 5)), RangeError, "knotsFromHandles", "q", "exactly 6", "got 5");
    throwsWith(() => knotsFromHandles([...six, [0, 0]]), RangeError, "q", "got 7");
    throwsWith(() => knotsFromHandles(null as unknown as Vec2[]), TypeError, "q");
  });
  it("a non-finite handle point", () => {
    const q = six.slice();
    q[3] = [3, NaN];
    throwsWith(() => knotsFromHandles(q), RangeError, "q[3][1]", "NaN");
  });
  it("handlesFromKnots with a bad knot", () => {
    throwsWith(() => handlesFromKnots(good()[0], { ...good()[1], a: [NaN, 0] }), RangeError, "handlesFromKnots", "k1.a[0]");
  });
});

describe("bad input: exercises", () => {
  const k0: Knot = { t: 0, p: [1, 0], v: [1, 1], a: [0, 0] };
  const k1: Knot = { t: 1, p: [2, 2], v: [1, -1], a: [0, 0] };

  it("interpolateSixPoints: not six points", () => {
    throwsWith(() => interpolateSixPoints(six.slice(1)), RangeError, "interpolateSixPoints", "points", "got 5");
    const bad = six.slice();
    bad[2] = [NaN, 2];
    throwsWith(() => interpolateSixPoints(bad), RangeError, "points[2][0]", "NaN");
  });

  it("interpolateSixPoints: not six strictly increasing finite times", () => {
    throwsWith(() => interpolateSixPoints(six, [0, 1, 2, 3, 4]), RangeError, "times", "got 5");
    throwsWith(() => interpolateSixPoints(six, [0, 1, 2, 3, NaN, 5]), RangeError, "times[4]", "NaN");
    throwsWith(() => interpolateSixPoints(six, [0, 1, 2, 2, 4, 5]), RangeError, "times[3] must be greater than times[2] (got 2 after 2)");
    throwsWith(() => interpolateSixPoints(six, [0, 1, 2, 3, 4, Infinity]), RangeError, "times[5]", "Infinity");
  });

  it("shortestAcceleration: which other than a0/a1", () => {
    throwsWith(() => shortestAcceleration(k0, k1, "a2" as "a0"), RangeError, "shortestAcceleration", "which", '"a2"');
    throwsWith(() => shortestAcceleration(k0, k1, 0 as unknown as "a0"), TypeError, "which", "0");
  });

  it("shortestAcceleration: bad knots and non-increasing times", () => {
    throwsWith(() => shortestAcceleration({ ...k0, v: [NaN, 1] }, k1, "a0"), RangeError, "k0.v[0]", "NaN");
    throwsWith(() => shortestAcceleration(k0, { ...k1, t: 0 }, "a1"), RangeError, "k1.t must be greater than k0.t (got 0 after 0)");
  });
});
