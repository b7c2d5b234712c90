// The input layer's public API: pure functions from plain events to what to do.
export type { Vec2 } from "./types";
export type { Cursor, Effect, InputEvent, PointerKind } from "./events";
export { HIT_RADIUS, hitCurve, hitTest, type CurveHit, type HitPoint } from "./hit-test";
export {
  CLICK_DISTANCE,
  IDLE,
  draggedHandle,
  step,
  type DragState,
  type PinchPointer,
  type StepResult,
} from "./drag-machine";
export { keyMove, keyStep, keyStepSize, snapToStep, type StepMods } from "./keyboard";
export { WHEEL_ZOOM_MAX, WHEEL_ZOOM_RATE, shouldZoom, wheelZoomFactor } from "./wheel";
export { nearestT, type NearestT } from "./nearest-t";
export { obstacleDraft, type ObstacleGesture } from "./obstacle-gestures";
export { CURSOR_HIT_RADIUS, scrubCursorT } from "./cursor-scrub";
export { doubleClickAction, type DoubleClickAction, type DoubleClickCurve } from "./double-click";
export { KEY_PAN_SHARE, KEY_ZOOM, viewKeyAction, type ViewKeyAction } from "./view-keys";
