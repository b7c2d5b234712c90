import type { Vec2 } from "../core/index";
import { addSegment, removeSegment, setCubic, setMode, setMotion, spaceKnots } from "../model/commands";
import { viewIncluding } from "../model/fit-view";
import { setBasisVisible, BasisPanel } from "./basis-panel";
import { CursorPanel } from "./cursor-panel";
import { DataPanel } from "./data-panel";
import { ExercisesPanel } from "./exercises-panel";
import { FormulaPanel } from "./formula-panel";
import { MotionPanel } from "./motion-panel";
import { buildLegend, LEGEND_TEXT } from "./legend";
import { fold, Folds } from "./fold";
import { setFlag, setText } from "../dom/elements";
import type { Layout } from "./layout";
import type { PanelHost } from "./panel-host";
import { followOutOfView } from "./out-of-view";

/** During a gesture the text readouts are refreshed at most this often (ms): 10 per second. */
export const LIVE_READOUT_MS = 100;

/** The side column's contents wait beside the stage at most this long (ms) after the first frame for an idle moment (see SidePanels.reveal). */
export const REVEAL_MS = 500;

/**
 * Everything beside the canvas — legend, basis plot, cursor, data, power form — and the
 * toolbar toggles that drive them. Reads state through the host; changes it only by commits.
 */
export class SidePanels {
  readonly #basis: BasisPanel;
  readonly #cursor: CursorPanel;
  readonly #data: DataPanel;
  readonly #formula: FormulaPanel;
  readonly #exercises: ExercisesPanel;
  readonly #motion: MotionPanel;
  readonly #legend = buildLegend();
  readonly #motionFold: HTMLDetailsElement;
  readonly #basisFold: HTMLDetailsElement;
  readonly #folds: Folds;
  /** Sections added by other owners (see addSection): updated each frame, flushed with the closed ones. */
  readonly #extra: { update(): void; flush(): void }[] = [];

