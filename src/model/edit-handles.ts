import { sub, type Knot, type Vec2 } from "../core/index";
import { handleKnot } from "./handles";
import { clampVec } from "./knot-ops";
import { setFigure7Value, syncFigure7 } from "./motion-commands";
import type { AppState, HandleId } from "./state";

/**
 * Sets one of knot `index`'s vectors: "p" its position, "v" its velocity, "a" its acceleration,
 * "j" its jerk (the septic comparison's; v, a, j w.r.t. global t). Coordinates are clamped to ±MAX_COORD; a NaN coordinate keeps the old
 * value. An index outside the knots returns `state` itself. The chain (segment mode) is untouched;
 * figure 7's middle path follows the segment (syncFigure7).
 */
export function setKnotValue(state: AppState, index: number, field: "p" | "v" | "a" | "j", value: Vec2): AppState {
  const old = state.knots[index];
  if (!Number.isInteger(index) || old === undefined) return state;
  const knot: Knot = { ...old, [field]: clampVec(value, old[field] ?? [0, 0]) };
  const knots = state.knots.slice();
  knots[index] = knot;
  return syncFigure7({ ...state, knots });
}

/**
 * Moves handle `id` to world point `pos`. A position handle moves p and keeps v and a, so its
 * vector handles travel with it; a velocity or acceleration handle sets v = pos − p or a = pos − p.
 * A figure-7 path handle (`id.path`) edits that path the same way.
 */
export function moveHandle(state: AppState, id: HandleId, pos: Vec2, round: (v: Vec2) => Vec2 = (v) => v): AppState {
  const knot = handleKnot(state, id);
  if (knot === undefined) return state;
  const value = round(id.kind === "p" ? pos : sub(pos, knot.p));
  return id.path === undefined ? setKnotValue(state, id.knot, id.kind, value) : setFigure7Value(state, id.path, id.knot, id.kind, value);
}

/** Places handle `id` at world point `pos` (typed coordinates, keyboard); same rules as moveHandle. */
export function setHandlePosition(state: AppState, id: HandleId, pos: Vec2): AppState {
  return moveHandle(state, id, pos);
}
