import { interpolateSixPoints, type Knot, type Vec2 } from "../../core/index";
import { equal, formatRational, type Rational } from "../../core/rational";
import { exactSixPointData, standsFor } from "../../model/exact-six-points";
import { parseExactInput } from "../../model/number-input";
import { clearSixPoints, loadSixPoints, setSixPoints } from "../../model/commands";
import { defaultSixTimes } from "../../model/defaults";
import { EXERCISE1_POINTS } from "../../model/presets";
import { err, ok, type Result } from "../../model/result";
import type { AppState, SixPointsState } from "../../model/state";
import { h, setFlag, setText } from "../../dom/elements";
import { toolButton } from "../layout";
import { NumberGrid, stateField, type NumberField, type NumberRow } from "../number-grid";
import type { PanelHost } from "../panel-host";
import { num, vec } from "./format";
import { ReadoutTable } from "./readout-table";
import { buttonRow, subsection, type ExerciseSection } from "./section";

const DATA_ROWS = ["p0", "v0", "a0", "p1", "v1", "a1"] as const;

/** The notes' exercise-1 data, used until the student types (state.sixPoints = null). */
function notesPoints(): SixPointsState {
  return { points: EXERCISE1_POINTS.map((p) => [p[0], p[1]] as Vec2), times: defaultSixTimes() };
}

/**
 * Exercise 1: six points and their times in a grid ("point i x", "point i y", "time i"); the
 * Hermite data of the quintic through them (w.r.t. their times); "Load into handles" makes the
 * segment that quintic. A bad entry (not a number, times not increasing) is marked and not applied,
 * and the answer then says it is still the one for the values in use. The data is shown also as
 * exact fractions: each point and time stands for the rational it was typed as ("1/3"), else the
 * simplest one its double rounds from (0.2 → 1/5); see exactSixPointData.
 */
export class SixPointsSection implements ExerciseSection {
  readonly root: HTMLElement;
  // a refusal changes whose answer the data is (see showData): update at once, no frame needed
  readonly #grid = new NumberGrid("Exercise 1: six points and their times", () => queueMicrotask(() => this.update()));
  readonly #rows: NumberRow[];
  readonly #data = new ReadoutTable("Hermite data of the quintic through the six points", ["w.r.t. t", "exact"], DATA_ROWS);
  /** What was typed into each field as an exact rational ("x2", "t5"), while its double is the one stored. */
  readonly #typed = new Map<string, Rational>();
  #typedChanges = 0;
  /** The fields showing a refused text ("" for none) and the typed rationals (typedChanges), as last shown. */
  #shownRefused = "";
  #shownTyped = 0;
  readonly #span = h("p", { class: "readout ex-note" });
  readonly #fit = h("p", { class: "readout" });
  readonly #load = toolButton("Load into handles", "Make the segment the quintic through these six points");
  readonly #clear = toolButton("Clear points", "Hide the six points (the curve stays)");
  #shownSix: SixPointsState | null | undefined = undefined;
  #shownKnots: readonly Knot[] | null = null;

