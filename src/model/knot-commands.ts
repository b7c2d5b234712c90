import { QuinticSpline, sub, type Knot, type Vec2 } from "../core/index";
import { readNumber } from "./checks";
import { clampVec, localTau, withKnots } from "./knot-ops";
import { MAX_COORD, MAX_KNOTS } from "./limits";
import { toPiecewise } from "./mode";
import { err, ok, type Result } from "./result";
import type { AppState } from "./state";

/**
 * Appends one segment after the last knot (segment mode switches to piecewise first). The new
 * segment repeats the previous one's chord and end data: t_new = t_last + h, p_new = 2 p_last −
 * p_prev, v_new = v_prev, a_new = a_prev (h = t_last − t_prev). So an S-curve continues as a wave,
 * repeated appends grow the chain linearly (never the blow-up of a Taylor extrapolation) and the
 * new handles never land on the last knot's. Returns `state` at MAX_KNOTS or the time bound.
 */
export function addSegment(state: AppState): AppState {
  const s = toPiecewise(state);
  const n = s.knots.length;
  const last = s.knots[n - 1];
  const prev = s.knots[n - 2];
  const h = last.t - prev.t;
  const t = last.t + h;
  if (n >= MAX_KNOTS || !(t <= MAX_COORD)) return state;
  const knot: Knot = { t, p: clampVec(sub(last.p, sub(prev.p, last.p))), v: prev.v, a: prev.a };
  return { ...s, knots: [...s.knots, knot] };
}

/** Removes the last knot (piecewise mode); never fewer than two knots — then returns `state`. */
export function removeSegment(state: AppState): AppState {
  return removeKnot(state, state.knots.length - 1);
}

/**
 * Removes knot `index` (piecewise mode; the neighbours join into one segment, times unchanged).
 * Returns `state` itself in segment mode, for an invalid index, or when only two knots remain.
 */
export function removeKnot(state: AppState, index: number): AppState {
  const n = state.knots.length;
  if (state.mode !== "piecewise" || n <= 2 || !Number.isInteger(index) || index < 0 || index >= n) return state;
  return withKnots(state, state.knots.filter((_, i) => i !== index));
}

/**
 * Appends a knot at world point `pos` (segment mode switches to piecewise first), one mean
 * spacing after the last knot, with the chord's average velocity v = (pos − p_last)/h and a = 0,
 * so the new segment heads straight for it. Returns `state` at MAX_KNOTS or the time bound.
 */
export function appendKnotAt(state: AppState, pos: Vec2): AppState {
  const s = toPiecewise(state);
  const n = s.knots.length;
  const last = s.knots[n - 1];
  const h = (last.t - s.knots[0].t) / (n - 1);
  const t = last.t + h;
  if (n >= MAX_KNOTS || !(t <= MAX_COORD) || !Number.isFinite(pos[0]) || !Number.isFinite(pos[1])) return state;
  const p = clampVec(pos);
  const d = sub(p, last.p);
  return { ...s, knots: [...s.knots, { t, p, v: clampVec([d[0] / h, d[1] / h]), a: [0, 0] }] };
}

/** The index i with knots[i].t < t < knots[i+1].t, or −1 if t is at a knot or outside. */
function segmentStrictlyContaining(knots: readonly Knot[], t: number): number {
  for (let i = 0; i + 1 < knots.length; i++) {
    if (knots[i].t < t && t < knots[i + 1].t) return i;
  }
  return -1;
}

/**
 * Inserts a knot at time `t` (the state's own time: τ in segment mode, which then switches to
 * piecewise) carrying the curve's p, c′, c″ there. A quintic restricted to a sub-interval is
 * the quintic Hermite interpolant of its own end data, so the curve is unchanged (up to
 * rounding). `ok(state)` itself unless t lies strictly inside a segment and a knot can be added;
 * refused with a message when the knot's data can't be held exactly — a segment a few denormals
 * wide has a velocity there beyond the double range, or beyond ±MAX_COORD (clamping it would
 * change the curve) — so the curve never changes shape and nothing throws.
 */
