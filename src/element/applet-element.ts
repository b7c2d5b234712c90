import { CubicHermiteSpline, QuinticSpline } from "../core/index";
import type { Vec2 } from "../core/index";
import { HIT_RADIUS, IDLE, draggedHandle, hitTest, keyMove, nearestT, shouldZoom, step, wheelZoomFactor } from "../input/index";
import type { DragState, Effect, InputEvent, PointerKind } from "../input/index";
import type { AppState, HandleId, ViewState } from "../model/state";
import { defaultState } from "../model/defaults";
import { parseState, serializeState } from "../model/parse-state";
import { handleAnchor, handleIds, handleKey, handleLabel, handlePosition, handleRole, sameHandle } from "../model/handles";
import { appendKnotAt, moveHandle, removeKnot, setView, splitSegment, syncFigure7 } from "../model/commands";
import { removeObstacle, setComb, setPlay } from "../model/motion-commands";
import { MIN_VIEW_SPAN } from "../model/limits";
import { fitView } from "../model/fit-view";
import { History as UndoHistory } from "../model/history";
import { lightPalette, darkPalette } from "../view/palette";
import type { Palette } from "../view/palette";
import { renderScene, type Scene } from "../view/render-scene";
import { SegmentSampler } from "../view/segment-pieces";
import type { HandleSprite } from "../view/draw-handles";
import { panView, toScreen, toWorld, viewportFromView, visibleView, zoomView } from "../view/viewport";
import type { Viewport } from "../view/viewport";
import type { Ctx2D } from "../view/ctx";
import { drawObstacles } from "../view/draw-overlays";
import { BackdropLayer } from "./backdrop-layer";
import { StillLayer } from "./still-layer";
import { ObstacleTool } from "./obstacle-tool";
import { Player } from "./player";
import { SceneOverlays } from "./scene-overlays";
import { exportCanvasPng } from "./export-png";
import { FrameScheduler } from "./frame-scheduler";
import { SizedCanvas } from "./sized-canvas";
import { HandleLayer } from "./handle-layer";
import type { HandleView } from "./handle-layer";
import { buildLayout } from "./layout";
import type { Layout } from "./layout";
import { SidePanels } from "./side-panels";
import { AttributeConfig, OBSERVED_ATTRIBUTES } from "./attribute-config";
import stylesText from "./styles.css?inline";
import exercisesCss from "./exercises/exercises.css?inline";
import { setFlag } from "./dom";

/** How a state change is reported: `input` while it happens, `change` when an edit ends. */
export type CommitKind = "input" | "change" | "silent";

let sheet: CSSStyleSheet | null = null;
function styleSheet(): CSSStyleSheet {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(`${stylesText}\n${exercisesCss}`);
  }
  return sheet;
}

/**
 * <quintic-hermite-applet>: drag q0..q5 (or a chain's knot handles) and watch the quintic
 * Hermite curve, its basis functions and its numbers answer. State in, state out:
 * `getState()`, `setState(state)`, and `input` / `change` events with the state as detail.
 */
export class QuinticHermiteApplet extends HTMLElement {
  static readonly observedAttributes = OBSERVED_ATTRIBUTES;

