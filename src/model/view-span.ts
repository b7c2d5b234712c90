import { MAX_VIEW, MIN_DRAWN_SPAN, REL_VIEW_SPAN } from "./limits";
import type { ViewState } from "./state";

/** Widened spans are this much above the minimum, so rounding of the ends keeps them drawable. */
const HEADROOM = 1.001;

/**
 * Whether [lo, hi] is wide enough to draw: hi − lo ≥ max(MIN_DRAWN_SPAN,
 * REL_VIEW_SPAN × max(|lo|, |hi|)). A narrower interval far from 0 would leave the grid and
 * curve fewer doubles than pixels (steps below an ulp).
 */
export function isDrawableSpan(lo: number, hi: number): boolean {
  return hi - lo >= Math.max(MIN_DRAWN_SPAN, REL_VIEW_SPAN * Math.max(Math.abs(lo), Math.abs(hi)));
}

/** [lo, hi] if drawable, else the smallest drawable interval around its centre (0.1 % headroom), kept within ±MAX_VIEW. */
function clampSpan(lo: number, hi: number): [number, number] {
  if (isDrawableSpan(lo, hi)) return [lo, hi];
  const centre = lo / 2 + hi / 2;
  const span = HEADROOM * Math.max(MIN_DRAWN_SPAN, REL_VIEW_SPAN * Math.abs(centre));
  // Near ±MAX_VIEW the interval moves inwards (by at most half its span, so it keeps the centre).
  const c = Math.max(-MAX_VIEW + span / 2, Math.min(MAX_VIEW - span / 2, centre));
  return [Math.max(-MAX_VIEW, c - span / 2), Math.min(MAX_VIEW, c + span / 2)];
}

/**
 * `view` with each axis widened, if its span is too small for its distance from the origin (see
 * isDrawableSpan: relative span below 1e-9, or below 1e-9 world units), to the smallest drawable
 * span around its centre; `clamped` says whether anything changed (for a short message).
 * Drawable views are returned as they are. For finite views within ±MAX_VIEW with min ≤ max
 * (callers refuse others first); the result is then finite, within ±MAX_VIEW, contains the
 * centre of `view`, and clampView of it changes nothing.
 */
export function clampView(view: ViewState): { view: ViewState; clamped: boolean } {
  const [xmin, xmax] = clampSpan(view.xmin, view.xmax);
  const [ymin, ymax] = clampSpan(view.ymin, view.ymax);
  const clamped = xmin !== view.xmin || xmax !== view.xmax || ymin !== view.ymin || ymax !== view.ymax;
  return clamped ? { view: { xmin, xmax, ymin, ymax }, clamped } : { view, clamped };
}
