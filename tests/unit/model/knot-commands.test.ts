import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import {
  addSegment,
  appendKnotAt,
  removeKnot,
  removeSegment,
  setKnotTime,
  spaceKnots,
  splitSegment,
} from "../../../src/model/knot-commands";
import { setMode } from "../../../src/model/mode";
import { parseState } from "../../../src/model/parse-state";
import type { AppState } from "../../../src/model/state";
import { runs } from "../runs";
import { PROPERTY_TIMEOUT, chainArb, deepFreeze, expectClose, expectValidState, stateArb, vec2Arb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

function piecewise(knots: AppState["knots"], t = knots[0].t): AppState {
  return { ...defaultState(), mode: "piecewise", knots, t };
}

describe("addSegment", () => {
  test("switches a segment to piecewise and repeats the previous segment's chord and end data", () => {
    const s = deepFreeze(defaultState());
    const p = addSegment(s);
    expect(p.mode).toBe("piecewise");
    expect(p.knots).toHaveLength(3);
    expect(p.knots.slice(0, 2)).toEqual(s.knots);
    expect(p.knots[2]).toEqual({ t: 2, p: [8, 0], v: [1, 5], a: [3, -3] });
  });

  test("is C² through the old last knot and keeps the state valid", () => {
    fc.assert(
      fc.property(stateArb, (s0) => {
        const s = deepFreeze(s0);
        const p = addSegment(s);
        expectValidState(p);
        expect(p.knots.length).toBe(setMode(s, "piecewise").knots.length + 1);
        expect(p.knots[p.knots.length - 1].t - p.knots[p.knots.length - 2].t).toBeCloseTo(
          p.knots[p.knots.length - 2].t - p.knots[p.knots.length - 3].t,
          9,
        );
      }),
    );
  });

  test("stops at 1000 knots", () => {
    const knots = Array.from({ length: 1000 }, (_, i) => ({ t: i, p: [i, 0] as const, v: [1, 0] as const, a: [0, 0] as const }));
    const s = piecewise(knots);
    expect(addSegment(s)).toBe(s);
    expect(appendKnotAt(s, [0, 0])).toBe(s);
  });
});

describe("removeSegment / removeKnot", () => {
  test("never below one segment", () => {
    const s = deepFreeze(defaultState());
    expect(removeSegment(s)).toBe(s);
    const p = setMode(s, "piecewise");
    expect(removeSegment(p)).toBe(p);
    expect(removeKnot(p, 0)).toBe(p);
    const three = deepFreeze(addSegment(s));
    const two = removeSegment(three);
    expect(two.knots).toEqual(three.knots.slice(0, 2));
    expect(removeSegment(two)).toBe(two);
  });

  test("removeKnot joins the neighbours and clamps the cursor", () => {
    const three = deepFreeze({ ...addSegment(defaultState()), t: 1.8 });
    const r = removeKnot(three, 1);
    expect(r.knots).toEqual([three.knots[0], three.knots[2]]);
    const last = removeKnot(three, 2);
    expect(last.t).toBe(1);
    const first = removeKnot(three, 0);
    expect(first.knots.map((k) => k.t)).toEqual([1, 2]);
    expect(removeKnot(three, 3)).toBe(three);
    expect(removeKnot(three, 1.5)).toBe(three);
  });

  test("add then remove is the identity on the knots", () => {
    fc.assert(
      fc.property(chainArb(), (knots) => {
        const s = deepFreeze(piecewise(knots));
        expect(removeSegment(addSegment(s)).knots).toEqual(knots);
      }),
    );
  });
});

describe("appendKnotAt", () => {
  test("appends at the point, one mean spacing later, heading straight for it", () => {
    const s = deepFreeze(piecewise([
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
      { t: 2, p: [2, 0], v: [1, 0], a: [1, 1] },
    ]));
    const p = appendKnotAt(s, [2, 4]);
    expect(p.knots[2]).toEqual({ t: 4, p: [2, 4], v: [0, 2], a: [0, 0] });
    const seg = appendKnotAt(defaultState(), [6, 6]);
    expect(seg.mode).toBe("piecewise");
    expect(seg.knots[2].t).toBe(2);
  });

  test("keeps the state valid", () => {
    fc.assert(fc.property(stateArb, vec2Arb, (s, pos) => expectValidState(appendKnotAt(deepFreeze(s), pos))));
  });
});

describe("splitSegment", () => {
  test("keeps the curve's shape", () => {
    fc.assert(
      fc.property(chainArb(), fc.double({ min: 0.01, max: 0.99, noNaN: true }), fc.nat(), (knots, frac, pick) => {
        const s = deepFreeze(piecewise(knots));
        const i = pick % (knots.length - 1);
        const t = knots[i].t + frac * (knots[i + 1].t - knots[i].t);
        const r = splitSegment(s, t);
        expect(r.ok).toBe(true);
        const split = r.ok ? r.value : s;
        expect(split.knots).toHaveLength(knots.length + 1);
        expect(split.knots[i + 1].t).toBe(t);
        const before = new QuinticSpline(knots);
        const after = new QuinticSpline(split.knots);
        const t0 = knots[0].t, t1 = knots[knots.length - 1].t;
        for (let j = 0; j <= 64; j++) {
          const u = t0 + ((t1 - t0) * j) / 64;
          expectClose(after.point(u), before.point(u), 1e-9);
          expectClose(after.derivative(u, 1), before.derivative(u, 1), 1e-7);
        }
        expectValidState(split);
      }),
    );
  });

  test("in segment mode splits at τ and switches to piecewise, same curve", () => {
    const s = deepFreeze(defaultState());
    const split = ok(splitSegment(s, 0.3));
    expect(split.mode).toBe("piecewise");
    expect(split.knots.map((k) => k.t)).toEqual([0, 0.3, 1]);
    const before = new QuinticSpline(s.knots);
    const after = new QuinticSpline(split.knots);
    for (let j = 0; j <= 20; j++) expectClose(after.point(j / 20), before.point(j / 20), 1e-9);
  });

  test("in segment mode with a chain, splits the chain's first segment at the matching time", () => {
    const chain = [
      { t: 1, p: [0, 0] as const, v: [1, 0] as const, a: [0, 1] as const },
      { t: 3, p: [2, 1] as const, v: [1, 1] as const, a: [0, 0] as const },
      { t: 4, p: [3, 0] as const, v: [0, -1] as const, a: [1, 0] as const },
    ];
    const s = deepFreeze(setMode(piecewise(chain), "segment"));
    const split = ok(splitSegment(s, 0.25));
    expect(split.knots.map((k) => k.t)).toEqual([1, 1.5, 3, 4]);
    const before = new QuinticSpline(chain);
    const after = new QuinticSpline(split.knots);
    for (let j = 0; j <= 30; j++) expectClose(after.point(1 + j / 10), before.point(1 + j / 10), 1e-9);
  });

  test("at a knot or outside the range nothing happens", () => {
    const s = addSegment(defaultState());
    for (const t of [0, 1, 2, -1, 3, NaN]) expect(ok(splitSegment(s, t))).toBe(s);
    const seg = defaultState();
    expect(ok(splitSegment(seg, 0))).toBe(seg);
    expect(ok(splitSegment(seg, 1))).toBe(seg);
  });

  test("a segment a few denormals wide (1e-323, as the Data panel accepts) is refused with a message, not a RangeError", () => {
    const base = defaultState();
    const knots = [
      { t: 0, p: [0, 0] as const, v: [1, 1] as const, a: [0, 0] as const },
      { t: 1e-323, p: [1, 0] as const, v: [1, -1] as const, a: [0, 0] as const },
      { t: 1, p: [3, 3] as const, v: [1, 0] as const, a: [0, 0] as const },
    ];
    const s = deepFreeze({ ...base, mode: "piecewise" as const, knots, t: 0 }) as AppState;
    for (const t of [5e-324, 1e-323 / 2]) {
      const r = splitSegment(s, t);
      expect(r).toEqual({ ok: false, error: "split: the segment from t = 0 to 1e-323 is too short to split (its velocity or acceleration there would exceed ±1000000000); nothing changed" });
    }
    // The wide neighbour still splits, exactly as before.
    expect(ok(splitSegment(s, 0.5)).knots.map((k) => k.t)).toEqual([0, 1e-323, 0.5, 1]);
  });

  test("property: on any chain, short segments included, a split keeps the curve or is refused; it never throws", () => {
    const tiny = fc.oneof(fc.constantFrom(5e-324, 1e-323, 2e-323, 1e-310, 1e-300), fc.double({ min: 5e-324, max: 1e-6, noNaN: true }));
    const chains = fc.record({ knots: chainArb(5), at: fc.nat(), width: fc.oneof(tiny, fc.double({ min: 0.25, max: 4, noNaN: true })), frac: fc.double({ min: 0, max: 1, noNaN: true }) });
    fc.assert(
      fc.property(chains, ({ knots, at, width, frac }) => {
        // Segment i runs from 0 to `width` (denormal widths exist only near 0); the others keep their lengths.
        const i = at % (knots.length - 1);
        const times = knots.map((k) => k.t);
        const chain = knots.map((k) => ({ ...k }));
        chain[i].t = 0;
        chain[i + 1].t = width;
        for (let j = i - 1; j >= 0; j--) chain[j].t = chain[j + 1].t - (times[j + 1] - times[j]);
        for (let j = i + 2; j < chain.length; j++) chain[j].t = chain[j - 1].t + (times[j] - times[j - 1]);
        const s = deepFreeze(piecewise(chain));
        const t = frac * width;
        const r = splitSegment(s, t);
        if (!r.ok) {
          expect(r.error).toMatch(/^split: the segment from t = .* is too short to split/);
          return;
        }
        expectValidState(r.value);
        if (r.value === s) return; // t not strictly inside (rounded onto a knot)
        expect(r.value.knots).toHaveLength(chain.length + 1);
        expect(r.value.knots[i + 1].t).toBe(t);
        const before = new QuinticSpline(chain);
        const after = new QuinticSpline(r.value.knots);
        for (const u of [chain[0].t, chain[chain.length - 1].t]) expectClose(after.point(u), before.point(u), 1e-9);
      }),
      runs(300),
    );
  });
});

/** A Result's value (the test fails on an error). */
function ok<T>(r: { ok: true; value: T } | { ok: false; error: string }): T {
  if (!r.ok) throw new Error(r.error);
  return r.value;
}

describe("setKnotTime", () => {
  const s = deepFreeze(addSegment(defaultState()));
  test("moves a time strictly between its neighbours", () => {
    const r = setKnotTime(s, 1, 1.5);
    expect(r.ok && r.value.knots.map((k) => k.t)).toEqual([0, 1.5, 2]);
    const last = setKnotTime({ ...s, t: 2 }, 2, 1.2);
    expect(last.ok && last.value.t).toBe(1.2);
    expect(setKnotTime(s, 0, -5).ok).toBe(true);
  });
  test.each([
    [1, 2, "knot 1 time: must be less than knot 2's (2), got 2"],
    [1, 0, "knot 1 time: must be greater than knot 0's (0), got 0"],
    [2, 0.5, "knot 2 time: must be greater than knot 1's (1), got 0.5"],
    [1, NaN, "knot 1 time: expected a finite number, got NaN"],
    [0, -1e10, "knot 0 time: too large"],
    [3, 5, "knot 3 time: no such knot"],
  ])("knot %d at %d is refused", (index, t, message) => {
    const r = setKnotTime(s, index, t);
    expect(r).toEqual({ ok: false, error: message.includes("too large") ? expect.stringContaining(message) : message });
  });
  test("segment mode refuses", () => {
    expect(setKnotTime(defaultState(), 1, 2).ok).toBe(false);
  });
});

describe("spaceKnots", () => {
  const knots = [
    { t: 5, p: [0, 0] as const, v: [1, 0] as const, a: [0, 0] as const },
    { t: 5.1, p: [3, 4] as const, v: [1, 0] as const, a: [0, 0] as const },
    { t: 9, p: [3, 4] as const, v: [1, 0] as const, a: [0, 0] as const },
    { t: 9.5, p: [3, 5] as const, v: [1, 0] as const, a: [0, 0] as const },
  ];

  test("uniform gives 0, 1, 2, …; vectors kept", () => {
    const s = deepFreeze(piecewise(knots, 7));
    const u = spaceKnots(s, "uniform");
    expect(u.knots.map((k) => k.t)).toEqual([0, 1, 2, 3]);
    expect(u.knots.map((k) => [k.p, k.v, k.a])).toEqual(knots.map((k) => [k.p, k.v, k.a]));
  });

  test("chord: increments ∝ chord length, mean 1, zero chords floored", () => {
    const c = spaceKnots(deepFreeze(piecewise(knots)), "chord");
    const inc = c.knots.slice(1).map((k, i) => k.t - c.knots[i].t);
    const floor = 6 / 3 / 1000;
    const total = 5 + floor + 1;
    expect(inc[0]).toBeCloseTo((5 * 3) / total, 12);
    expect(inc[1]).toBeCloseTo((floor * 3) / total, 12);
    expect(inc[2]).toBeCloseTo((1 * 3) / total, 12);
    expect(c.knots[3].t).toBeCloseTo(3, 12);
  });

  test("all knots at one point fall back to uniform", () => {
    const same = knots.map((k) => ({ ...k, p: [1, 1] as const }));
    expect(spaceKnots(piecewise(same), "chord").knots.map((k) => k.t)).toEqual([0, 1, 2, 3]);
  });

  test("always strictly increasing, cursor kept in its segment", () => {
    fc.assert(
      fc.property(chainArb(8), fc.constantFrom("uniform" as const, "chord" as const), fc.double({ min: 0, max: 1, noNaN: true }), (ks, how, frac) => {
        const t = ks[0].t + frac * (ks[ks.length - 1].t - ks[0].t);
        const s = deepFreeze(piecewise(ks, t));
        const r = spaceKnots(s, how);
        expectValidState(r);
        expect(r.knots[0].t).toBe(0);
        const seg = ks.findIndex((k, i) => i + 1 < ks.length && t >= k.t && t <= ks[i + 1].t);
        expect(r.t).toBeGreaterThanOrEqual(r.knots[seg].t - 1e-12);
        expect(r.t).toBeLessThanOrEqual(r.knots[seg + 1].t + 1e-12);
        expect(parseState(r).ok).toBe(true);
      }),
    );
  });

  test("segment mode is left alone", () => {
    const s = defaultState();
    expect(spaceKnots(s, "chord")).toBe(s);
  });
});
