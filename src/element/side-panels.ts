import { addSegment, removeSegment, setCubic, setMode, setMotion, spaceKnots } from "../model/commands";
import { setBasisVisible, BasisPanel } from "./basis-panel";
import { CursorPanel } from "./cursor-panel";
import { DataPanel } from "./data-panel";
import { ExercisesPanel } from "./exercises-panel";
import { FormulaPanel } from "./formula-panel";
import { MotionPanel } from "./motion-panel";
import { buildLegend, LEGEND_TEXT } from "./legend";
import { setText } from "./dom";
import type { Layout } from "./layout";
import type { PanelHost } from "./panel-host";

/**
 * Everything beside the canvas — legend, basis plot, cursor, data, power form — and the
 * toolbar toggles that drive them. Reads state through the host; changes it only by commits.
 */
export class SidePanels {
  private readonly basis: BasisPanel;
  private readonly cursor: CursorPanel;
  private readonly data: DataPanel;
  private readonly formula: FormulaPanel;
  private readonly exercises: ExercisesPanel;
  private readonly motion: MotionPanel;
  private readonly legend = buildLegend();

  constructor(private readonly layout: Layout, private readonly host: PanelHost) {
    this.basis = new BasisPanel(host, () => this.redraw());
    this.cursor = new CursorPanel(host);
    this.data = new DataPanel(host);
    this.formula = new FormulaPanel(host);
    this.exercises = new ExercisesPanel(host);
    this.motion = new MotionPanel(host, () => this.redraw());
    layout.side.append(this.legend.root, this.basis.root, this.cursor.root, this.motion.root, this.data.root, this.formula.root);
    layout.side.append(this.exercises.root);
    layout.basisToggle.addEventListener("change", () => setBasisVisible(host, layout.basisToggle.checked));
    layout.cubicToggle.addEventListener("change", () => host.commit(setCubic(host.state(), layout.cubicToggle.checked), "change"));
    layout.piecewiseToggle.addEventListener("change", () =>
      host.commit(setMode(host.state(), layout.piecewiseToggle.checked ? "piecewise" : "segment"), "change"),
    );
    layout.motionToggle.addEventListener("change", () => host.commit(setMotion(host.state(), layout.motionToggle.checked), "change"));
    layout.addSegment.addEventListener("click", () => !host.readonly() && host.commit(addSegment(host.state()), "change"));
    layout.removeSegment.addEventListener("click", () => !host.readonly() && host.commit(removeSegment(host.state()), "change"));
    layout.spacing.addEventListener("change", () => {
      const value = layout.spacing.value;
      layout.spacing.value = "";
      if ((value === "uniform" || value === "chord") && !host.readonly()) host.commit(spaceKnots(host.state(), value), "change");
    });
  }

  private redrawRequest: (() => void) | null = null;

  /** Lets the panels ask the applet for a frame (their plots draw inside it). */
  onRedraw(request: () => void): void {
    this.redrawRequest = request;
  }

  connect(): void {
    this.basis.connect();
    this.motion.connect();
  }

  disconnect(): void {
    this.basis.disconnect();
    this.motion.disconnect();
  }

  /** Syncs every control and readout with the state (cheap; call on each commit). */
  update(): void {
    const s = this.host.state();
    const l = this.layout;
    l.basisToggle.checked = s.basis.visible;
    l.cubicToggle.checked = s.basis.cubic;
    l.piecewiseToggle.checked = s.mode === "piecewise";
    l.motionToggle.checked = s.motion;
    l.piecewiseTools.hidden = s.mode !== "piecewise";
    l.removeSegment.disabled = s.knots.length <= 2;
    this.legend.cubic.hidden = !s.basis.cubic;
    LEGEND_TEXT[s.mode].forEach((text, i) => setText(this.legend.segmentNames[i], text));
    this.basis.update();
    this.cursor.update();
    this.data.update();
    this.formula.update();
    this.exercises.update();
    this.motion.update();
  }

  /** Asks for a redraw of the plots. */
  redraw(): void {
    this.redrawRequest?.();
  }

  /** Draws the plots; called inside the applet's animation frame. */
  draw(): void {
    this.basis.draw();
    this.motion.draw();
  }
}
