import {
  chordDeviation,
  closestPoint,
  interiorMinSpeed,
  limitViolations,
  loopSamples,
  reversesAt,
  obstacleHits,
  selfIntersection,
  type QuinticSpline,
  type Vec2,
} from "../core/index";
import type { AppState } from "./state";

/** The loop test's samples per segment and the cusp test's reversal (core/describe-curve.ts: the description counts the same way). */
export { loopSamples, reversesAt };

/** Whether a challenge is met, and a one-line explanation with the measured numbers. */
export interface ChallengeResult {
  done: boolean;
  detail: string;
}

/**
 * An interactive challenge. `check(state, spline)` must get the curve on screen as a function of
 * the applet's time, `new QuinticSpline(timeKnots(state))` (state.knots' spline unless exercise
 * 3's interval is set: then times and limits are in t); it is pure and never throws for a parsed state.
 */
export interface Challenge {
  id: string;
  title: string;
  hint: string;
  check(state: AppState, spline: QuinticSpline): ChallengeResult;
}

/** The target point of the "pass through a point" challenge, and the allowed distance. */
export const CHALLENGE_TARGET: Vec2 = Object.freeze([2, 1.5]) as Vec2;
export const TARGET_TOLERANCE = 0.05;

/** A number for a detail line: 4 significant digits, no exponent clutter for ordinary sizes. */
function fmt(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? x.toExponential(2) : String(Number(x.toPrecision(4)));
}

/** Chord of the curve, c(start) → c(end), is long enough to measure straightness or length against. */
function chordOk(spline: QuinticSpline, chord: number): boolean {
  const p = spline.point(spline.start), q = spline.point(spline.end);
  return chord > 1e-9 * (1 + Math.hypot(p[0], p[1]) + Math.hypot(q[0], q[1]));
}

/**
 * The challenges, in order:
 * - target: pass within TARGET_TOLERANCE (0.05) of CHALLENGE_TARGET (2, 1.5) (exact closest point).
 * - loop: the curve crosses itself (`selfIntersection`, a dense polyline test, see loopSamples).
 * - cusp: the smallest interior speed is < 1e-2 × the mean speed (arc length / duration) and the
 *   direction of travel reverses there (`reversesAt`).
 * - straight: the chord c(start)c(end) is non-degenerate and the curve stays within 1e-3 × chord
 *   of it: distance from the chord's line < 1e-3·chord, and no overshoot past either end by more.
 * - short: arc length < 1.1 × chord length (non-degenerate chord).
 * - avoid: at least one obstacle and at least one limit set; the curve hits no obstacle (touching
 *   counts as a hit) and breaks no limit.
 */
