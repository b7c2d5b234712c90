import type { Knot, Rect, Vec2 } from "../core/index";

/** Which curve the applet edits: one quintic segment (q0..q5) or a C² chain of segments. */
export type Mode = "segment" | "piecewise";

/** What the basis-function panel and the comparison overlay show. Toggling changes only display. */
export interface BasisState {
  /** The whole basis panel is shown. */
  visible: boolean;
  /** H0..H5 each shown (six booleans, the notes' order p0, v0, a0, a1, v1, p1). */
  quintic: boolean[];
  /** Overlay the cubic Hermite basis (H0³..H3³) and the cubic curve (same p, v) for comparison. */
  cubic: boolean;
  /**
   * Exercise 3: with an interval [t0, t1] ≠ [0, 1] (segment mode), plot the weights in t, h·H1,
   * h²·H2, h²·H3, h·H4 (h = t1 − t0; H0, H5 as they are), instead of H_i(τ). Display only.
   */
  scaled: boolean;
  /** Which derivative of the basis functions the plot shows: 0 H_i, 1 H_i′, 2 H_i″ (optional in a state read; default 0). */
  derivative: BasisDerivative;
  /**
   * Overlay the septic Hermite comparison (degree 7, C³: the quintic's six conditions plus the jerk
   * at both ends, knots' `j`, default 0): its basis H0⁷..H7⁷ in the plot, its curve on the canvas,
   * its |c′|, |c″|, |c‴| in the motion plots (optional in a state read; default false).
   */
  septic: boolean;
}

/** The basis plot's derivative order: H, H′ or H″. */
export type BasisDerivative = 0 | 1 | 2;

/** The world rectangle to show; the canvas fits it with equal scale on both axes, centred. */
export interface ViewState {
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}

/**
 * The applet's whole state as plain JSON (version 1). Everything on screen derives from it.
 * - segment mode: `knots` holds exactly two knots, at t = 0 and t = 1.
 * - piecewise mode: `knots` holds two or more knots with t strictly increasing.
 * `chain` keeps the piecewise chain while in segment mode, so switching modes loses nothing:
 * on switching back, its first segment is replaced by the (edited) segment.
 */
export interface AppState {
  version: 1;
  mode: Mode;
  knots: Knot[];
  chain: Knot[] | null;
  basis: BasisState;
  view: ViewState;
  /** The t cursor (global t), within [knots[0].t, knots[last].t]. */
  t: number;
  /** Piecewise mode: show the |c′|, |c″|, |c‴| plots along the chain. */
  motion: boolean;
  /** "Play": the time a run from start to end takes, and whether it repeats. */
  play: PlayState;
  /** Draw the curvature comb on the curve. Display only. */
  comb: boolean;
  /** Draw c′(t) and c″(t) as arrows at the cursor (also shown while playing or with the motion plots). Display only; optional in a state read (default false). */
  arrows: boolean;
  /** Figure 7's moving parabola: three control-point paths, or null when not shown. */
  figure7: Figure7State | null;
  /** Exercise 1's six points and times, or null. The curve is set from them by `loadSixPoints`. */
  sixPoints: SixPointsState | null;
  /**
   * Exercise 3: the segment's time interval [t0, t1] (t0 < t1, finite, |t| ≤ MAX_COORD, t1 − t0 ≥
   * MIN_INTERVAL). Display only: the stored knots stay at t = 0 and 1 (the unit data, v·h, a·h²);
   * `scaledData` gives the same curve's data w.r.t. t on [t0, t1]. Default [0, 1].
   */
  interval: [number, number];
  /** Optional motion limits (null = none; positive finite ≤ MAX_LIMIT when set). */
  limits: LimitsState;
  /** Rectangular obstacles, at most MAX_OBSTACLES, each finite with xmin < xmax, ymin < ymax. */
  obstacles: ObstacleState[];
}

/** Playback settings: `duration` seconds for t to run from start to end (MIN_DURATION..MAX_DURATION, default 4); `loop` repeats (default false). */
export interface PlayState {
  duration: number;
  loop: boolean;
}

/**
 * Figure 7: `paths[i]` is control point p_i's quintic Hermite path, two knots at t = 0 and 1;
 * exactly 3 paths. In segment mode the applet keeps `paths[1]` equal to `knots` (syncFigure7).
 */
export interface Figure7State {
  paths: [Knot, Knot][];
}

/** Exercise 1: six points (|coordinate| ≤ MAX_COORD) and their six strictly increasing times. */
export interface SixPointsState {
  points: Vec2[];
  times: number[];
}

/** Maximum speed |c′| (length per unit t) and acceleration |c″| (per unit t²); null = no limit. */
export interface LimitsState {
  speed: number | null;
  acceleration: number | null;
}

/** An obstacle: an axis-aligned rectangle in world units. */
export type ObstacleState = Rect;

/** Identifies one draggable handle: knot index and which of its three handles. */
export interface HandleId {
  knot: number;
  kind: "p" | "v" | "a";
  /**
   * Figure 7: a handle of control point p0(t)'s or p2(t)'s own path (`figure7.paths[path]`, knot 0
   * at t = 0, 1 at t = 1). Absent for the curve's own knots (p1(t)'s path in figure 7).
   */
  path?: 0 | 2;
}
