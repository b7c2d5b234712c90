import { describe, expect, it } from "vitest";
import { QuinticSpline, type Knot } from "../../../src/core/index";
import { sampleSegment } from "../../../src/view/sample-curve";
import { SegmentSampler } from "../../../src/view/segment-pieces";
import { viewportFromView } from "../../../src/view/viewport";

const chain = (n: number, bump = -1): Knot[] =>
  Array.from({ length: n + 1 }, (_, i) => ({ t: i, p: [i, i === bump ? 2 : Math.sin(i)], v: [1, Math.cos(i)], a: [0, -Math.sin(i)] }));
const vp = viewportFromView({ xmin: -1, xmax: 11, ymin: -3, ymax: 3 }, 600, 300);

describe("SegmentSampler", () => {
  it("gives each segment's samples as sampleSegment does, with their box", () => {
    const spline = new QuinticSpline(chain(10));
    const pieces = new SegmentSampler().pieces(spline, vp);
    expect(pieces).toHaveLength(10);
    pieces.forEach((p, i) => {
      expect(Array.from(p.pts)).toEqual(Array.from(sampleSegment(spline, vp, i)));
      const xs = Array.from(p.pts).filter((_, k) => k % 2 === 0);
      const ys = Array.from(p.pts).filter((_, k) => k % 2 === 1);
      expect(p.box).toEqual({ x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys) });
    });
  });

  it("reuses the pieces of unchanged segments and resamples the two next to a moved knot", () => {
    const sampler = new SegmentSampler();
    const before = sampler.pieces(new QuinticSpline(chain(10)), vp);
    // A copy with equal values is unchanged; knot 4 moved changes segments 3 and 4 only.
    const same = sampler.pieces(new QuinticSpline(chain(10)), vp);
    same.forEach((p, i) => expect(p).toBe(before[i]));
    const moved = sampler.pieces(new QuinticSpline(chain(10, 4)), vp);
    moved.forEach((p, i) => (i === 3 || i === 4 ? expect(p).not.toBe(before[i]) : expect(p).toBe(before[i])));
    expect(Array.from(moved[4].pts)).toEqual(Array.from(sampleSegment(new QuinticSpline(chain(10, 4)), vp, 4)));
  });

  it("starts afresh when the view, the size or the number of segments changes", () => {
    const sampler = new SegmentSampler();
    const spline = new QuinticSpline(chain(10));
    const a = sampler.pieces(spline, vp);
    const panned = sampler.pieces(spline, { ...vp, originX: vp.originX + 5 });
    expect(panned[0]).not.toBe(a[0]);
    expect(panned[0].pts[0]).toBeCloseTo(a[0].pts[0] + 5, 9);
    const longer = sampler.pieces(new QuinticSpline(chain(11)), { ...vp, originX: vp.originX + 5 });
    expect(longer).toHaveLength(11);
    expect(longer[0]).not.toBe(panned[0]);
  });
});
