import type { QuinticSpline } from "../core/index";
import type { CommitKind } from "../model/commit";
import { setComb, setPlay } from "../model/motion-commands";
import type { AppState } from "../model/state";
import { setFlag, setText } from "../dom/elements";
import { MAX_DURATION, MIN_DURATION } from "../model/limits";
import { parseNumberInput } from "../model/number-input";
import { ExportDialog } from "./export-dialog";
import type { Palette } from "../view/palette";
import type { Layout } from "./layout";
import type { Player } from "./player";
import type { StageGestures } from "./stage-gestures";

/** How far an arrow key moves the duration (s). */
const DURATION_STEP = 0.5;

/** What the toolbar reads from and asks of the element. */
export interface ToolbarHost {
  state(): AppState;
  spline(): QuinticSpline;
  palette(): Palette;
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
 * obstacle and Export (its dialog built at the first click). Its controls follow the state (undo,
 * setState, links) in sync(), called inside the frame.
 */
export class Toolbar {
  #exportDialog: ExportDialog | null = null;

  constructor(private readonly layout: Layout, private readonly host: ToolbarHost, private readonly player: Player, private readonly gestures: StageGestures) {
    const l = layout;
    l.fit.addEventListener("click", () => host.fit());
    l.undo.addEventListener("click", () => host.undo());
    l.redo.addEventListener("click", () => host.redo());
    l.play.addEventListener("click", () => player.toggle());
    l.loop.addEventListener("change", () => host.commit(setPlay(host.state(), { loop: l.loop.checked }), "change"));
    l.duration.addEventListener("change", () => this.#applyDuration());
    l.duration.addEventListener("keydown", (ev) => {
      if ((ev.key !== "ArrowUp" && ev.key !== "ArrowDown") || ev.shiftKey) return;
      ev.preventDefault();
      const d = host.state().play.duration + (ev.key === "ArrowUp" ? DURATION_STEP : -DURATION_STEP);
      l.duration.value = String(Math.min(MAX_DURATION, Math.max(MIN_DURATION, d)));
      this.#applyDuration();
    });
    // Leaving a refused value shows the current duration again.
    l.duration.addEventListener("blur", () => {
      if (l.duration.getAttribute("aria-invalid") !== "true") return;
      l.duration.removeAttribute("aria-invalid");
      setText(l.durationError, "");
      l.duration.value = String(host.state().play.duration);
    });
    l.comb.addEventListener("change", () => host.commit(setComb(host.state(), l.comb.checked), "change"));
    // Enter or Space on the button adds an obstacle in the middle; any other click (mouse, touch,
    // a script's click()) arms the tool. Enter clicks on keydown, Space on keyup: the flag set by
    // the key is read (and cleared) by the click it makes.
    let keyed = false;
    l.drawObstacle.addEventListener("keydown", (ev) => (keyed = ev.key === "Enter" || ev.key === " "));
    for (const type of ["pointerdown", "blur"]) l.drawObstacle.addEventListener(type, () => (keyed = false));
    l.drawObstacle.addEventListener("click", () => {
      gestures.toggleTool(!host.readonly(), keyed);
      keyed = false;
    });
    l.exportFigure.addEventListener("click", () => {
      const stageSize = (): { width: number; height: number } => ({ width: l.canvas.clientWidth, height: l.canvas.clientHeight });
      (this.#exportDialog ??= new ExportDialog(l.root, { state: () => host.state(), spline: () => host.spline(), palette: () => host.palette(), stageSize })).open();
    });
    l.more.addEventListener("click", () => this.#openMore(l.more.getAttribute("aria-expanded") !== "true"));
    l.toolbar.addEventListener("keydown", (ev) => {
      if (ev.key !== "Escape" || l.more.getAttribute("aria-expanded") !== "true") return;
      ev.stopPropagation();
      this.#openMore(false);
      l.more.focus();
    });
    l.toolbar.addEventListener("focusout", (ev) => {
      if (!l.toolbar.contains(ev.relatedTarget as Node | null)) this.#openMore(false);
    });
    this.syncPlay();
  }

  /**
   * Duration, strict like every number field: a value that isn't a number ("1,5"), empty, or
   * outside [MIN_DURATION, MAX_DURATION] s ("−1.5", "500") is refused and marked
   * (aria-invalid and a message beside the field); the duration stays as it was.
   */
  #applyDuration(): void {
    const l = this.layout;
    const input = l.duration;
    const r = parseNumberInput(input.value, "Duration");
    const inRange = r.ok && r.value >= MIN_DURATION && r.value <= MAX_DURATION;
    const message = !r.ok ? r.error : inRange ? "" : `Duration: between ${MIN_DURATION} and ${MAX_DURATION} s, got ${r.value}`;
    if (!r.ok || message) {
      input.setAttribute("aria-invalid", "true");
      input.setAttribute("aria-describedby", l.durationError.id);
      setText(l.durationError, message);
      return;
    }
    input.removeAttribute("aria-invalid");
    setText(l.durationError, "");
    if (r.value !== this.host.state().play.duration) this.host.commit(setPlay(this.host.state(), { duration: r.value }), "change");
    input.value = String(this.host.state().play.duration);
  }

  /**
   * Opens or closes the More menu: where the toolbar is narrow (a container query hides the
   * motion tools there, and on a phone the view toggles and Knot times), it shows them — the
   * motion tools below the row — and Play takes the focus; Escape closes it.
   */
  #openMore(open: boolean): void {
    const l = this.layout;
    l.more.setAttribute("aria-expanded", String(open));
    l.toolbar.classList.toggle("more-open", open);
    if (open) l.play.focus();
  }

  /** Undo and Redo, Loop, Duration and the comb follow the state. */
  sync(): void {
    const l = this.layout;
    const s = this.host.state();
    const focused = l.undo.matches(":focus") ? l.undo : l.redo.matches(":focus") ? l.redo : null;
    setFlag(l.undo, "disabled", !this.host.canUndo());
    setFlag(l.redo, "disabled", !this.host.canRedo());
    // A focused button that becomes disabled would drop the focus out of the applet, and Ctrl+Z
    // with it: the focus moves to the other button, or to the stage.
    if (focused?.disabled) {
      const other = focused === l.undo ? l.redo : l.undo;
      (other.disabled ? l.stage : other).focus({ preventScroll: true });
    }
    setFlag(l.drawObstacle, "disabled", this.host.readonly());
    l.loop.checked = s.play.loop;
    if (!l.duration.matches(":focus")) l.duration.value = String(s.play.duration);
    if (l.duration.getAttribute("aria-valuenow") !== String(s.play.duration)) l.duration.setAttribute("aria-valuenow", String(s.play.duration));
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
