/** localStorage key under which the standalone page keeps the last work (the URL-hash form). */
export const SAVED_WORK_KEY = "quintic-hermite-applet:last";

/** Reads the saved work's hash string, or null (nothing saved, or storage unavailable). */
export function readSavedWork(): string | null {
  try {
    return globalThis.localStorage?.getItem(SAVED_WORK_KEY) ?? null;
  } catch {
    return null;
  }
}

/** Saves the work's hash string; silently does nothing where storage is unavailable or full. */
export function saveWork(hash: string): void {
  try {
    globalThis.localStorage?.setItem(SAVED_WORK_KEY, hash);
  } catch {
    /* private mode or quota: the URL hash still holds the work */
  }
}
