import type { BasisDerivative } from "../model/state";
import { h } from "../dom/elements";

let groups = 0;

/** The three choices: the functions, their first and their second derivatives (radio names "H", "H′", "H″"). */
const CHOICES = [
  ["H", "the basis functions H_i(τ)"],
  ["H′", "their first derivatives H_i′(τ)"],
  ["H″", "their second derivatives H_i″(τ)"],
] as const;

/**
 * The basis plot's three-way choice, H, H′ or H″: native radio buttons in a group named "Plot",
 * shown as one segmented control (arrow keys move between them, as in any radio group); a change
 * calls `choose`. `sync` shows the state's choice.
 */
export class DerivativeChoice {
  readonly root: HTMLElement;
  readonly #inputs: HTMLInputElement[];

  constructor(choose: (derivative: BasisDerivative) => void) {
    const name = `qh-derivative-${++groups}`;
    this.#inputs = CHOICES.map((_, d) => {
      const input = h("input", { type: "radio", name, value: String(d) });
      input.addEventListener("change", () => input.checked && choose(d as BasisDerivative));
      return input;
    });
    const labels = CHOICES.map(([text, title], d) => h("label", { class: "seg-option", title: `Plot ${title}` }, [this.#inputs[d], h("span", { text })]));
    this.root = h("div", { class: "segmented", role: "radiogroup", "aria-label": "Plot" }, labels);
  }

  /** Checks the radio of `derivative` (without firing a change). */
  sync(derivative: BasisDerivative): void {
    const input = this.#inputs[derivative];
    if (input && !input.checked) input.checked = true;
  }
}
