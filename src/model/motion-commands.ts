import { QuinticSpline, sameKnot, type Knot, type Vec2 } from "../core/index";
import { clampVec } from "./knot-ops";
import { MAX_COORD, MAX_DURATION, MAX_OBSTACLES, MIN_DURATION } from "./limits";
import { checkLimit, parseFigure7, parseObstacle } from "./parse-extras";
import { err, ok, type Result } from "./result";
import type { AppState, Figure7State, LimitsState, ObstacleState, PlayState } from "./state";

/**
 * Changes the playback settings: `duration` (seconds) is clamped into [MIN_DURATION,
 * MAX_DURATION] = [0.5, 120] (NaN keeps the old value); `loop` as given. Missing fields keep theirs.
 */
export function setPlay(state: AppState, partial: Partial<PlayState>): AppState {
  let duration = state.play.duration;
  if (partial.duration !== undefined && !Number.isNaN(partial.duration)) {
    duration = Math.min(MAX_DURATION, Math.max(MIN_DURATION, partial.duration));
  }
  return { ...state, play: { duration, loop: partial.loop ?? state.play.loop } };
}

/** Shows or hides the curvature comb. Display only. */
export function setComb(state: AppState, comb: boolean): AppState {
  return { ...state, comb };
}

/**
 * Sets the motion limits: each of `speed`, `acceleration` that is given must be null (no limit)
 * or a positive finite number ≤ MAX_LIMIT (1e12); missing fields keep their value. Errors name
 * the field: `limits.speed: must be positive (or null for no limit), got -1`.
 */
export function setLimits(state: AppState, partial: Partial<LimitsState>): Result<AppState> {
  const out = { ...state.limits };
  for (const key of ["speed", "acceleration"] as const) {
    if (partial[key] === undefined) continue;
    const r = checkLimit(partial[key], `limits.${key}`);
    if (!r.ok) return r;
    out[key] = r.value;
  }
  return ok({ ...state, limits: out });
}

/**
 * Sets (or with null removes) figure 7's three control-point paths, validated as parseState does
 * (exactly 3 paths of two knots at t = 0 and 1, finite, |x| ≤ MAX_COORD); fresh copies are stored.
 */
export function setFigure7(state: AppState, figure7: Figure7State | null): Result<AppState> {
  const r = parseFigure7(figure7);
  return r.ok ? ok({ ...state, figure7: r.value }) : r;
}

/**
 * Sets one vector of figure 7's path `path` (0..2), knot `knot` (0 at t = 0, 1 at t = 1):
 * "p", "v" or "a", clamped to ±MAX_COORD (NaN coordinates keep the old value). Without figure 7
 * or for an invalid index returns `state` itself.
 */
export function setFigure7Value(state: AppState, path: number, knot: number, field: "p" | "v" | "a", value: Vec2): AppState {
  const f = state.figure7;
  if (f === null || !Number.isInteger(path) || path < 0 || path > 2 || (knot !== 0 && knot !== 1)) return state;
  if (field !== "p" && field !== "v" && field !== "a") return state;
  const paths = f.paths.slice();
  const pair = paths[path].slice() as typeof paths[number];
  pair[knot] = { ...pair[knot], [field]: clampVec(value, pair[knot][field]) };
  paths[path] = pair;
  return { ...state, figure7: { paths } };
}

/** Figure 7's three paths as splines (t ∈ [0, 1]) for `parabolaAt`, or null without figure 7. */
export function figure7Splines(state: AppState): QuinticSpline[] | null {
  return state.figure7 === null ? null : state.figure7.paths.map((p) => new QuinticSpline(p));
}

/** The rectangle with min/max put in order, or an error naming the field (finite, ≤ MAX_COORD, non-degenerate). */
function normalizedRect(rect: ObstacleState, path: string): Result<ObstacleState> {
  const { xmin, ymin, xmax, ymax } = rect ?? ({} as ObstacleState);
  const swap = (a: number, b: number): [number, number] => (a > b ? [b, a] : [a, b]);
  const [x0, x1] = typeof xmin === "number" && typeof xmax === "number" ? swap(xmin, xmax) : [xmin, xmax];
  const [y0, y1] = typeof ymin === "number" && typeof ymax === "number" ? swap(ymin, ymax) : [ymin, ymax];
  return parseObstacle({ xmin: x0, ymin: y0, xmax: x1, ymax: y1 }, path);
}

