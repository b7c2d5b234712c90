import { describe, expect, it } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { segmentTime, tFactor } from "../../../src/model/interval-time";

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
});
