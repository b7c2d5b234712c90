import type { Vec2 } from "../core/index";
import { moveHandle, setFigure7Value, setKnotTime, setKnotValue } from "../model/commands";
import { controlPointRole, handleIds, handleKnot, handleLabel, handlePosition, segmentDataNames } from "../model/handles";
import { parseNumberInput } from "../model/number-input";
import { segmentTime, tFactor } from "../model/interval-time";
import type { AppState, HandleId } from "../model/state";
import { h, setFlag } from "../dom/elements";
import { err, ok } from "../model/result";
import { NumberGrid, numberField } from "./number-grid";
import type { NumberField, NumberRow } from "./number-grid";
import type { PanelHost } from "./panel-host";

const FIELD_NAMES = { p: "position", v: "velocity", a: "acceleration", j: "jerk (the septic's)" } as const;

/** `v` with coordinate `axis` (0 x, 1 y) replaced by `value`. */
function withAxis(v: Vec2, axis: 0 | 1, value: number): Vec2 {
  return axis ? [v[0], value] : [value, v[1]];
}

/** A long chain lists this many knots at a time (a window around the cursor), so typing stays instant. */
const MAX_KNOT_ROWS = 12;

/** First knot of the window: the cursor's segment a third of the way down the list. */
function windowStart(s: AppState, segment: number): number {
  if (s.knots.length <= MAX_KNOT_ROWS) return 0;
  return Math.max(0, Math.min(s.knots.length - MAX_KNOT_ROWS, segment - 3));
}

/**
 * The numbers behind the picture, editable: in segment mode p0, v0, a0, p1, v1, a1 and q0..q5;
 * in piecewise mode each knot's t, p, v, a; with the septic comparison on, the jerk j at each end
 * or knot too (rows j0, j1 / jk; absent = 0). A typed number is applied when the whole text is one
 * (Enter or leaving the field; see NumberGrid), fractions such as 143/6 exactly rounded.
 */
export class DataPanel {
  readonly root: HTMLElement;
  readonly #grid = new NumberGrid("Hermite data and handles");
  readonly #note = h("p", { class: "readout", hidden: true });
  #readonlyKey = "";

