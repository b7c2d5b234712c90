import { setCubic, setMode } from "../model/commands";
import { setBasisVisible, BasisPanel } from "./basis-panel";
import { CursorPanel } from "./cursor-panel";
import { DataPanel } from "./data-panel";
import { FormulaPanel } from "./formula-panel";
import { buildLegend } from "./legend";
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
  private readonly legend = buildLegend();

  constructor(private readonly layout: Layout, private readonly host: PanelHost) {
    this.basis = new BasisPanel(host, () => this.redraw());
    this.cursor = new CursorPanel(host);
    this.data = new DataPanel(host);
    this.formula = new FormulaPanel(host);
    layout.side.append(this.legend.root, this.basis.root, this.cursor.root, this.data.root, this.formula.root);
    layout.basisToggle.addEventListener("change", () => setBasisVisible(host, layout.basisToggle.checked));
    layout.cubicToggle.addEventListener("change", () => host.commit(setCubic(host.state(), layout.cubicToggle.checked), "change"));
    layout.piecewiseToggle.addEventListener("change", () =>
      host.commit(setMode(host.state(), layout.piecewiseToggle.checked ? "piecewise" : "segment"), "change"),
    );
  }

  private redrawRequest: (() => void) | null = null;

  /** Lets the panels ask the applet for a frame (their plots draw inside it). */
  onRedraw(request: () => void): void {
    this.redrawRequest = request;
  }

  connect(): void {
    this.basis.connect();
  }

  disconnect(): void {
    this.basis.disconnect();
  }

  /** Syncs every control and readout with the state (cheap; call on each commit). */
  update(): void {
    const s = this.host.state();
    const l = this.layout;
    l.basisToggle.checked = s.basis.visible;
    l.cubicToggle.checked = s.basis.cubic;
    l.piecewiseToggle.checked = s.mode === "piecewise";
    this.legend.cubic.hidden = !s.basis.cubic;
    this.basis.update();
    this.cursor.update();
    this.data.update();
    this.formula.update();
  }

  /** Asks for a redraw of the plots. */
  redraw(): void {
    this.redrawRequest?.();
  }

  /** Draws the plots; called inside the applet's animation frame. */
  draw(): void {
    this.basis.draw();
  }
}
