import { h } from "../dom/elements";
import { splitSegment } from "../model/commands";
import type { ViewState } from "../model/state";
import type { Viewport } from "../view/viewport";
import { DescriptionPanel } from "./description-panel";
import type { Layout } from "./layout";
import type { PanelHost } from "./panel-host";
import { Shortcuts } from "./shortcuts";
import type { SidePanels } from "./side-panels";
import { SoundTrace } from "./sound-trace";
import { zoomButtons } from "./zoom-buttons";

/** What the accessibility tools read from and ask of the applet. */
export interface AccessHost extends PanelHost {
  viewport(): Viewport;
  say(message: string): void;
  /** Brings every readout up to date now (the element's flush). */
  flush(): void;
  /** Pan/zoom: a view change that is no edit. */
  setView(view: ViewState): void;
}

/**
 * The applet's tools for readers who don't see the canvas or don't use a mouse: the
 * "Description and sound" section (the curve in words, announced after a change, and the audio
 * trace), the single-key shortcuts with their list (K splits a segment at the cursor), the zoom
 * buttons, and the canvas described by the summary.
 */
export class AppletAccess {
  readonly sound: SoundTrace;
  readonly description: DescriptionPanel;
  readonly shortcuts: Shortcuts;

  constructor(layout: Layout, host: AccessHost, panels: SidePanels) {
    // headings and a landmark for the toolbar and the stage (the side sections have theirs)
    layout.toolbar.prepend(h("h3", { class: "sr-only", text: "Tools" }));
    layout.stage.setAttribute("role", "region");
    layout.stage.setAttribute("aria-label", "Curve and handles");
    layout.stage.prepend(h("h3", { class: "sr-only", text: "Curve and handles" }));
    layout.stage.append(zoomButtons(host)); // after the handles (and their skip link): the keys + and − zoom too
    this.sound = new SoundTrace(host, layout.root, () => this.description.syncSound());
    this.description = new DescriptionPanel(host, this.sound);
    panels.addSection("Description and sound", this.description);
    layout.root.append(this.description.live);
    layout.canvas.setAttribute("aria-describedby", this.description.summary.id);
    // K: a new knot at the t cursor, splitting its segment (the double click's keyboard way)
    const split = (): void => {
      const s = host.state();
      const split = host.readonly() ? null : splitSegment(s, s.t);
      if (split && !split.ok) return host.say(split.error);
      const next = split ? split.value : s;
      if (next !== s) host.commit(next, "change");
      host.say(next !== s ? `Knot added at t = ${Number(s.t.toFixed(3))}.` : "No knot added: move the t cursor inside a segment first.");
    };
    this.shortcuts = new Shortcuts(layout, { flush: () => host.flush(), hear: (kind) => this.description.toggle(kind), split });
    this.description.shortcuts.addEventListener("click", () => this.shortcuts.open());
    layout.root.addEventListener("keydown", (ev) => ev.key === "Escape" && this.sound.stop());
  }
}
