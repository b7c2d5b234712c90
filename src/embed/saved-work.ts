import { decodeHash } from "../model/hash";
import { workMeta } from "./work-summary";
import type { KeyValueStore, WorkStore } from "./work-store";

/** localStorage key under which earlier versions of the page kept the one last work (URL-hash form). */
export const SAVED_WORK_KEY = "quintic-hermite-applet:last";

/**
 * Moves the old single saved copy (SAVED_WORK_KEY) into `works` as document `id`, once: the old
 * key is removed only after the copy is saved. Unreadable old copies are left where they are.
 * Returns whether a copy was moved.
 */
export function migrateLegacyWork(store: KeyValueStore | null, works: WorkStore, id: string, now: number): boolean {
  let hash: string | null = null;
  try {
    hash = store?.getItem(SAVED_WORK_KEY) ?? null;
  } catch {
    return false;
  }
  if (hash === null) return false;
  const parsed = decodeHash(hash);
  if (!parsed.ok) return false;
  if (!works.save(id, hash, workMeta(parsed.value), now).ok) return false;
  try {
    store!.removeItem(SAVED_WORK_KEY);
  } catch {
    /* moved; a second move next time would only add a duplicate entry */
  }
  return true;
}
