/** The `type` of the message an embedded page posts to its parent with its height. */
export const HEIGHT_MESSAGE_TYPE = "quintic-hermite-applet:height";

/** The height message: `{ type: "quintic-hermite-applet:height", height: <CSS px> }` (no user data). */
export interface HeightMessage {
  type: typeof HEIGHT_MESSAGE_TYPE;
  height: number;
}

/**
 * Inside an iframe, tells the parent page the document's height on load and on every size
 * change (ResizeObserver), so the host can size the frame. Posted with targetOrigin "*": the
 * message carries nothing but a number. Does nothing when the page is not framed.
 */
export function reportFrameHeight(win: Window = window): void {
  if (win.parent === win) return;
  const root = win.document.documentElement;
  const post = (): void => {
    const height = Math.ceil(root.getBoundingClientRect().height);
    const message: HeightMessage = { type: HEIGHT_MESSAGE_TYPE, height };
    win.parent.postMessage(message, "*");
  };
  new ResizeObserver(post).observe(root);
  if (win.document.readyState === "complete") post();
  else win.addEventListener("load", post);
}
