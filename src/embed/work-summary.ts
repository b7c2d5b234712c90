import { QuinticSpline, type Knot } from "../core/index";
import type { AppState } from "../model/state";

/** The thumbnail box (SVG user units) that thumbnailPath draws into. */
export const THUMB_WIDTH = 96;
/** See THUMB_WIDTH. */
export const THUMB_HEIGHT = 60;

/** A saved copy's short description: "segment, 2 knots" or "chain, 7 knots". */
export function summarize(state: AppState): string {
  const n = state.knots.length;
  return `${state.mode === "piecewise" ? "chain" : "segment"}, ${n} knot${n === 1 ? "" : "s"}`;
}

/**
 * The curve as an SVG path ("M x y L …", one decimal) fitted into THUMB_WIDTH × THUMB_HEIGHT
 * with a 4-unit margin, equal scale, y up; at most 161 points whatever the chain's length.
 * "" when the knots don't make a curve.
 */
export function thumbnailPath(knots: readonly Knot[]): string {
  let spline: QuinticSpline;
  try {
    spline = new QuinticSpline(knots);
  } catch {
    return "";
  }
  const segments = knots.length - 1;
  const n = Math.min(160, Math.max(24, segments * 8));
  const pts: (readonly [number, number])[] = [];
  for (let j = 0; j <= n; j++) {
    const u = (j / n) * segments;
    const i = Math.min(segments - 1, Math.floor(u));
    pts.push(spline.point(knots[i].t + (u - i) * (knots[i + 1].t - knots[i].t)));
  }
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const m = 4;
  const scale = Math.min((THUMB_WIDTH - 2 * m) / Math.max(x1 - x0, 1e-9), (THUMB_HEIGHT - 2 * m) / Math.max(y1 - y0, 1e-9));
  if (!Number.isFinite(scale)) return "";
  const ox = (THUMB_WIDTH - (x1 - x0) * scale) / 2, oy = (THUMB_HEIGHT - (y1 - y0) * scale) / 2;
  const f = (v: number): string => (Math.round(v * 10) / 10).toString();
  return pts.map((p, j) => `${j ? "L" : "M"}${f(ox + (p[0] - x0) * scale)} ${f(THUMB_HEIGHT - oy - (p[1] - y0) * scale)}`).join("");
}

/** The index metadata of a state: summary and thumbnail. */
export function workMeta(state: AppState): { summary: string; thumb: string } {
  return { summary: summarize(state), thumb: thumbnailPath(state.knots) };
}
