import type { Knot } from "../core/index";
import { boxOfPoints, type Box } from "./box";
import { sampleSegment, type PointCurve } from "./sample-curve";
import { SegmentCache } from "./segment-cache";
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
  readonly #cache = new SegmentCache<Piece>();

  /** The pieces of `spline` on `vp`, segment i at index i. */
  pieces(spline: SegmentedCurve, vp: Viewport): Piece[] {
    // The point cap is shared across segments (see sampleSegment): a new count samples afresh.
    const key = `${viewportKey(vp)}:${spline.knots.length}`;
    return this.#cache.values(key, spline.knots, (i) => {
      const pts = sampleSegment(spline, vp, i);
      return { pts, box: boxOfPoints(pts) };
    });
  }
}
