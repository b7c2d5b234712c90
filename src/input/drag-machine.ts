import type { HandleId } from "../model/state";
import { endsGesture, movesOrLifts, type Cursor, type Effect, type InputEvent, type PointerKind } from "./events";
import type { Vec2 } from "./types";
import { startObstacleGesture, stepObstacleGesture, type ObstacleGesture } from "./obstacle-gestures";

/** Movement (CSS px, exclusive) beyond which a press becomes a drag or pan instead of a click. */
export const CLICK_DISTANCE: Readonly<Record<PointerKind, number>> = { mouse: 3, pen: 3, touch: 6 };

/** One touch pointer of a pinch and its last position. */
export interface PinchPointer {
  readonly pointerId: number;
  readonly pos: Vec2;
}

/**
 * The pointer gesture in progress (tldraw-style explicit states):
 * - `idle`: no button down (or the gesture was ended by Escape; its pointer is then ignored).
 * - `pointing`: pressed, not yet moved beyond the click distance; `hit` is the handle or null;
 *   `cursor`: the press is on the t cursor's marker.
 * - `dragging`: a handle follows the pointer: handleStart + (pointer − start).
 * - `scrubbing`: the t cursor's marker follows the pointer along the curve (mouse, pen or touch).
 * - `panning`: the view follows the pointer (a mouse or pen on empty space, or the finger left
 *   of a pinch: one finger alone scrolls the page); `last` is where the last pan left off.
 * - `pinching`: two touch pointers that went down on empty space zoom (and pan) the view.
 * - `drawing`: Draw obstacle is armed and the press began on empty canvas: the rectangle from
 *   `start` to `end` follows the pointer (see obstacle-gestures.ts).
 * - `moving-obstacle`: the press began inside obstacle `index`, which follows the pointer.
 */
export type DragState =
  | { readonly kind: "idle" }
  | {
      readonly kind: "pointing";
      readonly pointerId: number;
      readonly pointerType: PointerKind;
      readonly start: Vec2;
      readonly hit: HandleId | null;
      readonly handleStart: Vec2;
      readonly cursor?: boolean;
    }
  | {
      readonly kind: "dragging";
      readonly pointerId: number;
      readonly id: HandleId;
      readonly start: Vec2;
      readonly handleStart: Vec2;
      readonly last: Vec2;
    }
  | { readonly kind: "scrubbing"; readonly pointerId: number; readonly last: Vec2 }
  | { readonly kind: "panning"; readonly pointerId: number; readonly pointerType: PointerKind; readonly last: Vec2 }
  | { readonly kind: "pinching"; readonly a: PinchPointer; readonly b: PinchPointer }
  | ObstacleGesture;

/** The machine's starting state. */
export const IDLE: DragState = { kind: "idle" };

/** The result of one step: the next state and the effects to run, in order. */
export interface StepResult {
  readonly state: DragState;
  readonly effects: Effect[];
}

/** The handle being dragged, or null: lets the view highlight it. */
export function draggedHandle(state: DragState): HandleId | null {
  return state.kind === "dragging" ? state.id : null;
}

/**
 * Advances the gesture machine by one event. Pure: same state and event, same result.
 * Only the pointer that started a gesture drives it; other pointers are ignored, except a
 * second touch pointer while the first touch is pointing or panning on empty space, which
 * starts a pinch (wherever the second finger lands: a pinch never grabs a handle).
 * Non-primary mouse/pen buttons (button ≠ 0) are ignored.
 */
export function step(state: DragState, ev: InputEvent): StepResult {
  switch (state.kind) {
    case "idle":
      return stepIdle(ev);
    case "pointing":
      return stepPointing(state, ev);
    case "dragging":
      return stepDragging(state, ev);
    case "scrubbing":
      return stepScrubbing(state, ev);
    case "panning":
      return stepPanning(state, ev);
    case "pinching":
      return stepPinching(state, ev);
    default:
      return stepObstacleGesture(state, ev);
  }
}

/** No change: the same state, no effects. */
const same = (state: DragState): StepResult => ({ state, effects: [] });

