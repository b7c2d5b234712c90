import { describe, expect, it } from "vitest";
import { QuinticSpline, type Knot } from "../../../src/core/index";
import { changedSegments, nearStrips, sameFrame, stripsOf } from "../../../src/element/motion-still";
import { drawMotionBase, motionPlotModel } from "../../../src/view/draw-motion-plot";
import { lightPalette } from "../../../src/view/palette";
import { recordingCtx } from "./fake-ctx";

const knots = (n: number, bump = -1): Knot[] =>
  Array.from({ length: n + 1 }, (_, i) => ({ t: i, p: [i, Math.sin(i)], v: [1, i === bump ? 4 : Math.cos(i)], a: [0, -Math.sin(i)] }));
const opts = (k: Knot[], extra = {}) => ({ width: 400, height: 300, palette: lightPalette, spline: new QuinticSpline(k), t: 2.5, ...extra });

describe("the motion plot drawn in parts", () => {
  it("a scale floor is kept while it covers the data, and outgrown it leaves 1.5× headroom", () => {
    const free = motionPlotModel(opts(knots(10)));
    const floor = free.panels.map((p) => ({ vmax: p.vmax * 4, step: p.step * 4 }));
    const held = motionPlotModel(opts(knots(10), { floor }));
    held.panels.forEach((p, k) => expect([p.vmax, p.step]).toEqual([floor[k].vmax, floor[k].step]));
    const low = free.panels.map(() => ({ vmax: 1e-6, step: 1e-7 }));
    const grown = motionPlotModel(opts(knots(10), { floor: low }));
    grown.panels.forEach((p, k) => {
      let max = 0;
      for (const piece of p.pieces) for (const v of piece.v) if (Number.isFinite(v)) max = Math.max(max, v);
      if (k < 3) expect(p.vmax).toBeGreaterThanOrEqual(1.5 * max);
      expect(p.vmax).toBeGreaterThanOrEqual(free.panels[k].vmax);
    });
  });

  it("shares a frame only with the same t range, sampling and scales", () => {
    const a = motionPlotModel(opts(knots(10)));
    expect(sameFrame(a, motionPlotModel(opts(knots(10, 6), { floor: a.panels.map(({ vmax, step }) => ({ vmax: vmax * 3, step })) })))).toBe(false);
    expect(sameFrame(a, motionPlotModel(opts(knots(10))))).toBe(true);
    // The last knot's time typed later: one segment's samples change, but every x moves.
    const later = knots(10).map((kn, i) => (i === 10 ? { ...kn, t: 10.5 } : kn));
    const b = motionPlotModel(opts(later, { floor: a.panels.map(({ vmax, step }) => ({ vmax: vmax * 10, step })) }));
    const held = motionPlotModel(opts(knots(10), { floor: a.panels.map(({ vmax, step }) => ({ vmax: vmax * 10, step })) }));
    expect(changedSegments(held, b)).toEqual([9]);
    expect(sameFrame(held, b)).toBe(false);
  });

  it("finds the segments whose samples changed: the two next to a moved knot", () => {
    const a = motionPlotModel(opts(knots(10)));
    const b = motionPlotModel(opts(knots(10, 6)));
    expect(changedSegments(a, a)).toEqual([]);
    expect(changedSegments(a, b)).toEqual([5, 6]);
  });

  it("redraws the strips over changed segments with the pieces reaching them, and no others", () => {
    const k = knots(40, 20);
    const m = motionPlotModel(opts(k));
    const strips = stripsOf([19, 20], m, k);
    const x19 = m.layout.tToX(19), x21 = m.layout.tToX(21);
    expect(strips[0][0]).toBeLessThanOrEqual(x19 - 3);
    expect(strips[1][1]).toBeGreaterThanOrEqual(x21 + 3);
    const near = nearStrips(strips, m, k);
    const drawn = k.slice(0, -1).map((_, i) => i).filter(near);
    expect(drawn).toContain(18);
    expect(drawn).toContain(21);
    expect(drawn.length).toBeLessThan(8);
    // The base layer with that filter strokes only those pieces: far fewer points than in full.
    const lines = (keep?: (i: number) => boolean) => {
      const { ctx, ops } = recordingCtx();
      drawMotionBase(ctx, opts(k), m, keep);
      return ops.filter((o) => o.name === "lineTo").length;
    };
    expect(lines(near)).toBeLessThan(lines() / 3);
  });
});
