import type { Vec2 } from "../core/index";
import { moveHandle, setKnotTime, setKnotValue } from "../model/commands";
import { handleIds, handleLabel, handlePosition } from "../model/handles";
import { parseNumberInput } from "../model/number-input";
import { segmentTime, tFactor } from "../model/interval-time";
import type { AppState, HandleId } from "../model/state";
import { h, setFlag } from "../dom/elements";
import { NumberGrid } from "./number-grid";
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
 * or knot too (rows j0, j1 / jk; absent = 0). Typing a valid number applies it at once.
 */
export class DataPanel {
  readonly root: HTMLElement;
  private readonly grid = new NumberGrid("Hermite data and handles");
  private readonly note = h("p", { class: "readout", hidden: true });
  private readonlyKey = "";

  constructor(private readonly host: PanelHost) {
    this.root = h("section", { class: "panel data", "aria-label": "Data" }, [h("h3", { text: "Data" }), this.note, this.grid.root]);
  }

  /** Rebuilds rows when the mode or knot count changed, else refreshes the values. */
  update(): void {
    const s = this.host.state();
    const first = s.mode === "segment" ? 0 : windowStart(s, this.host.spline().segmentIndex(s.t));
    const rows = s.mode === "segment" ? this.segmentRows(s) : this.chainRows(s, first);
    const m = segmentTime(s);
    const structure = `${s.mode}:${s.knots.length}:${first}:${s.figure7 ? 7 : 0}:${m ? `${m.t0}:${m.h}` : ""}:${s.basis.septic ? "j" : ""}`;
    this.grid.update(rows, `${structure}:${this.host.readonly()}`);
    const shown = Math.min(s.knots.length, first + MAX_KNOT_ROWS) - first;
    setFlag(this.note, "hidden", m === null && (s.mode === "segment" || shown === s.knots.length));
    this.note.textContent = m
      ? `Exercise 3: v and a with respect to t ∈ [${s.interval[0]}, ${s.interval[1]}] (h = ${m.h}): v/h, a/h².`
      : `Knots ${first}–${first + shown - 1} of ${s.knots.length}, around the t cursor (move it to see others).`;
    // Rebuilt rows start editable; the read-only flag is applied when either changed, not per frame.
    const readonlyKey = `${structure}:${this.host.readonly()}`;
    if (readonlyKey !== this.readonlyKey) {
      this.readonlyKey = readonlyKey;
      for (const input of this.root.querySelectorAll("input")) input.readOnly = this.host.readonly();
    }
  }

  private segmentRows(s: AppState): NumberRow[] {
    const vectorRows: NumberRow[] = [];
    const names = [
      ["p0", 0, "p"],
      ["v0", 0, "v"],
      ["a0", 0, "a"],
      ["p1", 1, "p"],
      ["v1", 1, "v"],
      ["a1", 1, "a"],
    ] as const;
    for (const [label, knot, field] of names) {
      vectorRows.push({ label, title: `${FIELD_NAMES[field]} at p${knot}`, fields: this.vectorFields(label, knot, field) });
    }
    if (s.basis.septic) for (const knot of [0, 1]) vectorRows.push({ label: `j${knot}`, title: `${FIELD_NAMES.j} at p${knot}`, fields: this.vectorFields(`j${knot}`, knot, "j") });
    const handleRows: NumberRow[] = handleIds(s).map((id, i) => ({
      label: handleLabel(s, id),
      fields: this.handleFields(handleLabel(s, id), id),
      separator: i === 0,
    }));
    return [...vectorRows, ...handleRows];
  }

  private chainRows(s: AppState, first: number): NumberRow[] {
    const rows: NumberRow[] = [];
    const last = Math.min(s.knots.length, first + MAX_KNOT_ROWS);
    for (let k = first; k < last; k++) {
      rows.push({ label: `knot ${k}`, fields: [this.timeField(k)], separator: k > 0 });
      for (const field of s.basis.septic ? (["p", "v", "a", "j"] as const) : (["p", "v", "a"] as const)) {
        rows.push({ label: `${field}${k}`, title: `knot ${k} ${FIELD_NAMES[field]}`, fields: this.vectorFields(`knot ${k} ${field}`, k, field) });
      }
    }
    return rows;
  }

  private vectorFields(name: string, knot: number, field: "p" | "v" | "a" | "j"): NumberField[] {
    // Segment mode with exercise 3's interval: values with respect to t (v/h, a/h², j/h³).
    // The jerk has no handle (nothing to lock): it is checked against read-only alone.
    const vec = (s: AppState): Vec2 => s.knots[knot][field] ?? [0, 0];
    return this.axisFields(name, field === "j" ? null : { knot, kind: field }, (s, axis) => vec(s)[axis] * tFactor(s, field), (s, axis, typed) =>
      setKnotValue(s, knot, field, withAxis(vec(s), axis, typed / tFactor(s, field))),
    );
  }

  private handleFields(name: string, id: HandleId): NumberField[] {
    return this.axisFields(name, id, (s, axis) => handlePosition(s, id)[axis], (s, axis, typed) => moveHandle(s, id, withAxis(handlePosition(s, id), axis, typed)));
  }

  /**
   * The x and y fields of handle `id`'s vector: `read` gives a coordinate as shown, `write` the
   * state with one typed (the other coordinate kept exactly). Refused while read-only or locked.
   */
  private axisFields(
    name: string,
    id: HandleId | null,
    read: (s: AppState, axis: 0 | 1) => number,
    write: (s: AppState, axis: 0 | 1, typed: number) => AppState,
  ): NumberField[] {
    return ([0, 1] as const).map((axis) => {
      const label = `${name} ${axis ? "y" : "x"}`;
      return {
        name: label,
        get: () => read(this.host.state(), axis),
        set: (text: string, final: boolean) => {
          const blocked = this.blocked(id);
          if (blocked) return blocked;
          const parsed = parseNumberInput(text, label);
          if (!parsed.ok) return parsed.error;
          this.host.commit(write(this.host.state(), axis, parsed.value), final ? "change" : "input");
          return null;
        },
      };
    });
  }

  /** Why a handle's numbers can't be edited (read-only applet, locked handle), or null. */
  private blocked(id: HandleId | null): string | null {
    if (this.host.readonly()) return "The applet is read-only.";
    if (id && this.host.isLocked(id)) return `${handleLabel(this.host.state(), id)} is locked.`;
    return null;
  }

  private timeField(k: number): NumberField {
    return {
      name: `knot ${k} t`,
      get: () => this.host.state().knots[k].t,
      set: (text: string, final: boolean) => {
        if (this.host.readonly()) return "The applet is read-only.";
        const parsed = parseNumberInput(text, `knot ${k} t`);
        if (!parsed.ok) return parsed.error;
        const next = setKnotTime(this.host.state(), k, parsed.value);
        if (!next.ok) return next.error;
        this.host.commit(next.value, final ? "change" : "input");
        return null;
      },
    };
  }
}
