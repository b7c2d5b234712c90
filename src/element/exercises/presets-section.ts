import type { Knot } from "../../core/index";
import { PRESETS, presetById, type Preset } from "../../model/presets";
import { h, setFlag, setText } from "../../dom/elements";
import { toolButton } from "../layout";
import type { PanelHost } from "../panel-host";
import { subsection, type ExerciseSection } from "./section";

/** Keys that move through a closed select's options. */
const ARROWS = new Set(["ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight", "PageUp", "PageDown", "Home", "End"]);

const GENERAL = "The notes' examples and exercise data, and shapes worth seeing. Undo returns to your curve.";

/**
 * One-click examples: a select of PRESETS; choosing one commits its state as an undoable
 * "change" and shows it as the task at hand — its name as a heading and its description — while
 * the student works on it, with "Start over" to load it again. Undone back to the curve before
 * it (or "Choose an example…"), the task goes and the select returns to its prompt.
 */
export class PresetsSection implements ExerciseSection {
  readonly root: HTMLElement;
  readonly #select: HTMLSelectElement;
  readonly #description = h("p", { class: "readout ex-note" });
  readonly #heading = h("h4", { class: "ex-task", hidden: true });
  readonly #again = toolButton("Start over", "Load this example again, as it began", { hidden: true });
  /** The preset chosen and the knots before it (undone back to them, it is no longer the task). */
  #chosen: { preset: Preset; before: readonly Knot[] } | null = null;

  /** `onTask`: told the preset id whose task is at hand, or null when none is. */
  constructor(private readonly host: PanelHost, private readonly onTask: (id: string | null) => void = () => undefined) {
    this.#select = h("select", { class: "ex-select", "aria-label": "Preset" }, [
      h("option", { value: "", text: "Choose an example…" }),
      ...PRESETS.map((p) => h("option", { value: p.id, text: p.name })),
    ]);
    // Arrow keys on the closed list step through the options, firing a change each: browsing,
    // not choosing (it would replace the curve at every step). Enter chooses; so does a pick
    // from the open list (Alt+ArrowDown opens it).
    let browsing = false;
    this.#select.addEventListener("pointerdown", () => (browsing = false));
    this.#select.addEventListener("keydown", (ev) => {
      browsing = ARROWS.has(ev.key) && !ev.altKey;
      // The change a key makes fires in this task; later ones (a pick from an open menu) choose.
      if (browsing) setTimeout(() => (browsing = false), 0);
      if (ev.key === "Enter" && this.#select.value !== "") {
        ev.preventDefault();
        this.#choose(this.#select.value);
      }
    });
    this.#select.addEventListener("change", () => {
      if (!browsing) this.#choose(this.#select.value);
      browsing = false;
    });
    this.#again.addEventListener("click", () => this.#chosen && this.#choose(this.#chosen.preset.id));
    this.root = subsection("Presets", "ex-presets", null, [this.#select, this.#heading, this.#description, this.#again]);
    this.#description.textContent = GENERAL;
  }

  #choose(id: string): void {
    const preset = presetById(id);
    if (this.host.readonly()) return;
    if (!preset) return this.#show(null);
    const before = this.host.state().knots;
    this.host.commit(preset.state(), "change");
    this.#show({ preset, before: this.#chosen?.preset === preset ? this.#chosen.before : before });
  }

  /** Shows the task at hand (or, with null, the general note and the prompt). */
  #show(chosen: { preset: Preset; before: readonly Knot[] } | null): void {
    this.#chosen = chosen;
    this.#select.value = chosen?.preset.id ?? "";
    setText(this.#heading, chosen?.preset.name ?? "");
    setFlag(this.#heading, "hidden", chosen === null);
    setFlag(this.#again, "hidden", chosen === null);
    setText(this.#description, chosen?.preset.description ?? GENERAL);
    this.onTask(chosen?.preset.id ?? null);
  }

  update(): void {
    const ro = this.host.readonly();
    setFlag(this.#select, "disabled", ro);
    setFlag(this.#again, "disabled", ro);
    if (this.#chosen !== null && this.host.state().knots === this.#chosen.before) this.#show(null);
  }
}
