import { h } from "../dom/elements";
import { THUMB_HEIGHT, THUMB_WIDTH } from "./work-summary";
import type { WorkEntry } from "./work-store";

const SVG = "http://www.w3.org/2000/svg";

/** "18:42" for today, else "12 Mar, 18:42" (the reader's locale). */
export function workTime(updated: number, now = Date.now()): string {
  const d = new Date(updated);
  const time = d.toLocaleTimeString(undefined, { hour: "2-digit", minute: "2-digit" });
  if (d.toDateString() === new Date(now).toDateString()) return time;
  return `${d.toLocaleDateString(undefined, { day: "numeric", month: "short" })}, ${time}`;
}

/** How an entry is named: "chain, 7 knots, 18:42". */
export function workLabel(entry: WorkEntry): string {
  return `${entry.summary}, ${workTime(entry.updated)}`;
}

function thumbnail(d: string): SVGSVGElement {
  const svg = document.createElementNS(SVG, "svg");
  svg.setAttribute("viewBox", `0 0 ${THUMB_WIDTH} ${THUMB_HEIGHT}`);
  svg.setAttribute("class", "recent-thumb");
  svg.setAttribute("aria-hidden", "true");
  const path = document.createElementNS(SVG, "path");
  path.setAttribute("d", d);
  svg.append(path);
  return svg;
}

/**
 * The "Recent work" dialog: the saved documents, newest first, each with a thumbnail, its
 * summary and time, and a Restore button. A modal <dialog>; Close or Escape closes it.
 */
export class RecentWorkDialog {
  readonly dialog: HTMLDialogElement;
  readonly #list = h("ol", { class: "recent-list" });
  readonly #empty = h("p", { class: "hint", text: "Nothing saved yet: your work is saved here as you edit." });

  constructor(
    private readonly entries: () => WorkEntry[],
    private readonly currentId: () => string,
    private readonly restore: (id: string) => void,
  ) {
    const close = h("button", { type: "button", class: "page-button", text: "Close" });
    close.addEventListener("click", () => this.dialog.close());
    this.dialog = h("dialog", { class: "page-dialog recent-dialog", "aria-labelledby": "recent-title" }, [
      h("h2", { id: "recent-title", text: "Recent work" }),
      h("p", { class: "hint", text: "Saved in this browser only. Each tab and each opened link keeps its own copy; the last 20 are kept." }),
      this.#list,
      this.#empty,
      h("div", { class: "dialog-actions" }, [close]),
    ]);
    document.body.append(this.dialog);
  }

  /** Lists the saved work as it is now and opens the dialog (modal). */
  open(): void {
    const current = this.currentId();
    const items = this.entries().map((entry) => {
      const label = workLabel(entry);
      const restore = h("button", { type: "button", class: "page-button", "aria-label": `Restore ${label}`, text: "Restore" });
      restore.addEventListener("click", () => {
        this.dialog.close();
        this.restore(entry.id);
      });
      const here = entry.id === current;
      return h("li", { class: here ? "recent-item current" : "recent-item" }, [
        thumbnail(entry.thumb),
        h("div", { class: "recent-text" }, [
          h("span", { class: "recent-summary", text: entry.summary }),
          h("span", { class: "recent-time", text: here ? `${workTime(entry.updated)} · open in this tab` : workTime(entry.updated) }),
        ]),
        restore,
      ]);
    });
    this.#list.replaceChildren(...items);
    this.#list.hidden = items.length === 0;
    this.#empty.hidden = items.length > 0;
    this.dialog.showModal();
  }
}
