import { viewKeyAction } from "../input/index";
import type { ViewState } from "../model/state";
import { panView, zoomView, type Viewport } from "../view/viewport";
import { h } from "../dom/elements";

/** How long the "Ctrl + scroll to zoom" hint stays up (ms). */
export const HINT_MS = 1500;

/** What the page-friendly stage reads from and asks of the element. */
export interface StageScrollHost {
  viewport(): Viewport;
  setView(view: ViewState): void;
  /** Whether a touch starting at this client point would move something (a handle, an obstacle, the drawing tool). */
  grabs(at: { clientX: number; clientY: number }): boolean;
}

/**
 * Keeps the page's scroll: a plain wheel scrolls past (with a brief hint that Ctrl/⌘ + wheel
 * zooms), a one-finger touch away from a handle scrolls the page (the CSS lets it; a touch that
 * grabs something or a second finger cancels the scroll at touchstart), and the focused stage
 * zooms with + / − and pans with the arrows.
 */
export class StageScroll {
  readonly #hintBox: HTMLElement;
  #timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly stage: HTMLElement, canvas: HTMLCanvasElement, private readonly host: StageScrollHost) {
    const mac = /Mac|iPhone|iPad/.test(globalThis.navigator?.platform ?? "");
    this.#hintBox = h("div", { class: "wheel-hint", "aria-hidden": "true", hidden: true, text: `${mac ? "⌘" : "Ctrl"} + scroll to zoom` });
    stage.append(this.#hintBox);
    canvas.addEventListener(
      "touchstart",
      (ev) => {
        if (ev.touches.length > 1 || (ev.touches.length === 1 && host.grabs(ev.touches[0]))) ev.preventDefault();
      },
      { passive: false },
    );
    stage.addEventListener("keydown", (ev) => this.#onKey(ev));
  }

  /** Shows the zoom hint over the canvas for HINT_MS. */
  hint(): void {
    this.#hintBox.hidden = false;
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = setTimeout(() => {
      this.#timer = null;
      this.#hintBox.hidden = true;
    }, HINT_MS);
  }

  #onKey(ev: KeyboardEvent): void {
    if (ev.composedPath()[0] !== this.stage) return;
    const vp = this.host.viewport();
    const a = viewKeyAction(ev.key, { ctrl: ev.ctrlKey, meta: ev.metaKey, alt: ev.altKey }, Math.min(vp.width, vp.height));
    if (!a) return;
    ev.preventDefault();
    this.host.setView(a.kind === "zoom" ? zoomView(vp, a.factor, [vp.width / 2, vp.height / 2]) : panView(vp, a.dx, a.dy));
  }
}
