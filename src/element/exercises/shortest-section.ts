import { QuinticSpline, type Knot } from "../../core/index";
import { shortestAccelerationCommand } from "../../model/commands";
import { viewIncluding } from "../../model/fit-view";
import { segmentDataNames } from "../../model/handles";
import type { AppState } from "../../model/state";
import { presetById } from "../../model/presets";
import { h, setFlag, setText } from "../../dom/elements";
import { toolButton } from "../layout";
import type { PanelHost } from "../panel-host";
import { num, vec } from "./format";
import { buttonRow, subsection, type ExerciseSection } from "./section";
import { LengthLandscape } from "./length-landscape";

/** Within this fraction of the shortest length the student's curve counts as the shortest (0.1 %). */
export const SHORTEST_TOLERANCE = 1e-3;

/** Which end acceleration the exercise leaves free. */
type End = "a0" | "a1";

/** The shortest length of the segment with `end` free, for the data it was computed from. */
interface Optimum {
  key: string;
  length: number;
}

/**
 * Exercise 5: the arc length, live; "Shortest a0" / "Shortest a1" set that end acceleration to
 * the value that makes the segment shortest (all else fixed), bring it into view, and report the
 * length before and after ("Length 2.4786 → 2.4589") while the curve is still the one they made.
 * Once the exercise is on (its preset, or a Shortest button), the student's length is compared
 * with the shortest one the free end allows ("You're within 0.1 % of the shortest length"),
 * here and in `strip`, a short readout the side column shows next to the canvas. The shortest
 * length depends on everything but the free acceleration, so dragging that handle costs one
 * arc length a frame; it is recomputed when the idle applet's other data changed. Below, the
 * landscape of the length over a0 (issue 28), its "Yours" judged by the same 0.1 %.
 */
export class ShortestSection implements ExerciseSection {
  readonly root: HTMLElement;
  /** The exercise's key readouts, placed by the side panels beside (on a phone: right under) the canvas. */
  readonly strip: HTMLElement;
  readonly #length = h("p", { class: "readout ex-length" });
  readonly #compare = h("p", { class: "readout ex-compare" });
  readonly #result = h("p", { class: "readout ex-result", role: "status" });
  readonly #stripLines = [h("span", { class: "readout" }), h("span", { class: "readout" }), h("span", { class: "readout" })];
  readonly #task = h("span", { class: "ex-note", hidden: true });
  readonly #a0 = toolButton("Shortest a0", "Set a0 to the value that makes the curve shortest, all else fixed");
  readonly #a1 = toolButton("Shortest a1", "Set a1 to the value that makes the curve shortest, all else fixed");
  /** The exercise's own data, here where it is worked (the Presets list has it too). */
  readonly #load = toolButton("Load exercise 5", "c(0) = [1,0], c′(0) = [1,1], c(1) = [2,2], c′(1) = [1,−1], c″(1) = 0, a0 = 0 to start from");
  #shownKnots: readonly Knot[] | null = null;
  /** Whether the readouts shown were a drag's (the comparison waits for its end). */
  #shownLive = false;
  /** The knots the last result produced; the result line is cleared once the curve changes. */
  #resultKnots: readonly Knot[] | null = null;
  /** The free end the comparison is for, or null while the exercise is off. */
  #target: End | null = null;
  #optimum: Optimum | null = null;
  #pending: ReturnType<typeof setTimeout> | null = null;
  /** Exercise 5's landscape: the length over a0 (issue 28). */
  readonly #map: LengthLandscape;

