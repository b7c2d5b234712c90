import type { Vec2 } from "../core/index";
import { handleAnchor, handleIds, handleLabel, handlePosition } from "../model/handles";
import type { AppState, HandleId } from "../model/state";
import type { HandleSprite } from "./draw-handles";
import { toScreen, type Viewport } from "./viewport";

/** Up to this many handles every handle is labelled; up to LABEL_POSITIONS_MAX only positions (as on the canvas). */
const LABEL_ALL_MAX = 30;
const LABEL_POSITIONS_MAX = 90;
/** Beyond this many knots on the canvas only position handles are drawn (as on the canvas at rest). */
const DENSE_KNOTS = 50;
/** Margin (px) round the canvas within which a handle or its arrow still counts as on it. */
const OFF_MARGIN = 40;

/** Whether a handle and its arrow lie wholly outside the width × height canvas (beyond the margin). */
function offCanvas(vp: Viewport, p: Vec2, from?: Vec2): boolean {
  const m = OFF_MARGIN;
  const out = (q: Vec2): number => (q[0] < -m ? 1 : q[0] > vp.width + m ? 2 : 0) | (q[1] < -m ? 4 : q[1] > vp.height + m ? 8 : 0);
  const a = out(p);
  if (a === 0) return false;
  return !from || (a & out(from)) !== 0;
}

/** How many of the knots' positions lie on the canvas, counting up to DENSE_KNOTS + 1. */
function knotsOnCanvas(state: AppState, vp: Viewport): number {
  let count = 0;
  for (const k of state.knots) {
    const [x, y] = toScreen(vp, k.p);
    if (x >= 0 && y >= 0 && x <= vp.width && y <= vp.height && ++count > DENSE_KNOTS) break;
  }
  return count;
}

/** Options of {@link stateSprites}. */
export interface StateSpriteOptions {
  /** Label handles (default true), by the canvas's rules for how many. */
  labels?: boolean;
}

/**
 * The handles the canvas draws for `state` at rest (nothing hovered, focused or dragged), in draw
 * order (vectors first, positions on top): every handle of every knot (and figure 7's path
 * handles in segment mode) except those wholly off-canvas, and only positions beyond 50 knots on
 * the canvas. Labels as on the canvas: q0…q5 / p0(0)… in segment mode, p0, v0, a0… in piecewise
 * mode; all of them up to 30 handles, positions only up to 90, none beyond.
 */
export function stateSprites(state: AppState, vp: Viewport, o: StateSpriteOptions = {}): HandleSprite[] {
  const all = handleIds(state);
  const dense = state.knots.length > DENSE_KNOTS && knotsOnCanvas(state, vp) > DENSE_KNOTS;
  const labelAll = all.length <= LABEL_ALL_MAX;
  const labelPositions = all.length <= LABEL_POSITIONS_MAX;
  const label = (id: HandleId): string => {
    if (o.labels === false || !(labelAll || (labelPositions && id.kind === "p"))) return "";
    return state.mode === "segment" ? handleLabel(state, id) : `${id.kind}${id.knot}`;
  };
  const out: HandleSprite[] = [];
  for (const id of all) {
    if (dense && id.kind !== "p") continue;
    const screen = toScreen(vp, handlePosition(state, id));
    const from = id.kind === "p" ? undefined : toScreen(vp, handleAnchor(state, id));
    if (offCanvas(vp, screen, from)) continue;
    out.push({ id, kind: id.kind, screen, from, label: label(id) });
  }
  return [...out.filter((s) => s.kind !== "p"), ...out.filter((s) => s.kind === "p")];
}
