import { h } from "../dom/elements";
import { KEY_ZOOM } from "../input/index";
import type { QuinticSpline } from "../core/index";
import type { AppState, ViewState } from "../model/state";
import { toScreen, zoomView, type Viewport } from "../view/viewport";

/** What the zoom buttons read and do. */
export interface ZoomHost {
  state(): AppState;
  spline(): QuinticSpline;
  viewport(): Viewport;
  /** A view change that is no edit (refused past the zoom limits). */
  setView(view: ViewState): void;
}

/**
 * Zoom in and Zoom out on the stage, a single-pointer alternative to pinching and the wheel
 * (WCAG 2.5.1, 2.5.7): about the t cursor's point c(t) while it is in view (move the cursor, then
 * zoom, to look closely at any part of the curve), else about the centre; Fit frames it all again.
 */
export function zoomButtons(host: ZoomHost): HTMLElement {
  const button = (text: string, name: string, factor: number): HTMLButtonElement => {
    const b = h("button", { type: "button", class: "tool", text, "aria-label": name, title: `${name} (about the t cursor; keys + and − on the canvas)` });
    b.addEventListener("click", () => {
      const vp = host.viewport();
      const [x, y] = toScreen(vp, host.spline().point(host.state().t));
      const inside = x >= 0 && x <= vp.width && y >= 0 && y <= vp.height;
      host.setView(zoomView(vp, factor, inside ? [x, y] : [vp.width / 2, vp.height / 2]));
    });
    return b;
  };
  return h("div", { class: "zoom-buttons" }, [button("+", "Zoom in", KEY_ZOOM), button("−", "Zoom out", 1 / KEY_ZOOM)]);
}
