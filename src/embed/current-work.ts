import type { AppState } from "../model/state";
import { workMeta } from "./work-summary";
import type { SaveResult, WorkStore } from "./work-store";

/** The message shown (once) when the work can't be saved. */
export const SAVE_FAILED_MESSAGE =
  "Your work can't be saved in this browser (storage is full or blocked). The address bar still holds it: bookmark or copy the page address to keep it.";

/**
 * The document this page is editing and its saved copy: `save` writes the copy only when the
 * state differs from what was opened or last saved (so opening, restoring or sharing writes
 * nothing), and a failed save shows `notice` once — until a save succeeds again.
 */
export class CurrentWork {
  private baseline = "";
  private failing = false;

  constructor(
    private readonly works: WorkStore,
    private id: string,
    private readonly notice: HTMLElement,
    private readonly onSwitch: (id: string) => void = () => {},
  ) {}

  /** The current document's id. */
  get docId(): string {
    return this.id;
  }

  /** Makes `id` the current document, opened with the state whose hash is `hash` (not saved). */
  switchTo(id: string, hash: string): void {
    this.id = id;
    this.baseline = hash;
    this.onSwitch(id);
  }

  /** Saves `state` (its hash `hash`) as the current document's copy if it changed. */
  save(state: AppState, hash: string): void {
    if (hash === this.baseline) return;
    this.baseline = hash;
    this.report(this.works.save(this.id, hash, workMeta(state), Date.now()));
  }

  private report(result: SaveResult): void {
    if (result.ok === !this.failing) return;
    this.failing = !result.ok;
    this.notice.textContent = this.failing ? SAVE_FAILED_MESSAGE : "";
    this.notice.hidden = !this.failing;
  }
}
