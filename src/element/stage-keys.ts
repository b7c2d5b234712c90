import { keyMove } from "../input/index";
import type { CommitKind } from "../model/commit";
import { removeKnot } from "../model/commands";
import { viewFollowing } from "../model/fit-view";
import { handleIds, handlePosition } from "../model/handles";
import { canMove, constrainedMove, type MoveRules } from "../model/move-rules";
import type { AppState, HandleId } from "../model/state";
import { visibleView, type Viewport } from "../view/viewport";
import type { StageGestures } from "./stage-gestures";

/** What the keyboard reads from and asks of the element. */
export interface KeyHost {
  state(): AppState;
  rules(): MoveRules;
  viewport(): Viewport;
  commit(next: AppState, kind: CommitKind): void;
  undo(): void;
  redo(): void;
  /** Closes an open drag as one undo step (a key ends it where it stands). */
  commitMark(): void;
  /** Draws a pending frame now, so the handle buttons are where the state says. */
  flush(): void;
  focusHandle(id: HandleId): void;
  say(message: string): void;
  announce(id: HandleId): void;
}

/**
 * The applet's keys: on a handle button, arrows move it through the same move-and-constrain path
 * as the pointer (Shift ×10, Alt ÷10 of the view's step) and Delete removes a chain's knot; on
 * the stage, Delete removes the selected obstacle; anywhere in the applet, Escape cancels a
 * gesture and Ctrl/⌘+Z, Ctrl/⌘+Shift+Z and Ctrl/⌘+Y undo and redo (not inside a text field).
 */
export class StageKeys {
  constructor(private readonly host: KeyHost, private readonly gestures: StageGestures, private readonly stage: HTMLElement) {}

  /** A key on handle `id`'s button. */
  onHandleKey(id: HandleId, ev: KeyboardEvent): void {
    const host = this.host;
    const s = host.state();
    if (!canMove(s, id, host.rules())) return;
    if ((ev.key === "Delete" || ev.key === "Backspace") && s.mode === "piecewise") {
      ev.preventDefault();
      if (s.knots.length <= 2) return;
      // A drag in progress ends here (as it stands), so it can't go on with a knot that is gone.
      if (this.gestures.dragged) host.commitMark();
      this.gestures.drop();
      host.commit(removeKnot(host.state(), id.knot), "change");
      const left = host.state().knots.length;
      host.say(`Knot ${id.knot} removed; ${left} knots left`);
      host.flush();
      const next = handleIds(host.state()).find((h) => h.knot === Math.min(id.knot, left - 1) && h.kind === "p");
      if (next) host.focusHandle(next);
      return;
    }
    const v = visibleView(host.viewport());
    const span = Math.min(v.xmax - v.xmin, v.ymax - v.ymin);
    const target = keyMove(handlePosition(s, id), ev.key, { shift: ev.shiftKey, alt: ev.altKey }, span);
    if (!target) return;
    ev.preventDefault();
    const moved = constrainedMove(s, id, target, host.rules());
    if (!moved) return;
    // A handle walked off the canvas: the view follows it (in the same undo step).
    const next = { ...moved, view: viewFollowing(moved.view, v, handlePosition(moved, id)) };
    host.commit(next, "change");
    host.announce(id);
    host.flush();
  }

  /** A key anywhere in the applet (after the handle's own handler). */
  onAppletKey(ev: KeyboardEvent): void {
    const host = this.host;
    const g = this.gestures;
    const onStage = ev.composedPath()[0] === this.stage;
    if ((ev.key === "Delete" || ev.key === "Backspace") && onStage && g.selectedObstacle !== null && !host.rules().readonly) {
      ev.preventDefault();
      g.obstacles.removeAt(g.selectedObstacle, false);
      return;
    }
    if (ev.key === "Escape" && g.escape()) {
      ev.preventDefault();
      return;
    }
    const mod = ev.ctrlKey || ev.metaKey;
    if (!mod || isTextField(ev)) return;
    if (ev.key === "z" || ev.key === "Z") {
      ev.preventDefault();
      if (ev.shiftKey) host.redo();
      else host.undo();
    } else if (ev.key === "y" || ev.key === "Y") {
      ev.preventDefault();
      host.redo();
    }
  }
}

function isTextField(ev: KeyboardEvent): boolean {
  const t = ev.composedPath()[0];
  return t instanceof HTMLInputElement && t.type === "text";
}