function stepIdle(ev: InputEvent): StepResult {
  if (ev.type === "hover") {
    return { state: IDLE, effects: [{ type: "cursor", cursor: ev.hit || ev.cursor ? "grab" : "default" }] };
  }
  if (ev.type === "dblclick") return { state: IDLE, effects: ev.hit ? [] : [{ type: "double-click", pos: ev.pos }] };
  // A locked handle holds still: pressing it does nothing, not even a pan.
  if (ev.type !== "down" || ev.button !== 0 || ev.locked) return same(IDLE);
  const obstacle = ev.hit || ev.cursor ? null : startObstacleGesture(ev);
  if (obstacle) return obstacle;
  const state: DragState = {
    kind: "pointing",
    pointerId: ev.pointerId,
    pointerType: ev.pointerType,
    start: ev.pos,
    hit: ev.hit,
    handleStart: ev.handleScreen ?? ev.pos,
    ...(ev.cursor && !ev.hit ? { cursor: true } : {}),
  };
  const effects: Effect[] = [{ type: "capture", pointerId: ev.pointerId }];
  if (ev.hit || state.cursor) effects.push({ type: "cursor", cursor: "grabbing" });
  // A press on empty canvas outside every obstacle deselects the selected one.
  else if (ev.obstacle === null) effects.push({ type: "obstacle-select", index: null });
  return { state, effects };
}

type Pointing = Extract<DragState, { kind: "pointing" }>;
type Dragging = Extract<DragState, { kind: "dragging" }>;
type Panning = Extract<DragState, { kind: "panning" }>;
type Scrubbing = Extract<DragState, { kind: "scrubbing" }>;
type Pinching = Extract<DragState, { kind: "pinching" }>;

function stepPointing(s: Pointing, ev: InputEvent): StepResult {
  if (ev.type === "down") return s.hit === null ? maybePinch(s, s.start, ev) : same(s);
  if (endsGesture(ev, s.pointerId)) return toIdle([s.pointerId]);
  if (!movesOrLifts(ev, s.pointerId)) return same(s);
  if (ev.type === "up") return toIdle([s.pointerId], s.hit || s.cursor ? "grab" : "default", [{ type: "click", pos: s.start, hit: s.hit }]);
  const dx = ev.pos[0] - s.start[0];
  const dy = ev.pos[1] - s.start[1];
  const limit = CLICK_DISTANCE[s.pointerType];
  if (dx * dx + dy * dy <= limit * limit) return same(s);
  if (s.cursor) {
    return { state: { kind: "scrubbing", pointerId: s.pointerId, last: ev.pos }, effects: [{ type: "scrub-start" }, { type: "scrub", pos: ev.pos }] };
  }
  if (s.hit === null) {
    // One finger on empty space leaves the page to scroll (touch-action lets it); two fingers pan.
    if (s.pointerType === "touch") return { state: { ...s, start: ev.pos, handleStart: ev.pos }, effects: [] };
    return {
      state: { kind: "panning", pointerId: s.pointerId, pointerType: s.pointerType, last: ev.pos },
      effects: [{ type: "cursor", cursor: "move" }, { type: "pan", dx, dy }],
    };
  }
  const dragging: Dragging = {
    kind: "dragging",
    pointerId: s.pointerId,
    id: s.hit,
    start: s.start,
    handleStart: s.handleStart,
    last: ev.pos,
  };
  return {
    state: dragging,
    effects: [{ type: "drag-start", id: s.hit }, dragEffect(dragging, ev.pos)],
  };
}

function dragEffect(s: Dragging, pos: Vec2): Effect {
  return {
    type: "drag",
    id: s.id,
    handleScreen: [s.handleStart[0] + (pos[0] - s.start[0]), s.handleStart[1] + (pos[1] - s.start[1])],
  };
}

function stepDragging(s: Dragging, ev: InputEvent): StepResult {
  if (endsGesture(ev, s.pointerId)) return toIdle([s.pointerId], "default", [{ type: "drag-cancel", id: s.id }]);
  if (!movesOrLifts(ev, s.pointerId)) return same(s);
  const moved = ev.pos[0] !== s.last[0] || ev.pos[1] !== s.last[1];
  if (ev.type === "move") {
    return moved ? { state: { ...s, last: ev.pos }, effects: [dragEffect(s, ev.pos)] } : same(s);
  }
  const effects: Effect[] = moved ? [dragEffect(s, ev.pos)] : [];
  effects.push({ type: "drag-end", id: s.id });
  return toIdle([s.pointerId], "grab", effects);
}

