import type { Vec2 } from "../core/index";
import { moveHandle } from "./edit-handles";
import { handleKnot } from "./handles";
import type { AppState, HandleId } from "./state";

/** What may move: nothing when readonly, and no locked handle (the `locked` attribute). */
export interface MoveRules {
  readonly readonly: boolean;
  isLocked(id: HandleId): boolean;
}

/** Whether handle `id` may be moved under `rules` (it exists, the applet isn't readonly, it isn't locked). */
export function canMove(state: AppState, id: HandleId, rules: MoveRules): boolean {
  return !rules.readonly && !rules.isLocked(id) && handleKnot(state, id) !== undefined;
}

/**
 * The one move-and-constrain path for pointer and keys (Mafs' useMovable: pickup + total movement
 * → constrain → commit): handle `id` put at world point `target`, or null when `rules` hold it
 * still — so locking is one rule wherever a move comes from. `round` (a drag's pixel rounding)
 * applies to the value stored (the position, or the vector target − anchor).
 */
export function constrainedMove(state: AppState, id: HandleId, target: Vec2, rules: MoveRules, round?: (v: Vec2) => Vec2): AppState | null {
  return canMove(state, id, rules) ? moveHandle(state, id, target, round) : null;
}
