import type { Vec2 } from "./types";

/** The parameter of the curve point nearest a pointer, and its distance (both in the caller's units). */
export interface NearestT {
  t: number;
  distance: number;
}

/**
 * The t in [t0, t1] whose screen point `pointAt(t)` is nearest `pointer`: a coarse scan of
 * `samples` + 1 evenly spaced t, then golden-section refinement in the best bracket (35
 * iterations: bracket shrinks by 0.618^35 ≈ 5e-8 of a step). Deterministic; skips non-finite points.
 */
export function nearestT(pointAt: (t: number) => Vec2, t0: number, t1: number, pointer: Vec2, samples = 64): NearestT | null {
  const dist = (t: number) => {
    const [x, y] = pointAt(t);
    const d = Math.hypot(x - pointer[0], y - pointer[1]);
    return Number.isFinite(d) ? d : Infinity;
  };
  const n = Math.max(2, Math.floor(samples));
  const dt = (t1 - t0) / n;
  let best = 0;
  let bestD = Infinity;
  for (let i = 0; i <= n; i++) {
    const d = dist(t0 + i * dt);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  if (bestD === Infinity) return null;
  let a = t0 + Math.max(0, best - 1) * dt;
  let b = t0 + Math.min(n, best + 1) * dt;
  const g = (Math.sqrt(5) - 1) / 2;
  let c = b - g * (b - a);
  let d = a + g * (b - a);
  let fc = dist(c);
  let fd = dist(d);
  for (let k = 0; k < 35; k++) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = dist(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = dist(d);
    }
  }
  const t = (a + b) / 2;
  const dm = dist(t);
  return dm <= bestD ? { t, distance: dm } : { t: t0 + best * dt, distance: bestD };
}
