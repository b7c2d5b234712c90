import { limitViolations, type QuinticSpline, type TInterval, type TValue } from "../../core/index";
import { setLimits } from "../../model/commands";
import { MAX_LIMIT } from "../../model/limits";
import { parseNumberInput } from "../../model/number-input";
import { err, ok } from "../../model/result";
import type { LimitsState } from "../../model/state";
import { h, setText } from "../../dom/elements";
import { NumberGrid, stateField, type NumberField, type NumberRow } from "../number-grid";
import type { PanelHost } from "../panel-host";
import { num } from "./format";
import { subsection, type ExerciseSection } from "./section";

type Key = keyof LimitsState;
const NAMES: Record<Key, { field: string; symbol: string }> = {
  speed: { field: "max speed", symbol: "|c′|" },
  acceleration: { field: "max acceleration", symbol: "|c″|" },
};

/**
 * Optional motion limits ("max speed", "max acceleration"; empty = none) and, for each, the
 * largest value along the curve and where it occurs, marked when it breaks the limit.
 */
export class LimitsSection implements ExerciseSection {
  readonly root: HTMLElement;
  readonly #grid = new NumberGrid("Motion limits");
  readonly #rows: NumberRow[];
  readonly #reports: Record<Key, HTMLElement> = {
    speed: h("p", { class: "readout ex-limit" }),
    acceleration: h("p", { class: "readout ex-limit" }),
  };
  #shown: { spline: QuinticSpline; limits: LimitsState } | null = null;
  #placeholders = false;

  constructor(private readonly host: PanelHost) {
    this.#rows = (["speed", "acceleration"] as const).map((key) => ({
      label: `max ${NAMES[key].symbol}`,
      title: `${NAMES[key].field} (empty: no limit)`,
      fields: [this.#limitField(key)],
    }));
    this.root = subsection("Motion limits", "ex-limits", "Optional: the fastest speed and the hardest acceleration allowed (leave empty for none).", [
      this.#grid.root,
      this.#reports.speed,
      this.#reports.acceleration,
    ]);
  }

  #limitField(key: Key): NumberField {
    const name = NAMES[key].field;
    return stateField(
      this.host,
      name,
      () => this.host.state().limits[key] ?? NaN, // NaN shows as an empty field
      (v) => {
        const r = setLimits(this.host.state(), { [key]: Number.isNaN(v) ? null : v });
        return r.ok ? r : err(r.error.replace(`limits.${key}`, name).replace("or null for no limit", "or leave it empty for no limit"));
      },
      (text) => (text.trim() === "" ? ok(NaN) : parseNumberInput(text, name, MAX_LIMIT)), // empty: no limit
    );
  }

  update(): void {
    const s = this.host.state();
    this.#grid.update(this.#rows, "limits", this.host.readonly());
    if (!this.#placeholders) {
      this.#placeholders = true;
      for (const input of this.#grid.root.querySelectorAll("input")) input.placeholder = "none";
    }
    // with respect to the applet's time (exercise 3's interval: |dc/dt| = |dc/dτ|/h), like the motion plots
    const spline = this.host.timeSpline();
    if (this.#shown?.spline === spline && this.#shown.limits === s.limits) return;
    this.#shown = { spline, limits: s.limits };
    let report;
    try {
      report = limitViolations(spline, s.limits);
    } catch {
      setText(this.#reports.speed, "");
      setText(this.#reports.acceleration, "");
      return;
    }
    this.#report("speed", report.worstSpeed, report.speed, s.limits.speed);
    this.#report("acceleration", report.worstAcceleration, report.acceleration, s.limits.acceleration);
  }

  #report(key: Key, worst: TValue, over: readonly TInterval[], limit: number | null): void {
    const el = this.#reports[key];
    const head = `max ${NAMES[key].symbol} = ${num(worst.value)} at t = ${num(worst.t, 3)}`;
    let text: string;
    if (limit === null) text = `${head} (no limit)`;
    else if (over.length === 0) text = `${head} — within the limit ${num(limit)}`;
    else {
      const spans = over.slice(0, 3).map((iv) => `[${num(iv.t0, 3)}, ${num(iv.t1, 3)}]`).join(", ");
      text = `${head} — over the limit ${num(limit)} on t ∈ ${spans}${over.length > 3 ? ", …" : ""}`;
    }
    setText(el, text);
    el.classList.toggle("ex-over", limit !== null && over.length > 0);
  }
}
