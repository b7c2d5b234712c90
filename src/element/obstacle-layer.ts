import { h, setFlag, setText } from "../dom/elements";
import { keyStep } from "../input/index";
import type { CommitKind } from "../model/commit";
import { addObstacle, removeObstacle, resizeObstacle } from "../model/motion-commands";
import type { AppState, ObstacleState } from "../model/state";
import { toScreen, visibleView, type Viewport } from "../view/viewport";
import { clampPx, translatePx } from "./css-px";

/** What the obstacle buttons read from and ask of the stage. */
export interface ObstacleHost {
  state(): AppState;
  viewport(): Viewport;
  readonly(): boolean;
  commit(next: AppState, kind: CommitKind): void;
  say(message: string): void;
  requestFrame(): void;
}

/** The selection and the Draw obstacle tool, as the stage gestures hold them. */
export interface ObstacleSelection {
  selectedObstacle: number | null;
  readonly armed: boolean;
  /** Drawing by clicks: the first corner is set. */
  readonly corner: unknown;
}

const clean = (x: number): number => Number(x.toPrecision(12)) + 0;

/**
 * Obstacles without a mouse: one focusable button over each ("Obstacle 1": arrows move it,
 * Shift+arrows resize it, Delete removes it), and a hint on the stage that says what to do —
 * while Draw obstacle is armed, or for the selected obstacle with a visible Remove button (touch).
 */
export class ObstacleLayer {
  readonly root = h("div", { class: "handles obstacles" });
  readonly #text = h("span");
  readonly #remove = h("button", { type: "button", class: "tool", text: "Remove" });
  readonly #hint = h("div", { class: "stage-hint", hidden: true }, [this.#text, this.#remove]);
  #buttons: HTMLButtonElement[] = [];

  constructor(private readonly host: ObstacleHost, private readonly sel: ObstacleSelection) {
    this.root.append(this.#hint);
    this.#remove.addEventListener("click", () => this.removeAt(sel.selectedObstacle ?? -1));
  }

  /** Adds an obstacle in the middle of the view (a fifth of it), selected and focused. */
  addCentred(): void {
    const v = visibleView(this.host.viewport());
    const [cx, cy, w] = [(v.xmin + v.xmax) / 2, (v.ymin + v.ymax) / 2, Math.min(v.xmax - v.xmin, v.ymax - v.ymin) / 10];
    const r = addObstacle(this.host.state(), { xmin: clean(cx - w), xmax: clean(cx + w), ymin: clean(cy - w), ymax: clean(cy + w) });
    if (!r.ok) return this.host.say(r.error);
    this.host.commit(r.value, "change");
    this.sync();
    this.#buttons[r.value.obstacles.length - 1]?.focus({ preventScroll: true });
  }

  /** Buttons and hint follow the state (call each frame). */
  sync(): void {
    const { obstacles } = this.host.state();
    const vp = this.host.viewport();
    const off = this.host.readonly();
    while (this.#buttons.length > obstacles.length) this.#buttons.pop()!.remove();
    while (this.#buttons.length < obstacles.length) this.#buttons.push(this.#button(this.#buttons.length));
    obstacles.forEach((o, i) => place(this.#buttons[i], o, vp, off));
    const i = this.sel.selectedObstacle;
    const picked = i !== null && i < obstacles.length && !off;
    setText(this.#text, this.sel.armed ? (this.sel.corner ? "Click the opposite corner (Esc: cancel)" : "Drag out a rectangle (Esc: cancel) or click two corners") : picked ? `Obstacle ${i + 1}: drag or arrows move, Shift+arrows resize` : "");
    setFlag(this.#remove, "hidden", !picked || this.sel.armed);
    setFlag(this.#hint, "hidden", !this.sel.armed && !picked);
  }

  #button(i: number): HTMLButtonElement {
    const b = h("button", { type: "button", class: "handle obstacle", "aria-label": `Obstacle ${i + 1}` });
    b.addEventListener("focus", () => {
      this.sel.selectedObstacle = i;
      this.host.requestFrame();
    });
    b.addEventListener("keydown", (ev) => this.#onKey(i, ev));
    this.root.append(b);
    return b;
  }

  #onKey(i: number, ev: KeyboardEvent): void {
    const s = this.host.state();
    const o = s.obstacles[i];
    if (!o || this.host.readonly()) return;
    if (ev.key === "Delete" || ev.key === "Backspace") return this.removeAt(i);
    const v = visibleView(this.host.viewport());
    const d = keyStep(ev.key, { shift: false, alt: ev.altKey }, Math.min(v.xmax - v.xmin, v.ymax - v.ymin));
    if (!d) return;
    ev.preventDefault();
    const [dx, dy] = ev.shiftKey ? [0, 0] : d;
    // Shift+arrows move the right / top edge only, never past the other one.
    const rect = { xmin: clean(o.xmin + dx), ymin: clean(o.ymin + dy), xmax: clean(o.xmax + d[0]), ymax: clean(o.ymax + d[1]) };
    const r = resizeObstacle(s, i, rect);
    if (r.ok && rect.xmax > rect.xmin && rect.ymax > rect.ymin) this.host.commit(r.value, "change");
  }

  /**
   * Removes obstacle `i` (if there is one and the applet isn't read-only) and says so; `refocus`:
   * the focus goes to the next obstacle's button, or the stage (from a button or Remove).
   */
  removeAt(i: number, refocus = true): void {
    const s = this.host.state();
    if (!s.obstacles[i]) {
      this.sel.selectedObstacle = null; // a stale selection (the obstacle went by Undo) is dropped
      return;
    }
    if (this.host.readonly()) return;
    this.sel.selectedObstacle = null;
    this.host.commit(removeObstacle(s, i), "change");
    this.host.say(`Obstacle ${i + 1} removed`);
    this.sync();
    if (refocus) (this.#buttons[Math.min(i, this.#buttons.length - 1)] ?? this.root.parentElement)?.focus({ preventScroll: true });
  }
}

/** A button covering its obstacle's rectangle on screen (hidden when readonly). */
function place(b: HTMLButtonElement, o: ObstacleState, vp: Viewport, off: boolean): void {
  const [x0, y0] = toScreen(vp, [o.xmin, o.ymax]);
  const [x1, y1] = toScreen(vp, [o.xmax, o.ymin]);
  b.style.transform = translatePx(x0, y0);
  b.style.width = `${Math.max(8, clampPx(x1 - x0)).toFixed(1)}px`;
  b.style.height = `${Math.max(8, clampPx(y1 - y0)).toFixed(1)}px`;
  setFlag(b, "hidden", off);
}
