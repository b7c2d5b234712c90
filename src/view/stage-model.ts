import type { Vec2 } from "../core/index";
import { controlPointRole, handleIds, handleKey, handleLabel, handlePosition, handleRole, sameHandle } from "../model/handles";
import type { AppState, HandleId } from "../model/state";
import type { HandleSprite } from "./draw-handles";
import type { StageUi } from "./stage-ui";
import { toScreen, type Viewport } from "./viewport";
import { handleOnScreen } from "./zero-vector";

/** Up to this many handles every handle is labelled; up to LABEL_POSITIONS_MAX only positions. */
const LABEL_ALL_MAX = 30;
/** Up to this many handles position handles are labelled; beyond, only hovered, focused and dragged ones. */
export const LABEL_POSITIONS_MAX = 90;
/** Beyond this many knots on the canvas only positions (and the detail knot's vectors) are drawn and picked up. */
export const DENSE_KNOTS = 50;

/** What the stage needs to know of the element's options. */
export interface StageConfig {
  readonly readonly: boolean;
  /** Whether a handle is locked (the `locked` attribute). */
  isLocked(id: HandleId): boolean;
}

/** A handle the pointer can press: its centre in CSS px and whether it is locked (a press on it holds still). */
export interface PickablePoint {
  readonly id: HandleId;
  readonly screen: Vec2;
  readonly locked: boolean;
}

/** One focusable handle button over the canvas. */
export interface HandleView {
  id: HandleId;
  key: string;
  /** Accessible name; begins with the handle's label, e.g. "q1: velocity at p0, x 1.00, y 0.50". */
  name: string;
  /** Position in CSS px within the stage. */
  screen: Vec2;
  disabled: boolean;
}

/** The canvas's handles for one frame: what is drawn and what a press can pick up. */
export interface StageModel {
  /** Handles as drawn, in draw order (vectors first, positions on top); off-canvas ones left out. */
  readonly sprites: HandleSprite[];
  /** Handles a press can pick up, in the same order (the later wins a tie); none when readonly. */
  readonly pickable: PickablePoint[];
}

/**
 * The stage view-model: a pure function of (state, UI state, viewport, config). With many
 * handles only positions are labelled, and beyond that only the hovered, focused and dragged
 * ones; a dense chain (more than DENSE_KNOTS knots on the canvas) shows and picks up only its
 * positions plus the detail knot's and the focused handle's vectors; handles whose arrow lies
 * wholly off-canvas are not drawn (but stay pickable — the pointer can't reach them anyway).
 * With `drawn` false only `pickable` is built (a hover's hit test needs no sprites).
 */
export function stageModel(state: AppState, ui: StageUi, vp: Viewport, config: StageConfig, drawn = true): StageModel {
  const shown = vectorsShown(state, ui, vp);
  const all = handleIds(state);
  const ids = positionsOnTop(all.filter((id) => shown === null || id.kind === "p" || id.knot === shown || (ui.focused !== null && sameHandle(id, ui.focused))));
  const labelAll = all.length <= LABEL_ALL_MAX;
  const labelPositions = all.length <= LABEL_POSITIONS_MAX;
  const sprites: HandleSprite[] = [];
  const pickable: PickablePoint[] = [];
  for (const id of ids) {
    const { screen, zero, from } = handleOnScreen(state, id, vp);
    const locked = config.isLocked(id);
    if (!config.readonly) pickable.push({ id, screen, locked });
    if (!drawn) continue;
    if (offCanvas(vp, screen, from)) continue;
    const hovered = is(ui.hovered, id);
    const focused = is(ui.focused, id);
    const active = is(ui.dragged, id);
    const labelled = hovered || focused || active || labelAll || (labelPositions && id.kind === "p");
    const label = labelled ? (state.mode === "segment" ? handleLabel(state, id) : `${id.kind}${id.knot}`) : "";
    sprites.push({ id, kind: id.kind, screen, from, label, hovered, focused, active, locked, ...(zero ? { zero } : {}) });
  }
  return { sprites, pickable };
}

/**
 * The focusable button of handle `id`: its accessible name ("q1: velocity at p0, x 1.00, y 5.00"
 * in segment mode, "knot 2 velocity, x …" in piecewise mode), where it sits and whether it is disabled.
 */
export function handleButton(state: AppState, id: HandleId, vp: Viewport, config: StageConfig): HandleView {
  const [x, y] = handlePosition(state, id);
  const role = state.mode !== "segment" ? "" : `: ${state.figure7 && id.path === undefined ? controlPointRole(id, 1) : handleRole(id)}`;
  return {
    id,
    key: handleKey(id),
    name: `${handleLabel(state, id)}${role}, x ${x.toFixed(2)}, y ${y.toFixed(2)}`,
    screen: handleOnScreen(state, id, vp).screen,
    disabled: config.readonly || config.isLocked(id),
  };
}

/** Every handle's button, in tab order. */
export function handleButtons(state: AppState, vp: Viewport, config: StageConfig): HandleView[] {
  return handleIds(state).map((id) => handleButton(state, id, vp, config));
}

/**
 * Level of detail for dense chains: with more than DENSE_KNOTS knots on the canvas, vector
 * handles (overlapping into a blur there) are shown only for the detail knot — returned here,
 * −1 for none; null when all are shown.
 */
export function vectorsShown(state: AppState, ui: StageUi, vp: Viewport): number | null {
  if (state.knots.length <= DENSE_KNOTS) return null;
  let onCanvas = 0;
  for (const k of state.knots) {
    const [x, y] = toScreen(vp, k.p);
    if (x >= 0 && y >= 0 && x <= vp.width && y <= vp.height && ++onCanvas > DENSE_KNOTS) break;
  }
  if (onCanvas <= DENSE_KNOTS) return null;
  return ui.detailKnot < state.knots.length ? ui.detailKnot : -1;
}

/** Vector handles first, positions last (a stable partition): positions draw and hit on top. */
export function positionsOnTop<T extends { readonly kind: HandleId["kind"] }>(items: readonly T[]): T[] {
  return [...items.filter((x) => x.kind !== "p"), ...items.filter((x) => x.kind === "p")];
}

function is(a: HandleId | null, b: HandleId): boolean {
  return a !== null && handleKey(a) === handleKey(b);
}

/** Whether a handle and its arrow lie wholly outside the canvas (with a margin for shapes and labels). */
function offCanvas(vp: Viewport, p: Vec2, from?: Vec2): boolean {
  const m = 40;
  const out = (q: Vec2): number => (q[0] < -m ? 1 : q[0] > vp.width + m ? 2 : 0) | (q[1] < -m ? 4 : q[1] > vp.height + m ? 8 : 0);
  const a = out(p);
  if (a === 0) return false;
  if (!from) return true;
  // Cohen–Sutherland trivial reject: both ends beyond the same edge.
  return (a & out(from)) !== 0;
}
