import { h } from "../../dom/elements";

/** One sub-section of the Exercises panel: its DOM and a cheap per-frame sync with the state. */
export interface ExerciseSection {
  readonly root: HTMLElement;
  /** Syncs with the host's state; must be cheap when nothing it shows has changed. */
  update(): void;
}

/** A sub-section: `<section class="panel ex-section" aria-label=title>` with an h3 heading. */
export function subsection(title: string, className: string, children: (Node | string)[]): HTMLElement {
  return h("section", { class: `panel ex-section ${className}`, "aria-label": title }, [h("h3", { text: title }), ...children]);
}

/** A row of buttons (wraps on narrow screens). */
export function buttonRow(buttons: HTMLElement[]): HTMLElement {
  return h("div", { class: "ex-buttons" }, buttons);
}

/** Makes every input of `root` read-only (or editable) — the number grids in read-only mode. */
export function setInputsReadOnly(root: HTMLElement, readOnly: boolean): void {
  for (const input of root.querySelectorAll("input")) if (input.readOnly !== readOnly) input.readOnly = readOnly;
}