export function splitSegment(state: AppState, t: number): Result<AppState> {
  if (segmentStrictlyContaining(state.knots, t) < 0 || state.knots.length >= MAX_KNOTS) return ok(state);
  const s = toPiecewise(state);
  let tg = t;
  if (state.mode === "segment" && state.chain !== null) {
    tg = state.chain[0].t + t * (state.chain[1].t - state.chain[0].t);
  }
  const i = segmentStrictlyContaining(s.knots, tg);
  if (i < 0) return ok(state);
  const refused = err(`split: the segment from t = ${s.knots[i].t} to ${s.knots[i + 1].t} is too short to split (its velocity or acceleration there would exceed ±${MAX_COORD}); nothing changed`);
  let knot: Knot;
  try {
    const spline = new QuinticSpline(s.knots);
    knot = { t: tg, p: spline.point(tg), v: spline.derivative(tg, 1), a: spline.derivative(tg, 2) };
  } catch (e) {
    if (e instanceof RangeError) return refused;
    throw e;
  }
  if (![...knot.p, ...knot.v, ...knot.a].every((x) => Math.abs(x) <= MAX_COORD)) return refused;
  knot = { t: tg, p: clampVec(knot.p), v: clampVec(knot.v), a: clampVec(knot.a) }; // in range: only −0 becomes 0
  const knots = [...s.knots.slice(0, i + 1), knot, ...s.knots.slice(i + 1)];
  return ok({ ...s, knots });
}

/**
 * Sets knot `index`'s time (piecewise mode). It must be finite, |t| ≤ MAX_COORD and strictly
 * between its neighbours' times. v and a stay as stored (derivatives w.r.t. global t), so the
 * neighbouring segments change shape. The cursor is clamped into the new range.
 */
export function setKnotTime(state: AppState, index: number, t: number): Result<AppState> {
  const field = `knot ${index} time`;
  if (state.mode !== "piecewise") return err(`${field}: segment mode keeps the times at 0 and 1`);
  const knots = state.knots;
  if (!Number.isInteger(index) || index < 0 || index >= knots.length) return err(`${field}: no such knot`);
  const r = readNumber(t, field, MAX_COORD);
  if (!r.ok) return r;
  const prev = knots[index - 1];
  const next = knots[index + 1];
  if (prev !== undefined && !(r.value > prev.t)) {
    return err(`${field}: must be greater than knot ${index - 1}'s (${prev.t}), got ${r.value}`);
  }
  if (next !== undefined && !(r.value < next.t)) {
    return err(`${field}: must be less than knot ${index + 1}'s (${next.t}), got ${r.value}`);
  }
  const out = knots.slice();
  out[index] = { ...knots[index], t: r.value };
  return ok(withKnots(state, out));
}

/** How spaceKnots assigns times: 0, 1, 2, … or increments proportional to the chord lengths. */
export type Spacing = "uniform" | "chord";

/**
 * Re-times the chain from t = 0 (piecewise mode; segment mode returns `state`). "uniform":
 * t_i = i. "chord": increments ∝ |p_{i+1} − p_i|, scaled so the mean increment is 1; chords
 * shorter than 1/1000 of the mean count as that (no zero-length segments); all-zero chords fall
 * back to uniform. v and a are kept as stored (they are w.r.t. global t), so the shape changes.
 * The cursor keeps its segment and its fraction τ within it.
 */
export function spaceKnots(state: AppState, spacing: Spacing): AppState {
  if (state.mode !== "piecewise") return state;
  const old = state.knots;
  const n = old.length;
  let inc = new Array<number>(n - 1).fill(1);
  if (spacing === "chord") {
    const d = old.slice(1).map((k, i) => Math.hypot(k.p[0] - old[i].p[0], k.p[1] - old[i].p[1]));
    const mean = d.reduce((s, x) => s + x, 0) / (n - 1);
    if (mean > 0 && Number.isFinite(mean)) {
      const floored = d.map((x) => Math.max(x, mean / 1000));
      const total = floored.reduce((s, x) => s + x, 0);
      inc = floored.map((x) => (x * (n - 1)) / total);
    }
  }
  const times = [0];
  for (let i = 0; i < n - 1; i++) times.push(times[i] + inc[i]);
  const knots = old.map((k, i) => ({ ...k, t: times[i] }));
  // The cursor stays at the same fraction of the same segment.
  let seg = 0;
  while (seg < n - 2 && state.t >= old[seg + 1].t) seg++;
  const tau = localTau(old, seg, state.t);
  const t = times[seg] + tau * (times[seg + 1] - times[seg]);
  return { ...state, knots, t: Math.min(times[n - 1], Math.max(0, t)) };
}
