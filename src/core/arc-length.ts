/**
 * Arc length of a chain stored as in `PiecewiseCurve` (each segment expanded about both ends).
 */

import { ARC_LENGTH_TOLERANCE, gaussSpeed, segmentArcLength } from "./measure";

/**
 * ∫ |c′(t)| dt over [a, b] (a < b) for segments i0..i1: each segment's part split at its middle,
 * each half integrated in the expansion about its nearer end (a stop at either end is resolved
 * alike) by `segmentArcLength`, to a total tolerance of ARC_LENGTH_TOLERANCE × a first 8-point
 * estimate, shared in proportion to the pieces' widths in t.
 */
export function chainArcLength(
  c: Float64Array, times: Float64Array, widths: Float64Array, stride: number, degree: number,
  i0: number, i1: number, a: number, b: number,
): number {
  const d = degree;
  const far = 2 * (d + 1);
  const pieces: number[] = []; // offset, lo, hi, width in t
  let estimate = 0, span = 0;
  const add = (o: number, lo: number, hi: number, h: number): void => {
    if (!(hi > lo)) return;
    pieces.push(o, lo, hi, (hi - lo) * h);
    span += (hi - lo) * h;
    estimate += gaussSpeed(c, o, o + d + 1, d, lo, hi);
  };
  for (let i = i0; i <= i1; i++) {
    const ta = i === i0 ? a : times[i];
    const tb = i === i1 ? b : times[i + 1];
    const h = widths[i], o = i * stride;
    const tauA = (ta - times[i]) / h, tauB = (tb - times[i]) / h;
    if (tauA < 0.5) add(o, tauA, Math.min(tauB, 0.5), h);
    if (tauB > 0.5) add(o + far, tauA > 0.5 ? (ta - times[i + 1]) / h : -0.5, (tb - times[i + 1]) / h, h);
  }
  const tol = ARC_LENGTH_TOLERANCE * estimate;
  let total = 0;
  for (let k = 0; k < pieces.length; k += 4) {
    const o = pieces[k];
    const share = span > 0 ? (tol * pieces[k + 3]) / span : tol;
    total += segmentArcLength(c, o, o + d + 1, d, pieces[k + 1], pieces[k + 2], share);
  }
  return total;
}
