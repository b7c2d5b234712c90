import { h } from "../dom/elements";
import { serializeState } from "../model/parse-state";
import type { AppState } from "../model/state";
import { copyField, copyMessage } from "./clipboard";
import { elementSnippet, iframeSnippet, isPlainCurve, MODULE_FILE } from "./snippets";

/** One snippet block: heading, hint, readonly textarea and its Copy button. */
function snippetBlock(title: string, hint: string, what: string, status: HTMLElement): { root: HTMLElement; text: HTMLTextAreaElement } {
  const id = `embed-${what.toLowerCase().replace(/\W+/g, "-")}`;
  const text = h("textarea", { id, readonly: true, rows: 4, spellcheck: "false", autocomplete: "off", "aria-label": what });
  const copy = h("button", { type: "button", class: "page-button", "aria-label": `Copy ${what.toLowerCase()}`, text: "Copy" });
  copy.addEventListener("click", async () => {
    status.textContent = copyMessage(what, await copyField(text));
  });
  const root = h("section", { class: "snippet" }, [
    h("h3", { text: title }),
    h("p", { class: "hint", text: hint }),
    h("div", { class: "snippet-row" }, [text, copy]),
  ]);
  return { root, text };
}

/**
 * The "Embed" dialog: iframe and element snippets for the applet's current state, each ready to
 * paste, with Copy buttons and a status line. A modal <dialog>: Close or Escape closes it.
 * Built with createElement/textContent only.
 */
export class EmbedDialog {
  readonly dialog: HTMLDialogElement;
  private readonly status = h("p", { class: "status", role: "status" });
  private readonly iframe: HTMLTextAreaElement;
  private readonly element: HTMLTextAreaElement;
  private readonly note = h("p", { class: "hint" });

  constructor(private readonly state: () => AppState, private readonly pageUrl: () => string) {
    const frame = snippetBlock(
      "As an iframe",
      "Paste into any page or learning-management system that allows iframes. The frame reports its height to the page (see the README).",
      "Iframe snippet",
      this.status,
    );
    const element = snippetBlock(
      "As an element",
      `Put ${MODULE_FILE} (from this applet's dist folder) next to your page, then paste. No network, no account.`,
      "Element snippet",
      this.status,
    );
    this.iframe = frame.text;
    this.element = element.text;
    const close = h("button", { type: "button", class: "page-button", text: "Close" });
    close.addEventListener("click", () => this.dialog.close());
    this.dialog = h("dialog", { class: "embed-dialog", "aria-labelledby": "embed-title" }, [
      h("h2", { id: "embed-title", text: "Embed this applet" }),
      h("p", { text: "Both snippets show the curve as it is now." }),
      frame.root,
      element.root,
      this.note,
      this.status,
      h("div", { class: "dialog-actions" }, [close]),
    ]);
    document.body.append(this.dialog);
  }

  /** Fills both snippets from the current state and opens the dialog (modal). */
  open(): void {
    const s = this.state();
    this.iframe.value = iframeSnippet(this.pageUrl(), s);
    this.element.value = elementSnippet(s);
    // Says plainly what the element snippet carries (the short form frames the curve anew).
    this.note.textContent = isPlainCurve(serializeState(s)) ? "The element snippet frames the curve itself, not this view." : "The element snippet holds the whole state, this view included.";
    this.status.textContent = "";
    this.dialog.showModal();
    this.iframe.scrollTop = 0;
    this.element.scrollTop = 0;
  }
}
