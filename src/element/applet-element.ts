import type { CubicHermiteSpline, QuinticSpline } from "../core/index";
import type { AppState, HandleId, ViewState } from "../model/state";
import { sameEdits, type CommitKind } from "../model/commit";
import { parseState, serializeState } from "../model/parse-state";
import { stateEvent } from "./state-event";
import { handleKey, handleLabel, handlePosition } from "../model/handles";
import { openState, setView } from "../model/commands";
import { MIN_VIEW_SPAN } from "../model/limits";
import { clampView } from "../model/view-span";
import { fitView } from "../model/fit-view";
import { fitStage } from "../view/fit-stage";
import { HISTORY_LIMIT, History as UndoHistory } from "../model/history";
import { HISTORY_KNOT_BUDGET, stateWeight } from "../model/state-weight";
import type { Scene } from "../view/render-scene";
import { stageModel, type StageModel } from "../view/stage-model";
import { NO_STAGE_UI, sameUi, withDragged, withFocused, withHovered, type StageUi } from "../view/stage-ui";
import { toScreen, viewportFromView, type Viewport } from "../view/viewport";
import { Player } from "./player";
import { SceneOverlays } from "./scene-overlays";
import { FrameScheduler } from "./frame-scheduler";
import { SizedCanvas } from "./sized-canvas";
import { HandleLayer } from "./handle-layer";
import { buildLayout, type Layout } from "./layout";
import { SidePanels } from "./side-panels";
import type { PanelHost } from "./panel-host";
import { AttributeConfig, OBSERVED_ATTRIBUTES } from "./attribute-config";
import { StageRenderer } from "./stage-renderer";
import { StageGestures } from "./stage-gestures";
import { StageKeys } from "./stage-keys";
import { StageScroll } from "./stage-scroll";
import { whenNear } from "./near-viewport";
import { adoptStyles, initialState } from "./page-shared";
import { AppletMemory } from "./applet-memory";
import { Toolbar } from "./toolbar";
import { ThemeColors } from "./theme";
import { CurveCache } from "./curve-cache";
import { AppletProperties, reportPropertyErrors, upgradeProperties } from "./applet-properties";
import { AppletAccess } from "./applet-access";
/**
 * <quintic-hermite-applet>: drag q0..q5 (or a chain's knot handles) and watch the quintic
 * Hermite curve, its basis functions and its numbers answer. State in, state out:
 * `getState()`, `setState(state)`, and `input` / `change` events with the state as detail.
 * A thin shell: it holds the state and its history, commits changes and draws each frame; the
 * gestures (stage-gestures), keys (stage-keys), toolbar, side panels and the canvas's caches
 * (stage-renderer) each have an owner of their own. Every attribute is also a property
 * (applet-properties.ts); everything else here is #private, so a framework that sets properties
 * (React 19, Vue 3) can't overwrite an internal.
 */
export class QuinticHermiteApplet extends AppletProperties {
  static readonly observedAttributes = OBSERVED_ATTRIBUTES;

