import {
  QuinticSpline,
  exactSixPoints,
  interpolateSixPoints,
  mulRational,
  rationalToNumber,
  shortestAcceleration,
  simplestRational,
  subRational,
  type Knot,
  type Vec2,
} from "../core/index";
import { curveView } from "./fit-view";
import { clampCoord, clampToRange, clampVec, toUnit } from "./knot-ops";
import { MAX_COORD, MIN_INTERVAL } from "./limits";
import { setMode } from "./mode";
import { syncFigure7 } from "./motion-commands";
import { checkSixPoints, checkSixTimes } from "./parse-extras";
import { readNumber } from "./checks";
import { timeKnots } from "./interval-time";
import { err, ok, type Result } from "./result";
import type { AppState } from "./state";

/**
 * Exercise 1: stores six points and their times (default 0, 0.2, …, 1) in `sixPoints`, validated
 * (six finite points |x| ≤ MAX_COORD; six strictly increasing finite times, times[5] − times[0] ≥
 * MIN_INTERVAL); errors name the field, e.g. `times[3]: must be greater than times[2] …`. The
 * curve is not changed: follow with `loadSixPoints` to show the quintic through them.
 */
export function setSixPoints(state: AppState, points: readonly Vec2[], times: readonly number[] = [0, 0.2, 0.4, 0.6, 0.8, 1]): Result<AppState> {
  const p = checkSixPoints(points, "points");
  if (!p.ok) return p;
  const t = checkSixTimes(times, "times");
  if (!t.ok) return t;
  return ok({ ...state, sixPoints: { points: p.value, times: t.value } });
}

/** Forgets exercise 1's points (sixPoints = null); the curve is unchanged. */
export function clearSixPoints(state: AppState): AppState {
  return state.sixPoints === null ? state : { ...state, sixPoints: null };
}

/**
 * Exercise 1: makes the segment the quintic through `sixPoints` (state itself if null). Switches to
 * segment mode (the chain is kept, see setMode). The quintic of `interpolateSixPoints(points,
 * times)` runs over [times[0], times[5]]; the segment stores it on t = 0..1 as the unit data p,
 * v·h, a·h² with h = times[5] − times[0] (clamped to ±MAX_COORD), which is the SAME geometric curve.
 * `interval` is set to [times[0], times[5]], so `scaledData` shows the data w.r.t. the original
 * times (exactly interpolateSixPoints' v and a, up to rounding). The cursor keeps its τ; the view
 * frames the curve and the six points (the acceleration handles lie far off; Fit shows them).
 */
export function loadSixPoints(state: AppState): AppState {
  const six = state.sixPoints;
  if (six === null) return state;
  let knots: Knot[] | null = exactUnitKnots(six.points, six.times);
  if (knots === null) {
    let ends: [Knot, Knot];
    try {
      ends = interpolateSixPoints(six.points, six.times);
    } catch {
      return state; // only reachable with data parseState would refuse
    }
    const h = six.times[5] - six.times[0];
    knots = [toUnit(ends[0], 0, h), toUnit(ends[1], 1, h)].map((k) => ({ ...k, p: clampVec(k.p) }));
  }
  const s = setMode(state, "segment");
  return syncFigure7({ ...s, knots, t: clampToRange(knots, s.t), interval: [six.times[0], six.times[5]], view: curveView(knots, six.points) });
}

/**
 * Exercise 1 exactly: the unit knots (p, v·h, a·h², h = times[5] − times[0]) of the quintic through
 * the six points, each number of `points` and `times` read as the simplest fraction its double
 * stands for (0.2 → 1/5; see simplestRational), solved in rationals (exactSixPoints) and rounded
 * once, so a stored v0 = 143/6 is the double nearest 143/6 and reads back as 143/6 (the power form's
 * fractions). Clamped to ±MAX_COORD; null when a value is beyond the double range.
 */
export function exactUnitKnots(points: readonly Vec2[], times: readonly number[]): [Knot, Knot] | null {
  try {
    const ts = times.map(simplestRational);
    const h = subRational(ts[5], ts[0]), h2 = mulRational(h, h);
    const axes = [0, 1].map((d) => exactSixPoints(points.map((p) => simplestRational(p[d])), ts));
    const end = (e: 0 | 1): Knot => {
      const at = (f: (x: (typeof axes)[0][0]) => number): Vec2 => clampVec([f(axes[0][e]), f(axes[1][e])]);
      return { t: e, p: at((x) => rationalToNumber(x.p)), v: at((x) => rationalToNumber(mulRational(x.v, h))), a: at((x) => rationalToNumber(mulRational(x.a, h2))) };
    };
    return [end(0), end(1)];
  } catch {
    return null;
  }
}

