import type { Notice, NoteAction } from "../dom/work-note";
import type { AppState } from "../model/state";
import { headOf, sameHead, type CopyHead, type SavedCopy } from "../store/saved-copy";
import { workLabel } from "./recent-work";
import { workMeta } from "./work-summary";
import { MAX_WORKS, type WorkEntry, type WorkStore } from "./work-store";

/** The message shown (once) when the work can't be saved. */
export const SAVE_FAILED_MESSAGE =
  "Your work can't be saved in this browser (storage is full or blocked). The address bar still holds it: bookmark or copy the page address to keep it.";

/** Shown when a stale tab's edit became a document of its own. */
export const FORKED_MESSAGE =
  "This work was changed in another tab too, so your edits here are kept as a separate piece of work: Recent work lists both.";

/** Shown when another tab saved the work this tab shows. */
export const NEWER_MESSAGE = "This work was changed in another tab.";

/** Shown in a frame whose edit was not saved because another tab saved the same frame's work. */
export const DEFERRED_MESSAGE = "This applet was changed in another tab: your latest change here is not saved.";

/**
 * What a tab does with an edit of a copy another tab has saved since: "fork" (the standalone
 * page) saves it as a new document; "defer" (a frame, which has one copy) saves nothing and
 * offers the newer work or keeping this tab's.
 */
export type StalePolicy = "fork" | "defer";

/** How CurrentWork reaches the page. */
export interface CurrentWorkOptions {
  /** This page load's writer id (PAGE_LOAD). */
  by: string;
  policy: StalePolicy;
  /** A new document id (for a fork). */
  newId: () => string;
  /** The current document changed (switchTo, a fork). */
  onSwitch?: (id: string) => void;
  /** "Show the newer work": the page opens the stored copy of the current document. */
  showNewer?: () => void;
}

/** "Recent work keeps the newest 20: …" for the entries a save trimmed. */
export function trimmedMessage(dropped: readonly WorkEntry[]): string {
  const what = dropped.length === 1 ? `the oldest, ${workLabel(dropped[0])}, was` : `${dropped.length} older pieces of work were`;
  return `Recent work keeps the newest ${MAX_WORKS}: ${what} removed from this browser.`;
}

/**
 * The document this page is editing and its saved copy. `save` writes the copy only when the
 * state differs from what was opened or last saved (so opening, restoring or sharing writes
 * nothing), and never over a copy another tab saved since this one opened or saved it (its
 * revision differs): then it forks or defers (see StalePolicy) and says so. A failed save shows
 * its notice once, until a save succeeds again; a trimmed Recent work list says what went.
 */
export class CurrentWork {
  #baseline = "";
  /** The write of the copy this tab last opened or saved (null: none). */
  #seen: CopyHead | null = null;
  /** A defer-policy edit not saved because another tab's copy is newer. */
  #held: { state: AppState; hash: string } | null = null;
  /** What the notice shows: failures and offers go when a save works; other news stays. */
  #showing: "failed" | "offer" | "news" | null = null;

  constructor(
    private readonly works: WorkStore,
    private id: string,
    private readonly notice: Notice,
    private readonly options: CurrentWorkOptions,
  ) {}

  /** The current document's id. */
  get docId(): string {
    return this.id;
  }

  /** Makes `id` the current document, opened with the state whose hash is `hash` (not saved); its stored copy is what this tab has seen. */
  switchTo(id: string, hash: string): void {
    this.id = id;
    this.#baseline = hash;
    this.#seen = headOf(this.works.readCopy(id));
    this.#held = null;
    if (this.#showing === "offer" || this.#showing === "news") this.#say(null);
    this.options.onSwitch?.(id);
  }

  /** Saves `state` (its hash `hash`) as the current document's copy if it changed. */
  save(state: AppState, hash: string): void {
    if (hash === this.#baseline && this.#held === null) return;
    this.#baseline = hash;
    this.#write(state, hash, this.#seen);
  }

  #write(state: AppState, hash: string, seen: CopyHead | null): void {
    const meta = workMeta(state);
    const r = this.works.save(this.id, hash, meta, Date.now(), { by: this.options.by, seen });
    if (!r.ok && r.stale) return this.#stale(state, hash);
    this.#held = null;
    if (!r.ok) {
      if (r.head) this.#seen = r.head; // the copy was written (an orphan until the index has room)
      return this.#say("failed", SAVE_FAILED_MESSAGE);
    }
    this.#seen = r.head;
    if (r.dropped.length > 0) this.#say("news", trimmedMessage(r.dropped));
    else if (this.#showing === "failed" || this.#showing === "offer") this.#say(null);
  }

  /** Another tab saved the copy since: fork it into a new document, or hold it and offer both. */
  #stale(state: AppState, hash: string): void {
    if (this.options.policy === "defer") {
      this.#held = { state, hash };
      this.#say("offer", DEFERRED_MESSAGE, [...this.#newerAction(), { text: "Keep mine", run: () => this.#keepMine() }]);
      return;
    }
    this.id = this.options.newId();
    this.#seen = null;
    this.options.onSwitch?.(this.id);
    this.#write(state, hash, null);
    if (this.#showing !== "failed") this.#say("news", FORKED_MESSAGE);
  }

  /** "Keep mine": the held edit is written over the other tab's copy (the reader chose it). */
  #keepMine(): void {
    const held = this.#held;
    if (held === null) return;
    this.#write(held.state, held.hash, headOf(this.works.readCopy(this.id)));
  }

  /**
   * A `storage` event: the current document's copy is now `copy` (null: removed). When another
   * tab wrote it, this tab says so and offers to show it; its next save will fork or defer.
   */
  otherTabWrote(copy: SavedCopy | null): void {
    if (copy === null || sameHead(headOf(copy), this.#seen)) return;
    if (this.#held === null) this.#say("offer", NEWER_MESSAGE, this.#newerAction());
  }

  #newerAction(): NoteAction[] {
    const show = this.options.showNewer;
    return show ? [{ text: "Show the newer work", run: show }] : [];
  }

  #say(kind: "failed" | "offer" | "news" | null, message = "", actions: NoteAction[] = []): void {
    this.#showing = kind;
    if (kind === null) this.notice.hide();
    else this.notice.show(message, actions);
  }
}
