import type { Vec2 } from "../core/index";
import { fitViewPadded } from "../model/fit-view";
import { handleIds } from "../model/handles";
import type { AppState } from "../model/state";
import { toWorld, viewportFromView, type Viewport } from "./viewport";
import { handleOnScreen } from "./zero-vector";

/** CSS px that Fit keeps free round the curve and handles (a handle's label sits beside it). */
export const FIT_PAD_PX = 24;

/**
 * Fit on a stage of `width` × `height` CSS px: fitViewPadded with FIT_PAD_PX, framing also where
 * zero vectors' handles are drawn (ZERO_OFFSET_PX off their anchors, see drawnHandle). That offset
 * is in pixels, so the fit is taken again at the scale the last one gave (twice: enough to settle
 * within a fraction of a pixel, as each refit changes the scale by only a few per cent).
 */
export function fitStage(state: AppState, width: number, height: number): AppState {
  let fitted = fitViewPadded(state, width, height, FIT_PAD_PX);
  for (let i = 0; i < 2; i++) {
    const points = zeroHandlePoints(state, viewportFromView(fitted.view, width, height));
    if (points.length === 0) break;
    fitted = fitViewPadded(state, width, height, FIT_PAD_PX, points);
  }
  return fitted;
}

/** World points where `state`'s zero vectors' handles are drawn in `vp`. */
function zeroHandlePoints(state: AppState, vp: Viewport): Vec2[] {
  const points: Vec2[] = [];
  for (const id of handleIds(state)) {
    const d = handleOnScreen(state, id, vp);
    if (d.zero) points.push(toWorld(vp, d.screen));
  }
  return points;
}
