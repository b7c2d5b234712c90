import type { KeyValueStore } from "./work-store";

/** The page's localStorage, or null where reading it throws (blocked) or it is missing. */
export function localStore(): KeyValueStore | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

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
  const text = `${origin}\n${frameUrl}`;
  let a = 0x811c9dc5, b = 0x01000193 ^ 0x5bd1e995;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    a = Math.imul(a ^ c, 0x01000193);
    b = Math.imul(b ^ c, 0x5bd1e995) ^ (b >>> 15);
  }
  return `f${(a >>> 0).toString(16).padStart(8, "0")}${(b >>> 0).toString(16).padStart(8, "0")}`;
}
