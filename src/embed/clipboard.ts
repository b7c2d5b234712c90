/** What a copy did: put the text on the clipboard, or only select it for the user to copy. */
export type CopyOutcome = "copied" | "selected";

/**
 * Copies `field`'s text with navigator.clipboard when the browser allows it; otherwise (no
 * clipboard API, no permission, insecure context) selects the text so Ctrl+C / ⌘C copies it.
 */
export async function copyField(field: HTMLInputElement | HTMLTextAreaElement): Promise<CopyOutcome> {
  try {
    if (navigator.clipboard?.writeText) {
      await navigator.clipboard.writeText(field.value);
      return "copied";
    }
  } catch {
    // Fall through to selecting the text.
  }
  field.focus();
  field.select();
  return "selected";
}

/** The status line for a copy outcome, e.g. "Link copied." or "Link selected: press Ctrl+C to copy." */
export function copyMessage(what: string, outcome: CopyOutcome): string {
  if (outcome === "copied") return `${what} copied to the clipboard.`;
  const key = /Mac|iPhone|iPad/.test(navigator.platform) ? "⌘C" : "Ctrl+C";
  return `${what} selected: press ${key} to copy.`;
}
