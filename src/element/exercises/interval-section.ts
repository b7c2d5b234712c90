import type { Vec2 } from "../../core/index";
import { scaledData, setTimeInterval, type ScaledData } from "../../model/commands";
import { segmentDataNames } from "../../model/handles";
import { MIN_INTERVAL } from "../../model/limits";
import { err } from "../../model/result";
import type { AppState } from "../../model/state";
import { h, setFlag, setText } from "../../dom/elements";
import { NumberGrid, stateField, type NumberField, type NumberRow } from "../number-grid";
import type { PanelHost } from "../panel-host";
import { num, vec } from "./format";
import { ReadoutTable } from "./readout-table";
import { subsection, type ExerciseSection } from "./section";

const ROWS = ["p0", "v0", "a0", "p1", "v1", "a1"] as const;

/**
 * Exercise 3: the segment's time interval [t0, t1] (inputs "interval t0", "interval t1"); the
 * unit data (w.r.t. τ ∈ [0, 1]) beside the same curve's data w.r.t. t (chain rule: v/h, a/h²).
 * In piecewise mode: the segment under the cursor, whose knots already carry t-data.
 */
export class IntervalSection implements ExerciseSection {
  readonly root: HTMLElement;
  readonly #grid = new NumberGrid("Exercise 3: the segment's time interval");
  readonly #rows: NumberRow[];
  readonly #hLine = h("p", { class: "readout" });
  readonly #table = new ReadoutTable("Hermite data with respect to τ and to t", ["τ ∈ [0, 1]", "t ∈ [t0, t1]"], ROWS);
  readonly #caption = h("p", { class: "readout ex-note" });
  #shown = "";

  constructor(private readonly host: PanelHost) {
    this.#rows = [{ label: "[t0, t1]", title: "the time interval of the segment", fields: [0, 1].map((end) => this.#endField(end as 0 | 1)) }];
    this.root = subsection("Time interval", "ex-interval", "Exercise 3: run the same segment over t ∈ [t0, t1] instead of [0, 1]. The curve keeps its shape; v and a scale by the chain rule.", [
      this.#grid.root,
      this.#hLine,
      h("p", { class: "formula", text: "τ = (t − t0) / h" }),
      h("p", { class: "formula", text: "v_t = v_τ / h,  a_t = a_τ / h²" }),
      this.#caption,
      this.#table.root,
    ]);
  }

  #endField(end: 0 | 1): NumberField {
    const name = `interval t${end}`;
    return stateField(this.host, name, () => this.host.state().interval[end], (v) => {
      const s = this.host.state();
      const [t0, t1] = s.interval;
      const r = end === 0 ? setTimeInterval(s, v, t1) : setTimeInterval(s, t0, v);
      if (r.ok) return r;
      // t0 typed too large is t0's fault, said beside t0 (the model names t1 for any t1 − t0 too small)
      if (end === 0 && r.error.startsWith("t1: must exceed")) return err(`${name}: must be less than t1 (${t1}) by at least ${MIN_INTERVAL}, got ${v}`);
      return err(r.error.replace(/^t([01]):/, "interval t$1:"));
    });
  }

  update(): void {
    const s = this.host.state();
    const piecewise = s.mode === "piecewise";
    setFlag(this.#grid.root, "hidden", piecewise);
    if (!piecewise) this.#grid.update(this.#rows, "interval", this.host.readonly());
    const seg = piecewise ? this.host.spline().segmentIndex(s.t) : 0;
    const key = `${s.mode}:${seg}:${s.interval[0]}:${s.interval[1]}:${s.figure7 !== null}`;
    if (key === this.#shown && s.knots === this.#lastKnots) return;
    this.#shown = key;
    this.#lastKnots = s.knots;
    this.#show(s, piecewise ? segmentData(s, seg) : scaledData(s));
  }

  #lastKnots: AppState["knots"] | null = null;

  #show(s: AppState, d: ScaledData): void {
    const hh = d.h;
    setText(this.#hLine, `h = t1 − t0 = ${num(d.t1)} − ${num(d.t0)} = ${num(hh)}`);
    setText(
      this.#caption,
      s.mode === "piecewise"
        ? `Piecewise: segment ${d.segment} (under the cursor) on t ∈ [${num(d.t0)}, ${num(d.t1)}]; its knots store the t-data.`
        : `Stored unit data (τ) and the same curve's data w.r.t. t ∈ [${num(d.t0)}, ${num(d.t1)}]:`,
    );
    const times = (v: Vec2, f: number): Vec2 => [v[0] * f, v[1] * f];
    const scaled = [d.p0, d.v0, d.a0, d.p1, d.v1, d.a1];
    const [k0, k1] = s.knots;
    const unit =
      s.mode === "segment"
        ? [k0.p, k0.v, k0.a, k1.p, k1.v, k1.a] // the stored values themselves, not v/h·h (no rounding drift)
        : [d.p0, times(d.v0, hh), times(d.a0, hh * hh), d.p1, times(d.v1, hh), times(d.a1, hh * hh)];
    const names = segmentDataNames(s, d.segment); // as the canvas labels them
    ROWS.forEach((_, i) => {
      this.#table.setRowLabel(i, names[i]);
      this.#table.set(i, 0, vec(unit[i]));
      this.#table.set(i, 1, vec(scaled[i]));
    });
  }
}

/** Piecewise: segment i's stored data (already w.r.t. the global t), as scaledData gives it (without building a spline). */
function segmentData(s: AppState, i: number): ScaledData {
  const a = s.knots[i], b = s.knots[i + 1];
  return { t0: a.t, t1: b.t, h: b.t - a.t, p0: a.p, v0: a.v, a0: a.a, p1: b.p, v1: b.v, a1: b.a, segment: i };
}