  constructor(private readonly host: PanelHost) {
    this.root = h("section", { class: "panel data", "aria-label": "Data" }, [h("h3", { text: "Data" }), this.#note, this.#grid.root]);
  }

  /** Rebuilds rows when the mode or knot count changed, else refreshes the values. */
  update(): void {
    const s = this.host.state();
    const first = s.mode === "segment" ? 0 : windowStart(s, this.host.spline().segmentIndex(s.t));
    const rows = s.mode === "segment" ? this.#segmentRows(s) : this.#chainRows(s, first);
    const m = segmentTime(s);
    const structure = `${s.mode}:${s.knots.length}:${first}:${s.figure7 ? 7 : 0}:${m ? `${m.t0}:${m.h}` : ""}:${s.basis.septic ? "j" : ""}`;
    this.#grid.update(rows, `${structure}:${this.host.readonly()}`);
    const shown = Math.min(s.knots.length, first + MAX_KNOT_ROWS) - first;
    setFlag(this.#note, "hidden", m === null && (s.mode === "segment" || shown === s.knots.length));
    this.#note.textContent = m
      ? `Exercise 3: v and a with respect to t ∈ [${s.interval[0]}, ${s.interval[1]}] (h = ${m.h}): v/h, a/h².`
      : `Knots ${first}–${first + shown - 1} of ${s.knots.length}, around the t cursor (move it to see others).`;
    // Rebuilt rows start editable; the read-only flag is applied when either changed, not per frame.
    const readonlyKey = `${structure}:${this.host.readonly()}`;
    if (readonlyKey !== this.#readonlyKey) {
      this.#readonlyKey = readonlyKey;
      for (const input of this.root.querySelectorAll("input")) input.readOnly = this.host.readonly();
    }
  }

  #segmentRows(s: AppState): NumberRow[] {
    const vectorRows: NumberRow[] = [];
    const names = [
      ["p0", 0, "p"],
      ["v0", 0, "v"],
      ["a0", 0, "a"],
      ["p1", 1, "p"],
      ["v1", 1, "v"],
      ["a1", 1, "a"],
    ] as const;
    // Named as the canvas names them: figure 7's segment is p1(t)'s path, p1(0) … p1″(1).
    const shown = segmentDataNames(s);
    names.forEach(([, knot, field], i) => {
      const title = s.figure7 ? controlPointRole({ knot, kind: field }, 1) : `${FIELD_NAMES[field]} at p${knot}`;
      vectorRows.push({ label: shown[i], title, fields: this.#vectorFields(shown[i], knot, field) });
    });
    if (s.basis.septic) for (const knot of [0, 1]) vectorRows.push({ label: `j${knot}`, title: `${FIELD_NAMES.j} at p${knot}`, fields: this.#vectorFields(`j${knot}`, knot, "j") });
    // Figure 7's other paths: their data (p0′(0) is the velocity itself, as the name says), not where the handles sit.
    const handleRows: NumberRow[] = handleIds(s).map((id, i) => ({
      label: handleLabel(s, id),
      title: id.path === undefined ? undefined : controlPointRole(id, id.path),
      fields: id.path === undefined ? this.#handleFields(handleLabel(s, id), id) : this.#pathFields(handleLabel(s, id), id),
      separator: i === 0 || (id.path !== undefined && id.knot === 0 && id.kind === "p"),
    }));
    return [...vectorRows, ...handleRows];
  }

  #chainRows(s: AppState, first: number): NumberRow[] {
    const rows: NumberRow[] = [];
    const last = Math.min(s.knots.length, first + MAX_KNOT_ROWS);
    for (let k = first; k < last; k++) {
      rows.push({ label: `knot ${k}`, fields: [this.#timeField(k)], separator: k > 0 });
      for (const field of s.basis.septic ? (["p", "v", "a", "j"] as const) : (["p", "v", "a"] as const)) {
        rows.push({ label: `${field}${k}`, title: `knot ${k} ${FIELD_NAMES[field]}`, fields: this.#vectorFields(`knot ${k} ${field}`, k, field) });
      }
    }
    return rows;
  }

  #vectorFields(name: string, knot: number, field: "p" | "v" | "a" | "j"): NumberField[] {
    // Segment mode with exercise 3's interval: values with respect to t (v/h, a/h², j/h³).
    // The jerk has no handle (nothing to lock): it is checked against read-only alone.
    // A knot gone since the rows were built (a host's setState shrank the chain) reads as NaN (shown empty).
    const vec = (s: AppState): Vec2 => (s.knots[knot] ? s.knots[knot][field] ?? [0, 0] : [NaN, NaN]);
    return this.#axisFields(name, field === "j" ? null : { knot, kind: field }, (s, axis) => vec(s)[axis] * tFactor(s, field), (s, axis, typed) =>
      s.knots[knot] ? setKnotValue(s, knot, field, withAxis(vec(s), axis, typed / tFactor(s, field))) : s,
    );
  }

  #handleFields(name: string, id: HandleId): NumberField[] {
    return this.#axisFields(name, id, (s, axis) => handlePosition(s, id)[axis], (s, axis, typed) => moveHandle(s, id, withAxis(handlePosition(s, id), axis, typed)));
  }

  /** Figure 7: the x and y of a control point's path datum (position, velocity or acceleration at t = 0 or 1). */
  #pathFields(name: string, id: HandleId): NumberField[] {
    const datum = (s: AppState): Vec2 => handleKnot(s, id)![id.kind];
    const path = id.path!;
    return this.#axisFields(name, id, (s, axis) => datum(s)[axis], (s, axis, typed) => setFigure7Value(s, path, id.knot, id.kind, withAxis(datum(s), axis, typed)));
  }

  /**
   * The x and y fields of handle `id`'s vector: `read` gives a coordinate as shown, `write` the
   * state with one typed (the other coordinate kept exactly). Refused while read-only or locked.
   */
  #axisFields(
    name: string,
    id: HandleId | null,
    read: (s: AppState, axis: 0 | 1) => number,
    write: (s: AppState, axis: 0 | 1, typed: number) => AppState,
  ): NumberField[] {
    return ([0, 1] as const).map((axis) => {
      const label = `${name} ${axis ? "y" : "x"}`;
      const get = (): number => read(this.host.state(), axis);
      return numberField(this.host, label, get, (text) => {
        const blocked = this.#blocked(id);
        if (blocked) return err(blocked);
        const parsed = parseNumberInput(text, label);
        if (!parsed.ok) return parsed;
        return ok(Object.is(parsed.value, get()) ? this.host.state() : write(this.host.state(), axis, parsed.value));
      });
    });
  }

  /** Why a handle's numbers can't be edited (read-only applet, locked handle), or null. */
  #blocked(id: HandleId | null): string | null {
    if (this.host.readonly()) return "The applet is read-only.";
    if (id && this.host.isLocked(id)) return `${handleLabel(this.host.state(), id)} is locked.`;
    return null;
  }

  #timeField(k: number): NumberField {
    const get = (): number => this.host.state().knots[k]?.t ?? NaN;
    return numberField(this.host, `knot ${k} t`, get, (text) => {
      if (this.host.readonly()) return err("The applet is read-only.");
      const parsed = parseNumberInput(text, `knot ${k} t`);
      if (!parsed.ok) return parsed;
      return Object.is(parsed.value, get()) ? ok(this.host.state()) : setKnotTime(this.host.state(), k, parsed.value);
    });
  }
}