export const CHALLENGES: readonly Challenge[] = Object.freeze([
  {
    id: "target",
    title: "Pass through the target",
    hint: "Make the curve pass through the point (2, 1.5), within 0.05.",
    check: (_state: AppState, spline: QuinticSpline): ChallengeResult => {
      const c = closestPoint(spline, CHALLENGE_TARGET);
      return c.distance <= TARGET_TOLERANCE
        ? { done: true, detail: `Passes within ${fmt(c.distance)} of (2, 1.5) at t = ${fmt(c.t)}.` }
        : { done: false, detail: `Closest approach to (2, 1.5) is ${fmt(c.distance)} (need ≤ ${TARGET_TOLERANCE}).` };
    },
  },
  {
    id: "loop",
    title: "Make a loop",
    hint: "Make the curve cross itself. Try long end velocities that point across each other.",
    check: (_state: AppState, spline: QuinticSpline): ChallengeResult => {
      const x = selfIntersection(spline, loopSamples(spline.segmentCount));
      return x !== null
        ? { done: true, detail: `The curve crosses itself at (${fmt(x.point[0])}, ${fmt(x.point[1])}), t = ${fmt(x.t0)} and ${fmt(x.t1)}.` }
        : { done: false, detail: "The curve does not cross itself yet." };
    },
  },
  {
    id: "cusp",
    title: "Make a cusp",
    hint: "Make the moving point stop and turn back: a sharp point where the speed drops to zero.",
    check: (_state: AppState, spline: QuinticSpline): ChallengeResult => {
      const m = interiorMinSpeed(spline);
      const mean = spline.arcLength() / (spline.end - spline.start);
      if (m === null || !(mean > 0)) return { done: false, detail: "The speed has no interior minimum." };
      const ratio = m.value / mean;
      if (!(ratio < 1e-2)) {
        return { done: false, detail: `Slowest speed ${fmt(m.value)} at t = ${fmt(m.t)} is ${fmt(100 * ratio)} % of the mean (need < 1 %).` };
      }
      return reversesAt(spline, m.t)
        ? { done: true, detail: `Cusp at t = ${fmt(m.t)}: the speed drops to ${fmt(m.value)} and the direction reverses.` }
        : { done: false, detail: `The speed nearly vanishes at t = ${fmt(m.t)}, but the direction does not reverse.` };
    },
  },
  {
    id: "straight",
    title: "Make a straight line",
    hint: "Make the curve run straight from its start to its end: put every handle on that line.",
    check: (_state: AppState, spline: QuinticSpline): ChallengeResult => {
      const d = chordDeviation(spline);
      if (!chordOk(spline, d.chord)) return { done: false, detail: "The start and end coincide: there is no line to follow." };
      const tol = 1e-3 * d.chord;
      const over = Math.max(-d.along[0], d.along[1] - d.chord);
      if (d.maxOffset < tol && over < tol) return { done: true, detail: `Straight: at most ${fmt(d.maxOffset)} off the chord.` };
      return over >= tol && d.maxOffset < tol
        ? { done: false, detail: `On the line, but it overshoots an end by ${fmt(over)} (need < ${fmt(tol)}).` }
        : { done: false, detail: `Up to ${fmt(d.maxOffset)} off the chord (need < ${fmt(tol)}).` };
    },
  },
  {
    id: "short",
    title: "Stay under a length",
    hint: "Make the curve at most 10 % longer than the straight distance from start to end.",
    check: (_state: AppState, spline: QuinticSpline): ChallengeResult => {
      const d = chordDeviation(spline);
      if (!chordOk(spline, d.chord)) return { done: false, detail: "The start and end coincide: the chord has no length." };
      const L = spline.arcLength();
      const ratio = L / d.chord;
      return ratio < 1.1
        ? { done: true, detail: `Length ${fmt(L)} is ${fmt(ratio)} × the chord.` }
        : { done: false, detail: `Length ${fmt(L)} is ${fmt(ratio)} × the chord ${fmt(d.chord)} (need < 1.1 ×).` };
    },
  },
  {
    id: "avoid",
    title: "Avoid the obstacle within the limits",
    hint: "With an obstacle placed and a speed or acceleration limit set, keep the curve out of every obstacle without breaking a limit.",
    check: (state: AppState, spline: QuinticSpline): ChallengeResult => {
      if (state.obstacles.length === 0) return { done: false, detail: "Place at least one obstacle." };
      if (state.limits.speed === null && state.limits.acceleration === null) return { done: false, detail: "Set a speed or acceleration limit." };
      const hits = obstacleHits(spline, state.obstacles);
      const v = limitViolations(spline, state.limits);
      const problems: string[] = [];
      if (hits.length > 0) problems.push(`hits obstacle ${hits[0].index + 1} at t = ${fmt(hits[0].t0)}`);
      if (v.speed.length > 0) problems.push(`too fast (up to ${fmt(v.worstSpeed.value)} > ${fmt(state.limits.speed as number)})`);
      if (v.acceleration.length > 0) {
        problems.push(`accelerates too hard (up to ${fmt(v.worstAcceleration.value)} > ${fmt(state.limits.acceleration as number)})`);
      }
      return problems.length === 0
        ? { done: true, detail: "Clear of every obstacle and within the limits." }
        : { done: false, detail: `The curve ${problems.join("; ")}.` };
    },
  },
]);
