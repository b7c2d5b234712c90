import { describe, expect, it } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { curvatureSeries, drawMotionPlot, motionPlotLayout, motionSeries } from "../../../src/view/draw-motion-plot";
import { lightPalette } from "../../../src/view/palette";
import { numbersIn, recordingCtx } from "./fake-ctx";

const chain = new QuinticSpline([
  { t: 0, p: [0, 0], v: [1, 2], a: [0, -3] },
  { t: 0.6, p: [1, 1], v: [2, 0], a: [-4, 1] },
  { t: 1.7, p: [3, 0], v: [0, -1], a: [2, 2] },
]);

describe("motionSeries", () => {
  it("|c′| and |c″| are continuous at a knot; |c‴| jumps", () => {
    const [v1, a1, j1] = [1, 2, 3].map((k) => motionSeries(chain, k, 32));
    const left = (s: typeof v1) => s[0].v[s[0].v.length - 1];
    const right = (s: typeof v1) => s[1].v[0];
    expect(v1[0].t[32]).toBe(0.6);
    expect(v1[1].t[0]).toBe(0.6);
    expect(left(v1)).toBeCloseTo(right(v1), 9);
    expect(left(a1)).toBeCloseTo(right(a1), 9);
    expect(Math.abs(left(j1) - right(j1))).toBeGreaterThan(1);
  });

  it("matches the spline's derivatives inside segments", () => {
    const s = motionSeries(chain, 3, 10);
    const d = chain.derivative(s[1].t[4], 3);
    expect(s[1].v[4]).toBeCloseTo(Math.hypot(d[0], d[1]), 9);
  });

  it("reuses the pieces of unchanged segments from an earlier call, never stale ones", () => {
    const knots = [0, 1, 2, 3, 4].map((i) => ({ t: i, p: [i, Math.sin(i)] as [number, number], v: [1, Math.cos(i)] as [number, number], a: [0, -Math.sin(i)] as [number, number] }));
    const before = new QuinticSpline(knots);
    const edited = new QuinticSpline(knots.map((k, i) => (i === 2 ? { ...k, v: [3, -2] as [number, number] } : k)));
    for (const order of [1, 2, 3]) {
      const a = motionSeries(before, order, 12);
      const b = motionSeries(edited, order, 12);
      // Segments 0 and 3 don't touch knot 2: the same pieces; 1 and 2 are recomputed.
      expect(b[0]).toBe(a[0]);
      expect(b[3]).toBe(a[3]);
      expect(b[1]).not.toBe(a[1]);
      for (const piece of b) {
        for (let k = 0; k < piece.t.length - 1; k++) {
          const d = edited.derivative(piece.t[k], order);
          expect(piece.v[k]).toBeCloseTo(Math.hypot(d[0], d[1]), 9);
        }
      }
    }
    const kb = curvatureSeries(edited, 12);
    const ka = curvatureSeries(before, 12);
    expect(ka[1]).not.toBe(kb[1]);
    expect(curvatureSeries(before, 12)[1]).toBe(ka[1]);
  });
});

describe("drawMotionPlot", () => {
  it("draws the jump of |c‴| as a break: two pieces meeting the knot line at different heights", () => {
    const { ctx, ops } = recordingCtx();
    drawMotionPlot(ctx, { width: 500, height: 300, palette: lightPalette, spline: chain, t: 0.9 });
    const L = motionPlotLayout(500, 300, chain.start, chain.end);
    const xKnot = L.tToX(0.6);
    // Third panel, the |c‴| stroke in palette.text: its subpaths (each begun by moveTo) are the pieces.
    const panel = L.panels[2];
    const pieces: { x: number; y: number }[][] = [];
    let path: { x: number; y: number }[][] = [];
    for (const op of ops) {
      if (op.name === "beginPath") path = [];
      if (op.name === "moveTo") path.push([]);
      if ((op.name === "moveTo" || op.name === "lineTo") && path.length) path[path.length - 1].push({ x: op.args[0] as number, y: op.args[1] as number });
      if (op.name === "stroke" && op.strokeStyle === lightPalette.text) {
        for (const sub of path) if (sub.length > 3 && sub[0].y >= panel.top - 1 && sub[0].y <= panel.bottom + 1) pieces.push(sub);
      }
    }
    expect(pieces.length).toBe(2);
    const end = pieces[0][pieces[0].length - 1];
    const start = pieces[1][0];
    expect(end.x).toBeCloseTo(xKnot, 9);
    expect(start.x).toBeCloseTo(xKnot, 9);
    expect(Math.abs(end.y - start.y)).toBeGreaterThan(3);
  });

  it("labels the three plots and maps pointer x back to t", () => {
    const { ctx, ops } = recordingCtx();
    drawMotionPlot(ctx, { width: 500, height: 300, palette: lightPalette, spline: chain, t: 0.9 });
    const texts = ops.filter((o) => o.name === "fillText").map((o) => String(o.args[0]));
    for (const n of ["|c′(t)|", "|c″(t)|", "|c‴(t)|"]) expect(texts.some((s) => s.startsWith(n))).toBe(true);
    for (const n of numbersIn(ops)) expect(Number.isFinite(n)).toBe(true);
    const L = motionPlotLayout(500, 300, 0, 1.7);
    expect(L.xToT(L.tToX(1.234))).toBeCloseTo(1.234, 12);
    expect(L.xToT(-50)).toBe(0);
    expect(L.xToT(5000)).toBe(1.7);
  });
});

describe("curvatureSeries", () => {
  it("matches the core's signed curvature in magnitude at every sample, on each segment's own polynomial", () => {
    const spline = new QuinticSpline([
      { t: 0, p: [0, 0], v: [2, 1], a: [0, 3] },
      { t: 0.7, p: [2, 1], v: [1, -1], a: [-2, 1] },
      { t: 2, p: [3, -1], v: [0.5, 2], a: [1, 1] },
    ]);
    const pieces = curvatureSeries(spline, 16);
    expect(pieces).toHaveLength(2);
    for (const piece of pieces) {
      for (let k = 1; k < piece.t.length - 1; k++) {
        const ref = Math.abs(spline.curvature(piece.t[k]));
        expect(Math.abs(piece.v[k] - ref)).toBeLessThan(1e-9 * Math.max(1, ref));
      }
    }
  });
});

describe("drawMotionPlot t labels", () => {
  const tLabels = (spline: QuinticSpline): string[] => {
    const { ctx, ops } = recordingCtx();
    drawMotionPlot(ctx, { width: 600, height: 400, palette: lightPalette, spline, t: NaN });
    const bottom = motionPlotLayout(600, 400, spline.start, spline.end).panels[3].bottom;
    return ops.filter((o) => o.name === "fillText" && o.args[2] === bottom + 4).map((o) => String(o.args[0]));
  };

  it("labels t at nice steps over the chain's range", () => {
    expect(tLabels(chain)).toEqual(["0", "0.2", "0.4", "0.6", "0.8", "1.0", "1.2", "1.4", "1.6"]);
  });

  it("knot times far from 0 with a tiny range: no repeated labels (the step is below an ulp there)", () => {
    const far = new QuinticSpline([
      { t: 5e8, p: [0, 0], v: [1, 0], a: [0, 0] },
      { t: 5e8 + 1e-7, p: [1, 0], v: [1, 0], a: [0, 0] },
    ]);
    const labels = tLabels(far);
    expect(new Set(labels).size).toBe(labels.length);
    expect(labels.length).toBeLessThanOrEqual(11);
  });
});
