import type { AppState } from "./state";

/**
 * Exercise 3's interval as the applet's time: in segment mode with [t0, t1] ≠ [0, 1], the
 * cursor, slider and Data panel speak of t = t0 + h·τ (h = t1 − t0) while the knots stay at
 * τ = 0, 1. Null when there is nothing to map (piecewise mode, or [0, 1]).
 */
export function segmentTime(state: AppState): { t0: number; h: number } | null {
  const [t0, t1] = state.interval;
  return state.mode === "segment" && (t0 !== 0 || t1 !== 1) ? { t0, h: t1 - t0 } : null;
}

/** The chain rule's factor for a field's values with respect to t: 1 for p, 1/h for v, 1/h² for a. */
export function tFactor(state: AppState, field: "p" | "v" | "a"): number {
  const m = segmentTime(state);
  return m === null || field === "p" ? 1 : field === "v" ? 1 / m.h : 1 / (m.h * m.h);
}
