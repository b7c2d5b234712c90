import { handleNavIndex } from "../input/index";
import { handleIds, sameHandle } from "../model/handles";
import type { AppState, HandleId } from "../model/state";
import { h } from "../dom/elements";
import { handleButton, handleButtons, type HandleView, type StageConfig } from "../view/stage-model";
import { translatePx } from "./css-px";
import type { Viewport } from "../view/viewport";

/**
 * The focusable elements placed over the canvas handles, in tab order. They take no pointer
 * events (the canvas hit-tests); they exist for keyboard users, screen readers and tests. A long
 * chain's buttons are preceded by a "Skip the N handles" link (the one that takes the pointer).
 */
export class HandleLayer {
  readonly root = h("div", { class: "handles" });
  /** First in the tab order when there are many handles: one Tab stop past all of them. */
  readonly #skip = h("button", { type: "button", class: "skip-handles" });
  /** Where the skip link puts the focus: after the last handle (the next Tab leaves the stage). */
  readonly #after = h("span", { class: "after-handles", tabindex: "-1" });
  #buttons = new Map<string, HTMLButtonElement>();
  #order: string[] = [];
  /** Last transform written per button, so unchanged handles cost no style write. */
  readonly #transforms = new Map<string, string>();

  constructor(
    private readonly onKey: (id: HandleId, ev: KeyboardEvent) => void,
    private readonly onFocus: (id: HandleId | null) => void,
  ) {
    this.#skip.addEventListener("click", () => this.#after.focus({ preventScroll: true }));
  }

  /** How many buttons there are. */
  get size(): number {
    return this.#order.length;
  }

  /**
   * The buttons follow the handles of `state`. During a handle drag (`dragged`) only those of the
   * knot being dragged (and the `focused` one) are renamed, and none is moved — on a long chain
   * rewriting hundreds of invisible buttons was a tenth of the frame, and moving even one costs
   * each frame a style recalculation and a compositing update (about 80 ms in a 2 s one-segment
   * drag here); the canvas draws the handles and their focus ring. The gesture's end brings all
   * up to date.
   */
  follow(state: AppState, vp: Viewport, config: StageConfig, dragged: HandleId | null, focused: HandleId | null): void {
    const ids = handleIds(state);
    if (dragged !== null && this.size === ids.length) {
      const few = ids.filter((id) => (id.knot === dragged.knot && id.path === dragged.path) || (focused !== null && sameHandle(id, focused)));
      this.updateSome(few.map((id) => handleButton(state, id, vp, config)), false);
      return;
    }
    this.update(handleButtons(state, vp, config));
  }

  /** Brings the buttons in line with `views` (created, reordered, renamed, moved). */
  update(views: readonly HandleView[]): void {
    const keys = views.map((v) => v.key);
    const sameOrder = keys.length === this.#order.length && keys.every((k, i) => k === this.#order[i]);
    if (!sameOrder) this.#rebuild(views);
    this.updateSome(views);
  }

  /** Renames and (unless `move` is false) moves the buttons of `views` only (others stay as they are); unknown keys are skipped. */
  updateSome(views: readonly HandleView[], move = true): void {
    for (const view of views) {
      const button = this.#buttons.get(view.key);
      if (!button) continue;
      if (button.getAttribute("aria-label") !== view.name) button.setAttribute("aria-label", view.name);
      const transform = translatePx(view.screen[0], view.screen[1]);
      if (move && this.#transforms.get(view.key) !== transform) {
        button.style.transform = transform;
        this.#transforms.set(view.key, transform);
      }
      const disabled = String(view.disabled);
      if (button.getAttribute("aria-disabled") !== disabled) button.setAttribute("aria-disabled", disabled);
    }
  }

  /** The button for a handle, if it exists. */
  button(key: string): HTMLButtonElement | undefined {
    return this.#buttons.get(key);
  }

  /** Page Up / Page Down / Home / End on a handle: the focus moves to another handle (see handleNavIndex); true if the key did that. */
  #navigate(key: string, ev: KeyboardEvent): boolean {
    if (ev.altKey || ev.ctrlKey || ev.metaKey || ev.shiftKey) return false;
    const to = handleNavIndex(this.#order.length, this.#order.indexOf(key), ev.key);
    if (to === null) return false;
    ev.preventDefault();
    this.#buttons.get(this.#order[to])?.focus({ preventScroll: true });
    return true;
  }

  #rebuild(views: readonly HandleView[]): void {
    const focusedKey = [...this.#buttons].find(([, b]) => b.matches(":focus"))?.[0];
    this.root.replaceChildren();
    if (views.length > SKIP_FROM) {
      this.#skip.textContent = `Skip the ${views.length} handles`;
      this.root.append(this.#skip);
    }
    this.#buttons.clear();
    this.#transforms.clear();
    for (const view of views) {
      const button = h("button", { type: "button", class: "handle", "data-handle": view.key, "aria-roledescription": "draggable point" });
      const id = view.id;
      button.addEventListener("keydown", (ev) => this.#navigate(view.key, ev) || this.onKey(id, ev));
      button.addEventListener("focus", () => this.onFocus(id));
      button.addEventListener("blur", () => this.onFocus(null));
      this.#buttons.set(view.key, button);
      this.root.append(button);
    }
    if (views.length > SKIP_FROM) this.root.append(this.#after);
    this.#order = views.map((v) => v.key);
    if (focusedKey) this.#buttons.get(focusedKey)?.focus({ preventScroll: true });
  }
}

/** Beyond this many handles a "Skip the handles" link comes first in their tab order. */
const SKIP_FROM = 30;