  #state: AppState = initialState();
  readonly #history = new UndoHistory<AppState>(this.#state, HISTORY_LIMIT, { weigh: stateWeight, max: HISTORY_KNOT_BUDGET });
  readonly #layout: Layout;
  readonly #stage: SizedCanvas;
  readonly #handles: HandleLayer;
  readonly #panels: SidePanels;
  readonly #scheduler = new FrameScheduler(() => this.#draw());
  readonly #renderer: StageRenderer;
  readonly #overlays = new SceneOverlays();
  readonly #gestures: StageGestures;
  readonly #keys: StageKeys;
  readonly #pageScroll: StageScroll;
  readonly #toolbar: Toolbar;
  readonly #player: Player;
  readonly #config: AttributeConfig;
  /** Hover, focus, drag and the dense chain's detail knot (see stage-ui.ts). */
  #ui: StageUi = NO_STAGE_UI;
  /** The last commit was an "input" of a canvas gesture (a drag, with a "change" to come). */
  #midGesture = false;
  readonly #curves = new CurveCache();
  readonly #colors: ThemeColors;
  #fitPending = true;
  #start = { cancel: (): void => undefined, now: (): void => undefined };
  /** The reader's work kept across reloads (see applet-memory.ts). */
  readonly #memory: AppletMemory;

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open", delegatesFocus: false });
    adoptStyles(root);
    this.#layout = buildLayout();
    root.append(this.#layout.root);
    this.#memory = new AppletMemory({ el: this, canvas: this.#layout.canvas, noteParent: this.#layout.root });
    // Native `input` events are composed and would escape the shadow root looking like ours.
    root.addEventListener("input", (ev) => ev.stopPropagation());
    this.#stage = new SizedCanvas(this.#layout.canvas, () => {
      if (this.#fitPending && this.#stage.width > 0) this.#fitNow("silent");
      this.#scheduler.request();
      // The first size arrives in a ResizeObserver callback, after layout and before paint:
      // drawing right away puts the curve into the page's first paint instead of a frame later.
      if (this.#scheduler.frames === 0) this.#scheduler.flush();
    });
    const host: PanelHost = {
      state: () => this.#state,
      spline: () => this.#spline(),
      timeSpline: () => this.#curves.timed(this.#state),
      cubic: () => this.#curves.cubic(this.#state.knots),
      commit: (next, kind) => this.#commit(next, kind),
      palette: () => this.#colors.palette,
      readonly: () => this.#config.readonly,
      isLocked: (id) => this.#config.isLocked(id),
      live: () => this.#midGesture,
      progress: this.#memory.progress,
    };
    const common = {
      ...host,
      rules: () => this.#config,
      viewport: () => this.#viewport(),
      focusHandle: (id: HandleId) => this.#handles.button(handleKey(id))?.focus({ preventScroll: true }),
      say: (message: string): void => void (this.#layout.live.textContent = message),
      announce: (id: HandleId) => this.#announce(id),
    };
    this.#renderer = new StageRenderer({
      requestFrame: () => this.#scheduler.request(),
      context: () => this.#stage.context(),
      pointer: () => ({ pressed: this.#gestures.pressed, hovered: this.#ui.hovered, idle: this.#gestures.idle }),
      sceneAhead: (id) => (id.knot < this.#state.knots.length ? this.#scene(this.#viewport(), withFocused(this.#ui, id)) : null),
    });
    this.#gestures = new StageGestures(
      this.#layout.canvas,
      {
        ...common,
        pickable: () => stageModel(this.#state, this.#ui, this.#viewport(), this.#config, false).pickable,
        cursorScreen: () => toScreen(this.#viewport(), this.#spline().point(this.#state.t)),
        pointer: (ev) => this.#stage.pointer(ev),
        setView: (view) => this.#setViewSilently(view),
        mark: (op) => this.#mark(op),
        pointed: (kind, id) => this.#setUi(kind === "hovered" ? withHovered(this.#ui, id) : withDragged(this.#ui, id)),
        focusStage: () => !this.matches(":focus-within") && this.#layout.stage.focus({ preventScroll: true }),
        wheelHint: () => this.#pageScroll.hint(),
        requestFrame: () => this.#scheduler.request(),
        gestureEnded: () => {
          this.#scheduler.flush();
          this.#renderer.gestureEnded();
        },
      },
      () => this.#toolbar.syncTool(),
    );
    const scrollHost = { viewport: () => this.#viewport(), setView: (view: ViewState) => this.#setViewSilently(view), grabs: (at: Touch) => this.#gestures.grabs(at) };
    this.#pageScroll = new StageScroll(this.#layout.stage, this.#layout.canvas, scrollHost);
    const keyHost = { ...common, undo: () => this.undo(), redo: () => this.redo(), commitMark: () => this.#history.commitMark(), flush: () => this.#scheduler.flush() };
    this.#keys = new StageKeys(keyHost, this.#gestures, this.#layout.stage);
    this.#handles = new HandleLayer((id, ev) => this.#keys.onHandleKey(id, ev), (id) => this.#setUi(withFocused(this.#ui, id)));
    this.#layout.stage.append(this.#handles.root, this.#gestures.obstacles.root);
    this.addEventListener("keydown", (ev) => this.#keys.onAppletKey(ev));
    this.#panels = new SidePanels(this.#layout, host);
    this.#panels.onRedraw(() => this.#scheduler.request());
    new AppletAccess(this.#layout, { ...common, flush: () => void this.flush(), setView: (view) => this.#setViewSilently(view) }, this.#panels);
    this.#player = new Player(host, () => this.#toolbar.syncPlay(), (tick) => this.#scheduler.animate(tick));
    this.#toolbar = new Toolbar(
      this.#layout,
      { ...host, canUndo: () => this.#history.canUndo, canRedo: () => this.#history.canRedo, fit: () => this.fit(), undo: () => this.undo(), redo: () => this.redo() },
      this.#player,
      this.#gestures,
    );
    this.#colors = new ThemeColors(this.#layout.root, () => this.#config.theme, () => this.#applyTheme());
    this.#config = new AttributeConfig(
      {
        state: () => this.#state,
        replace: (next, opts) => this.#replaceState(next, opts),
        optionsChanged: () => this.#applyTheme(),
        attribute: (name) => this.getAttribute(name),
      },
      this.#layout.alert,
    );
    reportPropertyErrors(this, (name, message) => this.#config.reject(name, message));
  }

  connectedCallback(): void {
    upgradeProperties(this, OBSERVED_ATTRIBUTES);
    adoptStyles(this.shadowRoot!); // moved into another document (an iframe) and back: its sheet
    this.#scheduler.pause();
    this.#memory.connect();
    // Waiting, its DOM shows the state (so its height is the started one's); the rest waits.
    this.#start = whenNear(this, () => (this.#panels.prepare(), this.#toolbar.sync()), () => {
      this.#colors.connect();
      this.#applyTheme();
      this.#panels.connect();
      this.#stage.connect();
      this.#gestures.connect();
      this.#scheduler.resume();
      this.#scheduler.request();
    });
  }

  disconnectedCallback(): void {
    this.#memory.disconnect();
    this.#start.cancel();
    this.#stage.disconnect();
    this.#gestures.disconnect();
    this.#panels.disconnect();
    this.#colors.disconnect();
    this.#scheduler.pause();
    this.#renderer.stop();
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    this.#config.apply(name, value);
  }

  /** A deep copy of the current state (plain JSON, version 1). */
  getState(): AppState {
    return serializeState(this.#state);
  }

  /**
   * Replaces the state after validating it; throws an Error naming the bad field and leaves
   * the applet unchanged when the state is invalid. Becomes one undo step — or, with
   * `{ history: "reset" }` (a page opening a link or saved work), the start of the history, so
   * Undo can't go past it. Fires no event.
   */
  setState(input: unknown, options: { history?: "push" | "reset" } = {}): void {
    const parsed = parseState(input);
    if (!parsed.ok) throw new Error(`setState: ${parsed.error}`);
    this.#endGesture();
    this.#fitPending = false;
    this.#commit(openState(parsed.value), "silent");
    if (options.history === "reset") this.#history.reset(this.#state);
    else this.#history.push(this.#state);
  }

  /** Re-frames the view on the curve and all handles. */
  fit(): void {
    this.#fitNow("change");
  }

  /** Undo the last edit, if any (a drag under way ends first, so it is the edit undone). */
  undo(): void {
    this.#gestures.end();
    const s = this.#history.undo();
    if (s) this.#commit(s, "change", false);
  }

  /** Redo the last undone edit, if any. */
  redo(): void {
    this.#gestures.end();
    const s = this.#history.redo();
    if (s) this.#commit(s, "change", false);
  }

  /**
   * Draws a pending frame now (for screenshots and tests), with every readout up to date and, at
   * rest after a drag, the canvas redrawn in full (see StageRenderer); returns frames drawn so far.
   */
  flush(): number {
    this.#start.now(); // an applet still waiting to near the viewport starts now
    if (this.#panels.behind) {
      this.#panels.completeNext();
      this.#scheduler.request();
    }
    this.#renderer.settleIfDue();
    this.#scheduler.flush();
    this.#panels.updateClosed();
    return this.#scheduler.frames;
  }

  /**
   * @internal How the frames were drawn so far (for tests): canvas frames, those over a still
   * layer, still layers built; the motion plot's still layers built and panels repainted.
   */
  drawStats(): { frames: number; layered: number; stillBuilds: number; motionBuilds: number; motionRepaints: number } {
    const m = this.#panels.motionStill;
    return { frames: this.#scheduler.frames, ...this.#renderer.stats, motionBuilds: m.builds, motionRepaints: m.repaints };
  }

  /** Drops a gesture in progress (the state it started from is being replaced). */
  #endGesture(): void {
    this.#gestures.drop();
    this.#midGesture = false;
  }

  /** State replacement for attribute handling: no history, no event. */
  #replaceState(next: AppState, opts: { fit?: boolean } = {}): void {
    this.#endGesture();
    if (opts.fit !== undefined) this.#fitPending = opts.fit;
    this.#state = next;
    this.#history.reset(next);
    if (this.#fitPending && this.#stage.width > 0) this.#fitNow("silent");
    this.#scheduler.request();
  }

  /**
   * The one way the state changes (see CommitKind). During a drag the history's mark is open:
   * `input` commits move its present, and the drag's end records the whole drag as one step.
   */
  #commit(next: AppState, kind: CommitKind, record = true): void {
    if (next === this.#state && kind === "silent") return;
    this.#state = next;
    // Live only while a canvas gesture is under way (it always ends in a "change" or endGesture);
    // typing, sliders and plot scrubs keep every readout current.
    if (kind !== "silent") this.#midGesture = kind === "input" && !this.#gestures.idle;
    if (kind === "input" && this.#history.marking) this.#history.replace(next);
    // The view and the t cursor are no edit: a change of them alone (Fit, the t slider, a pan)
    // moves the history's present along, so the next undo step starts from the view on screen.
    else if (!this.#history.marking && sameEdits(next, this.#history.present)) this.#history.replace(next);
    else if (kind === "change" && record) this.#history.push(next);
    this.#scheduler.request();
    if (kind !== "silent") this.dispatchEvent(stateEvent(kind, next));
  }

  /**
   * The drag's history mark: begin at drag start (from the state on screen: pans and zooms don't
   * move the history's present); commit records it as one step; cancel restores the state it
   * began with (a change); drop forgets it silently (the state is being replaced).
   */
  #mark(op: "begin" | "commit" | "cancel" | "drop"): void {
    if (op === "begin") {
      this.#history.replace(this.#state);
      this.#history.beginMark();
    } else if (op === "commit") this.#history.commitMark();
    else {
      const restored = this.#history.cancelMark();
      if (restored && op === "cancel") this.#commit(restored, "change", false);
    }
  }

  #fitNow(kind: CommitKind): void {
    this.#fitPending = false;
    const { width, height } = this.#stage;
    this.#commit(width > 0 && height > 0 ? fitStage(this.#state, width, height) : fitView(this.#state), kind, kind === "change");
  }

  /**
   * Pan/zoom: a view change that is no edit (no history, no event). Views narrower than
   * MIN_VIEW_SPAN or beyond MAX_VIEW are refused, so zooming can't reach float breakdown.
   */
  #setViewSilently(view: ViewState): void {
    const span = Math.min(view.xmax - view.xmin, view.ymax - view.ymin);
    if (!(span >= MIN_VIEW_SPAN)) return;
    const drawable = clampView(view);
    if (drawable.clamped) this.#layout.live.textContent = "Zoomed in as far as this distance from the origin allows.";
    this.#commit(setView(this.#state, drawable.view), "silent");
  }

  /** Changes the UI state; a frame is drawn when it differs. */
  #setUi(next: StageUi): void {
    const changed = !sameUi(this.#ui, next);
    this.#ui = next;
    if (changed) this.#scheduler.request();
  }

  #spline(): QuinticSpline {
    return this.#curves.quintic(this.#state.knots);
  }

  #cubic(): CubicHermiteSpline | null {
    return this.#state.basis.cubic ? this.#curves.cubic(this.#state.knots) : null;
  }

  #viewport(): Viewport {
    return viewportFromView(this.#state.view, this.#stage.width, this.#stage.height, this.#stage.dpr);
  }

  #applyTheme(): void {
    this.#colors.apply();
    this.#scheduler.request();
    this.#panels.redraw();
  }

  /** The stage view-model for `vp` with UI state `ui`. */
  #model(vp: Viewport, ui: StageUi = this.#ui): StageModel {
    return stageModel(this.#state, ui, vp, this.#config);
  }

  #draw(): void {
    if (this.#scheduler.frames === 1) performance.mark("qh:first-frame");
    this.#panels.update(this.#midGesture || this.#player.playing);
    this.#toolbar.sync();
    // Every DOM write comes before any canvas text: a canvas font inside a container-query
    // container forces a layout when the tree is dirty, so writes between draws cost one each.
    const ctx = this.#stage.context();
    if (ctx) {
      const vp = this.#viewport();
      this.#handles.follow(this.#state, vp, this.#config, this.#midGesture ? this.#gestures.dragged : null, this.#ui.focused);
      this.#gestures.obstacles.sync();
      this.#gestures.syncHint();
      this.#renderer.draw(ctx, this.#scene(vp, this.#ui));
    }
    this.#panels.draw(!this.#gestures.idle || this.#player.playing);
  }

  /** The canvas's scene for viewport `vp` and UI state `ui` (its curve pieces kept between frames). */
  #scene(vp: Viewport, ui: StageUi): Scene {
    const palette = this.#colors.palette;
    const spline = this.#spline();
    this.#overlays.selectedObstacle = this.#gestures.selectedObstacle;
    this.#overlays.targets = this.#panels.targets();
    const overlays = this.#overlays.layers(this.#state, spline, vp, palette, this.#gestures.draft(vp));
    return this.#renderer.compose({
      viewport: vp,
      palette,
      spline,
      cubic: this.#cubic(),
      handles: this.#model(vp, ui).sprites,
      cursorT: this.#state.t,
      cursorVectors: this.#player.playing || this.#state.motion || this.#state.arrows,
      overlays,
      piecewise: this.#state.mode === "piecewise",
    });
  }

  #announce(id: HandleId): void {
    if (id.knot >= this.#state.knots.length) return;
    const [x, y] = handlePosition(this.#state, id);
    this.#layout.live.textContent = `${handleLabel(this.#state, id)} at x ${x.toFixed(2)}, y ${y.toFixed(2)}`;
  }
}