  private state: AppState = defaultState();
  private readonly history = new UndoHistory<AppState>(this.state);
  private readonly layout: Layout;
  private readonly stage: SizedCanvas;
  private readonly handles: HandleLayer;
  private readonly panels: SidePanels;
  private readonly scheduler = new FrameScheduler(() => this.draw());
  private readonly backdrop = new BackdropLayer();
  private readonly stillLayer = new StillLayer();
  private stageSettleTimer: ReturnType<typeof setTimeout> | undefined;
  private prepareTimer: ReturnType<typeof setTimeout> | undefined;
  private readonly quinticPieces = new SegmentSampler();
  private readonly cubicPieces = new SegmentSampler();
  private readonly overlays = new SceneOverlays();
  private readonly obstacles: ObstacleTool;
  private readonly player: Player;
  /** The last commit was an "input" of a canvas gesture (a drag, with a "change" to come). */
  private midGesture = false;
  /** A dense chain's knot whose vector handles are shown (see vectorsShown); −1 for none. */
  private detailKnot = -1;
  private readonly config: AttributeConfig;
  private machine: DragState = IDLE;
  private dragStart: AppState | null = null;
  private hovered: HandleId | null = null;
  private focused: HandleId | null = null;
  private splineCache: { knots: AppState["knots"]; spline: QuinticSpline } | null = null;
  private cubicCache: { knots: AppState["knots"]; spline: CubicHermiteSpline } | null = null;
  private darkQuery: MediaQueryList | null = null;
  private fitPending = true;

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open", delegatesFocus: false });
    root.adoptedStyleSheets = [styleSheet()];
    this.layout = buildLayout();
    root.append(this.layout.root);
    // Native `input` events are composed and would escape the shadow root looking like ours.
    root.addEventListener("input", (ev) => ev.stopPropagation());
    this.stage = new SizedCanvas(this.layout.canvas, () => {
      if (this.fitPending && this.stage.width > 0) this.fitNow("silent");
      this.scheduler.request();
      // The first size arrives in a ResizeObserver callback, after layout and before paint:
      // drawing right away puts the curve into the page's first paint instead of a frame later.
      if (this.scheduler.frames === 0) this.scheduler.flush();
    });
    this.handles = new HandleLayer(
      (id, ev) => this.onHandleKey(id, ev),
      (id) => {
        this.focused = id;
        if (id && id.path === undefined) this.detailKnot = id.knot;
        this.scheduler.request();
      },
    );
    this.layout.stage.append(this.handles.root);
    const host = {
      state: () => this.state,
      spline: () => this.spline(),
      commit: (next: AppState, kind: CommitKind) => this.commit(next, kind),
      palette: () => this.palette(),
      readonly: () => this.config.readonly,
      isLocked: (id: HandleId) => this.config.isLocked(id),
      live: () => this.midGesture,
    };
    this.panels = new SidePanels(this.layout, host);
    this.panels.onRedraw(() => this.scheduler.request());
    this.player = new Player(host, () => this.syncPlayButton());
    this.obstacles = new ObstacleTool({ ...host, say: (m) => (this.layout.live.textContent = m) });
    this.config = new AttributeConfig(this, this.layout.alert);
    this.wireStage();
    this.wireToolbar();
  }

  connectedCallback(): void {
    this.darkQuery = globalThis.matchMedia?.("(prefers-color-scheme: dark)") ?? null;
    this.darkQuery?.addEventListener("change", this.onSchemeChange);
    this.applyTheme();
    this.panels.connect();
    this.stage.connect();
    this.scheduler.request();
  }

  disconnectedCallback(): void {
    this.stage.disconnect();
    this.panels.disconnect();
    this.darkQuery?.removeEventListener("change", this.onSchemeChange);
    this.scheduler.cancel();
    clearTimeout(this.stageSettleTimer);
    this.stageSettleTimer = undefined;
    clearTimeout(this.prepareTimer);
    this.prepareTimer = undefined;
  }

  attributeChangedCallback(name: string, _old: string | null, value: string | null): void {
    this.config.apply(name, value);
  }

  /** A deep copy of the current state (plain JSON, version 1). */
  getState(): AppState {
    return serializeState(this.state);
  }

  /**
   * Replaces the state after validating it; throws an Error naming the bad field and leaves
   * the applet unchanged when the state is invalid. Becomes one undo step; fires no event.
   */
  setState(input: unknown): void {
    const parsed = parseState(input);
    if (!parsed.ok) throw new Error(`setState: ${parsed.error}`);
    this.endGesture();
    this.fitPending = false;
    this.commit(parsed.value, "silent");
    this.history.push(this.state);
  }

  /** Re-frames the view on the curve and all handles. */
  fit(): void {
    this.fitNow("change");
  }

  /** Undo the last edit, if any. */
  undo(): void {
    const s = this.history.undo();
    if (s) this.commit(s, "change", false);
  }

  /** Redo the last undone edit, if any. */
  redo(): void {
    const s = this.history.redo();
    if (s) this.commit(s, "change", false);
  }

  /**
   * Draws a pending frame now (for screenshots and tests), with every readout up to date and, at
   * rest after a drag, the canvas redrawn in full (see settleStage); returns frames drawn so far.
   */
  flush(): number {
    if (this.panels.behind) {
      this.panels.completeNext();
      this.scheduler.request();
    }
    if (this.stageSettleTimer !== undefined && this.machine.kind === "idle") this.settleNow();
    this.scheduler.flush();
    return this.scheduler.frames;
  }

  /** Drops a gesture in progress (the state it started from is being replaced). */
  private endGesture(): void {
    if (this.machine.kind === "idle") return;
    const m = this.machine;
    for (const id of m.kind === "pinching" ? [m.a.pointerId, m.b.pointerId] : [m.pointerId]) {
      if (this.layout.canvas.hasPointerCapture(id)) this.layout.canvas.releasePointerCapture(id);
    }
    this.machine = IDLE;
    this.dragStart = null;
    this.midGesture = false;
  }

  /** @internal State replacement used by attribute handling: no history, events optional. */
  replaceState(next: AppState, opts: { fit?: boolean } = {}): void {
    this.endGesture();
    if (opts.fit) this.fitPending = true;
    this.state = next = syncFigure7(next);
    this.midGesture = false;
    this.history.reset(next);
    if (this.fitPending && this.stage.width > 0) this.fitNow("silent");
    this.refresh();
  }

  /** @internal The current state without copying (read-only use). */
  currentState(): AppState {
    return this.state;
  }

  /** @internal Re-applies theme and options after an attribute change. */
  optionsChanged(): void {
    this.applyTheme();
    this.refresh();
  }

  private commit(next: AppState, kind: CommitKind, record = true): void {
    if (next === this.state && kind === "silent") return;
    this.state = next = syncFigure7(next);
    // Live only while a canvas gesture is under way (it always ends in a "change" or endGesture);
    // typing, sliders and plot scrubs keep every readout current.
    if (kind !== "silent") this.midGesture = kind === "input" && this.machine.kind !== "idle";
    if (kind === "change" && record) this.history.push(next);
    this.refresh();
    if (kind !== "silent") this.emit(kind);
  }

  /** Marks everything for the next frame: canvas, plots and the DOM readouts update there, once. */
  private refresh(): void {
    this.scheduler.request();
  }

  private emit(kind: "input" | "change"): void {
    this.dispatchEvent(new CustomEvent(kind, { detail: this.getState(), bubbles: true, composed: true }));
  }

  private fitNow(kind: CommitKind): void {
    this.fitPending = false;
    const aspect = this.stage.width > 0 && this.stage.height > 0 ? this.stage.width / this.stage.height : undefined;
    this.commit(fitView(this.state, aspect), kind, kind === "change");
  }

  private spline(): QuinticSpline {
    const knots = this.state.knots;
    if (this.splineCache?.knots !== knots) this.splineCache = { knots, spline: new QuinticSpline(knots) };
    return this.splineCache.spline;
  }

  private cubic(): CubicHermiteSpline | null {
    if (!this.state.basis.cubic) return null;
    const knots = this.state.knots;
    if (this.cubicCache?.knots !== knots) this.cubicCache = { knots, spline: new CubicHermiteSpline(knots) };
    return this.cubicCache.spline;
  }

  private viewport(): Viewport {
    return viewportFromView(this.state.view, this.stage.width, this.stage.height, this.stage.dpr);
  }

  private palette(): Palette {
    return this.isDark() ? darkPalette : lightPalette;
  }

  private isDark(): boolean {
    const theme = this.config.theme;
    return theme === "dark" || (theme === "auto" && !!this.darkQuery?.matches);
  }

  private readonly onSchemeChange = (): void => this.applyTheme();

  private applyTheme(): void {
    const p = this.palette();
    const el = this.layout.root;
    el.classList.toggle("dark", this.isDark());
    const vars: Record<string, string> = {
      "--qh-bg": p.background,
      "--qh-canvas": p.background,
      "--qh-fg": p.text,
      "--qh-muted": p.textMuted,
      "--qh-position": p.position,
      "--qh-velocity": p.velocity,
      "--qh-acceleration": p.acceleration,
      "--qh-focus": p.focus,
      "--qh-warning": p.warning,
      "--qh-accent": p.focus,
      "--qh-border": this.isDark() ? "#3a4350" : "#d5dae1",
      "--qh-border-strong": this.isDark() ? "#5b6675" : "#9aa4b1",
      "--qh-panel": this.isDark() ? "#181c22" : "#f6f8fa",
      "--qh-alert-bg": this.isDark() ? "#3b1d1d" : "#fff1f0",
    };
    for (const [k, v] of Object.entries(vars)) el.style.setProperty(k, v);
    this.scheduler.request();
    this.panels.redraw();
  }

  // ——— drawing ———

  /**
   * The handles as the view draws them. With many handles (long chains) only positions are
   * labelled, and beyond that only the hovered, focused and dragged ones; handles whose arrow
   * lies wholly off-canvas are not drawn, nor a dense chain's vectors (see vectorsShown) — their
   * focusable buttons still exist.
   */
  private sprites(vp: Viewport, forDrawing = true): HandleSprite[] {
    const s = this.state;
    const dragged = draggedHandle(this.machine);
    const shown = forDrawing ? this.vectorsShown(vp) : null;
    const all = handleIds(s);
    const ids = all.filter((id) => this.showsHandle(id, shown));
    const labelAll = all.length <= LABEL_ALL_MAX;
    const labelPositions = all.length <= LABEL_POSITIONS_MAX;
    const out: HandleSprite[] = [];
    for (const id of ids) {
      const key = handleKey(id);
      const screen = toScreen(vp, handlePosition(s, id));
      const from = id.kind === "p" ? undefined : toScreen(vp, handleAnchor(s, id));
      if (forDrawing && offCanvas(vp, screen, from)) continue;
      const hovered = !!this.hovered && handleKey(this.hovered) === key;
      const focused = !!this.focused && handleKey(this.focused) === key;
      const active = !!dragged && handleKey(dragged) === key;
      const labelled = hovered || focused || active || labelAll || (labelPositions && id.kind === "p");
      out.push({
        id,
        kind: id.kind,
        screen,
        from,
        label: labelled ? (s.mode === "segment" ? handleLabel(s, id) : shortLabel(id)) : "",
        hovered,
        focused,
        active,
        locked: this.config.isLocked(id),
      });
    }
    return out;
  }

  private draw(): void {
    if (this.scheduler.frames === 1) performance.mark("qh:first-frame");
    this.panels.update(this.midGesture || this.player.playing);
    setFlag(this.layout.undo, "disabled", !this.history.canUndo);
    setFlag(this.layout.redo, "disabled", !this.history.canRedo);
    this.syncMotionTools();
    // Every DOM write comes before any canvas text: a canvas font inside a container-query
    // container forces a layout when the tree is dirty, so writes between draws cost one each.
    const ctx = this.stage.context();
    if (ctx) {
      const vp = this.viewport();
      const sprites = this.sprites(vp);
      this.syncHandleButtons(vp, sprites);
      const scene = this.scene(vp, sprites);
      const pressed = this.pressedChainKnot(scene);
      if (!this.stillLayer.draw(ctx, scene, pressed)) {
        // Forget a drag's layer, but keep one built ahead of a press (it is checked at the press);
        // where no layer may be used (segment mode, a short chain, overlays), free its memory.
        if (pressed === undefined && this.machine.kind === "idle") this.stillLayer.free();
        else if (this.stillLayer.prepared === null || pressed === undefined) this.stillLayer.drop();
        renderScene(ctx, scene);
      } else if (pressed === null) {
        this.settleStage();
      }
      if (pressed === null) this.prepareStillSoon();
    }
    this.panels.draw(this.machine.kind !== "idle" || this.player.playing);
  }

  /** The canvas's scene for viewport `vp` with handles `sprites` (its curve pieces kept between frames). */
  private scene(vp: Viewport, sprites: HandleSprite[]): Scene {
    const palette = this.palette();
    const spline = this.spline();
    const cubic = this.cubic();
    return {
      viewport: vp,
      palette,
      backdrop: this.backdrop.get(vp, palette),
      spline,
      cubic,
      handles: positionsOnTop(sprites),
      cursorT: this.state.t,
      cursorVectors: this.player.playing || this.state.motion,
      overlays: this.overlayLayers(vp, palette),
      piecewise: this.state.mode === "piecewise",
      pieces: { quintic: this.quinticPieces.pieces(spline, vp), cubic: cubic && this.cubicPieces.pieces(cubic, vp) },
    };
  }

  /**
   * The pointer rests on a long chain's handle: build the still layer for its knot in a timer
   * task PREPARE_STILL_MS later, if it is still there, so that a press finds it ready instead of
   * spending its first frame on it (a layer that still fits costs nothing). Touch has no hover:
   * there the press builds it.
   */
  private prepareStillSoon(): void {
    const h = this.hovered;
    if (!h || h.path !== undefined || this.machine.kind !== "idle") return;
    clearTimeout(this.prepareTimer);
    this.prepareTimer = setTimeout(() => {
      this.prepareTimer = undefined;
      const now = this.hovered;
      const ctx = this.stage.context();
      if (!now || now.knot !== h.knot || now.path !== undefined || h.knot >= this.state.knots.length || this.machine.kind !== "idle" || !ctx) return;
      // The scene as the drag will see it: drag-start focuses the handle it moves. (The press
      // frame sees no handle focused, the stage having taken the focus, which for the layer's
      // key is the same: the focus is on this knot's own handle either way.)
      const focused = this.focused;
      this.focused = now;
      try {
        const vp = this.viewport();
        const scene = this.scene(vp, this.sprites(vp));
        if (this.pressedChainKnot(scene) === null) this.stillLayer.prepare(scene, h.knot);
      } finally {
        this.focused = focused;
      }
    }, PREPARE_STILL_MS);
  }

  /**
   * A frame after a drag reused its still layer (cheap, so the drag's last frame is quick): once
   * things are quiet, redraw in full, so the picture at rest never depends on how it was reached
   * (the layered one may differ from it in anti-aliasing at redrawn edges).
   */
  private settleStage(): void {
    clearTimeout(this.stageSettleTimer);
    this.stageSettleTimer = setTimeout(() => {
      if (this.machine.kind === "idle") this.settleNow();
      else this.stageSettleTimer = undefined;
    }, STAGE_SETTLE_MS);
  }

  private settleNow(): void {
    clearTimeout(this.stageSettleTimer);
    this.stageSettleTimer = undefined;
    // Drawn in full from now on; the layer is kept for the next press on the same knot.
    this.stillLayer.release();
    this.scheduler.request();
  }

  /**
   * @internal How the frames were drawn so far (for tests): canvas frames, those over a still
   * layer, still layers built; the motion plot's still layers built and panels repainted.
   */
  drawStats(): { frames: number; layered: number; stillBuilds: number; motionBuilds: number; motionRepaints: number } {
    const m = this.panels.motionStill;
    return { frames: this.scheduler.frames, layered: this.stillLayer.frames, stillBuilds: this.stillLayer.builds, motionBuilds: m.builds, motionRepaints: m.repaints };
  }

  /**
   * For StillLayer.draw: the knot of the chain handle pressed or being dragged; null when a still
   * layer may be used but no chain handle is pressed (a drag's layer is then reused while it
   * still fits and until the picture settles: the frame that ends a drag, a cursor moving; a
   * layer prepared ahead of a press is not); undefined when none may be (segment
   * mode, fewer than STILL_LAYER_KNOTS knots, overlays shown).
   */
  private pressedChainKnot(scene: Scene): number | null | undefined {
    if (this.state.mode !== "piecewise" || this.state.knots.length < STILL_LAYER_KNOTS) return undefined;
    if ((scene.overlays?.length ?? 0) > 0) return undefined;
    const m = this.machine;
    const d = m.kind === "dragging" ? m.id : m.kind === "pointing" ? m.hit : null;
    return d && d.path === undefined ? d.knot : null;
  }

  private overlayLayers(vp: Viewport, palette: Palette): ((ctx: Ctx2D) => void)[] {
    this.overlays.selectedObstacle = this.obstacles.selected;
    const layers = this.overlays.layers(this.state, this.spline(), vp, palette);
    const draft = this.obstacles.draft;
    // The rectangle being drawn: just the rectangle (no re-analysis of a preview state).
    if (draft) layers.push((ctx) => drawObstacles(ctx, [draft], vp, palette, NO_HITS, 0, this.state.obstacles.length));
    return layers;
  }

  /**
   * The focusable buttons follow the handles. During a handle drag only those of the knot being
   * dragged (and the focused one) are renamed and moved — on a long chain rewriting hundreds of
   * invisible buttons was a tenth of the frame; the gesture's end brings all up to date.
   */
  private syncHandleButtons(vp: Viewport, sprites: HandleSprite[]): void {
    const ids = handleIds(this.state);
    const d = draggedHandle(this.machine);
    if (this.midGesture && d !== null && this.handles.size === ids.length) {
      const f = this.focused;
      const few = ids.filter((id) => (id.knot === d.knot && id.path === d.path) || (f !== null && sameHandle(id, f)));
      const s = this.state;
      this.handles.updateSome(few.map((id) => this.handleView({ id, kind: id.kind, screen: toScreen(vp, handlePosition(s, id)), label: "", locked: this.config.isLocked(id) })));
      return;
    }
    this.handles.update((sprites.length === ids.length ? sprites : this.sprites(vp, false)).map((sp) => this.handleView(sp)));
  }

  private handleView(sp: HandleSprite): HandleView {
    const s = this.state;
    const [x, y] = handlePosition(s, sp.id);
    const label = handleLabel(s, sp.id);
    const role = s.mode === "segment" ? `: ${handleRole(sp.id)}` : "";
    return {
      id: sp.id,
      key: handleKey(sp.id),
      name: `${label}${role}, x ${x.toFixed(2)}, y ${y.toFixed(2)}`,
      screen: sp.screen,
      disabled: this.config.readonly || !!sp.locked,
    };
  }

  // ——— pointer input ———

  private wireStage(): void {
    const canvas = this.layout.canvas;
    canvas.addEventListener("pointerdown", (ev) => this.onPointer(ev, "down"));
    canvas.addEventListener("pointermove", (ev) => this.onPointer(ev, ev.buttons === 0 && this.machine.kind === "idle" ? "hover" : "move"));
    canvas.addEventListener("pointerup", (ev) => this.onPointer(ev, "up"));
    canvas.addEventListener("pointercancel", (ev) => this.onPointer(ev, "cancel"));
    canvas.addEventListener("pointerleave", () => {
      if (this.hovered && this.machine.kind === "idle") {
        this.hovered = null;
        this.scheduler.request();
      }
    });
    canvas.addEventListener("wheel", (ev) => this.onWheel(ev), { passive: false });
    canvas.addEventListener("dblclick", (ev) => this.onDoubleClick(ev));
    canvas.addEventListener("contextmenu", (ev) => {
      if (this.machine.kind !== "idle") ev.preventDefault();
    });
    this.addEventListener("keydown", (ev) => this.onHostKey(ev));
  }

  /**
   * Level of detail for dense chains: with more than DENSE_KNOTS knots on the canvas, vector
   * handles (overlapping into a blur there) are drawn and picked up only for the knot last
   * pointed at, focused or dragged — returned here, −1 for none; null when all are shown.
   */
  private vectorsShown(vp: Viewport): number | null {
    const s = this.state;
    if (s.knots.length <= DENSE_KNOTS) return null;
    let onCanvas = 0;
    for (const k of s.knots) {
      const [x, y] = toScreen(vp, k.p);
      if (x >= 0 && y >= 0 && x <= vp.width && y <= vp.height && ++onCanvas > DENSE_KNOTS) break;
    }
    if (onCanvas <= DENSE_KNOTS) return null;
    // Sticky: the knot last pointed at (or focused) keeps its vectors, so the pointer can travel
    // to them; a focused handle is shown anyway (see showsHandle).
    const of = draggedHandle(this.machine) ?? this.hovered;
    if (of && of.path === undefined) this.detailKnot = of.knot;
    return this.detailKnot < s.knots.length ? this.detailKnot : -1;
  }

  /** Whether handle `id` is drawn and picked up, given vectorsShown's answer `shown`. */
  private showsHandle(id: HandleId, shown: number | null): boolean {
    return shown === null || id.kind === "p" || id.knot === shown || (this.focused !== null && sameHandle(id, this.focused));
  }

  private hitPoints(vp: Viewport): { id: HandleId; screen: Vec2 }[] {
    if (this.config.readonly) return [];
    const shown = this.vectorsShown(vp);
    const points = handleIds(this.state)
      .filter((id) => !this.config.isLocked(id) && this.showsHandle(id, shown))
      .map((id) => ({ id, screen: toScreen(vp, handlePosition(this.state, id)) }));
    // Same order as drawn: where a zero vector puts its handle on its position, the position
    // (drawn on top) is what a press picks up; the vector can still be typed or stepped out.
    return positionsOnTop(points);
  }

  /** Whether the handle nearest `pos` (within the hit radius) is a locked one. */
  private lockedHit(vp: Viewport, pos: Vec2): boolean {
    if (this.config.locked.size === 0) return false;
    const shown = this.vectorsShown(vp);
    const all = handleIds(this.state)
      .filter((id) => this.showsHandle(id, shown))
      .map((id) => ({ id, screen: toScreen(vp, handlePosition(this.state, id)) }));
    const hit = hitTest(all, pos);
    return !!hit && this.config.isLocked(hit);
  }

  private onPointer(ev: PointerEvent, type: "down" | "hover" | "move" | "up" | "cancel"): void {
    const pos = this.stage.pointer(ev) as Vec2;
    const vp = this.viewport();
    if (type !== "down" && type !== "hover" && this.obstacles.owns(ev.pointerId)) {
      if (type === "move") this.obstacles.move(toWorld(vp, pos));
      else if (type === "up") this.obstacles.up();
      else this.obstacles.cancel();
      this.syncObstacleButton();
      this.scheduler.request();
      return;
    }
    let input: InputEvent;
    if (type === "down") {
      if (!this.matches(":focus-within")) this.layout.stage.focus({ preventScroll: true });
      // Pressing a locked handle does nothing (not even a pan): the student sees it is held.
      if (!this.config.readonly && this.lockedHit(vp, pos)) return;
      const points = this.hitPoints(vp);
      const hit = hitTest(points, pos);
      if (!hit && !this.config.readonly && ev.button === 0 && this.obstacles.down(ev.pointerId, toWorld(vp, pos))) {
        this.layout.canvas.setPointerCapture(ev.pointerId);
        this.syncObstacleButton();
        this.scheduler.request();
        return;
      }
      const handleScreen = hit ? points.find((p) => handleKey(p.id) === handleKey(hit))!.screen : null;
      input = { type: "down", pointerId: ev.pointerId, pos, button: ev.button, pointerType: pointerKind(ev.pointerType), hit, handleScreen };
    } else if (type === "hover") {
      input = { type: "hover", pos, hit: hitTest(this.hitPoints(vp), pos) };
    } else if (type === "cancel") {
      input = { type: "cancel", pointerId: ev.pointerId };
    } else {
      input = { type, pointerId: ev.pointerId, pos };
    }
    this.run(input, vp);
    // A press on a handle: draw now, while the pointer hasn't moved — a long chain whose still
    // layer wasn't built during the hover (touch) builds it in this frame, not the first move's.
    if (this.machine.kind === "pointing" && this.machine.hit) this.scheduler.request();
    // A gesture ended: bring canvas and handle elements up to date now, so whatever reads them
    // next (a test, a screen reader) sees the final positions, not the previous frame's.
    if (type === "up" || type === "cancel") {
      this.scheduler.flush();
      // A press that never moved drew over the still layer and asks for no frame: settle too.
      if (this.stillLayer.holding && this.stageSettleTimer === undefined) this.settleStage();
    }
    if (type === "hover") {
      const hit = (input as { hit: HandleId | null }).hit;
      const changed = (hit ? handleKey(hit) : "") !== (this.hovered ? handleKey(this.hovered) : "");
      this.hovered = hit;
      if (changed) this.scheduler.request();
    }
  }

  private run(input: InputEvent, vp: Viewport): void {
    const { state, effects } = step(this.machine, input);
    this.machine = state;
    for (const effect of effects) vp = this.execute(effect, vp);
  }

  private execute(effect: Effect, vp: Viewport): Viewport {
    const canvas = this.layout.canvas;
    switch (effect.type) {
      case "capture":
        try {
          canvas.setPointerCapture(effect.pointerId);
        } catch {
          /* the pointer may already be gone */
        }
        break;
      case "release":
        if (canvas.hasPointerCapture(effect.pointerId)) canvas.releasePointerCapture(effect.pointerId);
        break;
      case "drag-start":
        this.dragStart = this.state;
        this.handles.button(handleKey(effect.id))?.focus({ preventScroll: true });
        break;
      case "drag":
        this.commit(moveHandle(this.state, effect.id, toWorld(vp, effect.handleScreen)), "input");
        break;
      case "drag-end":
        this.dragStart = null;
        this.commit(this.state, "change");
        this.announce(effect.id);
        break;
      case "drag-cancel":
        if (this.dragStart) this.commit(this.dragStart, "change", false);
        this.dragStart = null;
        break;
      case "pan":
        this.setViewSilently(panView(vp, effect.dx, effect.dy));
        return this.viewport();
      case "pinch":
        this.setViewSilently(zoomView(vp, effect.factor, effect.center));
        return this.viewport();
      case "cursor":
        canvas.style.cursor = effect.cursor;
        break;
      case "click":
        break;
    }
    return vp;
  }

  private onWheel(ev: WheelEvent): void {
    if (!shouldZoom(this.matches(":focus-within"), ev.ctrlKey)) return;
    ev.preventDefault();
    const factor = wheelZoomFactor(ev.deltaY, ev.deltaMode as 0 | 1 | 2, ev.ctrlKey);
    const vp = this.viewport();
    this.setViewSilently(zoomView(vp, factor, this.stage.pointer(ev) as Vec2));
  }

  /**
   * Pan/zoom: a view change that is no edit (no history, no event). Views narrower than
   * MIN_VIEW_SPAN or beyond MAX_VIEW are refused, so zooming can't reach float breakdown.
   */
  private setViewSilently(view: ViewState): void {
    const span = Math.min(view.xmax - view.xmin, view.ymax - view.ymin);
    if (!(span >= MIN_VIEW_SPAN)) return;
    this.commit(setView(this.state, view), "silent");
  }

  /**
   * Piecewise mode: double-clicking the curve splits its segment there (shape unchanged);
   * double-clicking empty canvas appends a knot at that point.
   */
  private onDoubleClick(ev: MouseEvent): void {
    if (this.state.mode !== "piecewise" || this.config.readonly) return;
    const pos = this.stage.pointer(ev) as Vec2;
    const vp = this.viewport();
    if (hitTest(this.hitPoints(vp), pos)) return;
    ev.preventDefault();
    const spline = this.spline();
    let best: { t: number; distance: number } | null = null;
    for (let k = 0; k < spline.segmentCount; k++) {
      const hit = nearestT((t) => toScreen(vp, spline.point(t)), this.state.knots[k].t, this.state.knots[k + 1].t, pos, 48);
      if (hit && (!best || hit.distance < best.distance)) best = hit;
    }
    if (best && best.distance <= HIT_RADIUS) {
      const seg = spline.segmentIndex(best.t);
      const t0 = this.state.knots[seg].t;
      const t1 = this.state.knots[seg + 1].t;
      const margin = (t1 - t0) * 1e-3;
      if (best.t > t0 + margin && best.t < t1 - margin) this.commit(splitSegment(this.state, best.t), "change");
      return;
    }
    this.commit(appendKnotAt(this.state, toWorld(vp, pos)), "change");
  }

  // ——— keyboard ———

  private onHandleKey(id: HandleId, ev: KeyboardEvent): void {
    if (this.config.readonly || this.config.isLocked(id)) return;
    if ((ev.key === "Delete" || ev.key === "Backspace") && this.state.mode === "piecewise") {
      ev.preventDefault();
      if (this.state.knots.length <= 2) return;
      // A drag in progress ends here (as it stands), so it can't go on with a knot that is gone.
      if (this.machine.kind === "dragging") this.history.push(this.state);
      this.endGesture();
      this.commit(removeKnot(this.state, id.knot), "change");
      this.layout.live.textContent = `Knot ${id.knot} removed; ${this.state.knots.length} knots left`;
      this.scheduler.flush();
      const next = handleIds(this.state).find((h) => h.knot === Math.min(id.knot, this.state.knots.length - 1) && h.kind === "p");
      if (next) this.handles.button(handleKey(next))?.focus({ preventScroll: true });
      return;
    }
    const span = visibleSpan(visibleView(this.viewport()));
    const pos = handlePosition(this.state, id);
    const next = keyMove(pos, ev.key, { shift: ev.shiftKey, alt: ev.altKey }, span);
    if (!next) return;
    ev.preventDefault();
    this.commit(moveHandle(this.state, id, next), "change");
    this.announce(id);
    this.scheduler.flush();
  }

  private onHostKey(ev: KeyboardEvent): void {
    const onStage = ev.composedPath()[0] === this.layout.stage;
    if ((ev.key === "Delete" || ev.key === "Backspace") && onStage && this.obstacles.selected !== null && !this.config.readonly) {
      ev.preventDefault();
      const i = this.obstacles.selected;
      this.obstacles.selected = null;
      this.commit(removeObstacle(this.state, i), "change");
      this.layout.live.textContent = `Obstacle ${i + 1} removed`;
      return;
    }
    if (ev.key === "Escape" && this.machine.kind !== "idle") {
      ev.preventDefault();
      this.run({ type: "escape" }, this.viewport());
      return;
    }
    const mod = ev.ctrlKey || ev.metaKey;
    if (mod && (ev.key === "z" || ev.key === "Z") && !isTextField(ev)) {
      ev.preventDefault();
      if (ev.shiftKey) this.redo();
      else this.undo();
    } else if (mod && (ev.key === "y" || ev.key === "Y") && !isTextField(ev)) {
      ev.preventDefault();
      this.redo();
    }
  }

  private announce(id: HandleId): void {
    if (id.knot >= this.state.knots.length) return;
    const [x, y] = handlePosition(this.state, id);
    this.layout.live.textContent = `${handleLabel(this.state, id)} at x ${x.toFixed(2)}, y ${y.toFixed(2)}`;
  }

  private wireToolbar(): void {
    const l = this.layout;
    l.fit.addEventListener("click", () => this.fit());
    l.undo.addEventListener("click", () => this.undo());
    l.redo.addEventListener("click", () => this.redo());
    l.play.addEventListener("click", () => this.player.toggle());
    l.loop.addEventListener("change", () => this.commit(setPlay(this.state, { loop: l.loop.checked }), "change"));
    l.duration.addEventListener("change", () => {
      const d = Number(l.duration.value);
      if (Number.isFinite(d)) this.commit(setPlay(this.state, { duration: d }), "change");
      l.duration.value = String(this.state.play.duration);
    });
    l.comb.addEventListener("change", () => this.commit(setComb(this.state, l.comb.checked), "change"));
    l.drawObstacle.addEventListener("click", () => {
      this.obstacles.armed = !this.obstacles.armed && !this.config.readonly;
      this.syncObstacleButton();
    });
    l.exportPng.addEventListener("click", () => exportCanvasPng(this.layout.canvas, "quintic-hermite.png"));
    this.syncPlayButton();
  }

  /** Loop, duration and comb controls follow the state (undo, setState, links). */
  private syncMotionTools(): void {
    const l = this.layout;
    const s = this.state;
    l.loop.checked = s.play.loop;
    if (!l.duration.matches(":focus")) l.duration.value = String(s.play.duration);
    l.comb.checked = s.comb;
  }

  private syncPlayButton(): void {
    const b = this.layout.play;
    const reduced = this.player.reducedMotion;
    b.textContent = this.player.playing ? "Pause" : "Play";
    b.setAttribute("aria-pressed", String(this.player.playing));
    setFlag(b, "disabled", reduced);
    if (reduced) b.title = "Off: your system asks for reduced motion. Move the t slider instead.";
  }

  private syncObstacleButton(): void {
    this.layout.drawObstacle.setAttribute("aria-pressed", String(this.obstacles.armed));
    this.layout.stage.classList.toggle("drawing", this.obstacles.armed);
  }
}

