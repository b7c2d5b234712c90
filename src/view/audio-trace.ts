/**
 * The audio trace as a pure score: a curve (or the basis functions) becomes timed steps of pitch
 * (following y over the view), stereo position (following x over the view), flags for "below
 * the x axis" and "outside the view", and clicks at the knots. Played by element/sound-trace.ts.
 */

import { quinticBasis, type PiecewiseCurve } from "../core/index";
import type { ViewState } from "../model/state";

/** The pitch at the bottom of the view (Hz, A3). */
export const PITCH_LOW = 220;
/** The pitch at the top of the view (Hz, A5): two octaves above. */
export const PITCH_HIGH = 880;
/** Steps per second of sound (frequency and pan ramp linearly between them). */
export const STEP_RATE = 60;
/** The basis plot's range of H values mapped to PITCH_LOW..PITCH_HIGH (every H_i lies within it). */
export const BASIS_RANGE: readonly [number, number] = [-0.25, 1.05];
/** Silence between two basis sweeps (s). */
export const BASIS_GAP = 0.3;

/** One moment of a sweep: `time` (s from the score's start), the curve's t, the tone there. */
export interface TraceStep {
  time: number;
  t: number;
  /** Hz, PITCH_LOW..PITCH_HIGH. */
  frequency: number;
  /** −1 (left) .. 1 (right). */
  pan: number;
  /** y < 0: a buzz joins the tone. */
  below: boolean;
  /** The point is outside the view: a hiss joins the tone (pitch and pan stay at the edge). */
  outside: boolean;
}

/** A sweep: one continuous tone (the curve, or one H_i), named for announcing it. */
export interface Sweep {
  label: string;
  steps: TraceStep[];
}

/** A score: its length (s), the sweeps in time order and the clicks' times (s). */
export interface TraceScore {
  seconds: number;
  sweeps: Sweep[];
  clicks: number[];
}

/**
 * The pitch of height y over [ymin, ymax]: exponential from PITCH_LOW to PITCH_HIGH, so equal
 * steps in y are equal musical intervals (a quarter of the view: an octave's half); clamped
 * outside. A degenerate range gives the middle pitch.
 */
export function pitchOf(y: number, ymin: number, ymax: number): number {
  const u = ymax > ymin ? Math.min(1, Math.max(0, (y - ymin) / (ymax - ymin))) : 0.5;
  return PITCH_LOW * Math.pow(PITCH_HIGH / PITCH_LOW, u);
}

/** The stereo position of x over [xmin, xmax]: −1 at the left edge, 1 at the right, linear, clamped. */
export function panOf(x: number, xmin: number, xmax: number): number {
  const u = xmax > xmin ? Math.min(1, Math.max(0, (x - xmin) / (xmax - xmin))) : 0.5;
  return 2 * u - 1;
}

/** How many steps a sweep of `seconds` gets (at least 2: its ends). */
function stepCount(seconds: number): number {
  return Math.max(2, Math.ceil(seconds * STEP_RATE) + 1);
}

/**
 * The curve traced over `seconds` (> 0): t runs from start to end at a constant rate (time =
 * seconds·(t − start)/(end − start)); pitch follows y and pan follows x over `view`; a click at
 * every knot (the ends included).
 */
export function curveScore(curve: PiecewiseCurve, view: ViewState, seconds: number): TraceScore {
  const n = stepCount(seconds);
  const span = curve.end - curve.start;
  const steps: TraceStep[] = [];
  for (let k = 0; k < n; k++) {
    const u = k / (n - 1);
    const t = k === n - 1 ? curve.end : curve.start + u * span;
    const [x, y] = curve.point(t);
    const outside = !(x >= view.xmin && x <= view.xmax && y >= view.ymin && y <= view.ymax);
    steps.push({ time: u * seconds, t, frequency: pitchOf(y, view.ymin, view.ymax), pan: panOf(x, view.xmin, view.xmax), below: y < 0, outside });
  }
  const clicks = curve.knots.map((k) => (span > 0 ? ((k.t - curve.start) / span) * seconds : 0));
  return { seconds, sweeps: [{ label: "curve", steps }], clicks };
}

/**
 * The basis functions H_i (indices in 0..5, the notes' order) one after another, each a sweep
 * of τ over [0, 1] in `secondsEach`, with BASIS_GAP of silence between: pitch follows H_i(τ)
 * over BASIS_RANGE, pan follows τ (left to right); a click where each starts.
 */
export function basisScore(indices: readonly number[], secondsEach: number): TraceScore {
  const n = stepCount(secondsEach);
  const sweeps: Sweep[] = [];
  const clicks: number[] = [];
  indices.forEach((i, j) => {
    const t0 = j * (secondsEach + BASIS_GAP);
    clicks.push(t0);
    const steps: TraceStep[] = [];
    for (let k = 0; k < n; k++) {
      const tau = k / (n - 1);
      const v = quinticBasis(tau)[i];
      steps.push({ time: t0 + tau * secondsEach, t: tau, frequency: pitchOf(v, BASIS_RANGE[0], BASIS_RANGE[1]), pan: panOf(tau, 0, 1), below: v < 0, outside: false });
    }
    sweeps.push({ label: `H${i}`, steps });
  });
  const seconds = indices.length === 0 ? 0 : indices.length * secondsEach + (indices.length - 1) * BASIS_GAP;
  return { seconds, sweeps, clicks };
}
