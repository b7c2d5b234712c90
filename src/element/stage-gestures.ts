import type { QuinticSpline, Vec2 } from "../core/index";
import { CURSOR_HIT_RADIUS, IDLE, doubleClickAction, draggedHandle, hitTest, obstacleDraft, scrubCursorT, shouldZoom, step, wheelZoomFactor } from "../input/index";
import type { DragState, Effect, InputEvent, PointerKind } from "../input/index";
import type { CommitKind } from "../model/commit";
import { addObstacle, appendKnotAt, moveObstacle, obstacleAt, resizeObstacle, setCursor, splitSegment } from "../model/commands";
import { handleKey } from "../model/handles";
import { constrainedMove, type MoveRules } from "../model/move-rules";
import { roundRectToPixel, roundVecToPixel } from "../model/pixel-round";
import type { AppState, HandleId, ObstacleState, ViewState } from "../model/state";
import type { PickablePoint } from "../view/stage-model";
import { panView, toScreen, toWorld, zoomView, type Viewport } from "../view/viewport";
import { h, setFlag } from "../dom/elements";
import { ObstacleLayer } from "./obstacle-layer";
import { ClickPlace } from "./click-place";

/** What the canvas gestures read from and ask of the element. */
export interface GestureHost {
  state(): AppState;
  spline(): QuinticSpline;
  rules(): MoveRules;
  viewport(): Viewport;
  /** The handles a press can pick up now (the stage model's). */
  pickable(): readonly PickablePoint[];
  /** Where the t cursor's marker is drawn (CSS px), or null when it is not. */
  cursorScreen(): Vec2 | null;
  /** Canvas position (CSS px) of a pointer or mouse event, through any CSS transform on the way. */
  pointer(ev: { clientX: number; clientY: number }): Vec2;
  commit(next: AppState, kind: CommitKind): void;
  /** A view change that is no edit (no history, no event). */
  setView(view: ViewState): void;
  /**
   * The undo history's gesture mark: opened at a drag's start, closed as one step at its end,
   * cancelled (the state before it restored, a `change`), or dropped (restored silently: the
   * state is being replaced).
   */
  mark(op: "begin" | "commit" | "cancel" | "drop"): void;
  /** The pointer's handle changed (hover or drag; null: none). */
  pointed(kind: "hovered" | "dragged", id: HandleId | null): void;
  focusHandle(id: HandleId): void;
  /** Gives the stage the focus unless something in the applet has it. */
  focusStage(): void;
  requestFrame(): void;
  /** A gesture ended: bring canvas and handle buttons up to date now. */
  gestureEnded(): void;
  /** Speaks a short message (the live region). */
  say(message: string): void;
  /** Speaks where handle `id` now is. */
  announce(id: HandleId): void;
  /** A plain wheel over the canvas scrolled the page: hint that Ctrl/⌘ + wheel zooms. */
  wheelHint(): void;
}

/**
 * Every canvas gesture, through the input machine: DOM pointer events become plain InputEvents,
 * `step` decides, and each Effect is carried out here by commands and commits — handle drags
 * (pickup + total movement → constrainedMove), pans, pinches, the wheel, double clicks, and
 * obstacles drawn and moved. Holds the machine's state, the Draw obstacle tool and the selected
 * obstacle; state changes only through the host's commit.
 */
export class StageGestures {
  #machine: DragState = IDLE;
  /** Draw obstacle is on: a press on empty canvas draws a rectangle. */
  armed = false;
  /** Draw obstacle by clicks (WCAG 2.5.7): the first corner clicked, waiting for the opposite one (world units), or null. */
  corner: Vec2 | null = null;
  /** Index of the selected obstacle (moved by drag, removed by Delete), or null. */
  selectedObstacle: number | null = null;
  /** The obstacles' buttons and the stage's hint (keyboard, touch). */
  readonly obstacles: ObstacleLayer;
  /** Click a handle, then where it goes: moving without a drag (WCAG 2.5.7). */
  readonly place: ClickPlace;
  /** The obstacle the pointer is moving, where it would be unrounded (rounding each step would drift from the pointer). */
  #moving: { index: number; exact: ObstacleState } | null = null;
  /** The t where a drag of the t cursor's marker began (Escape returns there). */
  #scrubFrom = 0;
  /** Piecewise mode's hint on the canvas that teaches the double click, until one is made. */
  readonly #splitHint = h("div", { class: "split-hint", "aria-hidden": "true", hidden: true, text: "Double-click the curve to split a segment there, or empty space to add a knot." });
  #splitLearnt = false;

