import { h } from "../dom/elements";
import { parseNumberInput } from "../model/number-input";
import { serializeState } from "../model/parse-state";
import type { AppState } from "../model/state";
import { copyField, copyMessage } from "./clipboard";
import { frameFit } from "./frame-fit";
import { elementSnippet, iframeSnippet, isPlainCurve, MODULE_FILE, type IframeOptions } from "./snippets";

/** The course column the iframe snippet's height is measured for unless told otherwise (CSS px). */
export const DEFAULT_COLUMN = 720;
/** The column widths the dialog accepts (CSS px). */
const COLUMN_RANGE = [240, 2400] as const;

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
  readonly #status = h("p", { class: "status", role: "status" });
  readonly #iframe: HTMLTextAreaElement;
  readonly #element: HTMLTextAreaElement;
  readonly #note = h("p", { class: "hint" });
  /** The width of the column the frame goes in (CSS px): the snippet's height fits the applet there. */
  readonly #column = h("input", { type: "text", inputmode: "numeric", value: String(DEFAULT_COLUMN), class: "embed-column", "aria-label": "Column width (px)", "aria-describedby": "embed-column-error" });
  readonly #columnError = h("span", { class: "field-error", id: "embed-column-error", role: "status" });
  readonly #controls = h("select", { "aria-label": "Controls in the frame" }, [
    h("option", { value: "full", text: "full" }),
    h("option", { value: "minimal", text: "minimal" }),
    h("option", { value: "none", text: "none (canvas only)" }),
  ]);
  /** The iframe options last used (a refused column width keeps them). */
  #frame: IframeOptions & { column: number } = { column: DEFAULT_COLUMN, controls: "full" };

  constructor(private readonly state: () => AppState, private readonly pageUrl: () => string) {
    const frame = snippetBlock(
      "As an iframe",
      "Paste into any page or learning-management system that allows iframes. Its height fits the applet in a column of the width below; the frame also reports its height to the page (see the README).",
      "Iframe snippet",
      this.#status,
    );
    const element = snippetBlock(
      "As an element",
      `Put ${MODULE_FILE} (from this applet's dist folder) next to your page, then paste. No network, no account.`,
      "Element snippet",
      this.#status,
    );
    frame.root.insertBefore(
      h("div", { class: "frame-options" }, [
        h("label", {}, ["Column width ", this.#column, " px"]),
        h("label", {}, ["Controls ", this.#controls]),
        this.#columnError,
      ]),
      frame.root.querySelector(".snippet-row"),
    );
    this.#column.addEventListener("change", () => this.#refit());
    this.#controls.addEventListener("change", () => this.#refit());
    this.#iframe = frame.text;
    this.#element = element.text;
    const close = h("button", { type: "button", class: "page-button", text: "Close" });
    close.addEventListener("click", () => this.dialog.close());
    this.dialog = h("dialog", { class: "embed-dialog", "aria-labelledby": "embed-title" }, [
      h("h2", { id: "embed-title", text: "Embed this applet" }),
      h("p", { text: "Both snippets show the curve as it is now." }),
      frame.root,
      element.root,
      this.#note,
      this.#status,
      h("div", { class: "dialog-actions" }, [close]),
    ]);
    document.body.append(this.dialog);
  }

  /** Fills both snippets from the current state and opens the dialog (modal). */
  open(): void {
    const s = this.state();
    this.#refit();
    this.#element.value = elementSnippet(s);
    // Says plainly what the element snippet carries (the short form frames the curve anew).
    this.#note.textContent = isPlainCurve(serializeState(s)) ? "The element snippet frames the curve itself, not this view." : "The element snippet holds the whole state, this view included.";
    this.#status.textContent = "";
    this.dialog.showModal();
    this.#iframe.scrollTop = 0;
    this.#element.scrollTop = 0;
  }

  /**
   * The iframe snippet for the column width and controls chosen: its height measured (frameFit)
   * at that width. A width that isn't a number in COLUMN_RANGE is refused with a message beside the
   * field, and the snippet stays as it was.
   */
  #refit(): void {
    const r = parseNumberInput(this.#column.value, "Column width");
    const [lo, hi] = COLUMN_RANGE;
    const message = !r.ok ? r.error : r.value < lo || r.value > hi ? `Column width: between ${lo} and ${hi} px, got ${r.value}` : "";
    if (message) this.#column.setAttribute("aria-invalid", "true");
    else this.#column.removeAttribute("aria-invalid");
    this.#columnError.textContent = message;
    const controls = this.#controls.value as IframeOptions["controls"];
    if (r.ok && !message) this.#frame = { column: Math.round(r.value), controls };
    else this.#frame = { ...this.#frame, controls };
    const attributes: [string, string][] = this.#frame.controls === "full" ? [] : [["controls", this.#frame.controls!]];
    const height = frameFit(this.state(), this.#frame.column, attributes) ?? undefined;
    this.#iframe.value = iframeSnippet(this.pageUrl(), this.state(), { height, controls: this.#frame.controls });
  }
}