  constructor(private readonly host: PanelHost) {
    this.#a0.addEventListener("click", () => this.#run("a0"));
    this.#a1.addEventListener("click", () => this.#run("a1"));
    this.#load.addEventListener("click", () => {
      const preset = presetById("exercise-5")!;
      if (this.host.readonly()) return;
      const next = preset.state();
      this.#resultKnots = next.knots;
      this.host.commit(next, "change");
      this.setTarget("a0", preset.description); // as the Presets list does: the task and the comparison beside the canvas
      setText(this.#result, `Exercise 5 loaded: ${preset.description}`);
    });
    this.root = subsection("Shortest curve", "ex-shortest", "Exercise 5: keep everything but one end acceleration, and choose it to make the curve as short as possible.", [
      this.#length,
      this.#compare,
      buttonRow([this.#load, this.#a0, this.#a1]),
      this.#result,
    ]);
    this.#map = new LengthLandscape(host, SHORTEST_TOLERANCE);
    this.root.append(this.#map.root);
    this.strip = h("section", { class: "panel ex-strip", "aria-label": "Exercise 5 readout", hidden: true }, [h("h3", { text: "Exercise 5: shortest curve" }), this.#task, ...this.#stripLines]);
  }

  /** Turns the comparison on for the free end `end` (the exercise-5 preset: a0, with its `task` shown too), or off (null). */
  setTarget(end: End | null, task = ""): void {
    setText(this.#task, task);
    setFlag(this.#task, "hidden", task === "");
    if (end === this.#target) return;
    this.#target = end;
    this.#optimum = null;
    this.#shownKnots = null; // show it at the next update
  }

  #run(which: End): void {
    if (this.host.readonly()) return;
    const s = this.host.state();
    const r = shortestAccelerationCommand(s, which);
    if (!Number.isFinite(r.before)) {
      setText(this.#result, "The shortest acceleration could not be computed for this curve.");
      return;
    }
    const a = r.state.knots[r.knot].a;
    const names = segmentDataNames(s, r.segment);
    const name = which === "a0" ? names[2] : names[5];
    const where = s.mode === "piecewise" ? ` (segment ${r.segment})` : "";
    this.#resultKnots = r.state.knots;
    this.#target = which;
    this.#optimum = { key: this.#keyOf(r.state, which), length: r.after };
    setText(this.#result, `${name} = ${vec(a)}${where}. Length ${num(r.before, 5)} → ${num(r.after, 5)}`);
    // the optimum in view: it often lies far off (exercise 5's a0 handle, 20 units away)
    const view = viewIncluding(s.view, r.state.knots.slice(r.segment, r.segment + 2));
    this.host.commit({ ...r.state, view }, "change");
  }

  update(): void {
    const s = this.host.state();
    const ro = this.host.readonly();
    setFlag(this.#a0, "disabled", ro || this.host.isLocked({ knot: 0, kind: "a" }));
    setFlag(this.#a1, "disabled", ro || this.host.isLocked({ knot: 1, kind: "a" }));
    setFlag(this.#load, "disabled", ro);
    setFlag(this.strip, "hidden", this.#target === null);
    this.#map.update();
    const live = this.host.live();
    if (s.knots === this.#shownKnots && live === this.#shownLive) return;
    this.#shownKnots = s.knots;
    this.#shownLive = live;
    const spline = this.host.spline();
    const { segment, length } = this.#segmentLength(s, spline);
    if (s.mode === "piecewise") {
      setText(this.#length, `Arc length: ${num(spline.arcLength(), 6)} (segment ${segment}: ${num(length, 6)})`);
    } else {
      setText(this.#length, `Arc length: ${num(length, 6)}`);
    }
    if (this.#resultKnots !== null && s.knots !== this.#resultKnots) {
      this.#resultKnots = null;
      setText(this.#result, "");
    }
    this.#showComparison(s, length);
  }

  /** The segment under the cursor (0 in segment mode) and its arc length. */
  #segmentLength(s: AppState, spline: QuinticSpline): { segment: number; length: number } {
    if (s.mode !== "piecewise") return { segment: 0, length: spline.arcLength() };
    const i = spline.segmentIndex(s.t);
    return { segment: i, length: spline.arcLength(s.knots[i].t, s.knots[i + 1].t) };
  }

  /** The student's length against the shortest the free end allows (computed when idle, once per change of the other data). */
  #showComparison(s: AppState, length: number): void {
    const end = this.#target;
    const lines: string[] = [this.#length.textContent ?? ""];
    if (end === null) {
      setText(this.#compare, "");
      return;
    }
    const key = this.#keyOf(s, end);
    const best = this.#optimum?.key === key ? this.#optimum.length : null;
    let text: string;
    const free = `${end} free`;
    if (best === null) {
      text = this.host.live() ? `Let go to compare with the shortest length (${free}).` : `Comparing with the shortest length (${free})…`;
      if (!this.host.live()) this.#schedule(end);
    } else {
      const over = (length - best) / best;
      text =
        over <= SHORTEST_TOLERANCE
          ? `You're within 0.1 % of the shortest length (${num(best, 6)}, ${free}).`
          : `${percent(over)} longer than the shortest length (${num(best, 6)}, ${free}).`;
    }
    setText(this.#compare, text);
    lines.push(text, this.#result.textContent ?? "");
    this.#stripLines.forEach((el, i) => (setText(el, lines[i] ?? ""), setFlag(el, "hidden", !lines[i])));
  }

  /** Computes the shortest length for the current data in a task of its own (it takes tens of ms). */
  #schedule(end: End): void {
    if (this.#pending !== null) clearTimeout(this.#pending);
    this.#pending = setTimeout(() => {
      this.#pending = null;
      const s = this.host.state();
      if (this.#target !== end || this.host.live()) return;
      const r = shortestAccelerationCommand(s, end);
      if (!Number.isFinite(r.after)) return void setText(this.#compare, "The shortest length could not be computed for this curve.");
      this.#optimum = { key: this.#keyOf(s, end), length: r.after };
      this.#shownKnots = null;
      this.update(); // text only: no frame needed
    }, 0);
  }

  /** What the shortest length depends on: the segment's data but the free acceleration. */
  #keyOf(s: AppState, end: End): string {
    let i = 0;
    if (s.mode === "piecewise") i = this.host.spline().segmentIndex(s.t);
    const free = end === "a0" ? i : i + 1;
    const data = [s.knots[i], s.knots[i + 1]].map((k, j) => [k.t, k.p, k.v, i + j === free ? null : k.a]);
    return JSON.stringify([i, end, data]);
  }
}

/** A relative excess as "0.80 %" (two significant digits), "12 %". */
function percent(x: number): string {
  return `${num(x * 100, 2)} %`;
}
