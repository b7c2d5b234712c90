/** Zoom factor of one + or − key press on the stage. */
export const KEY_ZOOM = 1.25;

/** Share of the canvas's smaller side one arrow key press pans by. */
export const KEY_PAN_SHARE = 0.1;

/** What a key on the focused stage does to the view: zoom by a factor (about the centre), pan by CSS px, or nothing. */
export type ViewKeyAction = { kind: "zoom"; factor: number } | { kind: "pan"; dx: number; dy: number } | null;

/**
 * The view action of key `key` pressed on the stage itself (not on a handle button): + / = zoom
 * in, − / _ zoom out, arrows pan by KEY_PAN_SHARE of `sidePx` (the canvas's smaller side), the
 * picture following the arrow. Any other key, or one with Ctrl/⌘/Alt, does nothing.
 */
export function viewKeyAction(key: string, mods: { ctrl: boolean; meta: boolean; alt: boolean }, sidePx: number): ViewKeyAction {
  if (mods.ctrl || mods.meta || mods.alt) return null;
  if (key === "+" || key === "=") return { kind: "zoom", factor: KEY_ZOOM };
  if (key === "-" || key === "_" || key === "−") return { kind: "zoom", factor: 1 / KEY_ZOOM };
  const d = Math.max(1, sidePx) * KEY_PAN_SHARE;
  const pans: Record<string, [number, number]> = { ArrowLeft: [d, 0], ArrowRight: [-d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
  const p = pans[key];
  return p ? { kind: "pan", dx: p[0], dy: p[1] } : null;
}
