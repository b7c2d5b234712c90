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
  // The i-th sample as t0 + (t1 − t0)·i/n, not t0 + i·dt: on a span a few denormals wide dt is 0,
  // and the samples would all be t0 (the span's inside never seen).
  const at = (i: number): number => t0 + ((t1 - t0) * i) / n;
  let best = 0;
  let bestD = Infinity;
  for (let i = 0; i <= n; i++) {
    const d = dist(at(i));
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  if (bestD === Infinity) return null;
  let a = at(Math.max(0, best - 1));
  let b = at(Math.min(n, best + 1));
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
  return dm <= bestD ? { t, distance: dm } : { t: at(best), distance: bestD };
}
