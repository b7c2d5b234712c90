// A chain built from an earlier one (`previous`) must be the chain built afresh: same frozen
// knots, same coefficients about both ends, same errors — whatever changed between the two.
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { CubicHermiteSpline, HermiteSpline, QuinticSpline, type Knot, type PiecewiseCurve, type Vec2 } from "../../../src/core/index";
import { knotsArb, vec } from "./helpers";

/** Every coefficient of every segment, about its start and its end. */
function coefficients(c: PiecewiseCurve): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < c.segmentCount; i++) {
    for (const s of [c.coefficients(i), c.endCoefficients(i)]) out.push([...s.x], [...s.y]);
  }
  return out;
}

/** An edit of a chain: new p, v or a for one knot (or −0 for a zero), a jerk added, its time moved within its gaps, a knot removed or one inserted. */
interface Change {
  at: number;
  field: "p" | "v" | "a";
  to: Vec2;
  jerk: boolean;
  /** Moves the knot's time this share of the way to its neighbour (0: not moved; negative: towards the previous one). */
  shift: number;
  count: "same" | "remove" | "insert";
}

/** The knots with `changes` made, in order (a removal keeps at least two knots). */
function edited(ks: readonly Knot[], changes: Change[]): Knot[] {
  let out = ks.map((k) => ({ ...k }));
  for (const { at, field, to, jerk, shift, count } of changes) {
    const i = at % out.length;
    const k = out[i];
    k[field] = to;
    if (jerk) k.j = [0, 0];
    const next = shift > 0 ? out[i + 1] : out[i - 1];
    if (shift !== 0 && next) k.t += Math.abs(shift) * (next.t - k.t);
    if (count === "remove" && out.length > 2) out = out.filter((_, j) => j !== i);
    if (count === "insert" && i + 1 < out.length) out.splice(i + 1, 0, { ...k, t: (k.t + out[i + 1].t) / 2 });
  }
  return out;
}

const builders: [string, (ks: readonly Knot[], previous?: PiecewiseCurve) => PiecewiseCurve][] = [
  ["QuinticSpline", (ks, p) => new QuinticSpline(ks, p as QuinticSpline)],
  ["CubicHermiteSpline", (ks, p) => new CubicHermiteSpline(ks, p as CubicHermiteSpline)],
  ["HermiteSpline k = 3", (ks, p) => new HermiteSpline(ks, 3, p as HermiteSpline)],
];

const changeArb = fc.array(
  fc.record({
    at: fc.nat(20),
    field: fc.constantFrom("p" as const, "v" as const, "a" as const),
    to: fc.oneof(vec(), fc.constant<Vec2>([-0, 0])),
    jerk: fc.boolean(),
    shift: fc.oneof({ weight: 3, arbitrary: fc.constant(0) }, { weight: 1, arbitrary: fc.double({ min: -0.5, max: 0.5, noNaN: true }) }),
    count: fc.constantFrom("same" as const, "same" as const, "same" as const, "remove" as const, "insert" as const),
  }),
  { maxLength: 3 },
);

describe("a chain built from an earlier one", () => {
  for (const [name, build] of builders) {
    it(`${name}: equals the chain built afresh, exactly, for any knots changed, moved, removed or inserted`, () => {
      fc.assert(
        fc.property(knotsArb(8), changeArb, (ks, changes) => {
          const next = edited(ks, changes);
          const first = build(ks);
          let fresh: PiecewiseCurve;
          try {
            fresh = build(next);
          } catch (e) {
            // times moved onto each other by rounding: the same error either way
            expect(() => build(next, first)).toThrow((e as Error).message);
            return;
          }
          const reused = build(next, first);
          expect(reused.knots).toEqual(fresh.knots);
          expect(Object.isFrozen(reused.knots[0])).toBe(true);
          expect(coefficients(reused)).toEqual(coefficients(fresh));
          const t = (ks[0].t + ks[ks.length - 1].t) / 2;
          expect(reused.point(t)).toEqual(fresh.point(t));
          expect(reused.derivative(t, 2)).toEqual(fresh.derivative(t, 2));
        }),
      );
    });
  }

  it("reuses the knots' copies where they are unchanged, and copies the changed ones afresh", () => {
    const ks: Knot[] = [0, 1, 2, 3].map((t) => ({ t, p: [t, t * t], v: [1, 2 * t], a: [0, 2] }));
    const first = new QuinticSpline(ks);
    const moved = ks.map((k, i) => (i === 2 ? { ...k, p: [5, 5] as [number, number] } : { ...k, p: [...k.p] as [number, number] }));
    const second = new QuinticSpline(moved, first);
    expect(second.knots.map((k, i) => k === first.knots[i])).toEqual([true, true, false, true]);
    expect(second.knots[2].p).toEqual([5, 5]);
    // −0 is not 0, and a jerk given is not a jerk absent: both make new copies
    const signed = new QuinticSpline(ks.map((k, i) => (i === 0 ? { ...k, a: [-0, 2] as [number, number] } : i === 1 ? { ...k, j: [0, 0] as [number, number] } : k)), first);
    expect(Object.is(signed.knots[0].a[0], -0)).toBe(true);
    expect(signed.knots[1].j).toEqual([0, 0]);
    expect(signed.knots[3]).toBe(first.knots[3]);
  });

  it("checks the new knots in full: a bad knot throws the fresh build's error, an unordered time too", () => {
    const ks: Knot[] = [0, 1, 2].map((t) => ({ t, p: [t, 0], v: [1, 0], a: [0, 0] }));
    const first = new QuinticSpline(ks);
    for (const bad of [
      [ks[0], { ...ks[1], p: [NaN, 0] }, ks[2]],
      [ks[0], { ...ks[1], t: 5 }, ks[2]],
      [ks[0], { ...ks[1], p: [1, 0, 0] }, ks[2]],
      [ks[0], null, ks[2]],
      [ks[0]],
    ] as unknown as Knot[][]) {
      const fresh = (() => {
        try {
          new QuinticSpline(bad);
          return "no error";
        } catch (e) {
          return String(e);
        }
      })();
      expect(fresh).not.toBe("no error");
      expect(() => new QuinticSpline(bad, first)).toThrow(fresh.replace(/^\w+: /, ""));
    }
    // a valid two-knot list after a three-knot chain is simply built
    expect(coefficients(new QuinticSpline([ks[0], ks[1]], first))).toEqual(coefficients(new QuinticSpline([ks[0], ks[1]])));
  });

  it("ignores a previous curve of another class or degree", () => {
    const ks: Knot[] = [0, 1, 2].map((t) => ({ t, p: [t, Math.sin(t)], v: [1, Math.cos(t)], a: [0, -Math.sin(t)], j: [0.5, -1] }));
    const cubic = new CubicHermiteSpline(ks);
    expect(coefficients(new QuinticSpline(ks, cubic as unknown as QuinticSpline))).toEqual(coefficients(new QuinticSpline(ks)));
    const k2 = new HermiteSpline(ks, 2);
    expect(coefficients(new HermiteSpline(ks, 3, k2))).toEqual(coefficients(new HermiteSpline(ks, 3)));
    expect(coefficients(new HermiteSpline(ks, 1, k2))).toEqual(coefficients(new HermiteSpline(ks, 1)));
    // an object that only looks like one (its prototype, none of its fields) is ignored too
    const fake = Object.create(QuinticSpline.prototype) as QuinticSpline;
    expect(coefficients(new QuinticSpline(ks, fake))).toEqual(coefficients(new QuinticSpline(ks)));
  });
});
