import { CubicHermiteSpline, HermiteSpline, type Knot, type QuinticSpline } from "../core/index";
import { knotJumps } from "../core/jumps";
import { setCursor } from "../model/commands";
import { fromAppTime, segmentTime, toAppTime } from "../model/interval-time";
import { QuantileMemo, drawMotionPlot, motionPlotLayout, motionPlotModel, type MotionComparison } from "../view/draw-motion-plot";
import { h, setFlag, setText } from "../dom/elements";
import type { PanelHost } from "./panel-host";
import { scrubbable } from "./plot-drag";
import { MotionStill } from "./motion-still";
import { SizedCanvas } from "./sized-canvas";

/** Most knots listed in the jump readout; a longer chain lists the largest c‴ jumps. */
const MAX_ROWS = 12;

/**
 * Motion along the whole curve: |c′(t)|, |c″(t)|, |c‴(t)| with knots marked and the t cursor
 * (drag along the plot to move it), and a readout of the jumps in c, c′, c″, c‴ at each
 * interior knot — the first three zero up to rounding, c‴ not: the chain is C² and no more.
 */
export class MotionPanel {
  readonly root: HTMLElement;
  readonly #plot: SizedCanvas;
  readonly #table = h("table", { class: "data jumps" });
  readonly #note = h("p", { class: "readout" });
  /** The table's cells as last rendered, so an unchanged readout costs no DOM work. */
  #shown = "";
  readonly #still = new MotionStill();
  readonly #memo = new QuantileMemo();
  #liveScales: { vmax: number; step: number }[] | null = null;
  /** Which comparison curves are drawn (the key line under the plot says so). */
  readonly #key = h("p", { class: "readout motion-key", hidden: true });
  #compared: { quintic: QuinticSpline; cubic: CubicHermiteSpline | null; septic: HermiteSpline | null } | null = null;

