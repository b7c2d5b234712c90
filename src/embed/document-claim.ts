import type { KeyValueStore } from "../store/key-value";

/** Web Lock name prefix: one lock per document a standalone tab is editing. */
export const CLAIM_PREFIX = "quintic-hermite-applet:editing:";

/** localStorage key of the claim handshake where Web Locks are missing (plain http, old browsers). */
export const CLAIM_KEY = "quintic-hermite-applet:claim";

/** A handshake message: "who edits `id`?" (ask) or "I do" (the answer, `to` the asker). */
interface ClaimMessage {
  id: string;
  from: string;
  ask: boolean;
  to?: string;
  n: number;
}

/**
 * This tab's claim on the document it edits, held as a Web Lock for as long as the tab edits it.
 * A duplicated tab inherits the tab's document id (browsers copy sessionStorage), so without a
 * claim two tabs would write one saved copy; the tab that finds the lock taken calls `onTaken`,
 * which gives it a document of its own (it keeps showing the same curve). Where Web Locks are
 * missing (plain http, where they exist only in secure contexts; old browsers) the claim is a
 * handshake over `storage` events: the claiming tab asks who edits the document, and a tab that
 * does answers, so the asker takes a document of its own. (Revisions still keep a stale write
 * from winning if the handshake is missed.)
 */
export class DocumentClaim {
  #release: (() => void) | null = null;
  #claimed: string | null = null;
  #listening = false;

  constructor(
    private readonly onTaken: () => void,
    private readonly by: string,
    private readonly store: KeyValueStore | null,
  ) {}

  /** Claims document `id` for this tab, giving up the one claimed before. */
  claim(id: string): void {
    if (id === this.#claimed && (this.#release !== null || this.#listening)) return; // already ours (Restore of the open work)
    this.#release?.();
    this.#release = null;
    this.#claimed = id;
    const locks = globalThis.navigator?.locks;
    if (!locks) return this.#ask(id);
    let free = (): void => {};
    const held = new Promise<void>((resolve) => (free = resolve));
    this.#release = free;
    locks
      .request(CLAIM_PREFIX + id, { ifAvailable: true }, (lock) => {
        if (lock !== null) return held;
        if (this.#release === free) {
          this.#release = null;
          this.onTaken();
        }
        return undefined;
      })
      .catch(() => {
        /* locks refused (e.g. an opaque origin): edit unclaimed, as without Web Locks */
      });
  }

  /** Without Web Locks: asks the other tabs whether one of them edits `id`. */
  #ask(id: string): void {
    if (!this.#listening) {
      this.#listening = true;
      globalThis.addEventListener?.("storage", (ev) => ev.key === CLAIM_KEY && this.#heard(ev.newValue));
    }
    this.#send({ id, from: this.by, ask: true, n: Math.random() });
  }

  #heard(raw: string | null): void {
    let m: ClaimMessage;
    try {
      m = JSON.parse(raw ?? "null");
    } catch {
      return;
    }
    if (m === null || typeof m !== "object" || m.id !== this.#claimed || m.from === this.by) return;
    if (m.ask) this.#send({ id: m.id, from: this.by, ask: false, to: m.from, n: Math.random() });
    else if (m.to === this.by) this.onTaken();
  }

  #send(m: ClaimMessage): void {
    try {
      this.store?.setItem(CLAIM_KEY, JSON.stringify(m));
    } catch {
      /* storage full or blocked: nothing is saved either, so nothing can be overwritten */
    }
  }
}
