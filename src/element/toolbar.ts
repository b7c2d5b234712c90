import type { CommitKind } from "../model/commit";
import { setComb, setPlay } from "../model/motion-commands";
import type { AppState } from "../model/state";
import { setFlag } from "../dom/elements";
import { exportCanvasPng } from "./export-png";
import type { Layout } from "./layout";
import type { Player } from "./player";
import type { StageGestures } from "./stage-gestures";

/** What the toolbar reads from and asks of the element. */
export interface ToolbarHost {
  state(): AppState;
  commit(next: AppState, kind: CommitKind): void;
  readonly(): boolean;
  canUndo(): boolean;
  canRedo(): boolean;
  fit(): void;
  undo(): void;
  redo(): void;
}

/**
 * The toolbar above the canvas: Fit, Undo, Redo, Play, Loop, Duration, Curvature comb, Draw
 * obstacle and Export PNG. Its controls follow the state (undo, setState, links) in sync(),
 * called inside the frame.
 */
export class Toolbar {
  constructor(private readonly layout: Layout, private readonly host: ToolbarHost, private readonly player: Player, private readonly gestures: StageGestures) {
    const l = layout;
    l.fit.addEventListener("click", () => host.fit());
    l.undo.addEventListener("click", () => host.undo());
    l.redo.addEventListener("click", () => host.redo());
    l.play.addEventListener("click", () => player.toggle());
    l.loop.addEventListener("change", () => host.commit(setPlay(host.state(), { loop: l.loop.checked }), "change"));
    l.duration.addEventListener("change", () => {
      const d = Number(l.duration.value);
      if (Number.isFinite(d)) host.commit(setPlay(host.state(), { duration: d }), "change");
      l.duration.value = String(host.state().play.duration);
    });
    l.comb.addEventListener("change", () => host.commit(setComb(host.state(), l.comb.checked), "change"));
    l.drawObstacle.addEventListener("click", () => gestures.toggleTool(!host.readonly()));
    l.exportPng.addEventListener("click", () => exportCanvasPng(l.canvas, "quintic-hermite.png"));
    this.syncPlay();
  }

  /** Undo and Redo, Loop, Duration and the comb follow the state. */
  sync(): void {
    const l = this.layout;
    const s = this.host.state();
    setFlag(l.undo, "disabled", !this.host.canUndo());
    setFlag(l.redo, "disabled", !this.host.canRedo());
    l.loop.checked = s.play.loop;
    if (!l.duration.matches(":focus")) l.duration.value = String(s.play.duration);
    l.comb.checked = s.comb;
  }

  /** Play shows Pause while playing; it is off under prefers-reduced-motion. */
  syncPlay(): void {
    const b = this.layout.play;
    const reduced = this.player.reducedMotion;
    b.textContent = this.player.playing ? "Pause" : "Play";
    b.setAttribute("aria-pressed", String(this.player.playing));
    setFlag(b, "disabled", reduced);
    if (reduced) b.title = "Off: your system asks for reduced motion. Move the t slider instead.";
  }

  /** Draw obstacle shows whether it is armed; the stage shows the drawing cursor. */
  syncTool(): void {
    this.layout.drawObstacle.setAttribute("aria-pressed", String(this.gestures.armed));
    this.layout.stage.classList.toggle("drawing", this.gestures.armed);
  }
}
