import { scale, type Knot, type Vec2 } from "../core/index";
import { MAX_COORD } from "./limits";
import type { AppState } from "./state";

/** x clamped into [−MAX_COORD, MAX_COORD]; NaN becomes `fallback`; −0 becomes 0. */
export function clampCoord(x: number, fallback = 0): number {
  if (Number.isNaN(x)) return fallback;
  const c = Math.max(-MAX_COORD, Math.min(MAX_COORD, x));
  return c === 0 ? 0 : c;
}

/** Both coordinates clamped (see clampCoord); NaN coordinates fall back to `fallback`'s. */
export function clampVec(v: Vec2, fallback: Vec2 = [0, 0]): Vec2 {
  return [clampCoord(v[0], fallback[0]), clampCoord(v[1], fallback[1])];
}

/** A knot of a segment lasting `h` as the same knot of a unit segment at time `t`: v·h, a·h² (clamped). */
export function toUnit(k: Knot, t: number, h: number): Knot {
  return { t, p: k.p, v: clampVec(scale(k.v, h)), a: clampVec(scale(k.a, h * h)) };
}

/** A unit segment's knot as the knot of a segment lasting `h`, at time `t`: v/h, a/h² (clamped). */
export function fromUnit(k: Knot, t: number, h: number): Knot {
  return {
    t,
    p: k.p,
    v: clampVec([k.v[0] / h, k.v[1] / h]),
    a: clampVec([k.a[0] / h / h, k.a[1] / h / h]),
  };
}

/**
 * The local τ = (t − t_i) / (t_(i+1) − t_i) of global time `t` in segment `i` of `knots`, clamped
 * to [0, 1] (NaN, e.g. from an empty segment, gives 0) — the one local-τ helper.
 */
export function localTau(knots: readonly { readonly t: number }[], i: number, t: number): number {
  const tau = Math.min(1, Math.max(0, (t - knots[i].t) / (knots[i + 1].t - knots[i].t)));
  return Number.isNaN(tau) ? 0 : tau;
}

/** `t` clamped into the knots' time range [t_0, t_last]. */
export function clampToRange(knots: readonly Knot[], t: number): number {
  const lo = knots[0].t;
  const hi = knots[knots.length - 1].t;
  return Number.isNaN(t) ? lo : Math.min(hi, Math.max(lo, t));
}

/** The state with new knots and the cursor clamped into their range. */
export function withKnots(state: AppState, knots: Knot[]): AppState {
  return { ...state, knots, t: clampToRange(knots, state.t) };
}
