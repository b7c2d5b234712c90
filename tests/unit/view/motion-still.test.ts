import { describe, expect, it } from "vitest";
import { QuinticSpline, type Knot } from "../../../src/core/index";
import { changedSegments, nearStrips, panelBand, rescaledPanels, stripsOf } from "../../../src/element/motion-still";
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

  it("a frame is shared only with the same t range and sampling; the scales say which panels differ", () => {
    const a = motionPlotModel(opts(knots(10)));
    expect(rescaledPanels(a, motionPlotModel(opts(knots(10, 6), { floor: a.panels.map(({ vmax, step }) => ({ vmax: vmax * 3, step })) })))).toEqual([0, 1, 2, 3]);
    expect(rescaledPanels(a, motionPlotModel(opts(knots(10))))).toEqual([]);
    // The last knot's time typed later: one segment's samples change, but every x moves.
    const later = knots(10).map((kn, i) => (i === 10 ? { ...kn, t: 10.5 } : kn));
    const b = motionPlotModel(opts(later, { floor: a.panels.map(({ vmax, step }) => ({ vmax: vmax * 10, step })) }));
    const held = motionPlotModel(opts(knots(10), { floor: a.panels.map(({ vmax, step }) => ({ vmax: vmax * 10, step })) }));
    expect(changedSegments(held, b)).toEqual([9]);
    expect(rescaledPanels(held, b)).toBeNull();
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

  it("names the panels whose scale alone changed, and none when the frame itself did", () => {
    const a = motionPlotModel(opts(knots(10)));
    const floor = a.panels.map(({ vmax, step }, k) => (k === 2 ? { vmax: vmax * 3, step } : { vmax, step }));
    expect(rescaledPanels(a, motionPlotModel(opts(knots(10), { floor })))).toEqual([2]);
    const two = a.panels.map(({ vmax, step }, k) => (k === 0 || k === 3 ? { vmax: vmax * 2, step: step * 2 } : { vmax, step }));
    expect(rescaledPanels(a, motionPlotModel(opts(knots(10), { floor: two })))).toEqual([0, 3]);
    expect(rescaledPanels(a, a)).toEqual([]);
    const later = knots(10).map((kn, i) => (i === 10 ? { ...kn, t: 10.5 } : kn));
    expect(rescaledPanels(a, motionPlotModel(opts(later)))).toBeNull();
    expect(rescaledPanels(a, motionPlotModel(opts(knots(11))))).toBeNull();
  });

  // A panel repainted on its own must cover everything it draws and nothing of the others'.
  for (const segments of [10, 300]) {
    it(`each panel draws only inside its band, and the bands don't overlap (${segments} segments)`, () => {
      const k = knots(segments);
      const o = opts(k);
      const m = motionPlotModel(o);
      const bands = m.panels.map((_, i) => panelBand(m, i, o.height));
      for (let i = 1; i < bands.length; i++) expect(bands[i][0]).toBeGreaterThanOrEqual(bands[i - 1][1]);
      expect(bands[0][0]).toBeGreaterThanOrEqual(0);
      expect(bands.at(-1)![1]).toBeLessThanOrEqual(o.height);
      m.panels.forEach((_, i) => {
        const { ctx, ops } = recordingCtx();
        drawMotionBase(ctx, o, m, undefined, (p) => p === i);
        const ys: number[] = [];
        for (const op of ops) {
          if (op.name === "moveTo" || op.name === "lineTo") ys.push(op.args[1] as number);
          if (op.name === "rect") ys.push(op.args[1] as number, (op.args[1] as number) + (op.args[3] as number));
        }
        // The t labels along the bottom are drawn with every panel (clipped to the band).
        const labels = ops.filter((op) => op.name === "fillText" && (op.args[2] as number) < m.layout.panels.at(-1)!.bottom);
        expect(ys.length).toBeGreaterThan(4);
        const [y0, y1] = bands[i];
        // Lines are 2 px wide and labels' halos 1.5 px: 2 px inside the band is enough.
        expect(Math.min(...ys)).toBeGreaterThanOrEqual(y0 + 1);
        expect(Math.max(...ys)).toBeLessThanOrEqual(y1 - 1);
        for (const op of labels) {
          expect(op.args[2] as number).toBeGreaterThanOrEqual(y0 + 2);
          expect(op.args[2] as number).toBeLessThanOrEqual(y1 - 2);
        }
      });
    });
  }

  it("a dense plot is a filled band round every sample, about the line's 2 px thick", () => {
    const k = knots(300);
    const o = opts(k);
    const m = motionPlotModel(o);
    expect(m.pxPerSegment).toBeLessThan(2);
    const { ctx, ops } = recordingCtx();
    drawMotionBase(ctx, o, m, undefined, (p) => p === 0);
    expect(ops.filter((op) => op.name === "fill" && op.fillStyle === m.panels[0].color).length).toBe(1);
    expect(ops.some((op) => op.name === "stroke" && op.strokeStyle === m.panels[0].color)).toBe(false);
    // The band's outline, as polygons (moveTo starts one).
    const polys: [number, number][][] = [];
    for (const op of ops) {
      if (op.name === "moveTo" && op.fillStyle === m.panels[0].color) polys.push([]);
      if ((op.name === "moveTo" || op.name === "lineTo") && polys.length && op.fillStyle === m.panels[0].color) polys.at(-1)!.push([op.args[0] as number, op.args[1] as number]);
    }
    expect(polys.length).toBeGreaterThan(0);
    // Ray casting: a point is inside when a ray to its right crosses the outline an odd number of times.
    const inside = ([px, py]: [number, number]) =>
      polys.some((poly) => {
        let odd = false;
        for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
          const [xi, yi] = poly[i], [xj, yj] = poly[j];
          if (yi > py !== yj > py && px < ((xj - xi) * (py - yi)) / (yj - yi) + xi) odd = !odd;
        }
        return odd;
      });
    const p = m.panels[0];
    let checked = 0;
    for (const piece of p.pieces) {
      for (let i = 0; i < piece.t.length; i += 3) {
        const x = Math.floor(m.layout.tToX(piece.t[i]) - p.rect.left) + p.rect.left + 0.5;
        const y = p.y.toPx(Math.min(piece.v[i], p.vmax));
        expect(inside([x, y]), `sample at t = ${piece.t[i]}`).toBe(true);
        // 0.9 px above and below it too: the band is as thick as the 2 px line it replaces.
        expect(inside([x, y - 0.9]) && inside([x, y + 0.9])).toBe(true);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(100);
  });
});
