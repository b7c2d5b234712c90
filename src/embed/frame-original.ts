import { WorkNote } from "../dom/work-note";
import { decodeHash } from "../model/hash";
import type { AppState } from "../model/state";
import { workKey } from "../model/work-key";

/** The note under a frame that shows the reader's kept changes. */
export const FRAME_KEPT_MESSAGE = "Your changes to this applet are kept in this browser.";

/** The part of the applet FrameOriginal uses (its public API). */
interface AppletApi {
  getState(): AppState;
  setState(state: unknown): void;
}

/**
 * An `?embed` frame's original: the state its link carries (as first loaded; no link: the
 * applet's default). While the frame shows other work — the reader's changes, kept in its saved
 * copy — a note under it says so and offers "Reset to the original", which brings the link's
 * state back as one undo step and saves it.
 */
export class FrameOriginal {
  #state: AppState;
  #key: string;
  readonly #note: WorkNote;

  constructor(root: HTMLElement, linkHash: string, private readonly applet: AppletApi, private readonly save: (state: AppState) => void) {
    this.#note = new WorkNote(root, "page-button");
    this.#state = this.#fromLink(linkHash) ?? applet.getState();
    this.#key = workKey(this.#state);
  }

  /** A link followed in the frame becomes its original (a bad one changes nothing). */
  setLink(linkHash: string): void {
    const s = this.#fromLink(linkHash);
    if (s === null) return;
    this.#state = s;
    this.#key = workKey(s);
  }

  /** Shows or hides the note for the state on screen. */
  follow(shown: AppState): void {
    if (workKey(shown) === this.#key) this.#note.hide();
    else this.#note.show(FRAME_KEPT_MESSAGE, [{ text: "Reset to the original", run: () => this.#reset() }]);
  }

  #reset(): void {
    this.applet.setState(this.#state);
    const now = this.applet.getState();
    this.save(now);
    this.follow(now);
  }

  #fromLink(linkHash: string): AppState | null {
    if (linkHash === "") return null;
    const parsed = decodeHash(linkHash);
    return parsed.ok ? parsed.value : null;
  }
}