  constructor(private readonly layout: Layout, private readonly host: PanelHost) {
    this.#basis = new BasisPanel(host, () => this.redraw());
    this.#cursor = new CursorPanel(host);
    this.#data = new DataPanel(host);
    this.#formula = new FormulaPanel(host);
    this.#exercises = new ExercisesPanel(host);
    this.#motion = new MotionPanel(host, () => this.redraw());
    // Collapsible sections, so the column is one screen, not 3,500 px: the plots open, the rest closed.
    this.#motionFold = fold("Motion", [this.#motion.root], true);
    this.#basisFold = fold("Basis functions", [this.#basis.root], true);
    const folds = [
      this.#basisFold,
      fold("Cursor", [this.#cursor.root], true),
      this.#motionFold,
      fold("Data", [this.#data.root], false),
      fold("Power form", [this.#formula.root], false),
      fold("Exercises", [this.#exercises.root], false),
    ];
    // The legend (a key to the canvas) heads the column, in no section: it stays when the basis
    // plot is hidden, whose section goes with it (the toolbar's "Basis functions" brings both back).
    // Exercise 5's readouts head it while that exercise is on: beside the canvas, right under it on a phone.
    layout.side.append(this.#exercises.strip, this.#legend.root, ...folds);
    this.#folds = new Folds(folds, layout.side);
    for (const f of folds) f.addEventListener("toggle", () => this.#opened(f));
    for (const type of ["pointerdown", "focusin"]) layout.root.addEventListener(type, () => this.reveal(), { capture: true });
    layout.basisToggle.addEventListener("change", () => setBasisVisible(host, layout.basisToggle.checked));
    layout.cubicToggle.addEventListener("change", () => host.commit(setCubic(host.state(), layout.cubicToggle.checked), "change"));
    layout.piecewiseToggle.addEventListener("change", () =>
      host.commit(setMode(host.state(), layout.piecewiseToggle.checked ? "piecewise" : "segment"), "change"),
    );
    layout.motionToggle.addEventListener("change", () => host.commit(setMotion(host.state(), layout.motionToggle.checked), "change"));
    layout.addSegment.addEventListener("click", () => {
      if (host.readonly()) return;
      const next = addSegment(host.state());
      host.commit({ ...next, view: viewIncluding(next.view, next.knots.slice(-2)) }, "change");
    });
    layout.removeSegment.addEventListener("click", () => !host.readonly() && host.commit(removeSegment(host.state()), "change"));
    layout.spacing.addEventListener("change", () => {
      const value = layout.spacing.value;
      layout.spacing.value = "";
      if ((value === "uniform" || value === "chord") && !host.readonly()) host.commit(spaceKnots(host.state(), value), "change");
    });
  }

  /**
   * Adds a closed section `name` holding `panel` right below the legend; its update() runs in
   * every frame (it must be cheap and defer its own costly work), its flush() with updateClosed().
   */
  addSection(name: string, panel: { root: HTMLElement; update(): void; flush(): void }): void {
    this.#legend.root.after(fold(name, [panel.root], false));
    this.#extra.push(panel);
  }

  #redrawRequest: (() => void) | null = null;
  /** The points the started challenges ask the curve to pass through (drawn on the canvas). */
  targets(): Vec2[] {
    return this.#exercises.targets();
  }

  /** Readout panels whose DOM may wait while they are scrolled out of view during a gesture. */
  readonly #deferrable = (): { root: HTMLElement; update(full?: boolean): void }[] => [this.#cursor, this.#motion, this.#data, this.#formula, this.#exercises];
  readonly #offScreen = new Set<Element>();
  readonly #stale = new Set<Element>();
  #observer: IntersectionObserver | null = null;
  /** Between connect() (the applet started) and disconnect(). */
  #connected = false;
  /** When the readouts were last brought up to date during a gesture (performance.now() ms). */
  #lastLive = -Infinity;
  #catchUp: ReturnType<typeof setTimeout> | null = null;
  /** Whether the first update has happened (see update). */
  #started = false;
  /** The plots wait for the next frame: the first frame after the start draws the stage alone (see draw). */
  #plotsLater = false;
  /** The next update leaves nothing waiting (see completeNext). */
  #complete = false;
  #drainTimer: ReturnType<typeof setTimeout> | null = null;

  /** Lets the panels ask the applet for a frame (their plots draw inside it). */
  onRedraw(request: () => void): void {
    this.#redrawRequest = request;
  }

  /**
   * Before the applet starts (see whenNear): the sections as the reader left them and the
   * readouts up to date, so a waiting applet has the height it will have once started.
   */
  prepare(): void {
    this.#folds.restore();
    this.update();
    this.#started = false; // the first frame still leaves the costly panels below the fold to the next
  }

  connect(): void {
    this.#connected = true;
    // Beside the stage the column waits (styles.css, .side.later): reading the plots' sizes now would lay it out.
    const waits = this.layout.side.classList.contains("later") && getComputedStyle(this.layout.side).contentVisibility === "hidden";
    this.#basis.connect(!waits);
    this.#motion.connect(!waits);
    // a panel that scrolls into view while it waits catches up (see update)
    this.#observer ??= followOutOfView(this.#deferrable().map((p) => p.root), this.#offScreen, (t) => this.#stale.has(t) && this.redraw());
  }

  /**
   * Shows the column's contents where they waited beside the stage (styles.css, `.side.later`:
   * not styled, laid out or focusable until now; the column's size is fixed, so nothing moves).
   * Called when the page is first idle after the applet's first frame (within REVEAL_MS), when a
   * pointer or the focus enters the applet, and by flush() (its full update, see completeNext).
   */
  reveal(): void {
    if (!this.layout.side.classList.contains("later")) return;
    this.layout.side.classList.remove("later");
    if (this.#connected) {
      // their sizes were left to the ResizeObserver while the column waited: read them now, so
      // the next frame (flush()'s too) draws the plots
      this.#basis.measure();
      this.#motion.measure();
    }
    this.redraw();
  }

  /** Whether the reveal waits for an idle moment already (see revealWhenIdle). */
  #revealAsked = false;

  /** Reveals the column when the page is next idle (within REVEAL_MS; without requestIdleCallback, in a task of its own), once the applet has drawn its first frame. */
  #revealWhenIdle(): void {
    if (this.#revealAsked) return;
    this.#revealAsked = true;
    const reveal = (): void => this.reveal();
    if (typeof requestIdleCallback === "function") requestIdleCallback(reveal, { timeout: REVEAL_MS });
    else setTimeout(reveal, 0);
  }

  disconnect(): void {
    this.#connected = false;
    this.#basis.disconnect();
    this.#motion.disconnect();
    if (this.#catchUp !== null) clearTimeout(this.#catchUp);
    this.#catchUp = null;
    if (this.#drainTimer !== null) clearTimeout(this.#drainTimer);
    this.#drainTimer = null;
    this.#observer?.disconnect();
    this.#observer = null;
    this.#offScreen.clear();
  }

  /**
   * Syncs every control and readout with the state (call inside the frame). With `live` (a drag
   * or playback in progress) the text readouts follow at most every LIVE_READOUT_MS — numbers
   * changing 60 times a second can't be read, and their layout would double a drag frame's cost;
   * the canvas and plots still follow every frame — and panels scrolled out of view wait until
   * they scroll into view. The next update that isn't live (the gesture's end) brings the visible
   * ones up to date at once and the rest one per task right after (see drain), so a long chain's
   * gesture doesn't end in one long frame.
   */
  update(live = false): void {
    const full = this.#complete;
    if (full) {
      this.#complete = false;
      this.#started = true;
      live = false;
      this.reveal();
    }
    const s = this.host.state();
    const l = this.layout;
    l.basisToggle.checked = s.basis.visible;
    l.cubicToggle.checked = s.basis.cubic;
    l.piecewiseToggle.checked = s.mode === "piecewise";
    l.motionToggle.checked = s.motion;
    setFlag(l.piecewiseTools, "hidden", s.mode !== "piecewise");
    const ro = this.host.readonly();
    setFlag(l.addSegment, "disabled", ro);
    setFlag(l.removeSegment, "disabled", ro || s.knots.length <= 2);
    setFlag(l.spacing, "disabled", ro);
    setFlag(this.#legend.cubic, "hidden", !s.basis.cubic);
    setFlag(this.#legend.septic, "hidden", !s.basis.septic);
    setFlag(this.#legend.parabola, "hidden", !s.figure7);
    // Shown or hidden at once even while its readout waits (hidden, it never scrolls into view).
    setFlag(this.#motion.root, "hidden", !s.motion);
    setFlag(this.#motionFold, "hidden", !s.motion);
    setFlag(this.#basisFold, "hidden", !s.basis.visible);
    LEGEND_TEXT[s.figure7 && s.mode === "segment" ? "figure7" : s.mode].forEach((text, i) => setText(this.#legend.segmentNames[i], text));
    this.#basis.update();
    this.#cursor.follow();
    for (const panel of this.#extra) panel.update();
    const now = performance.now();
    const wait = live ? LIVE_READOUT_MS - (now - this.#lastLive) : 0;
    if (live && wait <= 0) this.#lastLive = now;
    // The first frame shows the canvas and the panels at the top; the costly ones below the
    // fold (power form and arc length, exercises, motion) follow in the next frame.
    const first = !this.#started;
    this.#started = true;
    this.#plotsLater = first;
    if (first) setTimeout(() => this.redraw(), 0);
    let drain = false;
    for (const panel of this.#deferrable()) {
      const hidden = this.#offScreen.has(panel.root);
      if ((!full && this.#shut(panel)) || (first && (panel === this.#formula || panel === this.#exercises || panel === this.#motion)) || (live && (wait > 0 || hidden))) {
        this.#stale.add(panel.root);
        continue;
      }
      if (!full && hidden && this.#stale.has(panel.root)) {
        drain = true;
        continue;
      }
      this.#stale.delete(panel.root);
      panel.update(full);
    }
    if (drain && this.#drainTimer === null) this.#drainTimer = setTimeout(() => this.#drain(), 0);
    // A pointer held still mid-drag asks for no more frames: catch the readouts up anyway (not
    // once the gesture is over: this update brought them up to date, and a frame is saved).
    if (!live && this.#catchUp !== null) {
      clearTimeout(this.#catchUp);
      this.#catchUp = null;
    }
    if (wait > 0 && this.#catchUp === null) {
      this.#catchUp = setTimeout(() => {
        this.#catchUp = null;
        this.redraw();
      }, wait);
    }
  }

  /** Brings one waiting off-screen panel up to date, then schedules the next (none mid-gesture). */
  #drain(): void {
    this.#drainTimer = null;
    if (this.host.live()) return;
    const waiting = this.#deferrable().filter((p) => this.#stale.has(p.root) && this.#offScreen.has(p.root) && !this.#shut(p));
    if (waiting.length === 0) return;
    this.#stale.delete(waiting[0].root);
    waiting[0].update();
    if (waiting.length > 1) this.#drainTimer = setTimeout(() => this.#drain(), 0);
  }

  /**
   * A panel in a closed section has no size and no reader: its readouts wait until the section
   * opens (see the folds' toggle listener). The exercises are built the first time theirs opens;
   * once built they keep up even when closed (a started challenge is judged as the curve moves).
   */
  #shut(panel: { root: HTMLElement }): boolean {
    return !(panel === this.#exercises && this.#exercises.built) && panel.root.closest("details")?.open === false;
  }

  /**
   * A section opened: its waiting readouts catch up at once — once the applet has drawn its first
   * frame (a section restored open by prepare() waits for the start and that frame, as before).
   */
  #opened(section: HTMLDetailsElement): void {
    if (!section.open || !this.#started || !this.#connected) return;
    this.#updateWaiting((p) => section.contains(p.root));
  }

  /** Updates the waiting panels that `which` picks, now. */
  #updateWaiting(which: (panel: { root: HTMLElement }) => boolean): void {
    for (const panel of this.#deferrable()) {
      if (!this.#stale.has(panel.root) || !which(panel)) continue;
      this.#stale.delete(panel.root);
      panel.update();
    }
  }

  /** For flush(): the panels in closed sections brought up to date too (no frame needed: text only). */
  updateClosed(): void {
    this.#updateWaiting((p) => this.#shut(p));
    this.#basis.fillClosed();
    for (const panel of this.#extra) panel.flush();
  }

  /** Whether some readout or plot waits for a frame (scrolled out of view during a gesture, below the fold after the first frame, or in the column that waits beside the stage: see reveal); closed sections' don't count (see updateClosed). */
  get behind(): boolean {
    return this.#plotsLater || this.layout.side.classList.contains("later") || this.#deferrable().some((p) => this.#stale.has(p.root) && !this.#shut(p));
  }

  /** Makes the next update bring every readout up to date (for flush()). */
  completeNext(): void {
    this.#complete = true;
  }

  /** Asks for a redraw of the plots. */
  redraw(): void {
    this.#redrawRequest?.();
  }

  /**
   * Draws the plots; called inside the applet's animation frame. `live`: a gesture is under way
   * or about to start (a press), or playback runs — the motion plot's still layer is patched
   * rather than rebuilt, and its scales only grow (see MotionPanel.draw).
   */
  draw(live = false): void {
    if (this.#plotsLater) return this.#revealWhenIdle(); // the first frame: the stage first, the plots in the next frame
    this.#basis.draw();
    this.#motion.draw(live);
  }

  /** @internal The motion plot's still layer: layers built and panels repainted so far (for tests). */
  get motionStill(): { builds: number; repaints: number } {
    return this.#motion.stillStats;
  }
}
