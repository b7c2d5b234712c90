import { h } from "../../dom/elements";

/** One sub-section of the Exercises panel: its DOM and a cheap per-frame sync with the state. */
export interface ExerciseSection {
  readonly root: HTMLElement;
  /** Syncs with the host's state; must be cheap when nothing it shows has changed. */
  update(): void;
}

/** A sub-section: `<section class="panel ex-section" aria-label=title>` with an h3 heading, then a note (if any) saying what it is for. */
export function subsection(title: string, className: string, note: string | null, children: (Node | string)[]): HTMLElement {
  const head = [h("h3", { text: title }), ...(note ? [h("p", { class: "ex-note", text: note })] : [])];
  return h("section", { class: `panel ex-section ${className}`, "aria-label": title }, [...head, ...children]);
}

/** A row of buttons (wraps on narrow screens). */
export function buttonRow(buttons: HTMLElement[]): HTMLElement {
  return h("div", { class: "ex-buttons" }, buttons);
}
