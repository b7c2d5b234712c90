import { digest } from "../store/digest";
import type { KeyValueStore } from "../store/key-value";

export { localStore } from "../store/key-value";

/** The tab's sessionStorage, or null where it is blocked or missing. */
export function sessionStore(): KeyValueStore | null {
  try {
    return globalThis.sessionStorage ?? null;
  } catch {
    return null;
  }
}

/** sessionStorage key holding the id of the document this tab is editing. */
export const TAB_DOC_KEY = "quintic-hermite-applet:tab-doc";

/** The id of the document this tab is editing (kept across reloads of the tab), or null. */
export function readTabDoc(session: KeyValueStore | null): string | null {
  try {
    return session?.getItem(TAB_DOC_KEY) || null;
  } catch {
    return null;
  }
}

/** Records which document this tab is editing. */
export function writeTabDoc(session: KeyValueStore | null, id: string): void {
  try {
    session?.setItem(TAB_DOC_KEY, id);
  } catch {
    /* blocked: a reload then starts a new document, which overwrites nothing */
  }
}

/**
 * The document id of an `?embed` frame: a digest of the framing page's origin and the frame's
 * own URL as first loaded, so each embed keeps one copy of its own work, apart from the
 * standalone page's and from other embeds'.
 */
export function frameDocumentId(frameUrl: string, referrer: string): string {
  let origin = "";
  try {
    origin = referrer ? new URL(referrer).origin : "";
  } catch {
    /* no usable referrer */
  }
  return `f${digest(`${origin}\n${frameUrl}`)}`;
}
