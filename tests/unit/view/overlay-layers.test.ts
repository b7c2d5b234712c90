import { describe, expect, it } from "vitest";
import { QuinticSpline, limitViolations } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { addSegment } from "../../../src/model/knot-commands";
import { setMode } from "../../../src/model/mode";
import { presetById } from "../../../src/model/presets";
import type { AppState } from "../../../src/model/state";
import { SceneOverlays } from "../../../src/element/scene-overlays";
import { setTimeInterval } from "../../../src/model/commands";
import { analyseOverlays, overlayLayers } from "../../../src/view/overlay-layers";
import { lightPalette } from "../../../src/view/palette";
import { viewportFromView } from "../../../src/view/viewport";

describe("the stage's overlays", () => {
  it("motion limits hold in the applet's time: with exercise 3's interval [t0, t1] the broken spans are those of |dc/dτ| > limit·h, in τ", () => {
    const unit = defaultState();
    const spline = new QuinticSpline(unit.knots);
    const top = limitViolations(spline, { speed: null, acceleration: null }).worstSpeed.value;
    const limit = 0.6 * top;
    const limited: AppState = { ...unit, limits: { speed: limit, acceleration: null } };
    expect(analyseOverlays(limited, spline).violations.length).toBeGreaterThan(0);
    // h = 2: the point moves half as fast in t, so 0.6 × the τ top speed is never broken
    expect(analyseOverlays({ ...limited, interval: [3, 5] }, spline).violations).toEqual([]);
    // h = 0.5: twice as fast; the spans, mapped back to τ, are where |dc/dτ| > limit·h
    const fast = analyseOverlays({ ...limited, interval: [1, 1.5] }, spline).violations;
    const want = limitViolations(spline, { speed: limit * 0.5, acceleration: null }).speed;
    expect(fast.length).toBe(want.length);
    fast.forEach((iv, i) => {
      expect(iv.t0).toBeCloseTo(want[i].t0, 9);
      expect(iv.t1).toBeCloseTo(want[i].t1, 9);
    });
  });

  it("figure 7's parabola is drawn while t ∈ [0, 1], and not past it on a chain (not frozen at t = 1)", () => {
    const fig7 = presetById("figure-7")!.state();
    const vp = viewportFromView(fig7.view, 600, 400);
    const layers = (s: AppState) => overlayLayers(s, new QuinticSpline(s.knots), vp, lightPalette).length;
    const chain = addSegment(setMode(fig7, "piecewise"));
    expect(chain.knots.length).toBe(3);
    expect(layers({ ...chain, t: 0.5 })).toBe(layers({ ...fig7, t: 0.5 }));
    expect(layers({ ...chain, t: 0.5 })).toBeGreaterThan(0);
    expect(layers({ ...chain, t: 1.6 })).toBe(layers({ ...chain, t: 0.5 }) - 1);
  });

  it("the canvas's cached analysis follows a change of interval alone (the knots array unchanged)", () => {
    const base: AppState = { ...defaultState(), limits: { speed: 3, acceleration: null } };
    const spline = new QuinticSpline(base.knots);
    const cache = new SceneOverlays();
    expect(cache.analyse(base, spline).violations.length).toBeGreaterThan(0);
    const slow = setTimeInterval(base, 0, 10);
    if (!slow.ok) throw new Error(slow.error);
    expect(slow.value.knots).toBe(base.knots);
    expect(cache.analyse(slow.value, spline)).toEqual(analyseOverlays(slow.value, spline));
    expect(cache.analyse(slow.value, spline).violations).toEqual([]);
  });
});
