import { keysWithPrefix, type KeyValueStore } from "../store/key-value";
import { decodeCopy, encodeCopy, headOf, nextRevision, overwrites, type CopyHead, type SavedCopy } from "../store/saved-copy";

export type { KeyValueStore } from "../store/key-value";

/** One saved piece of work as the index lists it (its hash is kept under its own key). */
export interface WorkEntry {
  /** The document's id (see newDocumentId). */
  id: string;
  /** When it was last saved (ms since the epoch; shown, never used to order: clocks jump). */
  updated: number;
  /** Its copy's revision when listed: the store's counter, which orders the list and the trimming. */
  seq: number;
  /** A short description, e.g. "segment, 2 knots" or "chain, 7 knots". */
  summary: string;
  /** An SVG path of the curve in a THUMB_WIDTH × THUMB_HEIGHT box ("" when none). */
  thumb: string;
}

/** Index metadata of a piece of work. */
export type WorkMeta = Pick<WorkEntry, "summary" | "thumb">;

/**
 * What a save says: written (its head, and the oldest entries trimmed to make room), or why
 * nothing (or not everything) was written — `stale`: another tab wrote the copy since this one
 * last saw it, and nothing was written.
 */
export type SaveResult = { ok: true; head: CopyHead; dropped: WorkEntry[] } | { ok: false; stale: boolean; error: string; head?: CopyHead };

/** Who writes and what it last saw: a save that would overwrite another tab's newer copy is refused. */
export interface WriteGuard {
  by: string;
  seen: CopyHead | null;
}

/** How many pieces of work a store keeps; saving a newer one drops the oldest (by revision). */
export const MAX_WORKS = 20;

/** Summary of a copy found without an index entry when it can't be described. */
export const UNLISTED_SUMMARY = "recovered work";

function isEntry(e: unknown): e is WorkEntry {
  if (typeof e !== "object" || e === null) return false;
  const r = e as Record<string, unknown>;
  return typeof r.id === "string" && r.id !== "" && typeof r.updated === "number" && Number.isFinite(r.updated)
    && typeof r.summary === "string" && typeof r.thumb === "string";
}

/**
 * The saved copies of the last MAX_WORKS documents under one key prefix: an index
 * (`<prefix>docs`, JSON) and each document's copy (`<prefix>doc:<id>`, see SavedCopy). Ordered
 * and trimmed by revision, a counter that only grows, never by the clock. A save writes its copy
 * first and then the index, so a store with room for the copy only leaves a copy that `list`
 * still finds (an orphan, described by `describe`). Never throws: a missing, blocked or full
 * store reads as empty and saves report `{ ok: false }`.
 */
export class WorkStore {
  constructor(
    private readonly store: KeyValueStore | null,
    readonly prefix: string,
    private readonly describe: (hash: string) => WorkMeta | null = () => null,
  ) {}

  /** The storage key of document `id`'s copy (a `storage` event names it). */
  copyKey(id: string): string {
    return `${this.prefix}doc:${id}`;
  }

  /** The saved documents, newest (highest revision) first: the index's, then any unlisted copies. */
  list(): WorkEntry[] {
    const listed = this.#listed();
    const known = new Set(listed.map((e) => e.id));
    const orphans: WorkEntry[] = [];
    for (const key of keysWithPrefix(this.store, this.copyKey(""))) {
      const id = key.slice(this.copyKey("").length);
      if (id === "" || known.has(id)) continue;
      const copy = this.readCopy(id);
      if (copy === null) continue;
      const meta = this.describe(copy.body) ?? { summary: UNLISTED_SUMMARY, thumb: "" };
      orphans.push({ id, updated: copy.at, seq: copy.rev, ...meta });
    }
    // Array sort is stable: entries from before revisions (seq 0) keep the index's order.
    return [...listed, ...orphans].sort((a, b) => b.seq - a.seq);
  }

  /** The index's entries (unreadable ones skipped). */
  #listed(): WorkEntry[] {
    let raw: string | null = null;
    try {
      raw = this.store?.getItem(`${this.prefix}docs`) ?? null;
    } catch {
      return [];
    }
    if (raw === null) return [];
    let parsed: unknown;
    try {
      parsed = JSON.parse(raw);
    } catch {
      return [];
    }
    if (!Array.isArray(parsed)) return [];
    const seen = new Set<string>();
    return parsed
      .filter((e): e is WorkEntry => isEntry(e) && !seen.has(e.id) && !!seen.add(e.id))
      .map((e) => ({ id: e.id, updated: e.updated, seq: Number.isSafeInteger(e.seq) && e.seq > 0 ? e.seq : 0, summary: e.summary, thumb: e.thumb }));
  }

  /** A document's saved copy (with its revision), or null. */
  readCopy(id: string): SavedCopy | null {
    try {
      return decodeCopy(this.store?.getItem(this.copyKey(id)) ?? null);
    } catch {
      return null;
    }
  }

  /** A document's saved hash text, or null. */
  read(id: string): string | null {
    return this.readCopy(id)?.body ?? null;
  }

  /** The newest saved document other than `except`, or null. */
  latest(except?: string): WorkEntry | null {
    return this.list().find((e) => e.id !== except) ?? null;
  }

  /**
   * Saves document `id`'s hash text (`at`: the wall-clock time, shown only) and lists it first;
   * other documents' copies are left alone, except the oldest beyond MAX_WORKS, which are dropped
   * (and returned, so the page can say so). With a `guard`, a copy another tab wrote since
   * `guard.seen` is not overwritten: nothing is written and the result is `stale`. A failure
   * after the copy was written (no room for the index) still gives the copy's `head`.
   */
  save(id: string, hash: string, meta: WorkMeta, at: number, guard?: WriteGuard): SaveResult {
    const store = this.store;
    if (!store) return { ok: false, stale: false, error: "no storage in this browser" };
    let written: CopyHead | undefined;
    try {
      const stored = headOf(this.readCopy(id));
      if (guard && overwrites(stored, guard.seen)) return { ok: false, stale: true, error: "changed in another tab" };
      const entries = this.list();
      const head = { rev: nextRevision(stored, entries.reduce((m, e) => Math.max(m, e.seq), 0)), by: guard?.by ?? "" };
      store.setItem(this.copyKey(id), encodeCopy({ ...head, at, body: hash }));
      written = head;
      const next: WorkEntry[] = [{ id, updated: at, seq: head.rev, ...meta }, ...entries.filter((e) => e.id !== id)];
      const dropped = next.splice(MAX_WORKS);
      store.setItem(`${this.prefix}docs`, JSON.stringify(next));
      for (const d of dropped) store.removeItem(this.copyKey(d.id));
      return { ok: true, head, dropped };
    } catch (e) {
      return { ok: false, stale: false, error: e instanceof Error ? `${e.name}: ${e.message}` : String(e), head: written };
    }
  }
}

/** A new document id: time plus randomness, short and URL-safe. */
export function newDocumentId(now = Date.now(), random = Math.random): string {
  return `${now.toString(36)}-${Math.floor(random() * 36 ** 6).toString(36).padStart(6, "0")}`;
}
