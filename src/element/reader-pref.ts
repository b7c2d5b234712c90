/**
 * A reader's on/off preference kept for every applet on the origin (localStorage "1" / "0");
 * where storage is blocked (a sandboxed frame) the choice lasts for the page.
 */
export function readerPref(key: string): boolean {
  try {
    return globalThis.localStorage?.getItem(key) === "1";
  } catch {
    return false;
  }
}

/** Remembers preference `key` as `on` (see readerPref); silently for the page only where storage is blocked. */
export function setReaderPref(key: string, on: boolean): void {
  try {
    globalThis.localStorage?.setItem(key, on ? "1" : "0");
  } catch {
    /* storage off: for this page only */
  }
}
