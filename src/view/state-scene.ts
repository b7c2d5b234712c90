import { CubicHermiteSpline, type QuinticSpline } from "../core/index";
import type { AppState } from "../model/state";
import { overlayLayers } from "./overlay-layers";
import type { Palette } from "./palette";
import type { Scene } from "./render-scene";
import { stageModel } from "./stage-model";
import { NO_STAGE_UI } from "./stage-ui";
import type { Viewport } from "./viewport";

/** Nothing locked, nothing readonly: the handles as drawn, not as pickable. */
const AT_REST = { readonly: false, isLocked: (): boolean => false };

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
 * state.basis.cubic, the overlays (overlayLayers), the handles as the canvas draws them at rest
 * (stageModel, nothing hovered, focused or dragged), the cursor at
 * state.t with its c′, c″ arrows when state.motion or state.arrows, knot ticks in piecewise mode.
 */
export function stateScene(state: AppState, spline: QuinticSpline, vp: Viewport, palette: Palette, o: StateSceneOptions = {}): Scene {
  return {
    viewport: vp,
    palette,
    grid: o.grid ?? true,
    spline,
    cubic: state.basis.cubic ? new CubicHermiteSpline(state.knots) : null,
    handles: stageModel(state, NO_STAGE_UI, vp, AT_REST).sprites.map((sp) => (o.labels ?? true ? sp : { ...sp, label: "" })),
    cursorT: state.t,
    cursorVectors: state.motion || state.arrows,
    overlays: overlayLayers(state, spline, vp, palette),
    piecewise: state.mode === "piecewise",
  };
}