/** No obstacle is hit (the draft rectangle's preview). */
const NO_HITS: ReadonlySet<number> = new Set();

/** Vector handles first, positions last (a stable partition): positions draw and hit on top. */
function positionsOnTop<T extends { id: HandleId }>(items: readonly T[]): T[] {
  return [...items.filter((x) => x.id.kind !== "p"), ...items.filter((x) => x.id.kind === "p")];
}

/** Up to this many handles every handle is labelled; up to LABEL_POSITIONS_MAX only positions. */
const LABEL_ALL_MAX = 30;
/** Beyond this many knots on the canvas only positions (and the pointed-at knot's vectors) are drawn. */
const DENSE_KNOTS = 50;
const LABEL_POSITIONS_MAX = 90;
/**
 * From this many knots a chain drag draws over a still layer. Beyond LABEL_POSITIONS_MAX handles
 * only hovered, focused and dragged handles carry labels, which the still layer never holds.
 */
const STILL_LAYER_KNOTS = LABEL_POSITIONS_MAX / 3 + 1;
/** Quiet time after a drag before the stage is redrawn in full (see settleStage), ms. */
const STAGE_SETTLE_MS = 400;
/** How long the pointer rests on a long chain's handle before its still layer is built (ms). */
const PREPARE_STILL_MS = 100;

/** Whether a handle and its arrow lie wholly outside the canvas (with a margin for shapes and labels). */
function offCanvas(vp: Viewport, p: Vec2, from?: Vec2): boolean {
  const m = 40;
  const out = (q: Vec2) => (q[0] < -m ? 1 : q[0] > vp.width + m ? 2 : 0) | (q[1] < -m ? 4 : q[1] > vp.height + m ? 8 : 0);
  const a = out(p);
  if (a === 0) return false;
  if (!from) return true;
  // Cohen–Sutherland trivial reject: both ends beyond the same edge.
  return (a & out(from)) !== 0;
}

function pointerKind(t: string): PointerKind {
  return t === "touch" || t === "pen" ? t : "mouse";
}

function visibleSpan(v: { xmin: number; xmax: number; ymin: number; ymax: number }): number {
  return Math.min(v.xmax - v.xmin, v.ymax - v.ymin);
}

function shortLabel(id: HandleId): string {
  return `${id.kind}${id.knot}`;
}

function isTextField(ev: KeyboardEvent): boolean {
  const t = ev.composedPath()[0];
  return t instanceof HTMLInputElement && t.type === "text";
}

