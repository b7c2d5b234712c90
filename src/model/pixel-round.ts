import type { Vec2 } from "../core/index";
import type { ObstacleState } from "./state";

/**
 * `x` rounded to what one pixel means at `scale` px per unit: to the power of ten at or below
 * 1/scale, so the value moves by at most half a pixel and reads short — at most 6 significant
 * digits whenever |x| is within 10⁵ px of 0 (farther out, staying within the pixel wins).
 * Non-finite input, or a scale without a meaningful pixel, gives `x` back.
 */
export function roundToPixel(x: number, scale: number): number {
  if (!Number.isFinite(x) || !(scale > 0) || !Number.isFinite(scale)) return x;
  const e = Math.floor(Math.log10(1 / scale));
  const r = e >= 0 ? Math.round(x / 10 ** e) * 10 ** e : Number(x.toFixed(Math.min(100, -e)));
  const short = Number(r.toPrecision(6));
  const out = Math.abs(short - x) * scale <= 0.5 ? short : r;
  return Number.isFinite(out) ? out + 0 : x;
}

/** Both coordinates of `v` through {@link roundToPixel}. */
export function roundVecToPixel(v: Vec2, scale: number): Vec2 {
  return [roundToPixel(v[0], scale), roundToPixel(v[1], scale)];
}

/** A rectangle's four sides through {@link roundToPixel} (an obstacle moved by the pointer). */
export function roundRectToPixel(r: ObstacleState, scale: number): ObstacleState {
  return { xmin: roundToPixel(r.xmin, scale), xmax: roundToPixel(r.xmax, scale), ymin: roundToPixel(r.ymin, scale), ymax: roundToPixel(r.ymax, scale) };
}
