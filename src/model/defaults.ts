import { knotsFromHandles, type Knot, type Vec2 } from "../core/index";
import { fittedView } from "./fit-view";
import { DEFAULT_DURATION } from "./limits";
import type { AppState, BasisState, LimitsState, PlayState } from "./state";

/**
 * The default segment's handles q0..q5: an S-shaped quintic from (0, 0) to (4, 0), point-symmetric
 * about (2, 0), with steep end velocities (1, 5) and accelerations that pull the ends apart,
 * so every handle sits in its own place and each basis function visibly matters.
 */
export const DEFAULT_HANDLES: readonly Vec2[] = [[0, 0], [1, 5], [3, -3], [4, 0], [5, 5], [1, 3]];

/** Basis panel shown, all six quintic functions visible, cubic and septic comparisons off, H_i unscaled, the functions themselves (not a derivative). */
export function defaultBasis(): BasisState {
  return { visible: true, quintic: [true, true, true, true, true, true], cubic: false, scaled: false, derivative: 0, septic: false };
}

/** Evenly spaced knot times 0, 1, …, n − 1. */
export function defaultKnotTimes(n: number): number[] {
  return Array.from({ length: n }, (_, i) => i);
}

/** Playback: 4 seconds, no loop. */
export function defaultPlay(): PlayState {
  return { duration: DEFAULT_DURATION, loop: false };
}

/** No motion limits. */
export function defaultLimits(): LimitsState {
  return { speed: null, acceleration: null };
}

/** The default times of exercise 1's six points: 0, 0.2, …, 1. */
export function defaultSixTimes(): number[] {
  return [0, 0.2, 0.4, 0.6, 0.8, 1];
}

/** The default segment's two knots (t = 0 and 1), fresh objects on every call. */
export function defaultKnots(): Knot[] {
  return knotsFromHandles(DEFAULT_HANDLES).map((k) => ({ t: k.t, p: k.p, v: k.v, a: k.a }));
}

/**
 * The applet's starting state: the default segment, view fitted with margin, cursor t = 0.5;
 * play 4 s without loop, no comb, no cursor arrows, no figure 7, no six points, interval [0, 1], no limits, no obstacles.
 */
export function defaultState(): AppState {
  const knots = defaultKnots();
  return {
    version: 1,
    mode: "segment",
    knots,
    chain: null,
    basis: defaultBasis(),
    view: fittedView(knots),
    t: 0.5,
    motion: false,
    play: defaultPlay(),
    comb: false,
    arrows: false,
    figure7: null,
    sixPoints: null,
    interval: [0, 1],
    limits: defaultLimits(),
    obstacles: [],
  };
}