  constructor(private readonly host: PanelHost, requestDraw: () => void) {
    const canvas = h("canvas", { class: "plot motion", role: "img", "aria-label": "Speed |c′(t)|, acceleration |c″(t)|, jerk |c‴(t)| and curvature |κ(t)| along the curve" });
    this.#plot = new SizedCanvas(canvas, requestDraw);
    this.root = h("section", { class: "panel motion-panel", "aria-label": "Motion" }, [h("h3", { text: "Motion |c′|, |c″|, |c‴|, |κ|" }), canvas, this.#key, this.#note, this.#table]);
    this.#wireCursor(canvas);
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

  /** Shows the panel when motion plots are on; refreshes the jump readout. */
  update(): void {
    const s = this.host.state();
    setFlag(this.root, "hidden", !s.motion);
    if (!s.motion) return;
    const { cubic, septic } = s.basis;
    setFlag(this.#key, "hidden", !cubic && !septic);
    setText(this.#key, [cubic && "dashed: the cubic (C¹: its c″ jumps at the knots)", septic && "dash-dotted: the septic (C³: its c‴ is continuous)"].filter(Boolean).join("; "));
    const jumps = knotJumps(this.host.spline());
    if (jumps.length === 0) {
      setText(this.#note, "One segment: no interior knots, so no jumps.");
      this.#table.replaceChildren();
      this.#shown = "";
      return;
    }
    const rows = jumps.length > MAX_ROWS ? [...jumps].sort((a, b) => b.magnitude[3] - a.magnitude[3]).slice(0, MAX_ROWS).sort((a, b) => a.knot - b.knot) : jumps;
    setText(this.#note, jumps.length > MAX_ROWS ? `Jumps at the ${MAX_ROWS} knots with the largest jerk jump (of ${jumps.length}):` : "Jumps at the interior knots:");
    const cells = rows.map((j) => [String(j.knot), ...j.magnitude.map(fmtJump)]);
    const key = cells.join(";");
    if (key === this.#shown) return;
    this.#shown = key;
    const head = h("tr", {}, ["knot", "Δc", "Δc′", "Δc″", "Δc‴"].map((t) => h("th", { scope: "col", text: t })));
    const body = cells.map(([knot, ...jumps]) => h("tr", {}, [h("th", { scope: "row", text: knot }), ...jumps.map((text) => h("td", { text }))]));
    this.#table.replaceChildren(head, ...body);
  }

  /**
   * Draws the plot (inside the frame) over its still layer, so only what changed is drawn again.
   * `live` (a drag or playback under way): patched where it can be; at rest exactly a full render.
   */
  draw(live = false): void {
    if (!this.host.state().motion) return;
    const ctx = this.#plot.context();
    if (!ctx) return;
    // While live, the scales only grow (a drag's plots don't jitter, and the still layer lasts);
    // at rest each panel is scaled to its own maximum again.
    const floor = live ? this.#liveScales : null;
    // in the applet's time: with exercise 3's interval, over [t0, t1] with dc/dt = (dc/dτ)/h
    const s = this.host.state();
    const spline = this.host.timeSpline();
    const o = { width: this.#plot.width, height: this.#plot.height, palette: this.host.palette(), spline, t: toAppTime(s, s.t), floor: floor ?? undefined, compare: this.#comparisons(spline) };
    const m = motionPlotModel(o, this.#memo);
    this.#liveScales = live ? m.panels.map(({ vmax, step }) => ({ vmax, step })) : null;
    if (this.#still.draw(ctx, o, m, this.#plot.dpr, !live)) return;
    this.#still.drop();
    drawMotionPlot(ctx, o, m);
  }

  /**
   * The comparison curves in the applet's time, for the plot: the cubic (same p, v) and the
   * septic (same p, v, a, and each knot's jerk j, divided by h³ with exercise 3's interval), as
   * the toggles ask; built once per curve.
   */
  #comparisons(quintic: QuinticSpline): MotionComparison[] {
    const { cubic, septic } = this.host.state().basis;
    let c = this.#compared;
    if (!c || c.quintic !== quintic || !!c.cubic !== cubic || !!c.septic !== septic) {
      const knots = quintic.knots;
      const unit = this.host.state().knots;
      // the jerk in the applet's time: with an interval (segment mode), j·h³ stored per unit τ
      const h = segmentTime(this.host.state())?.h ?? 1;
      const timed: Knot[] = knots.map((k, i) => ({ ...k, j: unit[i]?.j && [unit[i].j![0] / h / h / h, unit[i].j![1] / h / h / h] }));
      const make = <T>(f: () => T): T | null => {
        try {
          return f();
        } catch {
          return null;
        }
      };
      c = this.#compared = { quintic, cubic: cubic ? make(() => (quintic === this.host.spline() ? this.host.cubic() : new CubicHermiteSpline(knots, c?.cubic))) : null, septic: septic ? make(() => new HermiteSpline(timed, 3, c?.septic)) : null };
    }
    const p = this.host.palette();
    const out: MotionComparison[] = [];
    if (c.cubic) out.push({ curve: c.cubic, color: p.cubic, dash: [5, 3] });
    if (c.septic) out.push({ curve: c.septic, color: p.septic, dash: [8, 3, 2, 3] });
    return out;
  }

  /** @internal Layers built and panels repainted by the still layer so far (for tests). */
  get stillStats(): { builds: number; repaints: number } {
    return { builds: this.#still.builds, repaints: this.#still.repaints };
  }

  #wireCursor(canvas: HTMLCanvasElement): void {
    scrubbable(
      canvas,
      (ev) => {
        const spline = this.host.timeSpline();
        const t = motionPlotLayout(this.#plot.width, this.#plot.height, spline.start, spline.end).xToT(this.#plot.pointer(ev)[0]);
        this.host.commit(setCursor(this.host.state(), fromAppTime(this.host.state(), t)), "input");
      },
      () => this.host.commit(this.host.state(), "change"),
    );
  }
}

/** A jump magnitude: "0" below 1e-9 of rounding, else 3 significant digits. */
function fmtJump(m: number): string {
  if (!Number.isFinite(m)) return "–";
  if (m < 1e-9) return m === 0 ? "0" : `${m.toExponential(0)} ≈ 0`;
  // From 1e6 on "2.99e+18", not 19 digits a reader must count (and a row too wide for the panel).
  return m >= 1e6 ? m.toPrecision(3) : String(Number(m.toPrecision(3)));
}