function stepScrubbing(s: Scrubbing, ev: InputEvent): StepResult {
  if (endsGesture(ev, s.pointerId)) return toIdle([s.pointerId], "default", [{ type: "scrub-cancel" }]);
  if (!movesOrLifts(ev, s.pointerId)) return same(s);
  const moved = ev.pos[0] !== s.last[0] || ev.pos[1] !== s.last[1];
  const effects: Effect[] = moved ? [{ type: "scrub", pos: ev.pos }] : [];
  if (ev.type === "move") return { state: { ...s, last: ev.pos }, effects };
  return toIdle([s.pointerId], "grab", [...effects, { type: "scrub-end" }]);
}

function stepPanning(s: Panning, ev: InputEvent): StepResult {
  if (ev.type === "down") return maybePinch(s, s.last, ev);
  if (endsGesture(ev, s.pointerId)) return toIdle([s.pointerId]);
  if (!movesOrLifts(ev, s.pointerId)) return same(s);
  const dx = ev.pos[0] - s.last[0];
  const dy = ev.pos[1] - s.last[1];
  const effects: Effect[] = dx !== 0 || dy !== 0 ? [{ type: "pan", dx, dy }] : [];
  if (ev.type === "move") return { state: { ...s, last: ev.pos }, effects };
  return toIdle([s.pointerId], "default", effects);
}

/** A second touch pointer joins a first touch pointer (at `firstPos`) on empty space. */
function maybePinch(s: Pointing | Panning, firstPos: Vec2, ev: Extract<InputEvent, { type: "down" }>): StepResult {
  if (s.pointerType !== "touch" || ev.pointerType !== "touch" || ev.pointerId === s.pointerId) return same(s);
  return {
    state: { kind: "pinching", a: { pointerId: s.pointerId, pos: firstPos }, b: { pointerId: ev.pointerId, pos: ev.pos } },
    effects: [{ type: "capture", pointerId: ev.pointerId }],
  };
}

/** Below this finger separation (CSS px) a distance ratio is meaningless; no pinch is emitted. */
const MIN_PINCH_DISTANCE = 1;

function stepPinching(s: Pinching, ev: InputEvent): StepResult {
  if (ev.type === "escape") return toIdle([s.a.pointerId, s.b.pointerId]);
  if (ev.type === "up" || ev.type === "cancel") {
    // The remaining finger carries on panning from where it is.
    const rest = ev.pointerId === s.a.pointerId ? s.b : ev.pointerId === s.b.pointerId ? s.a : null;
    if (rest === null) return same(s);
    return {
      state: { kind: "panning", pointerId: rest.pointerId, pointerType: "touch", last: rest.pos },
      effects: [{ type: "release", pointerId: ev.pointerId }],
    };
  }
  if (ev.type !== "move") return same(s);
  const isA = ev.pointerId === s.a.pointerId;
  if (!isA && ev.pointerId !== s.b.pointerId) return same(s);
  const a = isA ? { pointerId: s.a.pointerId, pos: ev.pos } : s.a;
  const b = isA ? s.b : { pointerId: s.b.pointerId, pos: ev.pos };
  const oldCenter = mid(s.a.pos, s.b.pos);
  const center = mid(a.pos, b.pos);
  const effects: Effect[] = [];
  const dx = center[0] - oldCenter[0];
  const dy = center[1] - oldCenter[1];
  if (dx !== 0 || dy !== 0) effects.push({ type: "pan", dx, dy });
  const d0 = dist(s.a.pos, s.b.pos);
  const d1 = dist(a.pos, b.pos);
  if (d0 >= MIN_PINCH_DISTANCE && d1 >= MIN_PINCH_DISTANCE && d0 !== d1) {
    effects.push({ type: "pinch", factor: d1 / d0, center });
  }
  return { state: { kind: "pinching", a, b }, effects };
}

/** Back to idle: the effects `first`, then `pointerIds` released and the cursor set to `cursor`. */
function toIdle(pointerIds: number[], cursor: Cursor = "default", first: Effect[] = []): StepResult {
  const effects: Effect[] = [...first, ...pointerIds.map((pointerId): Effect => ({ type: "release", pointerId }))];
  effects.push({ type: "cursor", cursor });
  return { state: IDLE, effects };
}

function mid(p: Vec2, q: Vec2): Vec2 {
  return [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2];
}

function dist(p: Vec2, q: Vec2): number {
  return Math.hypot(q[0] - p[0], q[1] - p[1]);
}
