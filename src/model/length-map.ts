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

/** One step of refining a bowl's bottom: the point and the spacing of its 3 × 3 probe. */
export interface Probe {
  a: Vec2;
  spacing: number;
  length: number;
}

/**
 * One refinement of the bottom near `p.a`: the lengths at the 3 × 3 points p.a + spacing·(i, j),
 * i, j ∈ {−1, 0, 1} (8 new evaluations), a quadratic through them (central differences: gradient
 * and Hessian) and its vertex, taken when the Hessian is positive definite, the vertex within
 * four spacings and no longer than the best probe — the next spacing then as far as the step went
 * (between a sixteenth and the whole of the last): Newton's method where the length is smooth.
 * Otherwise the shortest probe: moved to, at the same spacing, or (the centre itself) kept at half
 * the spacing — a pattern search, for a bottom on a cusp (collinear data) where no quadratic fits.
 */
export function refineStep(length: AccelerationLength, p: Probe, relative = 1e-10): Probe {
  const s = p.spacing;
  const v: number[] = [];
  let best = { a: p.a, length: p.length };
  for (let j = -1; j <= 1; j++) {
    for (let i = -1; i <= 1; i++) {
      const centre = i === 0 && j === 0;
      const a: Vec2 = [p.a[0] + i * s, p.a[1] + j * s];
      const L = centre ? p.length : length.length(a[0], a[1], relative);
      v.push(L);
      if (!centre && L < best.length) best = { a, length: L };
    }
  }
  const at = (i: number, j: number): number => v[(j + 1) * 3 + i + 1];
  // central differences on the 3 × 3 stencil (exact for a quadratic), in units of s
  const gx = (at(1, 0) - at(-1, 0)) / 2, gy = (at(0, 1) - at(0, -1)) / 2;
  const hxx = at(1, 0) - 2 * at(0, 0) + at(-1, 0), hyy = at(0, 1) - 2 * at(0, 0) + at(0, -1);
  const hxy = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / 4;
  const det = hxx * hyy - hxy * hxy;
  if (hxx > 0 && det > 0) {
    const dx = -(hyy * gx - hxy * gy) / det, dy = -(hxx * gy - hxy * gx) / det;
    const step = Math.hypot(dx, dy);
    if (step <= 4) {
      const a: Vec2 = [p.a[0] + dx * s, p.a[1] + dy * s];
      const L = length.length(a[0], a[1], relative);
      if (L <= best.length) return { a, length: L, spacing: s * Math.min(1, Math.max(1 / 16, step)) };
    }
  }
  return best.a === p.a ? { ...p, spacing: s / 2 } : { ...best, spacing: s };
}

/**
 * How accurately a probe of `spacing` on a map `half` wide needs its lengths: near the bottom the
 * length differs by about (spacing/half)² of itself across the probe, so (spacing/half)², from
 * 1e-4 down to 1e-10 — cheap probes while far, exact ones at the end.
 */
export function probeAccuracy(spacing: number, half: number): number {
  const r = (spacing / half) ** 2;
  return Number.isFinite(r) ? Math.min(1e-4, Math.max(1e-10, r)) : 1e-10;
}

/** A probe starting the search for the bottom at `start` (see bottomStep). */
export function startProbe(length: AccelerationLength, start: Vec2, spacing: number, half: number): Probe {
  return { a: start, spacing, length: length.length(start[0], start[1], probeAccuracy(spacing, half)) };
}

/**
 * One step of the search for the bottom on a map `half` wide: refineStep at probeAccuracy, the
 * centre's length measured again first when that accuracy has become finer.
 */
export function bottomStep(length: AccelerationLength, p: Probe, half: number): Probe {
  const accuracy = probeAccuracy(p.spacing, half);
  const q = accuracy < probeAccuracy(4 * p.spacing, half) ? { ...p, length: length.length(p.a[0], p.a[1], accuracy) } : p;
  return refineStep(length, q, accuracy);
}

/** The bottom from a start on a map `half` wide: bottomStep until the spacing is under `tolerance` (or 60 steps), its length to 1e-10. */
export function bowlBottom(length: AccelerationLength, start: Vec2, spacing: number, tolerance: number, half = spacing): Probe {
  let p = startProbe(length, start, spacing, half);
  for (let k = 0; k < 60 && p.spacing > tolerance; k++) p = bottomStep(length, p, half);
  return { ...p, length: length.length(p.a[0], p.a[1], 1e-10) };
}
