import { h, setText } from "../dom/elements";
import { curveFacts } from "./curve-facts";
import { setSpeaksMotion, speaksMotion } from "./explore";
import { checkbox, toolButton } from "./layout";
import type { PanelHost } from "./panel-host";
import type { SoundTrace } from "./sound-trace";

/** After a change ends, the description waits this long (ms) for the next one, so a run of arrow-key steps is described once. */
export const DESCRIBE_SETTLE_MS = 300;

/** The sweep times offered (s). */
const SWEEPS = [2, 4, 8, 16];

/**
 * "Description and sound": the curve described in words (core/describe-curve.ts, at rest, once
 * per curve), its summary spoken politely after each change (while the reader works in this
 * applet; a checkbox turns it off), and the audio trace's controls: Hear curve, Hear basis
 * functions, sweep time and volume. The summary is also the canvas's description.
 */
export class DescriptionPanel {
  readonly root: HTMLElement;
  /** The polite announcement of the summary after a change (outside the section, so it speaks while that is closed). */
  readonly live = h("p", { class: "sr-only describe-live", role: "status" });
  /** The one-line summary (the canvas's aria-describedby; focus target of the `d` key). */
  readonly summary = h("p", { class: "readout describe-summary", id: "curve-summary", tabindex: "-1" });
  readonly #details = h("ul", { class: "describe-details" });
  readonly hear = toolButton("Hear curve", "Play the curve as sound: pitch follows y, left–right follows x; a click at each knot, a buzz below the x axis, a hiss outside the view (key h; Escape stops)", { "aria-pressed": "false" });
  readonly hearBasis = toolButton("Hear basis functions", "Play each shown H_i as a sweep over τ from 0 to 1 (Shift+H; Escape stops)", { "aria-pressed": "false" });
  readonly #seconds = h("select", { class: "ex-select", "aria-label": "Sweep time" }, SWEEPS.map((s) => h("option", { value: String(s), text: `${s} s` })));
  readonly #volume = h("input", { type: "range", min: "0", max: "100", step: "5", value: "60", "aria-label": "Volume", "aria-valuetext": "60 %" });
  readonly #announce = checkbox("Speak the summary after each change");
  readonly #motion = checkbox("t slider: also speak speed and curvature");
  readonly shortcuts = toolButton("Keyboard shortcuts", "All keys (?)");
  /** The curve described, and the one waiting to be. */
  #shown: unknown = null;
  #pending: unknown = null;
  #said: string | null = null;
  #timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly host: PanelHost, private readonly sound: SoundTrace) {
    this.#seconds.value = "4";
    this.#announce.input.checked = true;
    this.#motion.input.checked = speaksMotion();
    this.root = h("section", { class: "panel describe", "aria-label": "Description and sound" }, [
      h("h3", { text: "Description and sound" }),
      this.summary,
      this.#details,
      h("div", { class: "ex-buttons" }, [this.hear, this.hearBasis]),
      h("div", { class: "describe-sound" }, [h("label", { class: "check" }, ["Sweep ", this.#seconds]), h("label", { class: "check" }, ["Volume ", this.#volume])]),
      this.#announce.label,
      this.#motion.label,
      h("div", { class: "ex-buttons" }, [this.shortcuts]),
    ]);
    this.hear.addEventListener("click", () => this.toggle("curve"));
    this.hearBasis.addEventListener("click", () => this.toggle("basis"));
    this.#volume.addEventListener("input", () => this.#volume.setAttribute("aria-valuetext", `${this.#volume.value} %`));
    this.#motion.input.addEventListener("change", () => setSpeaksMotion(this.#motion.input.checked));
    setText(this.summary, "The description follows once the applet has started.");
  }

  /** Starts (or stops) the audio trace of the curve or of the basis functions. */
  toggle(kind: "curve" | "basis"): void {
    if (this.sound.playing === kind) return this.sound.stop();
    this.sound.start(kind, Number(this.#seconds.value), Number(this.#volume.value) / 100);
  }

  /** The buttons show what is playing. */
  syncSound(): void {
    this.hear.setAttribute("aria-pressed", String(this.sound.playing === "curve"));
    this.hearBasis.setAttribute("aria-pressed", String(this.sound.playing === "basis"));
  }

  /** Each frame: a changed curve is described once no gesture is under way and DESCRIBE_SETTLE_MS have passed without another change. */
  update(): void {
    const curve = this.host.timeSpline();
    if (curve === this.#shown || (curve === this.#pending && this.#timer !== null)) return;
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = null;
    this.#pending = null;
    if (this.host.live()) return;
    this.#pending = curve;
    // the first description (the applet's start: nothing to announce) waits for an idle moment
    const first = this.#shown === null;
    const idle = globalThis.requestIdleCallback ?? ((f: () => void) => setTimeout(f, 0));
    this.#timer = setTimeout(() => (first ? idle(() => this.#pending === curve && this.#describe(false)) : this.#describe(true)), first ? 0 : DESCRIBE_SETTLE_MS);
  }

  /** Describes the curve now if it changed and no gesture is under way (for flush()); says nothing. */
  flush(): void {
    if (this.host.timeSpline() !== this.#shown && !this.host.live()) this.#describe(false);
  }

  #describe(speak: boolean): void {
    this.#timer = null;
    const s = this.host.state();
    const curve = this.host.timeSpline();
    this.#shown = curve;
    const facts = curveFacts(curve, s.mode);
    const text = facts?.text ?? { summary: "This curve is too large to describe.", details: [] };
    setText(this.summary, text.summary);
    this.#details.replaceChildren(...text.details.map((d) => h("li", { text: d })));
    // only the applet the reader is working in speaks (a lesson has nine), and only a new summary
    const here = (this.root.getRootNode() as ShadowRoot).host?.matches(":focus-within") ?? false;
    if (speak && here && this.#announce.input.checked && text.summary !== this.#said) {
      this.#said = text.summary;
      setText(this.live, text.summary);
    }
  }
}
