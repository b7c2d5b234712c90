import type { AppState } from "../model/state";
import { copyField, copyMessage } from "./clipboard";
import { EmbedDialog } from "./embed-dialog";
import { shareUrl } from "./snippets";

/** The page chrome the share bar drives (all in index.html, outside the element). */
export interface ShareBarParts {
  copyLink: HTMLButtonElement;
  embed: HTMLButtonElement;
  link: HTMLInputElement;
  status: HTMLElement;
}

/**
 * Wires "Copy link" (the page URL with the current state in its hash; the clipboard when
 * allowed, else the link shown selected) and "Embed" (the snippet dialog). `beforeShare`
 * lets the page bring its own URL up to date first.
 */
export function wireShareBar(parts: ShareBarParts, state: () => AppState, beforeShare: (s: AppState) => void): EmbedDialog {
  const dialog = new EmbedDialog(state, () => location.href);
  parts.copyLink.addEventListener("click", async () => {
    const s = state();
    beforeShare(s);
    parts.link.value = shareUrl(location.href, s);
    parts.link.hidden = false;
    parts.status.textContent = copyMessage("Link", await copyField(parts.link));
  });
  parts.embed.addEventListener("click", () => {
    beforeShare(state());
    dialog.open();
  });
  return dialog;
}
