import { sameHandle } from "../model/handles";
import type { HandleId } from "../model/state";

/**
 * What the pointer and focus single out on the canvas, as one immutable value: the handle
 * hovered, focused (its button has keyboard focus) and dragged, and the dense chain's detail
 * knot — the knot last pointed at, focused or dragged, whose vector handles stay shown when a
 * long chain shows only positions (−1 for none). Changed only through the functions below.
 */
export interface StageUi {
  readonly hovered: HandleId | null;
  readonly focused: HandleId | null;
  readonly dragged: HandleId | null;
  readonly detailKnot: number;
}

/** Nothing hovered, focused or dragged. */
export const NO_STAGE_UI: StageUi = { hovered: null, focused: null, dragged: null, detailKnot: -1 };

/** The detail knot after `id` is pointed at, focused or dragged: a knot's own handles make it the detail knot; figure 7's paths don't. */
function detailAfter(ui: StageUi, id: HandleId | null): number {
  return id && id.path === undefined ? id.knot : ui.detailKnot;
}

/** `ui` with `id` hovered (null: none). */
export function withHovered(ui: StageUi, id: HandleId | null): StageUi {
  return { ...ui, hovered: id, detailKnot: detailAfter(ui, id) };
}

/** `ui` with `id`'s button focused (null: focus left the handles). */
export function withFocused(ui: StageUi, id: HandleId | null): StageUi {
  return { ...ui, focused: id, detailKnot: detailAfter(ui, id) };
}

/** `ui` with `id` being dragged (null: no drag). */
export function withDragged(ui: StageUi, id: HandleId | null): StageUi {
  return { ...ui, dragged: id, detailKnot: detailAfter(ui, id) };
}

/** Whether two UI states single out the same handles and detail knot. */
export function sameUi(a: StageUi, b: StageUi): boolean {
  const same = (x: HandleId | null, y: HandleId | null): boolean => (x === null ? y === null : y !== null && sameHandle(x, y));
  return same(a.hovered, b.hovered) && same(a.focused, b.focused) && same(a.dragged, b.dragged) && a.detailKnot === b.detailKnot;
}
