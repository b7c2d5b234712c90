import { sameKnot, type Knot } from "../core/index";
import { boxOfPoints, type Box } from "./box";
import { sampleSegment, type PointCurve } from "./sample-curve";
import { viewportKey, type Viewport } from "./viewport";

/** One segment of a curve as drawn: its screen polyline (CSS px, x,y interleaved) and its box. */
export interface Piece {
  readonly pts: Float64Array;
  /** Bounding box of the finite samples (the stroke's width not included); null when none. */
  readonly box: Box | null;
}

/** A spline whose segments can be compared by value (QuinticSpline and CubicHermiteSpline fit). */
export interface SegmentedCurve extends PointCurve {
  readonly knots: readonly Knot[];
}

/**
 * The screen pieces of a spline, one per segment, sampled as {@link sampleSegment} samples them
 * and kept between calls: a segment whose two knots are unchanged by value (and the viewport and
 * segment count the same) reuses its piece, so dragging one knot of a long chain resamples two
 * segments, not all of them. Knots are compared in full (t, p, v, a), which suits both the
 * quintic and the cubic chain.
 */
export class SegmentSampler {
  private key = "";
  private cache: { a: Knot; b: Knot; piece: Piece }[] = [];

  /** The pieces of `spline` on `vp`, segment i at index i. */
  pieces(spline: SegmentedCurve, vp: Viewport): Piece[] {
    const knots = spline.knots;
    const segs = Math.max(0, knots.length - 1);
    const key = `${viewportKey(vp)}:${segs}`;
    if (key !== this.key) {
      this.key = key;
      this.cache = [];
    }
    this.cache.length = Math.min(this.cache.length, segs);
    const out: Piece[] = [];
    for (let i = 0; i < segs; i++) {
      const a = knots[i], b = knots[i + 1];
      let hit = this.cache[i];
      if (!hit || !sameKnot(hit.a, a) || !sameKnot(hit.b, b)) {
        const pts = sampleSegment(spline, vp, i);
        hit = this.cache[i] = { a, b, piece: { pts, box: boxOfPoints(pts) } };
      }
      out.push(hit.piece);
    }
    return out;
  }
}
