import type { Knot, Vec2 } from "../core/index";
import { defaultState } from "./defaults";
import { loadSixPoints } from "./exercise-commands";
import { fittedView } from "./fit-view";
import type { AppState, ViewState } from "./state";

/** One-click example: a stable id (for links and tests), a short name and a one-line description. */
export interface Preset {
  id: string;
  name: string;
  description: string;
  /** A fresh, valid state (passes parseState) with the view fitted; shares nothing between calls. */
  state(): AppState;
}

const k = (t: number, p: Vec2, v: Vec2, a: Vec2): Knot => ({ t, p: [p[0], p[1]], v: [v[0], v[1]], a: [a[0], a[1]] });

/** The default state with a new segment (segment mode), the cursor in the middle and the view fitted. */
function segmentState(k0: Knot, k1: Knot): AppState {
  const knots = [k0, k1];
  return { ...defaultState(), knots, t: 0.5, view: fittedView(knots) };
}

/** Exercise 1's points, at t = 0, 0.2, …, 1. */
export const EXERCISE1_POINTS: readonly Vec2[] = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];

/** Figure 7: the three control points' paths (t = 0 → 1). The parabola opens down, then flips to open up. */
function figure7Paths(): [Knot, Knot][] {
  return [
    // End accelerations are non-zero so that no vector handle sits on its position (unreachable by pointer).
    [k(0, [0, 0], [4, 2], [0, -4]), k(1, [4, 1], [4, -1], [0, 2])],
    [k(0, [1.5, 3], [3, 0], [0, -6]), k(1, [5.5, -2], [3, 0], [0, 6])],
    [k(0, [3, 0], [4, -2], [0, 4]), k(1, [7, 1], [4, 1], [0, -2])],
  ];
}

/** The smallest view holding every path's fitted view. */
function unionView(views: readonly ViewState[]): ViewState {
  return {
    xmin: Math.min(...views.map((v) => v.xmin)),
    xmax: Math.max(...views.map((v) => v.xmax)),
    ymin: Math.min(...views.map((v) => v.ymin)),
    ymax: Math.max(...views.map((v) => v.ymax)),
  };
}

/**
 * A figure-eight chain (9 knots at t = 0..8) sampled exactly from the Lissajous curve
 * x = 2 sin θ, y = sin 2θ with θ = πt/4 (so v and a are its true derivatives w.r.t. t).
 */
function figure8Knots(): Knot[] {
  const w = Math.PI / 4;
  return Array.from({ length: 9 }, (_, i) => {
    const th = i * w;
    const r = (x: number): number => (Math.abs(x) < 1e-12 ? 0 : x);
    return k(
      i,
      [r(2 * Math.sin(th)), r(Math.sin(2 * th))],
      [r(2 * Math.cos(th) * w), r(2 * Math.cos(2 * th) * w)],
      [r(-2 * Math.sin(th) * w * w), r(-4 * Math.sin(2 * th) * w * w)],
    );
  });
}

/**
 * The one-click examples, in menu order:
 * - default: the notes' figure-6-style segment (the applet's start).
 * - exercise-1: the quintic through the six points of exercise 1 (sixPoints set and loaded).
 * - exercise-5: exercise 5's data with a0 = [0, 0], ready for "shortest a0".
 * - figure-7: the moving parabola (figure7 set; the segment shown is the middle control point's path).
 * - figure-8: a C² piecewise figure-eight chain.
 * - loop, cusp (a genuine cusp: c′(1/2) = 0 by mirror symmetry), straight (collinear data, the
 *   curve stays on its chord), s-curve: shapes worth seeing.
 * - obstacle-course: a segment, one obstacle in its way and speed/acceleration limits (the
 *   "avoid an obstacle within the limits" challenge).
 */
export const PRESETS: readonly Preset[] = Object.freeze<Preset[]>([
  {
    id: "default",
    name: "Default segment",
    description: "The notes' figure 6: one quintic segment with its six handles q0..q5.",
    state: () => defaultState(),
  },
  {
    id: "exercise-1",
    name: "Exercise 1: through six points",
    description: "The quintic through [1,0], [2,0], [2,2], [3,1], [3,2], [4,1] at t = 0, 0.2, …, 1.",
    state: () =>
      loadSixPoints({ ...defaultState(), sixPoints: { points: EXERCISE1_POINTS.map((p) => [p[0], p[1]] as const), times: [0, 0.2, 0.4, 0.6, 0.8, 1] } }),
  },
  {
    id: "exercise-5",
    name: "Exercise 5: shortest path",
    description: "c(0) = [1,0], c′(0) = [1,1], c(1) = [2,2], c′(1) = [1,−1], c″(1) = 0; find the a0 that makes it shortest.",
    state: () => segmentState(k(0, [1, 0], [1, 1], [0, 0]), k(1, [2, 2], [1, -1], [0, 0])),
  },
  {
    id: "figure-7",
    name: "Figure 7: moving parabola",
    description: "A parabola whose three control points each follow a quintic Hermite path: q0..q5 shape the middle one's, p0(0)…p2″(1) the others'. Press Play.",
    state: () => {
      const paths = figure7Paths();
      const knots = [paths[1][0], paths[1][1]].map((q) => k(q.t, q.p, q.v, q.a));
      return { ...defaultState(), knots, t: 0, figure7: { paths }, view: unionView(paths.map((p) => fittedView(p))) };
    },
  },
  {
    id: "figure-8",
    name: "Piecewise figure eight",
    description: "A C² chain of eight quintic segments tracing a figure eight.",
    state: () => {
      const knots = figure8Knots();
      return { ...defaultState(), mode: "piecewise" as const, knots, chain: null, t: 0, view: fittedView(knots) };
    },
  },
  {
    id: "loop",
    name: "Loop",
    description: "Steep end velocities that cross: the curve loops and crosses itself.",
    state: () => segmentState(k(0, [0, 0], [8, 8], [0, 0]), k(1, [1, 0], [8, -8], [0, 0])),
  },
  {
    id: "cusp",
    name: "Cusp",
    description: "Mirror-symmetric data chosen so that c′(1/2) = 0: the curve stops and turns back at a sharp cusp.",
    state: () => segmentState(k(0, [0, 0], [3, 4], [18, 0]), k(1, [2, 0], [3, -4], [-18, 0])),
  },
  {
    id: "straight",
    name: "Straight line",
    description: "Positions, velocities and accelerations all along one line: the curve stays on it (speeding up, then slowing).",
    state: () => segmentState(k(0, [0, 0], [2, 1], [4, 2]), k(1, [4, 2], [2, 1], [-4, -2])),
  },
  {
    id: "s-curve",
    name: "S-curve",
    description: "Leaves and arrives horizontally at different heights: an S.",
    state: () => segmentState(k(0, [0, 0], [6, 0], [0, 0]), k(1, [3, 2], [6, 0], [0, 0])),
  },
  {
    id: "obstacle-course",
    name: "Obstacle course",
    description: "An obstacle in the way and limits on speed and acceleration: reshape the curve to avoid it within the limits.",
    state: () => ({
      ...segmentState(k(0, [0, 0], [4, 0], [0, 0]), k(1, [4, 0], [4, 0], [0, 0])),
      obstacles: [{ xmin: 1.5, ymin: -0.5, xmax: 2.5, ymax: 0.5 }],
      limits: { speed: 8, acceleration: 40 },
    }),
  },
]);

/** The preset with this id, or undefined. */
export function presetById(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
