/** Web Lock name prefix: one lock per document a standalone tab is editing. */
export const CLAIM_PREFIX = "quintic-hermite-applet:editing:";

/**
 * This tab's claim on the document it edits, held as a Web Lock for as long as the tab edits it.
 * A duplicated tab inherits the tab's document id (browsers copy sessionStorage), so without a
 * claim two tabs would write one saved copy; the tab that finds the lock taken calls `onTaken`,
 * which gives it a document of its own (it keeps showing the same curve). Where Web Locks are
 * missing (old browsers), nothing is claimed and nothing changes.
 */
export class DocumentClaim {
  private release: (() => void) | null = null;
  private claimed: string | null = null;

  constructor(private readonly onTaken: () => void) {}

  /** Claims document `id` for this tab, giving up the one claimed before. */
  claim(id: string): void {
    if (id === this.claimed && this.release !== null) return; // already ours (Restore of the open work)
    this.release?.();
    this.release = null;
    this.claimed = id;
    const locks = globalThis.navigator?.locks;
    if (!locks) return;
    let free = (): void => {};
    const held = new Promise<void>((resolve) => (free = resolve));
    this.release = free;
    locks
      .request(CLAIM_PREFIX + id, { ifAvailable: true }, (lock) => {
        if (lock !== null) return held;
        if (this.release === free) {
          this.release = null;
          this.onTaken();
        }
        return undefined;
      })
      .catch(() => {
        /* locks refused (e.g. an opaque origin): edit unclaimed, as without Web Locks */
      });
  }
}
