/** The part of the Web Storage API the work store needs (localStorage, or a Map in a test). */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** One saved piece of work as the index lists it (its hash is kept under its own key). */
export interface WorkEntry {
  /** The document's id (see newDocumentId). */
  id: string;
  /** When it was last saved (ms since the epoch). */
  updated: number;
  /** A short description, e.g. "segment, 2 knots" or "chain, 7 knots". */
  summary: string;
  /** An SVG path of the curve in a THUMB_WIDTH × THUMB_HEIGHT box ("" when none). */
  thumb: string;
}

/** What a save says: ok, or why nothing (or not everything) was written. */
export type SaveResult = { ok: true } | { ok: false; error: string };

/** How many pieces of work a store keeps; saving a newer one drops the oldest. */
export const MAX_WORKS = 20;

function isEntry(e: unknown): e is WorkEntry {
  if (typeof e !== "object" || e === null) return false;
  const r = e as Record<string, unknown>;
  return typeof r.id === "string" && r.id !== "" && typeof r.updated === "number" && Number.isFinite(r.updated)
    && typeof r.summary === "string" && typeof r.thumb === "string";
}

/**
 * The saved copies of the last MAX_WORKS documents under one key prefix: an index
 * (`<prefix>docs`, JSON, newest first) and each document's URL-hash text (`<prefix>doc:<id>`).
 * A save writes only its own document's copy. Never throws: a missing, blocked or full store
 * reads as empty and saves report `{ ok: false }`.
 */
export class WorkStore {
  constructor(private readonly store: KeyValueStore | null, readonly prefix: string) {}

  /** The saved documents, newest first (unreadable entries skipped). */
  list(): WorkEntry[] {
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
    const entries = parsed.filter((e): e is WorkEntry => isEntry(e) && !seen.has(e.id) && !!seen.add(e.id));
    return entries.sort((a, b) => b.updated - a.updated);
  }

  /** A document's saved hash text, or null. */
  read(id: string): string | null {
    try {
      return this.store?.getItem(`${this.prefix}doc:${id}`) ?? null;
    } catch {
      return null;
    }
  }

  /** The newest saved document other than `except`, or null. */
  latest(except?: string): WorkEntry | null {
    return this.list().find((e) => e.id !== except) ?? null;
  }

  /**
   * Saves document `id`'s hash text and lists it first; other documents' copies are left alone,
   * except the oldest beyond MAX_WORKS, which are dropped.
   */
  save(id: string, hash: string, meta: { summary: string; thumb: string }, now: number): SaveResult {
    const store = this.store;
    if (!store) return { ok: false, error: "no storage in this browser" };
    try {
      store.setItem(`${this.prefix}doc:${id}`, hash);
      const others = this.list().filter((e) => e.id !== id);
      const next: WorkEntry[] = [{ id, updated: now, summary: meta.summary, thumb: meta.thumb }, ...others];
      const dropped = next.splice(MAX_WORKS);
      store.setItem(`${this.prefix}docs`, JSON.stringify(next));
      for (const d of dropped) store.removeItem(`${this.prefix}doc:${d.id}`);
      return { ok: true };
    } catch (e) {
      return { ok: false, error: e instanceof Error ? `${e.name}: ${e.message}` : String(e) };
    }
  }
}

/** A new document id: time plus randomness, short and URL-safe. */
export function newDocumentId(now = Date.now(), random = Math.random): string {
  return `${now.toString(36)}-${Math.floor(random() * 36 ** 6).toString(36).padStart(6, "0")}`;
}