  constructor(private readonly host: PanelHost) {
    this.#rows = Array.from({ length: 6 }, (_, i) => ({
      label: `${i}`,
      title: `point ${i}: x, y and its time`,
      fields: [this.#pointField(i, 0), this.#pointField(i, 1), this.#timeField(i)],
    }));
    this.#load.addEventListener("click", () => this.#loadIntoHandles());
    this.#clear.addEventListener("click", () => !this.host.readonly() && this.host.commit(clearSixPoints(this.host.state()), "change"));
    this.root = subsection("Through six points", "ex-six", "Exercise 1: type six points (x, y) and their times t.", [
      h("div", { class: "ex-grid-head", "aria-hidden": "true" }, [h("span"), h("span", { text: "x" }), h("span", { text: "y" }), h("span", { text: "t" })]),
      this.#grid.root,
      this.#span,
      this.#data.root,
      this.#fit,
      buttonRow([this.#load, this.#clear]),
    ]);
  }

  #six(): SixPointsState {
    return this.host.state().sixPoints ?? notesPoints();
  }

  #pointField(i: number, axis: 0 | 1): NumberField {
    const name = `point ${i} ${axis ? "y" : "x"}`;
    return stateField(this.host, name, () => this.#six().points[i][axis], (v) => {
      const six = this.#six();
      const points = six.points.map((p, j) => (j === i ? (axis ? [p[0], v] : [v, p[1]]) : p) as Vec2);
      return this.#named(setSixPoints(this.host.state(), points, six.times));
    }, this.#exactParser(name, `${axis ? "y" : "x"}${i}`));
  }

  #timeField(i: number): NumberField {
    const name = `time ${i}`;
    return stateField(this.host, name, () => this.#six().times[i], (t) => {
      const six = this.#six();
      const before = six.times[i - 1], after = six.times[i + 1];
      // the message names the field typed in, beside which it shows
      if (i > 0 && !(t > before)) return err(`${name}: must be greater than time ${i - 1} (${num(before)}), got ${num(t)}`);
      if (i < 5 && !(t < after)) return err(`${name}: must be less than time ${i + 1} (${num(after)}), got ${num(t)}`);
      const times = six.times.map((old, j) => (j === i ? t : old));
      return this.#named(setSixPoints(this.host.state(), six.points, times));
    }, this.#exactParser(name, `t${i}`));
  }

  /** Reads a typed number and remembers the rational it spells under `key` (see standsFor). */
  #exactParser(name: string, key: string): (text: string) => Result<number> {
    return (text) => {
      const r = parseExactInput(text, name);
      if (!r.ok) return r;
      const before = this.#typed.get(key);
      if (!before || !equal(before, r.value.exact)) (this.#typed.set(key, r.value.exact), this.#typedChanges++);
      return ok(r.value.value);
    };
  }

  /** A model error (e.g. `times[3]: must be greater …`) with the field named as on screen. */
  #named(r: Result<AppState>): Result<AppState> {
    return r.ok ? r : err(r.error.replace(/^times\[(\d)\]/, "time $1").replace(/^points\[(\d)\]/, "point $1"));
  }

  #loadIntoHandles(): void {
    if (this.host.readonly()) return;
    let s = this.host.state();
    if (s.sixPoints === null) {
      const six = notesPoints();
      const r = setSixPoints(s, six.points, six.times);
      if (!r.ok) return;
      s = r.value;
    }
    this.host.commit(loadSixPoints(s), "change");
  }

  update(): void {
    const s = this.host.state();
    const ro = this.host.readonly();
    this.#grid.update(this.#rows, "six", ro);
    setFlag(this.#load, "disabled", ro);
    setFlag(this.#clear, "disabled", ro || s.sixPoints === null);
    const refused = this.#grid.refused().join(", ");
    if (s.sixPoints !== this.#shownSix || refused !== this.#shownRefused || this.#typedChanges !== this.#shownTyped) {
      this.#shownSix = s.sixPoints;
      this.#shownRefused = refused;
      this.#shownTyped = this.#typedChanges;
      this.#shownKnots = null;
      this.#showData();
    }
    if (s.knots !== this.#shownKnots) {
      this.#shownKnots = s.knots;
      this.#showFit(s);
    }
  }

  /** The Hermite data of the interpolant, w.r.t. the typed times, in decimals and exactly. */
  #showData(): void {
    const six = this.#six();
    let ends: [Knot, Knot];
    try {
      ends = interpolateSixPoints(six.points, six.times);
    } catch {
      DATA_ROWS.forEach((_, i) => (this.#data.set(i, 0, "–"), this.#data.set(i, 1, "–")));
      return;
    }
    const times = six.times.map((t) => num(t)).join(", ");
    const span = `The quintic through them, on t ∈ [${num(six.times[0])}, ${num(six.times[5])}]:`;
    // a refused entry is not in the answer: say whose answer it is (the values in use)
    setText(this.#span, this.#shownRefused ? `Not applied: ${this.#shownRefused} (see above). This answer is still for the values in use, times ${times}:` : span);
    this.#span.classList.toggle("ex-stale", this.#shownRefused !== "");
    const [k0, k1] = ends;
    [k0.p, k0.v, k0.a, k1.p, k1.v, k1.a].forEach((v, i) => this.#data.set(i, 0, vec(v)));
    const exact = exactSixPointData(six, (kind, i, stored) => standsFor(stored, this.#typed.get(`${kind}${i}`)));
    DATA_ROWS.forEach((_, i) => this.#data.set(i, 1, exact ? `(${fraction(exact[i][0])}, ${fraction(exact[i][1])})` : "–"));
  }

  /** Whether the curve in the handles passes through the points (segment mode: at τ = (tᵢ − t₀)/(t₅ − t₀)). */
  #showFit(s: AppState): void {
    const six = s.sixPoints;
    if (six === null) {
      setText(this.#fit, "These are the notes' points. Edit them, or load them into the handles.");
      return;
    }
    if (s.mode !== "segment") {
      setText(this.#fit, "Load into handles switches to one segment through the points.");
      return;
    }
    const spline = this.host.spline();
    const span = six.times[5] - six.times[0];
    let worst = 0, at = 0;
    six.points.forEach((p, i) => {
      const q = spline.point((six.times[i] - six.times[0]) / span);
      const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
      if (d > worst) [worst, at] = [d, i];
    });
    const scale = 1 + Math.max(...six.points.map((p) => Math.hypot(p[0], p[1])));
    setText(
      this.#fit,
      worst <= 1e-9 * scale
        ? "The curve passes through all six points."
        : `The curve misses point ${at} by ${num(worst)}: press Load into handles.`,
    );
  }
}

/** A rational for the readout: "143/6", "−1000/3" (typeset minus); "…" past 12 digits a part. */
function fraction(r: Rational): string {
  const text = formatRational(r);
  return text.replace("-", "").split("/").some((part) => part.length > 12) ? "…" : text.replace("-", "−");
}
