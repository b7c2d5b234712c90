import { basisRole } from "../view/palette";
import { basisPlotLayout, drawBasisPlot } from "../view/draw-basis-plot";
import { basisPlotOptions } from "../view/figure";
import { sizeKey } from "../view/viewport";
import { setBasis, setCursor, toggleBasisFunction } from "../model/commands";
import { segmentTime } from "../model/interval-time";
import { h, setFlag } from "../dom/elements";
import { checkbox } from "./layout";
import { ConditionsTable } from "./conditions-table";
import { DerivativeChoice } from "./derivative-choice";
import { openByDefault } from "./explain-open";
import type { PanelHost } from "./panel-host";
import { scrubbable } from "./plot-drag";
import { SizedCanvas } from "./sized-canvas";

/**
 * The basis-function panel: a plot of H0..H5 on τ ∈ [0, 1] for the segment under the cursor —
 * or their derivatives H′, H″ (the three-way choice above it, radios "H", "H′", "H″"), with the
 * cubic and septic comparisons when on — one checkbox per function (names "H0" … "H5"), and a
 * cursor that can be dragged along the plot. With exercise 3's interval [t0, t1] the axis is t,
 * and "Scaled by h (weights in t)" plots h·H1, h²·H2, … (the canvas's accessible name lists what
 * is drawn and the cursor's values). Below, the collapsible table of end conditions.
 */
export class BasisPanel {
  readonly root: HTMLElement;
  readonly #plot: SizedCanvas;
  readonly #toggles: HTMLInputElement[] = [];
  readonly #scaled = checkbox("Scaled by h (weights in t)");
  /** The septic comparison (degree 7, C³): its basis here, its curve on the canvas, its motion in the plots. */
  readonly #septic = checkbox("Septic basis", [h("span", { class: "swatch septic-swatch", "aria-hidden": "true" })]);
  readonly #caption = h("h3", { text: "Basis functions" });
  readonly #canvas: HTMLCanvasElement;
  /** Shown instead of an empty plot (basis="none"). */
  readonly #empty = h("p", { class: "readout", text: "None shown: tick H0–H5 below to plot them.", hidden: true });
  /** What the canvas shows now (a key of every input of the drawing); "" = must draw. */
  #drawn = "";
  readonly #choice: DerivativeChoice;
  readonly #conditions = new ConditionsTable();

  constructor(private readonly host: PanelHost, private readonly requestDraw: () => void) {
    const canvas = (this.#canvas = h("canvas", { class: "plot", role: "img", "aria-label": "Basis functions on τ ∈ [0, 1]" }));
    this.#plot = new SizedCanvas(canvas, () => {
      this.#drawn = "";
      requestDraw();
    });
    const toggleRow = h("div", { class: "toggles", role: "group", "aria-label": "Show basis functions" });
    for (let i = 0; i < 6; i++) {
      const swatch = h("span", { class: `swatch role-${basisRole(i)}`, "aria-hidden": "true" });
      const { label, input } = checkbox(`H${i}`, [swatch]);
      input.addEventListener("change", () => host.commit(toggleBasisFunction(host.state(), i), "change"));
      this.#toggles.push(input);
      toggleRow.append(label);
    }
    this.#scaled.input.addEventListener("change", () => host.commit(setBasis(host.state(), { scaled: this.#scaled.input.checked }), "change"));
    this.#septic.input.addEventListener("change", () => host.commit(setBasis(host.state(), { septic: this.#septic.input.checked }), "change"));
    toggleRow.append(this.#septic.label);
    this.#choice = new DerivativeChoice((derivative) => host.commit(setBasis(host.state(), { derivative }), "change"));
    this.root = h("section", { class: "panel basis", "aria-label": "Basis functions" }, [this.#caption, this.#choice.root, canvas, this.#empty, toggleRow, this.#scaled.label, this.#conditions.root]);
    this.#wireCursorDrag(canvas);
  }

  /** Starts following the plot's size (see SizedCanvas.connect for `measureNow`). */
  connect(measureNow = true): void {
    this.#plot.connect(measureNow);
  }

  /** Reads the plot's size now (its column has just been laid out; see SidePanels.reveal). */
  measure(): void {
    this.#plot.measure();
  }

  disconnect(): void {
    this.#plot.disconnect();
  }

  /** Syncs the checkboxes and visibility with the state. */
  update(): void {
    const s = this.host.state();
    setFlag(this.root, "hidden", !s.basis.visible);
    s.basis.quintic.forEach((on, i) => (this.#toggles[i].checked = on));
    this.#choice.sync(s.basis.derivative);
    this.#septic.input.checked = s.basis.septic;
    openByDefault(this.#conditions.root);
    const none = !s.basis.cubic && !s.basis.septic && !s.basis.quintic.includes(true);
    setFlag(this.#canvas, "hidden", none);
    setFlag(this.#empty, "hidden", !none);
    setFlag(this.#scaled.label, "hidden", segmentTime(s) === null);
    this.#scaled.input.checked = s.basis.scaled;
  }

  /** Builds what waits for its section to open (the end-condition table), for flush(). */
  fillClosed(): void {
    this.#conditions.fill();
  }

  /**
   * Draws the plot (call inside the frame) — only when what it shows changed: the basis
   * functions don't depend on the handles, so a handle drag leaves this canvas alone.
   */
  draw(): void {
    const s = this.host.state();
    if (!s.basis.visible) {
      this.#drawn = "";
      return;
    }
    const palette = this.host.palette();
    const o = basisPlotOptions(s, this.host.spline(), palette, this.#plot.width, this.#plot.height);
    const time = o.time;
    const b = s.basis;
    const key = `${sizeKey(this.#plot.width, this.#plot.height, this.#plot.dpr)}|${palette.background}|${b.quintic}|${b.cubic}|${b.septic}|${b.derivative}|${o.t}|${o.segmentLabel}|${s.interval}|${b.scaled}`;
    if (key === this.#drawn) return;
    const ctx = this.#plot.context();
    if (!ctx) return;
    const lines = drawBasisPlot(ctx, o);
    const kind = ["Basis functions", "First derivatives H′ of the basis functions", "Second derivatives H″ of the basis functions"][b.derivative];
    const what = time ? `${time.scaled ? `Weights in t${b.derivative ? `, ${["", "first", "second"][b.derivative]} derivatives in τ` : ""}` : `${kind} of τ = (t − t0)/h`} on t ∈ [${s.interval[0]}, ${s.interval[1]}]` : `${kind} on τ ∈ [0, 1]`;
    this.#canvas.setAttribute("aria-label", lines.length ? `${what}: ${lines.join(", ")}` : what);
    this.#drawn = key;
  }

  #wireCursorDrag(canvas: HTMLCanvasElement): void {
    scrubbable(
      canvas,
      (ev) => {
        const s = this.host.state();
        const i = this.host.spline().segmentIndex(s.t);
        const tau = Math.min(1, Math.max(0, basisPlotLayout(this.#plot.width, this.#plot.height).xToTau(this.#plot.pointer(ev)[0])));
        this.host.commit(setCursor(s, s.knots[i].t + tau * (s.knots[i + 1].t - s.knots[i].t)), "input");
      },
      () => this.host.commit(this.host.state(), "change"),
    );
  }
}

/** Shows or hides the whole basis panel (the "Basis functions" checkbox). */
export function setBasisVisible(host: PanelHost, visible: boolean): void {
  host.commit(setBasis(host.state(), { visible }), "change");
}
