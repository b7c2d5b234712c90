import { AccelerationLength, QuinticSpline, type Knot, type Vec2 } from "../core/index";
import type { AppState } from "./state";

/** The square of accelerations a length map shows: centre (cx, cy) and half-width, per unit t². */
export interface MapFrame {
  cx: number;
  cy: number;
  half: number;
}

/** ∫₀¹ |H2′(τ)| dτ = 2·max H2 = 2·H2(0.4) (H2 = ½τ²(1 − τ)³ rises to τ = 0.4, then falls); H3 the same, mirrored. */
const G_MASS = 2 * 0.5 * 0.4 ** 2 * 0.6 ** 3;

/**
 * The least half-width of the map: the length grows by at most |Δa|·h²·∫|H2′| (the triangle
 * inequality), so Δa = L / (h²·∫|H2′|) is the change that could double it; in practice the walls
 * rise by a tenth to a half of the bottom over it (exercise 5: 1.2–1.6×), so the bowl shows.
 */
export function accelerationScale(length: number, h: number): number {
  const s = length / (h * h * G_MASS);
  return Number.isFinite(s) && s > 0 ? s : 1;
}

/** The frame around `centre` that shows `current` with a fifth to spare, at least `scale` half-wide. */
export function mapFrame(centre: Vec2, current: Vec2, scale: number): MapFrame {
  const far = Math.max(Math.abs(current[0] - centre[0]), Math.abs(current[1] - centre[1]));
  return { cx: centre[0], cy: centre[1], half: Math.max(scale, 1.2 * far) };
}

/** Point (i, j) of an n × n grid of the frame's corners and interior, i along x, j along y (0 … n − 1). */
export function gridPoint(f: MapFrame, n: number, i: number, j: number): Vec2 {
  const step = (2 * f.half) / (n - 1);
  return [f.cx - f.half + i * step, f.cy - f.half + j * step];
}

/**
 * The grid's smallest value and where: the grid point, then moved within its cell by the vertex
 * of the parabola through it and its two neighbours along each axis (where it has both and the
 * parabola opens upwards). `values[j·n + i]` is the length at gridPoint(f, n, i, j).
 */
export function gridMinimum(values: ArrayLike<number>, n: number, f: MapFrame): { i: number; j: number; a: Vec2; length: number } {
  let best = 0;
  for (let k = 1; k < n * n; k++) if (values[k] < values[best]) best = k;
  const i = best % n, j = Math.floor(best / n);
  const step = (2 * f.half) / (n - 1);
  const vertex = (lo: number, mid: number, hi: number): number => {
    const curve = lo - 2 * mid + hi;
    return curve > 0 ? Math.max(-0.5, Math.min(0.5, (lo - hi) / (2 * curve))) : 0;
  };
  const [x, y] = gridPoint(f, n, i, j);
  const dx = i > 0 && i < n - 1 ? vertex(values[best - 1], values[best], values[best + 1]) : 0;
  const dy = j > 0 && j < n - 1 ? vertex(values[best - n], values[best], values[best + n]) : 0;
  return { i, j, a: [x + dx * step, y + dy * step], length: values[best] };
}

/** Exercise 5's segment in `state`: segment mode's, or the one under the cursor in piecewise mode, and its index. */
export function shortestSegment(state: AppState): { k0: Knot; k1: Knot; segment: number } {
  const k = state.knots;
  const segment = state.mode === "piecewise" ? new QuinticSpline(k).segmentIndex(state.t) : 0;
  return { k0: k[segment], k1: k[segment + 1], segment };
}

/**
 * The lengths of an n × n grid over `f`, rows `fromRow` up to (not including) `toRow`, written into
 * `out[j·n + i]` (see gridPoint): the core's arc length of the segment at each a0 (or a1), to
 * relative accuracy `relative`.
 */
export function fillRows(length: AccelerationLength, f: MapFrame, n: number, fromRow: number, toRow: number, out: Float64Array, relative: number): void {
  for (let j = fromRow; j < toRow; j++) {
    for (let i = 0; i < n; i++) {
      const [x, y] = gridPoint(f, n, i, j);
      out[j * n + i] = length.length(x, y, relative);
    }
  }
}
