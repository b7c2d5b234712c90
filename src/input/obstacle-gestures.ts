import type { DragState, StepResult } from "./drag-machine";
import { endsGesture, movesOrLifts, type Effect, type InputEvent } from "./events";
import type { Vec2 } from "./types";

/**
 * The input machine's obstacle gestures (CSS px, like every position it sees):
 * - `drawing`: the rectangle from `start` to `end` follows the pointer; on release it is added.
 * - `moving-obstacle`: obstacle `index` follows the pointer from `last`.
 */
export type ObstacleGesture =
  | { readonly kind: "drawing"; readonly pointerId: number; readonly start: Vec2; readonly end: Vec2 }
  | { readonly kind: "moving-obstacle"; readonly pointerId: number; readonly index: number; readonly last: Vec2 };

type Down = Extract<InputEvent, { type: "down" }>;

/**
 * A press on empty canvas (no handle under it) that starts an obstacle gesture: drawing while the
 * tool is armed, else moving the obstacle under the pointer (which it selects); null otherwise.
 * No click distance: the gesture starts at the press.
 */
export function startObstacleGesture(ev: Down): StepResult | null {
  const capture: Effect = { type: "capture", pointerId: ev.pointerId };
  if (ev.tool === "obstacle") {
    return { state: { kind: "drawing", pointerId: ev.pointerId, start: ev.pos, end: ev.pos }, effects: [capture, { type: "obstacle-draft" }] };
  }
  if (ev.obstacle === undefined || ev.obstacle === null) return null;
  return {
    state: { kind: "moving-obstacle", pointerId: ev.pointerId, index: ev.obstacle, last: ev.pos },
    effects: [capture, { type: "obstacle-select", index: ev.obstacle }],
  };
}

/** One event of an obstacle gesture; only its own pointer drives it. Escape or cancel drops a drawing and ends a move where it is. */
export function stepObstacleGesture(s: ObstacleGesture, ev: InputEvent): StepResult {
  const release: Effect = { type: "release", pointerId: s.pointerId };
  if (endsGesture(ev, s.pointerId)) {
    const end: Effect = s.kind === "drawing" ? { type: "obstacle-draft" } : { type: "obstacle-moved", index: s.index };
    return { state: IDLE_STATE, effects: [end, release] };
  }
  if (!movesOrLifts(ev, s.pointerId)) return { state: s, effects: [] };
  if (s.kind === "drawing") {
    if (ev.type === "move") return { state: { ...s, end: ev.pos }, effects: [{ type: "obstacle-draft" }] };
    return { state: IDLE_STATE, effects: [{ type: "obstacle-drawn", from: s.start, to: ev.pos }, release] };
  }
  const dx = ev.pos[0] - s.last[0];
  const dy = ev.pos[1] - s.last[1];
  const effects: Effect[] = dx !== 0 || dy !== 0 ? [{ type: "obstacle-move", index: s.index, dx, dy }] : [];
  if (ev.type === "move") return { state: { ...s, last: ev.pos }, effects };
  effects.push({ type: "obstacle-moved", index: s.index }, release);
  return { state: IDLE_STATE, effects };
}

/** The rectangle being drawn (CSS px corners), or null when no obstacle is being drawn. */
export function obstacleDraft(state: DragState): { from: Vec2; to: Vec2 } | null {
  return state.kind === "drawing" ? { from: state.start, to: state.end } : null;
}

const IDLE_STATE: DragState = { kind: "idle" };