  constructor(private readonly canvas: HTMLCanvasElement, private readonly host: GestureHost, private readonly onToolChange: () => void) {
    this.obstacles = new ObstacleLayer({ ...host, readonly: () => host.rules().readonly }, this);
    this.place = new ClickPlace(host);
    this.obstacles.root.append(this.place.hint);
    canvas.parentElement?.append(this.#splitHint);
    canvas.addEventListener("pointerdown", (ev) => this.#onPointer(ev, "down"));
    canvas.addEventListener("pointermove", (ev) => this.#onPointer(ev, ev.buttons === 0 && this.#machine.kind === "idle" ? "hover" : "move"));
    canvas.addEventListener("pointerup", (ev) => this.#onPointer(ev, "up"));
    canvas.addEventListener("pointercancel", (ev) => this.#onPointer(ev, "cancel"));
    canvas.addEventListener("pointerleave", () => {
      if (this.#machine.kind === "idle") host.pointed("hovered", null);
    });
    canvas.addEventListener("wheel", (ev) => this.#onWheel(ev), { passive: false });
    canvas.addEventListener("dblclick", (ev) => {
      const pos = host.pointer(ev);
      this.#run({ type: "dblclick", pos, hit: hitTest(host.pickable(), pos) }, ev);
    });
    canvas.addEventListener("contextmenu", (ev) => {
      if (this.#machine.kind !== "idle") ev.preventDefault();
    });
    // Capture lost without a pointerup (the element moved mid-drag, the browser took the pointer):
    // the gesture ends where it is instead of following a mouse with no button down.
    canvas.addEventListener("lostpointercapture", (ev) => {
      const m = this.#machine;
      if (m.kind !== "idle" && m.kind !== "pinching" && m.pointerId === ev.pointerId) this.end();
    });
  }

  /** Shows the double-click hint while it is news: piecewise mode, editable, not yet split or appended here (call each frame). */
  syncHint(): void {
    const s = this.host.state();
    setFlag(this.#splitHint, "hidden", this.#splitLearnt || s.mode !== "piecewise" || this.host.rules().readonly || this.armed);
  }

  /** Starts ending gestures when the window loses focus or the page is hidden (call on connect). */
  connect(): void {
    globalThis.addEventListener?.("blur", this.#onLeave);
    globalThis.document?.addEventListener("visibilitychange", this.#onLeave);
  }

  /** Stops listening to the window and ends any gesture (call on disconnect). */
  disconnect(): void {
    globalThis.removeEventListener?.("blur", this.#onLeave);
    globalThis.document?.removeEventListener("visibilitychange", this.#onLeave);
    this.end();
  }

  readonly #onLeave = (): void => {
    if (document.visibilityState === "hidden" || !document.hasFocus()) this.end();
  };

  /**
   * Ends the gesture under way as it stands: a drag is released where the pointer was last seen
   * (one undo step, a change event); anything else stops (pan, pinch, a draft rectangle dropped,
   * a moved obstacle kept).
   */
  end(): void {
    const m = this.#machine;
    if (m.kind === "idle") return;
    if (m.kind === "dragging") this.#run({ type: "up", pointerId: m.pointerId, pos: m.last });
    else if (m.kind === "pointing") this.#run({ type: "up", pointerId: m.pointerId, pos: m.start });
    else this.#run({ type: "escape" });
    this.host.gestureEnded();
  }

  /** Whether no gesture is under way. */
  get idle(): boolean {
    return this.#machine.kind === "idle";
  }

  /** The handle pressed (before it moves) or being dragged, or null. */
  get pressed(): HandleId | null {
    const m = this.#machine;
    return m.kind === "dragging" ? m.id : m.kind === "pointing" ? m.hit : null;
  }

  /** The handle being dragged, or null. */
  get dragged(): HandleId | null {
    return draggedHandle(this.#machine);
  }

  /** The obstacle being drawn, in world units, or null. */
  draft(vp: Viewport): ObstacleState | null {
    const d = obstacleDraft(this.#machine);
    return d && rectOf(toWorld(vp, d.from), toWorld(vp, d.to));
  }

  /** Escape: cancels the gesture under way (a drag goes back to where it started); false when there is none. */
  escape(): boolean {
    if (this.idle && this.place.drop()) return true;
    if (this.idle && this.armed) this.toggleTool(false);
    else if (this.idle) return false;
    this.#run({ type: "escape" });
    return true;
  }

  /** Drops a gesture in progress without carrying it out (the state it started from is being replaced). */
  drop(): void {
    if (this.#machine.kind === "idle") return;
    const m = this.#machine;
    for (const id of m.kind === "pinching" ? [m.a.pointerId, m.b.pointerId] : [m.pointerId]) {
      if (this.canvas.hasPointerCapture(id)) this.canvas.releasePointerCapture(id);
    }
    if (m.kind === "dragging") this.host.mark("drop");
    this.#machine = IDLE;
    this.host.pointed("dragged", null);
  }

  /** Whether a press at this client point would move something (a handle, an obstacle, or draw one): a touch there must not scroll the page. */
  grabs(at: { clientX: number; clientY: number }): boolean {
    // The pointerdown comes first: a press on empty canvas ("pointing" at nothing) still lets the page scroll.
    const m = this.#machine;
    if (this.armed || (m.kind !== "idle" && m.kind !== "panning" && !(m.kind === "pointing" && m.hit === null && !m.cursor))) return true;
    const pos = this.host.pointer(at);
    if (hitTest(this.host.pickable().filter((p) => !p.locked), pos)) return true; // a locked handle doesn't move: the page scrolls
    if (this.#onCursor(pos, null)) return true;
    return !this.host.rules().readonly && obstacleAt(this.host.state(), toWorld(this.host.viewport(), pos)) !== null;
  }

  /** Turns Draw obstacle on or off (off when `allowed` is false); from the keyboard it adds one in the middle. */
  toggleTool(allowed: boolean, keyboard = false): void {
    if (keyboard && allowed && !this.armed) return this.obstacles.addCentred();
    this.armed = !this.armed && allowed;
    this.corner = null;
    this.onToolChange();
    this.host.requestFrame();
  }

  #onPointer(ev: PointerEvent, type: "down" | "hover" | "move" | "up" | "cancel"): void {
    const host = this.host;
    const pos = host.pointer(ev);
    let input: InputEvent;
    if (type === "down") {
      host.focusStage();
      const points = host.pickable();
      const hit = hitTest(points, pos);
      const picked = hit ? points.find((p) => handleKey(p.id) === handleKey(hit))! : null;
      const rules = host.rules();
      const obstacle = rules.readonly ? undefined : obstacleAt(host.state(), toWorld(host.viewport(), pos));
      input = {
        type: "down",
        pointerId: ev.pointerId,
        pos,
        button: ev.button,
        pointerType: pointerKind(ev.pointerType),
        hit: picked && !picked.locked ? hit : null,
        handleScreen: picked && !picked.locked ? picked.screen : null,
        locked: !!picked?.locked,
        obstacle,
        tool: this.armed && !rules.readonly ? "obstacle" : null,
        cursor: !this.armed && this.#onCursor(pos, picked && !picked.locked ? picked.screen : null),
      };
      if (input.cursor) input.hit = input.handleScreen = null;
    } else if (type === "hover") {
      const points = host.pickable().filter((p) => !p.locked);
      const hit = hitTest(points, pos);
      const cursor = this.#onCursor(pos, hit ? points.find((p) => handleKey(p.id) === handleKey(hit))!.screen : null);
      input = { type: "hover", pos, hit: cursor ? null : hit, cursor };
      host.pointed("hovered", input.hit);
    } else if (type === "cancel") {
      input = { type: "cancel", pointerId: ev.pointerId };
    } else {
      input = { type, pointerId: ev.pointerId, pos };
    }
    this.#run(input, ev);
    // A press on a handle: draw now, while the pointer hasn't moved — a long chain whose still
    // layer wasn't built during the hover (touch) builds it in this frame, not the first move's.
    if (this.#machine.kind === "pointing" && this.#machine.hit) host.requestFrame();
    if (type === "up" || type === "cancel") host.gestureEnded();
  }

  /** Whether `pos` takes the t cursor's marker: within CURSOR_HIT_RADIUS of it and nearer it than the handle at `handle` (if any). */
  #onCursor(pos: Vec2, handle: Vec2 | null): boolean {
    const c = this.host.cursorScreen();
    if (c === null) return false;
    const d = Math.hypot(c[0] - pos[0], c[1] - pos[1]);
    return d <= CURSOR_HIT_RADIUS && (handle === null || d < Math.hypot(handle[0] - pos[0], handle[1] - pos[1]));
  }

  #onWheel(ev: WheelEvent): void {
    if (!shouldZoom(ev.ctrlKey, ev.metaKey)) return void (ev.deltaY !== 0 && this.host.wheelHint());
    ev.preventDefault();
    const factor = wheelZoomFactor(ev.deltaY, ev.deltaMode as 0 | 1 | 2, ev.ctrlKey);
    this.host.setView(zoomView(this.host.viewport(), factor, this.host.pointer(ev)));
  }

  #run(input: InputEvent, ev?: Event): void {
    const { state, effects } = step(this.#machine, input);
    this.#machine = state;
    let vp = this.host.viewport();
    for (const effect of effects) vp = this.#execute(effect, vp, ev);
  }

  /** Carries out one effect; returns the viewport for the next (a pan or pinch moves it). */
  #execute(effect: Effect, vp: Viewport, ev?: Event): Viewport {
    const host = this.host;
    switch (effect.type) {
      case "capture":
        try {
          this.canvas.setPointerCapture(effect.pointerId);
        } catch {
          /* the pointer may already be gone */
        }
        break;
      case "release":
        if (this.canvas.hasPointerCapture(effect.pointerId)) this.canvas.releasePointerCapture(effect.pointerId);
        break;
      case "click":
        this.place.click(effect.pos, effect.hit);
        break;
      case "drag-start":
        this.place.drop(false);
        host.mark("begin");
        host.pointed("dragged", effect.id);
        host.focusHandle(effect.id);
        break;
      case "drag": {
        // Rounded to one pixel's worth (≤ 6 significant digits): short numbers, no visible jump.
        const next = constrainedMove(host.state(), effect.id, toWorld(vp, effect.handleScreen), host.rules(), (v) => roundVecToPixel(v, vp.scale));
        if (next) host.commit(next, "input");
        break;
      }
      case "drag-end":
        host.pointed("dragged", null);
        host.mark("commit");
        host.commit(host.state(), "change");
        host.announce(effect.id);
        break;
      case "drag-cancel":
        host.pointed("dragged", null);
        host.mark("cancel");
        break;
      case "pan":
        host.setView(panView(vp, effect.dx, effect.dy));
        return host.viewport();
      case "pinch":
        host.setView(zoomView(vp, effect.factor, effect.center));
        return host.viewport();
      case "cursor":
        this.canvas.style.cursor = effect.cursor;
        break;
      case "obstacle-select":
        if (this.selectedObstacle !== effect.index) host.requestFrame();
        this.selectedObstacle = effect.index;
        this.#moving = null;
        break;
      case "obstacle-draft":
        host.requestFrame();
        break;
      case "obstacle-drawn": {
        // Corners rounded to one pixel's worth, like a dragged handle.
        const at = (p: Vec2): Vec2 => roundVecToPixel(toWorld(vp, p), vp.scale);
        // a click, not a drag: the first corner, or (with one set) the opposite one
        if (Math.hypot(effect.to[0] - effect.from[0], effect.to[1] - effect.from[1]) <= 3) {
          if (this.corner === null) {
            this.corner = at(effect.to);
            this.host.requestFrame();
            break;
          }
          this.#addDrawn(rectOf(this.corner, at(effect.to)));
        } else this.#addDrawn(rectOf(at(effect.from), at(effect.to)));
        break;
      }
      case "obstacle-move": {
        // Sides rounded to one pixel's worth, like a dragged handle's; a rectangle thinner than that keeps them exact.
        const s = host.state();
        const from = this.#moving?.index === effect.index ? this.#moving.exact : s.obstacles[effect.index];
        if (!from) break;
        const exact = moveObstacle({ ...s, obstacles: [from] }, 0, effect.dx / vp.scale, -effect.dy / vp.scale).obstacles[0];
        this.#moving = { index: effect.index, exact };
        const rounded = roundRectToPixel(exact, vp.scale);
        const next = resizeObstacle(s, effect.index, rounded.xmax > rounded.xmin && rounded.ymax > rounded.ymin ? rounded : exact);
        if (next.ok) host.commit(next.value, "input");
        break;
      }
      case "obstacle-moved":
        this.#moving = null;
        host.commit(host.state(), "change");
        break;
      case "double-click":
        this.#doubleClick(effect.pos, vp, ev);
        break;
      case "scrub-start":
        this.#scrubFrom = host.state().t;
        break;
      case "scrub": {
        const s = host.state();
        host.commit(setCursor(s, scrubCursorT(host.spline(), (p) => toScreen(vp, p), effect.pos, s.t)), "input");
        break;
      }
      case "scrub-end":
        host.commit(host.state(), "change"); // t alone: no undo step (see sameEdits)
        break;
      case "scrub-cancel":
        host.commit(setCursor(host.state(), this.#scrubFrom), "change");
        break;
    }
    return vp;
  }

  /** The drawn rectangle becomes an obstacle (and the selected one); the tool turns off either way. */
  #addDrawn(r: ObstacleState): void {
    this.armed = false;
    this.corner = null;
    this.onToolChange();
    this.host.requestFrame(); // the draft rectangle goes, whether or not an obstacle is added
    if (!(r.xmax > r.xmin && r.ymax > r.ymin)) return;
    const next = addObstacle(this.host.state(), r);
    if (!next.ok) {
      this.host.say(next.error);
      return;
    }
    this.selectedObstacle = next.value.obstacles.length - 1;
    this.host.commit(next.value, "change");
  }

  /** Piecewise mode: double-clicking the curve splits its segment there (shape unchanged); double-clicking empty canvas appends a knot there. */
  #doubleClick(pos: Vec2, vp: Viewport, ev?: Event): void {
    const s = this.host.state();
    if (s.mode !== "piecewise" || this.host.rules().readonly) return;
    ev?.preventDefault();
    const action = doubleClickAction(this.host.spline(), (p) => toScreen(vp, p), pos);
    if (action?.kind === "split") {
      const split = splitSegment(s, action.t);
      if (split.ok) this.host.commit(split.value, "change");
      else this.host.say(split.error);
    }
    else if (action?.kind === "append") this.host.commit(appendKnotAt(s, toWorld(vp, pos)), "change");
    if (action !== null) this.#splitLearnt = true;
  }
}

function pointerKind(t: string): PointerKind {
  return t === "touch" || t === "pen" ? t : "mouse";
}

function rectOf(a: Vec2, b: Vec2): ObstacleState {
  return { xmin: Math.min(a[0], b[0]), xmax: Math.max(a[0], b[0]), ymin: Math.min(a[1], b[1]), ymax: Math.max(a[1], b[1]) };
}
