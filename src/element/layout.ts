import { h, type Props } from "../dom/elements";

/** The element's shadow DOM, built once, with references to the parts the code drives. */
export interface Layout {
  root: HTMLElement;
  alert: HTMLElement;
  toolbar: HTMLElement;
  fit: HTMLButtonElement;
  undo: HTMLButtonElement;
  redo: HTMLButtonElement;
  basisToggle: HTMLInputElement;
  cubicToggle: HTMLInputElement;
  piecewiseToggle: HTMLInputElement;
  piecewiseTools: HTMLElement;
  motionToggle: HTMLInputElement;
  addSegment: HTMLButtonElement;
  removeSegment: HTMLButtonElement;
  spacing: HTMLSelectElement;
  play: HTMLButtonElement;
  loop: HTMLInputElement;
  duration: HTMLInputElement;
  /** The message of a refused duration, next to its field. */
  durationError: HTMLElement;
  comb: HTMLInputElement;
  drawObstacle: HTMLButtonElement;
  /** "Export": opens the export dialog (PNG, SVG, TikZ; see ExportDialog). */
  exportFigure: HTMLButtonElement;
  /** "More": where the toolbar is narrow, opens the motion tools as a menu (on a phone the view toggles and Knot times too; see Toolbar). */
  more: HTMLButtonElement;
  motionTools: HTMLElement;
  main: HTMLElement;
  stage: HTMLElement;
  canvas: HTMLCanvasElement;
  side: HTMLElement;
  live: HTMLElement;
}

/** A labelled checkbox; the accessible name is the label text. */
export function checkbox(label: string, extra: (Node | string)[] = []): { label: HTMLLabelElement; input: HTMLInputElement } {
  const input = h("input", { type: "checkbox" });
  return { input, label: h("label", { class: "check" }, [input, ...extra, label]) };
}

/** A toolbar button; `props` adds attributes or replaces its class ("tool", and more). */
export function toolButton(text: string, title?: string, props: Props = {}): HTMLButtonElement {
  return h("button", { type: "button", class: "tool", title, text, ...props });
}

/** Builds the static structure: toolbar, stage (canvas + handle layer), side panel, live region. */
export function buildLayout(): Layout {
  const fit = toolButton("Fit", "Frame the curve and all handles");
  const undo = toolButton("Undo", "Undo (Ctrl+Z)");
  const redo = toolButton("Redo", "Redo (Ctrl+Shift+Z)");
  const basis = checkbox("Basis functions");
  const cubic = checkbox("Cubic basis");
  const piecewise = checkbox("Piecewise");
  const motion = checkbox("Motion plots");
  const addSegment = toolButton("Add segment", "Append a knot after the last one");
  const removeSegment = toolButton("Remove segment", "Remove the last knot (never below one segment)");
  const spacing = h("select", { "aria-label": "Knot spacing", title: "Knot times" }, [
    h("option", { value: "", text: "Knot times…" }),
    h("option", { value: "uniform", text: "Uniform: 0, 1, 2, …" }),
    h("option", { value: "chord", text: "By chord length" }),
  ]);
  const piecewiseTools = h("div", { class: "group piecewise-tools", hidden: true }, [addSegment, removeSegment, spacing]);
  const play = toolButton("Play", "Move a point along the curve as t runs from start to end", { class: "tool play", "aria-pressed": "false" });
  const loop = checkbox("Loop");
  // A text field in the role of a spin button: a number field hides what was typed ("1,5" reads
  // as 15, "−1.5" as nothing), so a bad value could not be refused with a message.
  const duration = h("input", {
    type: "text",
    inputmode: "decimal",
    role: "spinbutton",
    class: "duration",
    value: "4",
    "aria-valuemin": "0.5",
    "aria-valuemax": "120",
    "aria-valuenow": "4",
    "aria-label": "Duration (s)",
    title: "Seconds for t to run from start to end (0.5 to 120; arrow keys step by 0.5)",
  });
  const durationError = h("span", { class: "field-error", id: "duration-error", role: "status" });
  const comb = checkbox("Curvature comb");
  const drawObstacle = toolButton("Draw obstacle", "Then drag out a rectangle on the canvas (Enter key: one in the middle); select one and press Delete to remove it", { "aria-pressed": "false" });
  const exportFigure = toolButton("Export", "Save the figure as PNG or SVG, or the curve as TikZ for LaTeX", { "aria-haspopup": "dialog" });
  const more = toolButton("More", "More controls: Play, Loop, Duration, Curvature comb, Draw obstacle, Export (on a phone, the view toggles and Knot times too)", {
    class: "tool more",
    "aria-haspopup": "true",
    "aria-expanded": "false",
    "aria-controls": "motion-tools",
  });
  const motionTools = h("div", { class: "group motion-tools", id: "motion-tools", role: "group", "aria-label": "More controls" }, [play, loop.label, h("label", { class: "check" }, [duration, "s"]), durationError, comb.label, drawObstacle, exportFigure]);
  const toolbar = h("div", { class: "toolbar", role: "toolbar", "aria-label": "Applet controls" }, [
    h("div", { class: "group views" }, [basis.label, cubic.label, motion.label, piecewise.label]),
    piecewiseTools,
    h("div", { class: "spacer" }),
    h("div", { class: "group history" }, [undo, redo, fit, more]),
    motionTools,
  ]);
  const canvas = h("canvas", { class: "scene", role: "img", "aria-label": "Quintic Hermite curve with its handles" });
  const stage = h("div", { class: "stage", tabindex: "-1" }, [canvas]);
  const side = h("div", { class: "side later" }); // "later": see SidePanels.reveal
  const main = h("div", { class: "main" }, [stage, side]);
  const alert = h("div", { class: "alert", role: "alert", hidden: true });
  const live = h("div", { class: "sr-only", "aria-live": "polite" });
  const root = h("div", { class: "applet" }, [alert, toolbar, main, live]);
  return {
    root,
    alert,
    toolbar,
    fit,
    undo,
    redo,
    basisToggle: basis.input,
    cubicToggle: cubic.input,
    piecewiseToggle: piecewise.input,
    piecewiseTools,
    motionToggle: motion.input,
    addSegment,
    removeSegment,
    spacing,
    play,
    loop: loop.input,
    duration,
    durationError,
    comb: comb.input,
    drawObstacle,
    exportFigure,
    more,
    motionTools,
    main,
    stage,
    canvas,
    side,
    live,
  };
}
