import type { Knot, Vec2 } from "../core/index";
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

/** The chain rule's factor for a field's values with respect to t: 1 for p, 1/h for v, 1/h² for a, 1/h³ for the jerk j. */
export function tFactor(state: AppState, field: "p" | "v" | "a" | "j"): number {
  const m = segmentTime(state);
  return m === null || field === "p" ? 1 : field === "v" ? 1 / m.h : field === "a" ? 1 / (m.h * m.h) : 1 / (m.h * m.h * m.h);
}

/** The applet's time t of a curve parameter (state.t's units): t0 + h·τ with an interval, else itself. */
export function toAppTime(state: AppState, tau: number): number {
  const m = segmentTime(state);
  return m ? m.t0 + m.h * tau : tau;
}

/** The curve parameter of an applet time t: (t − t0)/h with an interval, else t itself (inverse of toAppTime). */
export function fromAppTime(state: AppState, t: number): number {
  const m = segmentTime(state);
  return m ? (t - m.t0) / m.h : t;
}

/**
 * The curve as a function of the applet's time: with exercise 3's interval, the segment's two
 * knots at t0 and t1 with p, v/h and a/h² (the same curve: dc/dt = (dc/dτ)/h, d²c/dt² =
 * (d²c/dτ²)/h²; a divided by h twice, so h² never overflows); else the state's own knots.
 * Motion plots, limits and their times read this curve.
 */
export function timeKnots(state: AppState): readonly Knot[] {
  if (segmentTime(state) === null) return state.knots;
  const [t0, t1] = state.interval;
  const h = t1 - t0;
  const div = (u: Vec2, times: number): Vec2 => (times === 1 ? [u[0] / h, u[1] / h] : [u[0] / h / h, u[1] / h / h]);
  const [k0, k1] = state.knots;
  return [
    { t: t0, p: k0.p, v: div(k0.v, 1), a: div(k0.a, 2) },
    { t: t1, p: k1.p, v: div(k1.v, 1), a: div(k1.a, 2) },
  ];
}
