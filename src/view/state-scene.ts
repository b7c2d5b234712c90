import { CubicHermiteSpline, type QuinticSpline } from "../core/index";
import type { AppState } from "../model/state";
import { overlayLayers } from "./overlay-layers";
import type { Palette } from "./palette";
import type { Scene } from "./render-scene";
import { stateSprites } from "./state-sprites";
import type { Viewport } from "./viewport";

/** Options of {@link stateScene}. */
export interface StateSceneOptions {
  /** Grid, axes and tick labels (default true). */
  grid?: boolean;
  /** Handle labels (default true). */
  labels?: boolean;
}

/**
 * The Scene the canvas shows for `state` at rest in viewport `vp` (no backdrop image: the grid is
 * drawn): the quintic curve `spline` (= new QuinticSpline(state.knots)), the dashed cubic when
 * state.basis.cubic, the overlays (overlayLayers), the handles (stateSprites), the cursor at
 * state.t with its c′, c″ arrows when state.motion, knot ticks in piecewise mode.
 */
export function stateScene(state: AppState, spline: QuinticSpline, vp: Viewport, palette: Palette, o: StateSceneOptions = {}): Scene {
  return {
    viewport: vp,
    palette,
    grid: o.grid ?? true,
    spline,
    cubic: state.basis.cubic ? new CubicHermiteSpline(state.knots) : null,
    handles: stateSprites(state, vp, { labels: o.labels }),
    cursorT: state.t,
    cursorVectors: state.motion,
    overlays: overlayLayers(state, spline, vp, palette),
    piecewise: state.mode === "piecewise",
  };
}