/**
 * Adds an obstacle rectangle (world units). Min and max may come in either order (they are
 * sorted); the rectangle must be finite, within ±MAX_COORD and of non-zero width and height, and
 * at most MAX_OBSTACLES (100) obstacles fit. Errors name the field: `obstacle.xmax: …`.
 */
export function addObstacle(state: AppState, rect: ObstacleState): Result<AppState> {
  if (state.obstacles.length >= MAX_OBSTACLES) return err(`obstacles: at most ${MAX_OBSTACLES} obstacles`);
  const r = normalizedRect(rect, "obstacle");
  return r.ok ? ok({ ...state, obstacles: [...state.obstacles, r.value] }) : r;
}

/**
 * Moves obstacle `index` by (dx, dy) world units, the shift cut so that the rectangle stays within
 * ±MAX_COORD (its size never changes). An invalid index or a NaN/infinite shift returns `state`.
 */
export function moveObstacle(state: AppState, index: number, dx: number, dy: number): AppState {
  const o = state.obstacles[index];
  if (!Number.isInteger(index) || o === undefined || !Number.isFinite(dx) || !Number.isFinite(dy)) return state;
  const cx = Math.min(MAX_COORD - o.xmax, Math.max(-MAX_COORD - o.xmin, dx));
  const cy = Math.min(MAX_COORD - o.ymax, Math.max(-MAX_COORD - o.ymin, dy));
  const obstacles = state.obstacles.slice();
  obstacles[index] = { xmin: o.xmin + cx + 0, ymin: o.ymin + cy + 0, xmax: o.xmax + cx + 0, ymax: o.ymax + cy + 0 };
  return { ...state, obstacles };
}

/**
 * Replaces obstacle `index` by `rect` (as in addObstacle: sorted min/max, finite, non-degenerate).
 * Errors for an invalid index (`obstacles[7]: no such obstacle`) or rectangle (`obstacles[0].xmax: …`).
 */
export function resizeObstacle(state: AppState, index: number, rect: ObstacleState): Result<AppState> {
  if (!Number.isInteger(index) || state.obstacles[index] === undefined) return err(`obstacles[${index}]: no such obstacle`);
  const r = normalizedRect(rect, `obstacles[${index}]`);
  if (!r.ok) return r;
  const obstacles = state.obstacles.slice();
  obstacles[index] = r.value;
  return ok({ ...state, obstacles });
}

/** Removes obstacle `index`; an invalid index returns `state` itself. */
export function removeObstacle(state: AppState, index: number): AppState {
  if (!Number.isInteger(index) || state.obstacles[index] === undefined) return state;
  return { ...state, obstacles: state.obstacles.filter((_, i) => i !== index) };
}

/**
 * Figure 7's middle control point p1(t) follows the curve itself: in segment mode `paths[1]` is
 * kept equal to the segment's knots, so dragging q0..q5 moves that control point's path. Returns
 * `state` itself when there is nothing to change: no figure 7, piecewise mode, already equal, or
 * knots not at t = 0 and 1 (segment mode always stores them there; a path must be on [0, 1]).
 */
export function syncFigure7(state: AppState): AppState {
  const f = state.figure7;
  if (f === null || state.mode !== "segment" || state.knots.length !== 2) return state;
  const [k0, k1] = state.knots;
  if (k0.t !== 0 || k1.t !== 1) return state;
  const [m0, m1] = f.paths[1];
  if (sameKnot(k0, m0) && sameKnot(k1, m1)) return state;
  const paths = f.paths.slice();
  paths[1] = [k0, k1];
  return { ...state, figure7: { paths } };
}

/** The topmost obstacle containing world point `p` (edges included), or null. */
export function obstacleAt(state: AppState, p: Vec2): number | null {
  for (let i = state.obstacles.length - 1; i >= 0; i--) {
    const r = state.obstacles[i];
    if (p[0] >= r.xmin && p[0] <= r.xmax && p[1] >= r.ymin && p[1] <= r.ymax) return i;
  }
  return null;
}

/**
 * A state opened from outside — setState, a followed link, an imported file — as the applet
 * shows it: figure 7's middle path follows the segment (syncFigure7). Parsing itself returns
 * exactly what it read.
 */
export function openState(state: AppState): AppState {
  return syncFigure7(state);
}
