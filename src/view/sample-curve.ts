import type { Knot, Vec2 } from "../core/index";
import { toScreen, type Viewport } from "./viewport";

/** Options for {@link sampleCurve}. */
export interface SampleOptions {
  /** Largest accepted chord error in px (distance from probe points to the chord). Default 0.25. */
  tolerance?: number;
  /** Uniform intervals before adaptive refinement. Default 8. */
  initial?: number;
  /** Deepest bisection of an initial interval. Default 18. */
  maxDepth?: number;
  /** Hard cap on the number of points returned. Default 20000. */
  maxPoints?: number;
  /** Intervals lying wholly beyond one side of this box (px) are not refined (off-screen culling). */
  clip?: { xmin: number; ymin: number; xmax: number; ymax: number };
}

/** Default cap on sampled points, so extreme data can't hang the renderer. */
export const MAX_SAMPLE_POINTS = 20000;

function segDist(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  let u = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  u = u < 0 ? 0 : u > 1 ? 1 : u;
  return Math.hypot(px - (ax + u * dx), py - (ay + u * dy));
}

function finite(p: Vec2): boolean {
  return Number.isFinite(p[0]) && Number.isFinite(p[1]);
}

/**
 * Samples `pointAt` (screen px) on [t0, t1] as an x,y-interleaved polyline. Starts from `initial`
 * uniform intervals and bisects an interval while the curve at τ = 0.5 or at the fixed off-centre
 * τ = 0.4 lies farther than `tolerance` px from its chord (the off-centre probe catches symmetric
 * bulges the midpoint misses; a fixed probe rather than Mafs' random jitter keeps output
 * repeatable). Deterministic: no randomness. Compromises: features narrower than both probes can
 * be missed; the point cap and `maxDepth` win over the tolerance; intervals wholly beyond one side
 * of `clip` are accepted unrefined. Non-finite points are kept (they break the polyline when drawn).
 */
export function sampleCurve(
  pointAt: (t: number) => Vec2,
  t0: number,
  t1: number,
  opts: SampleOptions = {},
): Float64Array {
  const tol = Math.max(opts.tolerance ?? 0.25, 1e-6);
  const maxPoints = Math.max(2, Math.floor(opts.maxPoints ?? MAX_SAMPLE_POINTS));
  const maxDepth = Math.max(0, Math.floor(opts.maxDepth ?? 18));
  const n = Math.max(1, Math.min(Math.floor(opts.initial ?? 8), maxPoints - 1));
  const clip = opts.clip;
  if (!Number.isFinite(t0) || !Number.isFinite(t1)) return new Float64Array(0);

  const out: number[] = [];
  let budget = maxPoints - (n + 1);
  const push = (p: Vec2): void => {
    out.push(p[0], p[1]);
  };
  const offscreen = (ps: Vec2[]): boolean => {
    if (!clip) return false;
    let l = true, r = true, u = true, d = true;
    for (const p of ps) {
      l &&= p[0] < clip.xmin;
      r &&= p[0] > clip.xmax;
      u &&= p[1] < clip.ymin;
      d &&= p[1] > clip.ymax;
    }
    return l || r || u || d;
  };

  const refine = (a: number, pa: Vec2, b: number, pb: Vec2, depth: number): void => {
    if (depth >= maxDepth || budget <= 0) return;
    const m = a + 0.5 * (b - a);
    const pm = pointAt(m);
    const pq = pointAt(a + 0.4 * (b - a));
    const fa = finite(pa), fb = finite(pb), fm = finite(pm), fq = finite(pq);
    let need: boolean;
    if (fa && fb && fm && fq) {
      need =
        segDist(pm[0], pm[1], pa[0], pa[1], pb[0], pb[1]) > tol ||
        segDist(pq[0], pq[1], pa[0], pa[1], pb[0], pb[1]) > tol;
      if (need && offscreen([pa, pb, pm, pq])) need = false;
    } else {
      // Refine towards the boundary of a non-finite region, but not inside one.
      need = fa || fb || fm || fq;
    }
    if (!need) return;
    budget--;
    refine(a, pa, m, pm, depth + 1);
    push(pm);
    refine(m, pm, b, pb, depth + 1);
  };

  let ta = t0;
  let pa = pointAt(t0);
  push(pa);
  for (let i = 1; i <= n; i++) {
    const tb = i === n ? t1 : t0 + ((t1 - t0) * i) / n;
    const pb = pointAt(tb);
    refine(ta, pa, tb, pb, 0);
    push(pb);
    ta = tb;
    pa = pb;
  }
  return Float64Array.from(out);
}

/** What {@link sampleSegment} needs of a spline (QuinticSpline and CubicHermiteSpline both fit). */
export interface PointCurve {
  readonly knots: readonly Pick<Knot, "t">[];
  point(t: number): Vec2;
}

/**
 * Segment i of `spline` (screen space) on its closed interval [t_i, t_{i+1}], so joints are exact
 * samples. The point cap (MAX_SAMPLE_POINTS) is shared across segments; refinement is culled more
 * than half a viewport off-screen; at most 8 uniform starts: a segment spanning few px gets
 * fewer (≥ 2).
 */
export function sampleSegment(spline: PointCurve, vp: Viewport, i: number): Float64Array {
  const knots = spline.knots;
  const per = Math.max(16, Math.floor(MAX_SAMPLE_POINTS / Math.max(1, knots.length - 1)));
  const clip = { xmin: -vp.width / 2, ymin: -vp.height / 2, xmax: vp.width * 1.5, ymax: vp.height * 1.5 };
  const at = (t: number): Vec2 => toScreen(vp, spline.point(t));
  const t0 = knots[i].t, t1 = knots[i + 1].t;
  // A segment a few px long on screen needs fewer uniform starts (refinement still adds
  // points where it bends): its size is read off a 5-point polyline of it.
  const n = Math.max(2, Math.min(8, Math.ceil(polylineLength(at, t0, t1, 4) / 12)));
  return sampleCurve(at, t0, t1, { initial: Number.isFinite(n) ? n : 8, maxPoints: per, clip });
}

/** Length in px of the polyline through `n` + 1 equally spaced points of `at` on [t0, t1]. */
function polylineLength(at: (t: number) => Vec2, t0: number, t1: number, n: number): number {
  let len = 0;
  let prev = at(t0);
  for (let k = 1; k <= n; k++) {
    const p = at(t0 + ((t1 - t0) * k) / n);
    len += Math.hypot(p[0] - prev[0], p[1] - prev[1]);
    prev = p;
  }
  return len;
}
