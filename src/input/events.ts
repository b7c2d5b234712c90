import type { HandleId } from "../model/state";
import type { Vec2 } from "./types";

/** The pointer kinds of the Pointer Events spec (`PointerEvent.pointerType`). */
export type PointerKind = "mouse" | "touch" | "pen";

/** A CSS cursor the canvas should show. */
export type Cursor = "grab" | "grabbing" | "default" | "move";

/**
 * A pointer or key event as a plain object, built by the element from the DOM event.
 * Positions are CSS px relative to the canvas. `hit` is the handle under the pointer
 * (null on empty space, or when the applet is readonly); `handleScreen` is that handle's centre
 * at pickup (null when `hit` is null).
 * - `down`: pointerdown. `locked`: the handle hit is locked (the press holds still: no drag, no
 *   pan). `obstacle`: the obstacle under the pointer (index, or null; none when readonly).
 *   `tool`: "obstacle" while Draw obstacle is armed (a press on empty canvas draws one).
 *   `cursor`: the press is on the t cursor's marker (and on no handle): dragging it moves t.
 * - `hover`: pointermove with no button pressed; `cursor`: over the t cursor's marker.
 * - `move`/`up`/`cancel`: pointermove with a button, pointerup, pointercancel.
 * - `dblclick`: a double click at `pos`; `hit` is the handle under it, locked or not (a double click on any handle does nothing).
 * - `escape`: the Escape key while the applet has focus.
 */
export type InputEvent =
  | {
      type: "down";
      pointerId: number;
      pos: Vec2;
      button: number;
      pointerType: PointerKind;
      hit: HandleId | null;
      handleScreen: Vec2 | null;
      locked?: boolean;
      obstacle?: number | null;
      tool?: "obstacle" | null;
      cursor?: boolean;
    }
  | { type: "hover"; pos: Vec2; hit: HandleId | null; cursor?: boolean }
  | { type: "dblclick"; pos: Vec2; hit: HandleId | null }
  | { type: "move"; pointerId: number; pos: Vec2 }
  | { type: "up"; pointerId: number; pos: Vec2 }
  | { type: "cancel"; pointerId: number }
  | { type: "escape" };

/**
 * What the element should do, in order. Positions and deltas are CSS px.
 * - `capture`/`release`: set/release pointer capture on the canvas.
 * - `drag-start`: mark history (the state to restore on `drag-cancel`).
 * - `drag`: put handle `id` at `handleScreen` (pickup position + total pointer delta).
 * - `drag-end`: commit the drag (one undo step, a `change` event).
 * - `drag-cancel`: restore the state from drag start.
 * - `pan`: move the view so content follows the pointer by (dx, dy) since the last pan.
 * - `pinch`: zoom by `factor` (> 1 in) about `center`, incremental since the last pinch.
 * - `click`: a press and release that never moved beyond the click distance.
 * - `cursor`: set the canvas cursor.
 * - `obstacle-select`: select obstacle `index` (null: none).
 * - `obstacle-draft`: the rectangle being drawn changed (read it with obstacleDraft).
 * - `obstacle-drawn`: add the rectangle spanned by `from` and `to` (disarms the tool).
 * - `obstacle-move`: move obstacle `index` by (dx, dy) CSS px since the last move (an `input`).
 * - `obstacle-moved`: the move of obstacle `index` ends (a `change`).
 * - `double-click`: split the segment under `pos`, or append a knot there (piecewise mode).
 * - `scrub-start`, `scrub`, `scrub-end`, `scrub-cancel`: the t cursor's marker is dragged: t
 *   follows the curve point nearest `pos` (an `input`); the end commits it (a `change`, no undo
 *   step); Escape puts t back where the drag began.
 */
export type Effect =
  | { type: "capture"; pointerId: number }
  | { type: "release"; pointerId: number }
  | { type: "drag-start"; id: HandleId }
  | { type: "drag"; id: HandleId; handleScreen: Vec2 }
  | { type: "drag-end"; id: HandleId }
  | { type: "drag-cancel"; id: HandleId }
  | { type: "pan"; dx: number; dy: number }
  | { type: "pinch"; factor: number; center: Vec2 }
  | { type: "click"; pos: Vec2; hit: HandleId | null }
  | { type: "cursor"; cursor: Cursor }
  | { type: "obstacle-select"; index: number | null }
  | { type: "obstacle-draft" }
  | { type: "obstacle-drawn"; from: Vec2; to: Vec2 }
  | { type: "obstacle-move"; index: number; dx: number; dy: number }
  | { type: "obstacle-moved"; index: number }
  | { type: "double-click"; pos: Vec2 }
  | { type: "scrub-start" }
  | { type: "scrub"; pos: Vec2 }
  | { type: "scrub-end" }
  | { type: "scrub-cancel" };

/** Whether `ev` ends the gesture of pointer `pointerId` as cancelled: Escape, or a cancel of that pointer. */
export function endsGesture(ev: InputEvent, pointerId: number): boolean {
  return ev.type === "escape" || (ev.type === "cancel" && ev.pointerId === pointerId);
}

/** Whether `ev` is a move or release of pointer `pointerId` (the only events that drive its gesture on). */
export function movesOrLifts(ev: InputEvent, pointerId: number): ev is Extract<InputEvent, { type: "move" | "up" }> {
  return (ev.type === "move" || ev.type === "up") && ev.pointerId === pointerId;
}
