import type { QuinticSpline } from "../core/index";
import type { AppState } from "../model/state";
import { clampView } from "../model/view-span";
import { h, setFlag, setText } from "../dom/elements";
import { exportFigureSvg } from "../view/export-svg";
import { exportTikz } from "../view/export-tikz";
import type { FigureSpec } from "../view/figure";
import type { Palette } from "../view/palette";
import { viewportFromView, visibleView } from "../view/viewport";
import { downloadBlob, downloadMessage } from "./exercises/download";
import { figurePng, figureSize, pngFits } from "./export-png";
import { checkbox, toolButton } from "./layout";
import { legendEntries } from "./legend";

/** What the export dialog reads from the applet. */
export interface ExportHost {
  state(): AppState;
  spline(): QuinticSpline;
  palette(): Palette;
  /** The stage's size in CSS px now (the figure is drawn at it). */
  stageSize(): { width: number; height: number };
}

/** The PNG scales offered: device px per CSS px of the figure. */
const SCALES = [1, 2, 3, 4];
const NAME = "quintic-hermite";

/**
 * The toolbar's Export: a modal dialog ("Export figure") that saves the figure as shown — the
 * stage at its size on screen, with the legend and the basis plot when ticked ("Legend",
 * "Basis plot") — as a PNG at the chosen scale ("PNG scale", 1×–4×, each with its size in px;
 * those too large for a canvas are disabled), as SVG, or the curve and handles as TikZ
 * (quintic-hermite.png, .svg, .tex). Close or Escape closes it.
 */
export class ExportDialog {
  readonly dialog: HTMLDialogElement;
  readonly #legend = checkbox("Legend");
  readonly #basis = checkbox("Basis plot");
  readonly #scale = h("select", { "aria-label": "PNG scale", class: "ex-select" });
  readonly #status = h("p", { class: "readout export-status", role: "status" });

  constructor(parent: HTMLElement, private readonly host: ExportHost) {
    this.#legend.input.checked = true;
    this.#basis.input.checked = true;
    const png = toolButton("Export PNG", "Save the figure as quintic-hermite.png at the chosen scale");
    const svg = toolButton("Export SVG", "Save the figure as quintic-hermite.svg (vector graphics)");
    const tikz = toolButton("Export TikZ", "Save the curve and its handles as quintic-hermite.tex, a TikZ picture for LaTeX");
    const close = toolButton("Close");
    png.addEventListener("click", () => void this.#png());
    svg.addEventListener("click", () => this.#offer(new Blob([exportFigureSvg(this.#spec())], { type: "image/svg+xml" }), `${NAME}.svg`));
    tikz.addEventListener("click", () => this.#offer(new Blob([this.#tikz()], { type: "application/x-tex" }), `${NAME}.tex`));
    close.addEventListener("click", () => this.dialog.close());
    for (const c of [this.#legend.input, this.#basis.input]) c.addEventListener("change", () => this.#sizes());
    this.dialog = h("dialog", { class: "export-dialog", "aria-labelledby": "export-title" }, [
      h("h3", { id: "export-title", text: "Export figure" }),
      h("p", { class: "readout", text: "The stage as shown, and below it what you tick. TikZ: the curve and its handles, for LaTeX." }),
      h("div", { class: "toggles", role: "group", "aria-label": "Include" }, [this.#legend.label, this.#basis.label]),
      h("label", { class: "export-scale" }, ["PNG scale ", this.#scale]),
      h("div", { class: "export-actions" }, [png, svg, tikz, close]),
      this.#status,
    ]);
    parent.append(this.dialog);
  }

  /** Opens the dialog (modal) for the applet as it is now. */
  open(): void {
    const shown = this.host.state().basis.visible;
    setFlag(this.#basis.input, "disabled", !shown);
    this.#basis.label.title = shown ? "" : "The basis plot is hidden (toolbar: Basis functions)";
    setText(this.#status, "");
    this.#sizes();
    this.dialog.showModal();
  }

  /** The figure as chosen now. */
  #spec(): FigureSpec {
    const s = this.host.state();
    const { width, height } = this.host.stageSize();
    return {
      state: s,
      spline: this.host.spline(),
      palette: this.host.palette(),
      width,
      height,
      basis: this.#basis.input.checked && !this.#basis.input.disabled,
      legend: this.#legend.input.checked ? legendEntries(s) : null,
    };
  }

  /** The scale options with the PNG's size at each; a scale too large for a canvas is disabled. */
  #sizes(): void {
    const { width, height } = figureSize(this.#spec());
    const chosen = Number(this.#scale.value) || 2;
    this.#scale.replaceChildren(
      ...SCALES.map((k) => {
        const fits = pngFits(width, height, k);
        return h("option", { value: String(k), text: `${k}× (${Math.round(width * k)} × ${Math.round(height * k)} px)${fits ? "" : ": too large"}`, disabled: !fits });
      }),
    );
    const best = [...SCALES].reverse().find((k) => k <= chosen && pngFits(width, height, k)) ?? 1;
    this.#scale.value = String(best);
  }

  async #png(): Promise<void> {
    const blob = await figurePng(this.#spec(), Number(this.#scale.value) || 1);
    if (!blob) return setText(this.#status, "This browser could not make the PNG (no canvas). Try Export SVG.");
    this.#offer(blob, `${NAME}.png`);
  }

  /** TikZ of the stage's visible view (what the stage shows, at its size). */
  #tikz(): string {
    const s = this.host.state();
    const { width, height } = this.host.stageSize();
    const view = visibleView(viewportFromView(clampView(s.view).view, Math.max(1, width), Math.max(1, height)));
    return exportTikz(s, this.host.spline(), view);
  }

  #offer(blob: Blob, filename: string): void {
    downloadBlob(this.dialog, blob, filename);
    setText(this.#status, downloadMessage(filename));
  }
}
