/**
 * Motion along a curve: playback timing, the speed/acceleration/jerk/curvature profile, the
 * curvature comb, and the notes' figure 7 (a parabola whose three control points each follow
 * a quintic Hermite path).
 */

import { sampleTimes } from "./analysis";
import { signedCurvature } from "./curvature";
import { hypot } from "./float";
import type { PiecewiseCurve } from "./piecewise";
import { describe, requireFinite, requireVec2 } from "./validate";
import type { Vec2 } from "./vec";

/** Where playback is: the curve time t and whether a non-looping run has finished. */
export interface PlaybackPosition {
  t: number;
  done: boolean;
}

function checkDuration(duration: number, where: string): number {
  const d = requireFinite(duration, "duration", where);
  if (!(d > 0)) throw new RangeError(`${where}: duration must be positive (got ${describe(d)})`);
  return d;
}

/**
 * The curve time after `elapsedSeconds` of playback that runs t linearly from `start` to `end`
 * in `duration` seconds (> 0, finite). Without `loop`: t = start + (end − start)·elapsed/duration,
 * held at `end` with done = true once elapsed ≥ duration. With `loop`: the run repeats (elapsed
 * taken modulo duration), done is always false, and +Infinity maps to `start`. Elapsed times that
 * are negative or NaN count as 0. t always lies between start and end (end < start runs backwards).
 * Domain: any finite start, end (the whole double range) and duration > 0; throws RangeError
 * for a non-finite start or end or a bad duration.
 */
export function playbackT(elapsedSeconds: number, start: number, end: number, duration: number, loop: boolean): PlaybackPosition {
  const where = "playbackT";
  requireFinite(start, "start", where);
  requireFinite(end, "end", where);
  const d = checkDuration(duration, where);
  const e = elapsedSeconds > 0 ? elapsedSeconds : 0; // NaN and negatives → 0
  let f: number;
  if (loop) {
    f = Number.isFinite(e) ? (e % d) / d : 0;
  } else {
    if (e >= d) return { t: end, done: true };
    f = e / d;
  }
  const span = end - start;
  const t = Number.isFinite(span) ? start + span * f : start * (1 - f) + end * f; // no overflow for any finite ends
  const lo = Math.min(start, end), hi = Math.max(start, end);
  return { t: Math.min(hi, Math.max(lo, t)), done: false };
}

/**
 * The elapsed seconds at which `playbackT` reaches `t` (clamped into [start, end]), so playback
 * can resume from the cursor: (t − start)/(end − start)·duration, 0 when start = end or t is NaN.
 * Domain: any finite start, end (the whole double range: the differences are formed halved
 * where they would overflow), duration > 0 finite; ±Infinity t clamps to an end. Result in
 * [0, duration]. RangeError for a non-finite start or end or a bad duration.
 */
export function playbackElapsed(t: number, start: number, end: number, duration: number): number {
  const where = "playbackElapsed";
  requireFinite(start, "start", where);
  requireFinite(end, "end", where);
  const d = checkDuration(duration, where);
  if (start === end || Number.isNaN(t)) return 0;
  const tc = Math.min(Math.max(t, Math.min(start, end)), Math.max(start, end)); // clamp first: ±Infinity too
  const f = Number.isFinite(end - start) ? (tc - start) / (end - start) : (0.5 * tc - 0.5 * start) / (0.5 * end - 0.5 * start);
  return Math.min(1, Math.max(0, f)) * d;
}

/** Speed, acceleration, jerk and curvature sampled along the curve (see `motionProfile`). */
export interface MotionProfile {
  /** Sample times (global t), increasing, knots included exactly. */
  t: Float64Array;
  /** |c′(t)|, length per unit t. */
  speed: Float64Array;
  /** |c″(t)|, length per unit t². */
  acceleration: Float64Array;
  /** |c‴(t)|, length per unit t³ (at an interior knot: the segment starting there; c‴ jumps at knots). */
  jerk: Float64Array;
  /** Signed curvature κ(t), 1/length (positive turning counter-clockwise); Infinity where c′ = 0 exactly. */
  curvature: Float64Array;
}

/**
 * The motion plots' data at `samplesPerSegment` (default 64) equal τ steps per segment plus the
 * end: speed, acceleration, jerk magnitudes and signed curvature. Horner evaluation (`sample`),
 * ~1e-15 relative; curvature scaled (`signedCurvature`), finite for any finite chain except
 * Infinity at an exact stop; allocation of 6 arrays of length segmentCount·samplesPerSegment + 1.
 * RangeError where a magnitude exceeds the double range (e.g. c‴ of a very short segment).
 */
export function motionProfile(curve: PiecewiseCurve, samplesPerSegment = 64): MotionProfile {
  const t = sampleTimes(curve, samplesPerSegment);
  const n = t.length;
  const d1 = curve.sample(t, new Float64Array(2 * n), 1);
  const d2 = curve.sample(t, new Float64Array(2 * n), 2);
  const d3 = curve.sample(t, new Float64Array(2 * n), 3);
  const speed = new Float64Array(n), acceleration = new Float64Array(n), jerk = new Float64Array(n), curvature = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    speed[k] = hypot(d1[2 * k], d1[2 * k + 1]);
    acceleration[k] = hypot(d2[2 * k], d2[2 * k + 1]);
    jerk[k] = hypot(d3[2 * k], d3[2 * k + 1]);
    curvature[k] = signedCurvature(d1[2 * k], d1[2 * k + 1], d2[2 * k], d2[2 * k + 1]);
    if (!Number.isFinite(speed[k] + acceleration[k] + jerk[k])) {
      throw new RangeError(`motionProfile: |c′|, |c″|, |c‴| at t = ${describe(t[k])} must be within ±${describe(Number.MAX_VALUE)}`);
    }
  }
  return { t, speed, acceleration, jerk, curvature };
}

