import { decodeHash } from "../model/hash";
import type { AppState } from "../model/state";
import type { WorkStore } from "./work-store";

/**
 * What the page opens on load (or on a followed link), and as which document:
 * - "link": the URL's state — the tab's own document when it is that document's saved copy
 *   (a reload), else a new document (a shared link starts a copy; the original stays saved);
 * - "saved" on a reload (or back/forward) of a tab with a saved copy: that copy, whatever the
 *   URL says — a reload keeps the address from before the last edit (the edit written as the
 *   page went is in the copy, not in the reloaded URL), so the copy is the newer;
 * - "saved": no link: the tab's own document, or else the newest saved work as a new document
 *   (another tab may still be editing it, so this one never writes over it);
 * - "bad-link": the URL can't be read: the default curve as a new document; `error` says why;
 * - "empty": no link and nothing saved.
 */
export type Opening =
  | { kind: "link" | "saved"; docId: string; state: AppState; hash: string }
  | { kind: "bad-link"; docId: string; error: string }
  | { kind: "empty"; docId: string };

/**
 * Decides what to open (see Opening); `tabDoc` is the tab's current document id, if any;
 * `returning`: the page was reloaded or reached by back/forward (not a new navigation).
 */
export function openDocument(urlHash: string, tabDoc: string | null, works: WorkStore, newId: () => string, returning = false): Opening {
  const own = tabDoc === null ? null : works.read(tabDoc);
  if (returning && tabDoc !== null && own !== null) {
    const parsed = decodeHash(own);
    if (parsed.ok) return { kind: "saved", docId: tabDoc, state: parsed.value, hash: own };
  }
  if (urlHash !== "") {
    const parsed = decodeHash(urlHash);
    if (!parsed.ok) return { kind: "bad-link", docId: newId(), error: parsed.error };
    const docId = tabDoc !== null && own === urlHash ? tabDoc : newId();
    return { kind: "link", docId, state: parsed.value, hash: urlHash };
  }
  if (tabDoc !== null && own !== null) {
    const parsed = decodeHash(own);
    if (parsed.ok) return { kind: "saved", docId: tabDoc, state: parsed.value, hash: own };
  }
  for (const entry of works.list()) {
    const hash = works.read(entry.id);
    const parsed = hash === null ? null : decodeHash(hash);
    if (parsed?.ok) return { kind: "saved", docId: newId(), state: parsed.value, hash: hash! };
  }
  return { kind: "empty", docId: newId() };
}