/**
 * Exercise 3: sets the segment's time interval [t0, t1] (display only: the knots stay at t = 0
 * and 1, see `scaledData`). Both finite, |t| ≤ MAX_COORD, t1 − t0 ≥ MIN_INTERVAL (1e-9); else an
 * error naming `t0` or `t1`. Also exported as `setTimeInterval` (which does not shadow the
 * global timer function where it is imported).
 */
export function setInterval(state: AppState, t0: number, t1: number): Result<AppState> {
  const a = readNumber(t0, "t0", MAX_COORD);
  if (!a.ok) return a;
  const b = readNumber(t1, "t1", MAX_COORD);
  if (!b.ok) return b;
  if (!(b.value - a.value >= MIN_INTERVAL)) {
    return err(`t1: must exceed t0 (${a.value}) by at least ${MIN_INTERVAL}, got ${b.value}`);
  }
  return ok({ ...state, interval: [a.value, b.value] });
}

/** The same as `setInterval` (a name that does not shadow the global timer). */
export const setTimeInterval = setInterval;

/** Hermite data of one segment with respect to the time t on [t0, t1] (see `scaledData`). */
export interface ScaledData {
  t0: number;
  t1: number;
  /** t1 − t0. */
  h: number;
  p0: Vec2;
  /** c′(t0), length per unit t. */
  v0: Vec2;
  /** c″(t0), length per unit t². */
  a0: Vec2;
  p1: Vec2;
  v1: Vec2;
  a1: Vec2;
  /** Which segment (0 in segment mode; the one under the cursor in piecewise mode). */
  segment: number;
}

/**
 * Exercise 3 (chain rule): the Hermite data of the shown segment w.r.t. t on [t0, t1].
 * Segment mode: [t0, t1] = `interval`, h = t1 − t0; the stored unit data (derivatives w.r.t.
 * τ = (t − t0)/h) give p unchanged, v = v_unit/h, a = a_unit/h² — the same geometric curve, so
 * dc/dt = (dc/dτ)/h and d²c/dt² = (d²c/dτ²)/h². Not clamped (finite: |v|, |a| ≤ 1e27).
 * Piecewise mode: the segment under the cursor (the one that evaluates state.t), whose knots
 * already carry global-t data: returned as stored with t0, t1 its knot times (`interval` unused).
 */
export function scaledData(state: AppState): ScaledData {
  const k = state.knots;
  if (state.mode === "piecewise") {
    let i = 0;
    try {
      i = new QuinticSpline(k).segmentIndex(state.t);
    } catch {
      i = 0;
    }
    const a = k[i], b = k[i + 1];
    return { t0: a.t, t1: b.t, h: b.t - a.t, p0: a.p, v0: a.v, a0: a.a, p1: b.p, v1: b.v, a1: b.a, segment: i };
  }
  const [t0, t1] = state.interval;
  const [a, b] = timeKnots(state);
  return { t0, t1, h: t1 - t0, p0: a.p, v0: a.v, a0: a.a, p1: b.p, v1: b.v, a1: b.a, segment: 0 };
}

/** What `shortestAccelerationCommand` did. */
export interface ShortestAccelerationResult {
  state: AppState;
  /** Arc length of the segment before and after (world units). */
  before: number;
  after: number;
  /** The segment optimized and the knot whose acceleration was set. */
  segment: number;
  knot: number;
}

/**
 * Exercise 5: sets one end acceleration of a segment to the value that makes that segment
 * shortest (core `shortestAcceleration`, length within ~1e-10 relative of the minimum), all other
 * data fixed. Segment mode: the segment; "a0" is knot 0's a, "a1" knot 1's. Piecewise mode: the
 * segment i under the cursor; "a0" sets knots[i].a and "a1" knots[i+1].a — note that this knot is
 * shared, so the neighbouring segment changes too. `before`/`after` are segment i's arc lengths
 * (after ≤ before up to ~1e-9 relative). The result is clamped to ±MAX_COORD; on any core error (not
 * reachable for a parsed state) the state is returned unchanged with before = after = NaN.
 */
export function shortestAccelerationCommand(state: AppState, which: "a0" | "a1"): ShortestAccelerationResult {
  const knots = state.knots;
  let segment = 0;
  try {
    if (state.mode === "piecewise") segment = new QuinticSpline(knots).segmentIndex(state.t);
    const k0 = knots[segment], k1 = knots[segment + 1];
    const before = new QuinticSpline([k0, k1]).arcLength();
    const a = shortestAcceleration(k0, k1, which);
    const knot = which === "a0" ? segment : segment + 1;
    const next = knots.slice();
    next[knot] = { ...knots[knot], a: [clampCoord(a[0]), clampCoord(a[1])] };
    const after = new QuinticSpline([next[segment], next[segment + 1]]).arcLength();
    return { state: syncFigure7({ ...state, knots: next }), before, after, segment, knot };
  } catch {
    return { state, before: NaN, after: NaN, segment, knot: which === "a0" ? segment : segment + 1 };
  }
}
