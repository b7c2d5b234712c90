import type { Knot } from "../../core/index";
import { PRESETS, presetById } from "../../model/presets";
import { h, setFlag, setText } from "../../dom/elements";
import type { PanelHost } from "../panel-host";
import { subsection, type ExerciseSection } from "./section";

/** Keys that move through a closed select's options. */
const ARROWS = new Set(["ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight", "PageUp", "PageDown", "Home", "End"]);

const GENERAL = "The notes' examples and exercise data, and shapes worth seeing. Undo returns to your curve.";

/**
 * One-click examples: a select of PRESETS; choosing one commits its state as an undoable
 * "change" and shows its description. Once the curve is edited (or undone) away from the
 * preset, the select returns to its prompt, so the same preset can be chosen again.
 */
export class PresetsSection implements ExerciseSection {
  readonly root: HTMLElement;
  private readonly select: HTMLSelectElement;
  private readonly description = h("p", { class: "readout ex-note" });
  /** The knots of the preset last applied (the select shows it while the state still has them). */
  private applied: readonly Knot[] | null = null;

  constructor(private readonly host: PanelHost) {
    this.select = h("select", { class: "ex-select", "aria-label": "Preset" }, [
      h("option", { value: "", text: "Choose an example…" }),
      ...PRESETS.map((p) => h("option", { value: p.id, text: p.name })),
    ]);
    // Arrow keys on the closed list step through the options, firing a change each: browsing,
    // not choosing (it would replace the curve at every step). Enter chooses; so does a pick
    // from the open list (Alt+ArrowDown opens it).
    let browsing = false;
    this.select.addEventListener("pointerdown", () => (browsing = false));
    this.select.addEventListener("keydown", (ev) => {
      browsing = ARROWS.has(ev.key) && !ev.altKey;
      // The change a key makes fires in this task; later ones (a pick from an open menu) choose.
      if (browsing) setTimeout(() => (browsing = false), 0);
      if (ev.key === "Enter" && this.select.value !== "") {
        ev.preventDefault();
        this.choose(this.select.value);
      }
    });
    this.select.addEventListener("change", () => {
      if (!browsing) this.choose(this.select.value);
      browsing = false;
    });
    this.root = subsection("Presets", "ex-presets", null, [this.select, this.description]);
    this.description.textContent = GENERAL;
  }

  private choose(id: string): void {
    const preset = presetById(id);
    if (!preset || this.host.readonly()) return;
    const next = preset.state();
    this.applied = next.knots;
    this.host.commit(next, "change");
    setText(this.description, preset.description);
  }

  update(): void {
    setFlag(this.select, "disabled", this.host.readonly());
    if (this.applied !== null && this.host.state().knots !== this.applied) {
      this.applied = null;
      this.select.value = "";
      setText(this.description, GENERAL);
    }
  }
}
