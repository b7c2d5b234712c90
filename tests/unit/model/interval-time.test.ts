import { describe, expect, it } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { QuinticSpline } from "../../../src/core/index";
import { fromAppTime, segmentTime, tFactor, timeKnots, toAppTime } from "../../../src/model/interval-time";

describe("exercise 3's interval as the applet's time", () => {
  it("maps nothing on [0, 1] or in piecewise mode", () => {
    const s = defaultState();
    expect(segmentTime(s)).toBeNull();
    expect(tFactor(s, "a")).toBe(1);
    expect(segmentTime({ ...s, mode: "piecewise", interval: [2, 4] })).toBeNull();
  });
  it("on [2, 4]: t = 2 + 2τ, v/h and a/h² (p unchanged)", () => {
    const s = { ...defaultState(), interval: [2, 4] as [number, number] };
    expect(segmentTime(s)).toEqual({ t0: 2, h: 2 });
    expect([tFactor(s, "p"), tFactor(s, "v"), tFactor(s, "a")]).toEqual([1, 0.5, 0.25]);
  });
  it("timeKnots: the same curve in t — c(t0 + hτ) = c_unit(τ), c′ = c′_unit/h, c″ = c″_unit/h² (finite differences agree)", () => {
    const base = defaultState();
    expect(timeKnots(base)).toBe(base.knots);
    for (const [t0, t1] of [[2, 4], [-1, 0.5], [10, 10.001]] as [number, number][]) {
      const s = { ...base, interval: [t0, t1] as [number, number] };
      const h = t1 - t0;
      const unit = new QuinticSpline(s.knots);
      const timed = new QuinticSpline(timeKnots(s));
      expect([timed.start, timed.end]).toEqual([t0, t1]);
      for (const tau of [0, 0.1, 0.37, 0.5, 0.9, 1]) {
        const t = toAppTime(s, tau);
        expect(fromAppTime(s, t)).toBeCloseTo(tau, 9);
        const scale = Math.hypot(...unit.point(tau)) + 1;
        unit.point(tau).forEach((x, i) => expect(Math.abs(timed.point(t)[i] - x)).toBeLessThan(1e-9 * scale));
        for (const k of [1, 2]) {
          const want = unit.derivative(tau, k).map((x) => x / h ** k);
          // a few ulps of the derivative's own scale on the segment (its end values), not of its value here
          const size = (1 + Math.max(...[0, 0.5, 1].map((u) => Math.hypot(...unit.derivative(u, k))))) / h ** k;
          timed.derivative(t, k).forEach((x, i) => expect(Math.abs(x - want[i])).toBeLessThan(1e-9 * size));
        }
      }
      // an independent check of dc/dt: a central difference of the timed curve's points
      const t = toAppTime(s, 0.37), d = h * 1e-6;
      const fd = timed.point(t + d).map((x, i) => (x - timed.point(t - d)[i]) / (2 * d));
      const v = timed.derivative(t, 1);
      fd.forEach((x, i) => expect(Math.abs(x - v[i])).toBeLessThan(1e-5 * (Math.hypot(...v) + 1)));
    }
  });
});
