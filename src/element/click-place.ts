import type { Vec2 } from "../core/index";
import { h, setFlag, setText } from "../dom/elements";
import type { CommitKind } from "../model/commit";
import { handleLabel, sameHandle } from "../model/handles";
import { constrainedMove, type MoveRules } from "../model/move-rules";
import { roundVecToPixel } from "../model/pixel-round";
import type { AppState, HandleId } from "../model/state";
import { toWorld, type Viewport } from "../view/viewport";

/** What click-to-place reads from and asks of the stage. */
export interface PlaceHost {
  state(): AppState;
  rules(): MoveRules;
  viewport(): Viewport;
  commit(next: AppState, kind: CommitKind): void;
  focusHandle(id: HandleId): void;
  say(message: string): void;
  announce(id: HandleId): void;
}

/**
 * Moving a handle without dragging (WCAG 2.5.7): a click or tap on a handle picks it up (it takes
 * the focus and its ring; a hint on the stage says what next), a click or tap on the canvas puts
 * it there (through the same move rules as a drag: locks, readonly; one undo step). A second click
 * on it, the hint's Put down, or Escape puts it down where it is.
 */
export class ClickPlace {
  /** The handle picked up, or null. */
  picked: HandleId | null = null;
  readonly #text = h("span");
  readonly #putDown = h("button", { type: "button", class: "tool", text: "Put down" });
  readonly hint = h("div", { class: "place-hint", hidden: true }, [this.#text, this.#putDown]);

  constructor(private readonly host: PlaceHost) {
    this.#putDown.addEventListener("click", () => this.drop());
  }

  /** A click (no drag) at canvas point `pos` (CSS px), on handle `hit` or on empty canvas. */
  click(pos: Vec2, hit: HandleId | null): void {
    const host = this.host;
    if (this.picked && this.picked.knot >= host.state().knots.length) this.drop();
    if (hit !== null) {
      if (this.picked && sameHandle(this.picked, hit)) return void this.drop();
      if (host.rules().readonly) return;
      this.picked = hit;
      host.focusHandle(hit);
      const name = handleLabel(host.state(), hit);
      setText(this.#text, `${name} picked up: click where it goes`);
      setFlag(this.hint, "hidden", false);
      host.say(`${name} picked up. Click or tap where it should go; Escape puts it down.`);
      return;
    }
    const id = this.picked;
    if (id === null) return;
    const vp = host.viewport();
    const next = constrainedMove(host.state(), id, toWorld(vp, pos), host.rules(), (v) => roundVecToPixel(v, vp.scale));
    this.drop(false);
    if (!next) return;
    host.commit(next, "change");
    host.announce(id);
  }

  /** Puts the picked handle down where it is; false when none was picked. */
  drop(say = true): boolean {
    if (this.picked === null) return false;
    if (say) this.host.say(`${handleLabel(this.host.state(), this.picked)} put down.`);
    this.picked = null;
    setFlag(this.hint, "hidden", true);
    return true;
  }
}