/**
 * The curvature comb: at `samplesPerSegment` equal τ steps per segment plus the end (so
 * segmentCount·samplesPerSegment + 1 teeth), tooth k is out[4k..4k+3] = (x, y, x + nx·κ·scale,
 * y + ny·κ·scale) in world units, where (x, y) = c(t), κ the signed curvature (1/length) and
 * n = (c′y, −c′x)/|c′| the unit normal to the right of the direction of travel. So the teeth
 * point away from the centre of curvature (the outside of every bend; a negative `scale` draws
 * them inside), with length |κ|·|scale|. A tooth is cut to `maxLength` (world units, default
 * Infinity) and has length 0 where c′ = 0 exactly (κ undefined). Deterministic; all numbers
 * finite for a finite curve, or RangeError naming the tooth if |κ·scale| (capped at maxLength)
 * puts its tip beyond the double range.
 */
export function curvatureComb(curve: PiecewiseCurve, samplesPerSegment: number, scale: number, maxLength = Infinity): Float64Array {
  const where = "curvatureComb";
  requireFinite(scale, "scale", where);
  if (!(maxLength >= 0)) throw new RangeError(`${where}: maxLength must be ≥ 0 (got ${describe(maxLength)})`);
  const t = sampleTimes(curve, samplesPerSegment);
  const n = t.length;
  const p = curve.sample(t, new Float64Array(2 * n), 0);
  const d1 = curve.sample(t, new Float64Array(2 * n), 1);
  const d2 = curve.sample(t, new Float64Array(2 * n), 2);
  const out = new Float64Array(4 * n);
  for (let k = 0; k < n; k++) {
    const x = p[2 * k], y = p[2 * k + 1];
    const dx = d1[2 * k], dy = d1[2 * k + 1];
    const s = hypot(dx, dy);
    const kappa = signedCurvature(dx, dy, d2[2 * k], d2[2 * k + 1]);
    let len = s === 0 || kappa === Infinity || scale === 0 || kappa === 0 ? 0 : kappa * scale;
    if (Math.abs(len) > maxLength) len = Math.sign(kappa) * Math.sign(scale) * maxLength;
    const nx = s === 0 ? 0 : dy / s, ny = s === 0 ? 0 : -dx / s;
    out[4 * k] = x;
    out[4 * k + 1] = y;
    out[4 * k + 2] = x + nx * len;
    out[4 * k + 3] = y + ny * len;
    if (!(Number.isFinite(out[4 * k + 2]) && Number.isFinite(out[4 * k + 3]))) {
      throw new RangeError(
        `${where}: tooth ${k} (t = ${describe(t[k])}) must end within ±${describe(Number.MAX_VALUE)}: |κ·scale| = ${describe(Math.abs(len))}; lower scale or set a finite maxLength`,
      );
    }
  }
  return out;
}

/**
 * The quadratic Bézier point (1 − s)² p0 + 2s(1 − s) p1 + s² p2 (any finite s; s ∈ [0, 1] is
 * the arc). RangeError if the point is beyond the double range (large |s| or points).
 */
export function quadraticBezier(p0: Vec2, p1: Vec2, p2: Vec2, s: number): Vec2 {
  const u = 1 - s;
  const a = u * u, b = 2 * s * u, c = s * s;
  const x = a * p0[0] + b * p1[0] + c * p2[0], y = a * p0[1] + b * p1[1] + c * p2[1];
  if (x - x !== 0 || y - y !== 0) {
    throw new RangeError(`quadraticBezier: the point at s = ${describe(s)} must be within ±${describe(Number.MAX_VALUE)} (got [${describe(x)}, ${describe(y)}])`);
  }
  return [x, y];
}

/** The three control points p0(t), p1(t), p2(t) of figure 7's parabola at time t (each path's point; extrapolates outside its range). */
export function parabolaControls(paths: readonly PiecewiseCurve[], t: number): [Vec2, Vec2, Vec2] {
  const where = "parabolaControls";
  if (!Array.isArray(paths) || paths.length !== 3) {
    throw new RangeError(`${where}: paths must be exactly 3 curves (got ${describe(paths)})`);
  }
  requireFinite(t, "t", where);
  return [paths[0].point(t), paths[1].point(t), paths[2].point(t)];
}

/**
 * Figure 7: the parabola c(s, t) = (1 − s)² p0(t) + 2s(1 − s) p1(t) + s² p2(t) at time t, where
 * p_i(t) is paths[i].point(t): `samples` (≥ 2) points at s = k/(samples − 1), k = 0..samples − 1,
 * x, y interleaved (length 2·samples; the first is p0(t), the last p2(t)). World units.
 */
export function parabolaAt(paths: readonly PiecewiseCurve[], t: number, samples: number): Float64Array {
  const [p0, p1, p2] = parabolaControls(paths, t).map((p) => requireVec2(p, "p", "parabolaAt"));
  if (!Number.isInteger(samples) || samples < 2 || samples > 1e6) {
    throw new RangeError(`parabolaAt: samples must be a whole number in 2..1e6 (got ${describe(samples)})`);
  }
  const out = new Float64Array(2 * samples);
  for (let k = 0; k < samples; k++) {
    const q = quadraticBezier(p0, p1, p2, k === samples - 1 ? 1 : k / (samples - 1));
    out[2 * k] = q[0];
    out[2 * k + 1] = q[1];
  }
  return out;
}
