import { quinticBasis } from "../core/index";
import { setCursor } from "../model/commands";
import { fromAppTime, segmentTime, toAppTime } from "../model/interval-time";
import { weightFactor, weightName } from "../view/basis-weights";
import { localTau } from "../model/knot-ops";
import { segmentDataNames } from "../model/handles";
import { niceStep } from "../view/nice-step";
import { h, setText } from "../dom/elements";
import type { PanelHost } from "./panel-host";
import { exploreKeys, spokenCursor } from "./explore";
import { CursorDerivatives } from "./cursor-derivatives";

/** About this many slider steps over the curve, each a round 1, 2 or 5 × 10^k. */
const STEPS = 1000;

/**
 * The t slider (accessible name "t") over the whole curve, with c(t) and, for the segment
 * under the cursor, each weight H_i(τ) as numbers. With exercise 3's interval [t0, t1] the
 * slider and readouts run over t ∈ [t0, t1] (the knots stay at τ = 0, 1; τ = (t − t0)/h).
 */
export class CursorPanel {
  readonly root: HTMLElement;
  readonly #slider = h("input", { type: "range", "aria-label": "t", min: "0", max: "1", step: "any" });
  readonly #value = h("output", { "aria-hidden": "true" });
  readonly #point = h("div", { class: "readout" });
  readonly #weights = h("div", { class: "readout weights" });
  readonly #derivatives: CursorDerivatives;

  constructor(private readonly host: PanelHost) {
    this.root = h("section", { class: "panel cursor", "aria-label": "Cursor" }, [
      h("h3", { text: "Cursor" }),
      h("div", { class: "slider-row" }, [this.#slider, this.#value]),
      this.#point,
      this.#weights,
    ]);
    this.#derivatives = new CursorDerivatives(host);
    this.root.append(this.#derivatives.root);
    const at = (): number => fromAppTime(host.state(), Number(this.#slider.value));
    this.#slider.addEventListener("input", () => host.commit(setCursor(host.state(), at()), "input"));
    this.#slider.addEventListener("change", () => host.commit(setCursor(host.state(), at()), "change"));
    exploreKeys(this.#slider, host);
  }

  /** Syncs the slider range and the readouts with the state. */
  update(): void {
    this.follow();
    const s = this.host.state();
    const spline = this.host.spline();
    const [x, y] = spline.point(s.t);
    setText(this.#point, `c(t) = (${x.toFixed(3)}, ${y.toFixed(3)})`);
    const i = spline.segmentIndex(s.t);
    const tau = localTau(s.knots, i, s.t);
    const hs = quinticBasis(tau);
    // named as the canvas labels them (a chain's segment i: its knots' p{i} … p{i+1}), in H0..H5's order
    const [p0, v0, a0, p1, v1, a1] = segmentDataNames(s, i);
    const names = [p0, v0, a0, a1, v1, p1];
    // with the basis plot's "Scaled by h", the weights in t it shows: h·H1, h²·H2, …
    const m = segmentTime(s);
    const time = m && { ...m, scaled: s.basis.scaled };
    const weight = (v: number, k: number) => `${weightName("q", k, !!time?.scaled)} = ${(v * weightFactor("q", k, time)).toFixed(3)} (${names[k]})`;
    setText(this.#weights, `${s.mode === "piecewise" ? `segment ${i}: ` : ""}${hs.map(weight).join(" · ")}`);
    this.#derivatives.update();
  }

  /** The slider and its t alone (every frame, even mid-Play: they agree with the basis plot's τ). */
  follow(): void {
    const s = this.host.state();
    const spline = this.host.spline();
    const m = segmentTime(s);
    const start = m ? m.t0 : spline.start;
    const end = m ? m.t0 + m.h : spline.end;
    const t = toAppTime(s, s.t);
    const step = niceStep(end - start, STEPS);
    setAttr(this.#slider, "min", String(start));
    setAttr(this.#slider, "max", String(end));
    setAttr(this.#slider, "step", String(step));
    if (!this.#slider.matches(":active")) this.#slider.value = String(t);
    const text = m ? `t = ${t.toFixed(3)} (τ = ${s.t.toFixed(3)})` : `t = ${s.t.toFixed(3)}`;
    setAttr(this.#slider, "aria-valuetext", spokenCursor(text, s, spline, this.host.timeSpline()));
    setText(this.#value, text);
  }
}

function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}
