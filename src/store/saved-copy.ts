/**
 * A saved copy as it is stored: the work (URL-hash text of a state) and its revision. The same
 * rules serve every copy — the standalone page's documents, `?embed` frames and the element's
 * own (one per page and applet) — so a tab that has not seen the stored copy never writes over it.
 */
export interface SavedCopy {
  /** Grows by one with every write of this copy (see nextRevision); 0: written before revisions. */
  rev: number;
  /** The page load that wrote it (see PAGE_LOAD); "" for a copy written before revisions. */
  by: string;
  /** Wall-clock time of the write (ms since the epoch): shown to the reader, never used to order. */
  at: number;
  /** The state as URL-hash text (encodeHash). */
  body: string;
  /** The element's copies: a digest of the page's attributes the work started from. */
  fp?: string;
  /** The element's copies: challenge progress (checked by its reader). */
  marks?: unknown;
}

/** Which write a copy is: its revision and writer. Two heads are the same write when both match. */
export type CopyHead = Pick<SavedCopy, "rev" | "by">;

/** A random id for this page load, written into each copy it saves (a reload gets a new one). */
export const PAGE_LOAD = `${Date.now().toString(36)}.${Math.floor(Math.random() * 36 ** 8).toString(36)}`;

/** The text stored for `copy` (JSON, tagged so a copy from before revisions is told apart). */
export function encodeCopy(copy: SavedCopy): string {
  return JSON.stringify({ qh: 2, ...copy });
}

/**
 * Reads a stored copy: the tagged JSON encodeCopy writes, or an older copy (plain hash text),
 * which reads as revision 0 by nobody. null for nothing stored or a copy that can't be read.
 */
export function decodeCopy(raw: string | null): SavedCopy | null {
  if (raw === null) return null;
  if (!raw.startsWith('{"qh":')) return { rev: 0, by: "", at: 0, body: raw };
  let parsed: unknown;
  try {
    parsed = JSON.parse(raw);
  } catch {
    return null;
  }
  const r = parsed as Record<string, unknown>;
  if (typeof r !== "object" || r === null || r.qh !== 2) return null;
  const { rev, by, at, body, fp, marks } = r;
  if (!Number.isSafeInteger(rev) || (rev as number) < 0 || typeof by !== "string" || typeof body !== "string") return null;
  return { rev: rev as number, by, at: typeof at === "number" && Number.isFinite(at) ? at : 0, body, fp: typeof fp === "string" ? fp : undefined, marks };
}

/** The head of a copy (null stays null). */
export function headOf(copy: SavedCopy | null): CopyHead | null {
  return copy === null ? null : { rev: copy.rev, by: copy.by };
}

/** Whether two heads name the same write (both null: nothing stored, nothing seen). */
export function sameHead(a: CopyHead | null, b: CopyHead | null): boolean {
  return a === null || b === null ? a === b : a.rev === b.rev && a.by === b.by;
}

/**
 * Whether writing now would overwrite another tab's work: something is stored and it is not the
 * write this tab last saw (`seen`: the copy it opened or last saved; null: none). A copy that
 * is gone (trimmed, cleared) may be written again.
 */
export function overwrites(stored: CopyHead | null, seen: CopyHead | null): boolean {
  return stored !== null && !sameHead(stored, seen);
}

/** The revision of the next write over `stored`: one more than it and than `floor` (a store-wide counter). */
export function nextRevision(stored: CopyHead | null, floor = 0): number {
  return Math.max(stored?.rev ?? 0, floor) + 1;
}
