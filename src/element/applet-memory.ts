import { h } from "../dom/elements";
import { WorkNote, type NoteAction } from "../dom/work-note";
import { decodeHash, encodeHash } from "../model/hash";
import type { AppState } from "../model/state";
import { workKey } from "../model/work-key";
import { localStore, type KeyValueStore } from "../store/key-value";
import { decodeCopy, encodeCopy, headOf, nextRevision, overwrites, PAGE_LOAD, sameHead, type CopyHead, type SavedCopy } from "../store/saved-copy";
import { fitStage } from "../view/fit-stage";
import { attributeFingerprint, attributeState } from "./attribute-state";
import { ChallengeProgress, readMarks } from "./challenge-progress";

/** localStorage key prefix of the element's saved copies: `<prefix><page path>|id:<id>` (or `|n:<position>`). */
export const APPLET_COPY_PREFIX = "quintic-hermite-applet:applet:";

/** The note under an applet that shows the reader's kept changes. */
export const KEPT_MESSAGE = "Your changes are kept in this browser.";
/** The note when another tab saved this applet's work. */
export const NEWER_MESSAGE = "This applet was changed in another tab.";
/** The note when an edit was not saved because another tab's copy is newer. */
export const HELD_MESSAGE = "This applet was changed in another tab: your latest change here is not saved.";
/** The note when the browser won't store anything. */
export const UNSAVED_MESSAGE = "Your changes can't be kept in this browser (storage is full or blocked).";

/** Runs `f` when the page is idle (within a second), or after the current task where browsers can't tell. */
const whenIdle = (f: () => void): void => void ("requestIdleCallback" in globalThis ? requestIdleCallback(f, { timeout: 1000 }) : setTimeout(f, 0));

/** The element as its memory uses it: the public API, and where its canvas and note go. */
export interface MemoryHost {
  el: HTMLElement & { getState(): AppState; setState(state: unknown, options?: { history?: "push" | "reset" }): void };
  /** The stage's canvas (its CSS size frames a reset). */
  canvas: HTMLCanvasElement;
  /** Where the note goes (the end of the shadow layout). */
  noteParent: HTMLElement;
}

/** Where an applet's copy is kept: its page's path and its id, else its position among the page's applets. */
function placeKey(el: HTMLElement): string {
  const root = el.getRootNode() as Document | ShadowRoot;
  const place = el.id ? `id:${el.id}` : `n:${[...root.querySelectorAll(el.localName)].indexOf(el)}`;
  return `${APPLET_COPY_PREFIX}${el.ownerDocument.location?.pathname ?? ""}|${place}`;
}

/**
 * The reader's work on one applet of a page, kept in localStorage across reloads (unless the
 * page says `remember="off"`): one copy per page and applet, with the fingerprint of the page's
 * attributes it started from and the challenge progress. On its first connect the applet shows
 * its copy — when the attributes are still the ones it was saved under (an instructor's edit of
 * the page starts fresh) and no script has set a state of its own. Edits are written when the
 * page is idle, and at once when it may go (pagehide, hidden, beforeunload, removed). Copies
 * carry revisions (see saved-copy.ts): a copy another tab saved since is never overwritten —
 * the note says so and offers the newer work or keeping this tab's. While the applet shows work
 * other than the page's, the note says it is kept and offers "Reset to the original".
 */
