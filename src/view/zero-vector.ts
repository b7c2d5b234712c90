import type { Vec2 } from "../core/index";
import { handleAnchor, handlePosition } from "../model/handles";
import type { AppState, HandleId } from "../model/state";
import { toScreen, type Viewport } from "./viewport";

/** A vector handle closer than this (CSS px) to its anchor is drawn, hit and focused off its anchor, as a zero vector. */
export const ZERO_VECTOR_PX = 6;
/** How far (CSS px) from its anchor a zero vector's handle sits: v up-left, a down-left (position labels go up-right). */
export const ZERO_OFFSET_PX = 18;

/**
 * Where a handle is drawn and picked up: its own screen position, except that a vector handle
 * (v, a) within ZERO_VECTOR_PX of its anchor sits ZERO_OFFSET_PX off it in a fixed direction —
 * so a = 0 (q2 on q0) can still be grabbed; `zero` marks it (drawn with a dashed stub, no arrow).
 * Dragging it makes the vector pointer − anchor, so the state stays exact.
 */
export function drawnHandle(kind: "p" | "v" | "a", screen: Vec2, anchor: Vec2 | undefined): { screen: Vec2; zero: boolean } {
  if (kind === "p" || !anchor || !(Math.hypot(screen[0] - anchor[0], screen[1] - anchor[1]) < ZERO_VECTOR_PX)) return { screen, zero: false };
  const d = ZERO_OFFSET_PX * Math.SQRT1_2;
  return { screen: [anchor[0] - d, anchor[1] + (kind === "v" ? -d : d)], zero: true };
}

/** Where handle `id` of `state` is drawn and picked up in `vp` (see drawnHandle), with its arrow's origin (its anchor on screen; none for a position). */
export function handleOnScreen(state: AppState, id: HandleId, vp: Viewport): { screen: Vec2; zero: boolean; from: Vec2 | undefined } {
  const from = id.kind === "p" ? undefined : toScreen(vp, handleAnchor(state, id));
  return { ...drawnHandle(id.kind, toScreen(vp, handlePosition(state, id)), from), from };
}
