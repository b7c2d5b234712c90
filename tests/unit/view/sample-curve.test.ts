import { describe, expect, it } from "vitest";
import { QuinticSpline, type Vec2 } from "../../../src/core/index";
import { sampleCurve } from "../../../src/view/sample-curve";
import { SegmentSampler } from "../../../src/view/segment-pieces";
import { toScreen, viewportFromView } from "../../../src/view/viewport";

function distToPolyline(x: number, y: number, pts: Float64Array): number {
  let best = Infinity;
  for (let i = 2; i + 1 < pts.length; i += 2) {
    const ax = pts[i - 2], ay = pts[i - 1], bx = pts[i], by = pts[i + 1];
    const dx = bx - ax, dy = by - ay;
    const l2 = dx * dx + dy * dy;
    const u = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(x - ax - u * dx, y - ay - u * dy));
  }
  return best;
}

const circle = (t: number): Vec2 => [400 + 300 * Math.cos(t), 300 - 300 * Math.sin(t)];

const spline = new QuinticSpline([
  { t: 0, p: [0, 0], v: [3, 4], a: [-20, 5] },
  { t: 1, p: [2, 1], v: [1, -3], a: [8, 12] },
]);
const vp = viewportFromView({ xmin: -1, xmax: 3, ymin: -2, ymax: 2 }, 800, 600);

describe("sampleCurve", () => {
  it.each([0.25, 0.05, 1])("keeps a circle arc within tolerance %f px", (tolerance) => {
    const pts = sampleCurve(circle, 0, 1.5 * Math.PI, { tolerance });
    for (let k = 0; k <= 3000; k++) {
      const [x, y] = circle((1.5 * Math.PI * k) / 3000);
      expect(distToPolyline(x, y, pts)).toBeLessThanOrEqual(tolerance + 1e-9);
    }
    // Not grossly oversampled: a chord with sagitta ≤ tol has length ≈ sqrt(8 r tol).
    const arc = 1.5 * Math.PI * 300;
    expect(pts.length / 2).toBeLessThan((4 * arc) / Math.sqrt(8 * 300 * tolerance) + 10);
  });

  it("keeps a quintic segment (screen space) within 0.25 px", () => {
    const at = (t: number): Vec2 => toScreen(vp, spline.point(t));
    const pts = sampleCurve(at, 0, 1);
    for (let k = 0; k <= 4000; k++) {
      const [x, y] = at(k / 4000);
      expect(distToPolyline(x, y, pts)).toBeLessThanOrEqual(0.25 + 0.02);
    }
    expect(pts[0]).toBe(at(0)[0]);
    expect(pts[pts.length - 1]).toBe(at(1)[1]);
  });

  it("is deterministic", () => {
    const at = (t: number): Vec2 => toScreen(vp, spline.point(t));
    expect(Array.from(sampleCurve(at, 0, 1))).toEqual(Array.from(sampleCurve(at, 0, 1)));
  });

  it("caps the number of points on wild input", () => {
    const wild = (t: number): Vec2 => [Math.sin(t * 1e7) * 1e9, Math.cos(t * 3e6) * 1e9];
    const pts = sampleCurve(wild, 0, 1, { maxDepth: 40 });
    expect(pts.length / 2).toBeLessThanOrEqual(20000);
    const small = sampleCurve(wild, 0, 1, { maxPoints: 500, maxDepth: 40 });
    expect(small.length / 2).toBeLessThanOrEqual(500);
    expect(small.length / 2).toBeGreaterThan(100);
  });

  it("keeps non-finite points as breaks without refining inside them", () => {
    const pts = sampleCurve((t) => (t > 0.5 ? [NaN, NaN] : [t * 100, 0]), 0, 1);
    expect(pts.length / 2).toBeLessThan(100);
    expect(pts[0]).toBe(0);
  });
});

/** A chain's pieces as one polyline (joints once), as the curve is stroked. */
function sampleChain(chain: QuinticSpline, view: typeof vp): Float64Array {
  const parts = new SegmentSampler().pieces(chain, view).map((p, i) => (i === 0 ? Array.from(p.pts) : Array.from(p.pts).slice(2)));
  return Float64Array.from(parts.flat());
}

describe("SegmentSampler pieces", () => {
  it("run from knot to knot: each starts where the last ended, at the knot exactly", () => {
    const chain = new QuinticSpline([
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
      { t: 0.7, p: [1, 1], v: [0, 2], a: [3, 0] },
      { t: 2, p: [2, -1], v: [1, 1], a: [0, -4] },
    ]);
    const [a, b] = new SegmentSampler().pieces(chain, vp);
    expect(a.pts[0]).toBe(vp.originX);
    expect([a.pts[a.pts.length - 2], a.pts[a.pts.length - 1]]).toEqual([b.pts[0], b.pts[1]]);
    expect(b.pts[0]).toBeCloseTo(vp.originX + 1 * vp.scale, 9);
    expect(b.pts[b.pts.length - 2]).toBeCloseTo(vp.originX + 2 * vp.scale, 9);
  });

  it("a long chain of few-px segments is sampled with fewer points, still within a pixel of the curve", () => {
    // 200 segments across 800 px (4 px each), each bending: every point of the curve must lie
    // within 1 px of the polyline, and the polyline must use fewer than 8 starts per segment.
    const knots = Array.from({ length: 201 }, (_, i) => ({ t: i, p: [i * 0.02, 0.05 * Math.sin(i * 0.7)] as Vec2, v: [0.02, 0.035 * Math.cos(i * 0.7)] as Vec2, a: [0.01 * Math.cos(i), -0.02 * Math.sin(i * 0.7)] as Vec2 }));
    const chain = new QuinticSpline(knots);
    const view = viewportFromView({ xmin: -0.1, xmax: 4.1, ymin: -1.6, ymax: 1.6 }, 800, 600);
    const pts = sampleChain(chain, view);
    expect(pts.length / 2).toBeLessThan(200 * 8);
    let worst = 0;
    for (let k = 0; k <= 4000; k++) {
      const [x, y] = toScreen(view, chain.point((200 * k) / 4000));
      worst = Math.max(worst, distToPolyline(x, y, pts));
    }
    expect(worst).toBeLessThan(1);
  });
});