export class AppletMemory {
  readonly progress = new ChallengeProgress(() => this.#soon());
  readonly #note: WorkNote;
  readonly #store: KeyValueStore | null = localStore();
  /** The copy's key (set on the first connect). */
  #key: string | null = null;
  /** The write of the copy this tab opened or last saved. */
  #seen: CopyHead | null = null;
  #dirty = false;
  #idleQueued = false;
  #quietTimer: ReturnType<typeof setTimeout> | undefined;
  /** Another tab's copy is newer: this tab's edits wait for the reader's choice. */
  #held = false;
  #original: { fp: string; key: string } | null = null;
  #win: Window | null = null;

  readonly #host: MemoryHost;

  constructor(host: MemoryHost) {
    this.#host = host;
    const root = h("div", { class: "memory-note", role: "status", hidden: true });
    host.noteParent.append(root);
    this.#note = new WorkNote(root, "tool");
    host.el.addEventListener("change", (ev) => ev instanceof CustomEvent && this.#soon());
    // An input (a drag, a typed value, playback) is written once the inputs pause.
    host.el.addEventListener("input", (ev) => {
      if (!(ev instanceof CustomEvent)) return;
      this.#dirty = true;
      clearTimeout(this.#quietTimer);
      this.#quietTimer = setTimeout(() => this.#soon(), 300);
    });
  }

  /** The element was connected: the first time, its copy is read (and shown); the page's leaving is watched. */
  connect(): void {
    if (this.#key === null) this.#open();
    const win = this.#host.el.ownerDocument.defaultView;
    if (win === this.#win) return;
    this.#unwatch();
    this.#win = win;
    win?.addEventListener("pagehide", this.#flush);
    win?.addEventListener("beforeunload", this.#flush);
    win?.addEventListener("storage", this.#onStorage);
    win?.document.addEventListener("visibilitychange", this.#onVisibility);
  }

  /** The element was removed: pending work is written now. */
  disconnect(): void {
    this.#flush();
    this.#unwatch();
  }

  #unwatch(): void {
    const win = this.#win;
    this.#win = null;
    win?.removeEventListener("pagehide", this.#flush);
    win?.removeEventListener("beforeunload", this.#flush);
    win?.removeEventListener("storage", this.#onStorage);
    win?.document.removeEventListener("visibilitychange", this.#onVisibility);
  }

  #enabled(): boolean {
    return this.#key !== null && this.#store !== null && this.#host.el.getAttribute("remember")?.trim() !== "off";
  }

  #read(): SavedCopy | null {
    try {
      return this.#key === null ? null : decodeCopy(this.#store?.getItem(this.#key) ?? null);
    } catch {
      return null;
    }
  }

  /** The first connect: finds the copy, and shows it when it belongs to this page as it is now. */
  #open(): void {
    const el = this.#host.el;
    this.#key = placeKey(el);
    if (!this.#enabled()) {
      // Switched off: nothing of this applet stays in the browser.
      if (el.getAttribute("remember")?.trim() === "off") this.#remove();
      return;
    }
    const copy = this.#read();
    this.#seen = headOf(copy);
    const fp = attributeFingerprint(el);
    if (copy === null || copy.fp !== fp || workKey(el.getState()) !== this.#originalKey(fp)) return;
    this.#show(copy);
  }

  /** Shows a copy (its state as the start of the history, its challenge progress); false when it can't be read. */
  #show(copy: SavedCopy, history: "reset" | "push" = "reset"): void {
    const parsed = decodeHash(copy.body);
    if (!parsed.ok) return;
    try {
      this.#host.el.setState(parsed.value, { history });
    } catch {
      return;
    }
    this.progress.restore(readMarks(copy.marks));
    this.#seen = headOf(copy);
    this.#held = false;
    this.#dirty = false;
    this.#follow(this.#host.el.getState());
  }

  #remove(): void {
    try {
      if (this.#key !== null) this.#store?.removeItem(this.#key);
    } catch {
      /* blocked: nothing could have been kept either */
    }
  }

  /** The work key of what the page's attributes describe (cached per fingerprint). */
  #originalKey(fp: string): string {
    if (this.#original?.fp !== fp) this.#original = { fp, key: workKey(attributeState(this.#host.el).state) };
    return this.#original.key;
  }

  /** Writes when the page is next idle (several changes before then write once). */
  #soon(): void {
    this.#dirty = true;
    if (this.#idleQueued) return;
    this.#idleQueued = true;
    whenIdle(() => {
      this.#idleQueued = false;
      this.#flush();
    });
  }

  /** Writes pending work now (synchronously: the page may be going). */
  readonly #flush = (): void => {
    clearTimeout(this.#quietTimer);
    if (!this.#dirty) return;
    this.#dirty = false;
    this.#write(false);
  };

  readonly #onVisibility = (): void => {
    if (this.#win?.document.visibilityState === "hidden") this.#flush();
  };

  /** Another tab wrote this applet's copy: say so (this tab's next edit will wait for the reader). */
  readonly #onStorage = (ev: StorageEvent): void => {
    if (ev.key === null || ev.key !== this.#key || this.#held) return;
    const copy = decodeCopy(ev.newValue);
    if (copy !== null && !sameHead(headOf(copy), this.#seen)) this.#say(NEWER_MESSAGE, [this.#newerAction()]);
  };

  /** Writes the state now; `force` (Keep mine) writes over another tab's newer copy. */
  #write(force: boolean): void {
    if (!this.#enabled()) return;
    const el = this.#host.el;
    const stored = headOf(this.#read());
    if (!force && overwrites(stored, this.#seen)) {
      this.#held = true;
      return this.#say(HELD_MESSAGE, [this.#newerAction(), { text: "Keep mine", run: () => this.#write(true) }]);
    }
    const state = el.getState();
    const copy: SavedCopy = { rev: nextRevision(stored), by: PAGE_LOAD, at: Date.now(), body: encodeHash(state), fp: attributeFingerprint(el), marks: this.progress.marks() };
    try {
      this.#store!.setItem(this.#key!, encodeCopy(copy));
    } catch {
      return this.#say(UNSAVED_MESSAGE);
    }
    this.#seen = headOf(copy);
    this.#held = false;
    this.#follow(state);
  }

  /** The note for the state shown: kept changes (with Reset), or nothing when it is the page's own. */
  #follow(state: AppState): void {
    if (workKey(state) === this.#originalKey(attributeFingerprint(this.#host.el))) this.#note.hide();
    else this.#say(KEPT_MESSAGE, [{ text: "Reset to the original", run: () => this.#reset() }]);
  }

  #newerAction(): NoteAction {
    return {
      text: "Show the newer work",
      run: () => {
        const copy = this.#read();
        if (copy !== null) this.#show(copy, "push");
      },
    };
  }

  /**
   * "Reset to the original": the state the page's attributes describe (framed as at start-up),
   * as one undo step and a `change` event, saved at once; started challenges start over from it.
   */
  #reset(): void {
    const el = this.#host.el;
    const { state, fit } = attributeState(el);
    const { clientWidth: w, clientHeight: h } = this.#host.canvas;
    el.setState(fit && w > 0 && h > 0 ? fitStage(state, w, h) : state);
    this.progress.rebase();
    el.dispatchEvent(new CustomEvent("change", { detail: el.getState(), bubbles: true, composed: true }));
    this.#flush();
  }

  #say(message: string, actions: NoteAction[] = []): void {
    this.#note.show(message, actions);
  }
}
