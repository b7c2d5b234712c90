import { h, setText } from "../dom/elements";

let gridCount = 0;

/** One editable number: how to read it from the host's state and how to apply a typed value. */
export interface NumberField {
  /** Accessible name, e.g. "v0 x". */
  name: string;
  get(): number;
  /**
   * Applies typed text (`final`: the edit ended, e.g. Enter or leaving the field); returns an
   * error message when it cannot be applied, and then applies nothing.
   */
  set(text: string, final: boolean): string | null;
}

/** A row of the grid: a heading and its fields (usually x and y). */
export interface NumberRow {
  label: string;
  title?: string;
  fields: NumberField[];
  /** A row that starts a new group gets a little space above it. */
  separator?: boolean;
}

/**
 * A table of number inputs. A valid entry is applied while typing; a bad one is marked
 * (aria-invalid + message) and not applied; leaving the field shows the current value again.
 */
export class NumberGrid {
  readonly root: HTMLElement;
  private readonly table = h("table", { class: "data", tabindex: "-1" });
  private readonly error = h("div", { class: "field-error", role: "status", id: `qh-field-error-${++gridCount}` });
  private inputs: { input: HTMLInputElement; field: NumberField }[] = [];
  private structure = "";

  constructor(caption: string) {
    this.root = h("div", {}, [this.table, this.error]);
    this.table.append(h("caption", { class: "sr-only", text: caption }));
  }

  /** Rebuilds the rows when their structure (labels) changed; otherwise refreshes values. */
  update(rows: readonly NumberRow[], structureKey: string): void {
    if (structureKey !== this.structure) this.rebuild(rows, structureKey);
    else this.rebind(rows);
    this.refresh();
  }

  /** Writes current values into every input that is not being edited. */
  refresh(): void {
    for (const { input, field } of this.inputs) {
      if (input.matches(":focus")) continue;
      setValue(input, format(field.get()));
      input.removeAttribute("aria-invalid");
    }
  }

  private rebind(rows: readonly NumberRow[]): void {
    const fields = rows.flatMap((r) => r.fields);
    if (fields.length !== this.inputs.length) return;
    fields.forEach((f, i) => (this.inputs[i].field = f));
  }

  private rebuild(rows: readonly NumberRow[], key: string): void {
    // The field being typed in keeps the focus, its text and its caret across the rebuild (a
    // typed knot time can shift a long chain's window); if it is gone, the table takes the focus,
    // so it never falls out of the applet and the applet's keys keep working.
    const active = this.inputs.find((e) => e.input.matches(":focus"));
    const kept = active && { name: active.field.name, text: active.input.value, caret: active.input.selectionStart, invalid: active.input.getAttribute("aria-invalid") };
    this.rebuildRows(rows, key);
    if (!kept) return;
    const again = this.inputs.find((e) => e.field.name === kept.name);
    if (!again) {
      this.table.focus({ preventScroll: true });
      return;
    }
    again.input.value = kept.text;
    if (kept.invalid !== null) again.input.setAttribute("aria-invalid", kept.invalid);
    again.input.focus({ preventScroll: true });
    if (kept.caret !== null) again.input.setSelectionRange(kept.caret, kept.caret);
  }

  private rebuildRows(rows: readonly NumberRow[], key: string): void {
    this.structure = key;
    const caption = this.table.querySelector("caption");
    this.table.replaceChildren(...(caption ? [caption] : []));
    this.inputs = [];
    for (const row of rows) {
      const tr = h("tr", { class: row.separator ? "sep" : undefined });
      tr.append(h("th", { scope: "row", title: row.title, text: row.label }));
      for (const field of row.fields) {
        const input = h("input", { type: "text", inputmode: "decimal", autocomplete: "off", spellcheck: "false", "aria-label": field.name });
        const entry = { input, field };
        input.addEventListener("input", () => this.apply(entry, false));
        input.addEventListener("change", () => this.apply(entry, true));
        input.addEventListener("blur", () => {
          if (input.getAttribute("aria-invalid") !== "true") setValue(input, format(entry.field.get()));
        });
        input.addEventListener("keydown", (ev) => {
          if (ev.key === "Escape") {
            setValue(input, format(entry.field.get()));
            input.removeAttribute("aria-invalid");
            setText(this.error, "");
          }
        });
        this.inputs.push(entry);
        tr.append(h("td", {}, [input]));
      }
      this.table.append(tr);
    }
  }

  private apply(entry: { input: HTMLInputElement; field: NumberField }, final: boolean): void {
    const message = entry.field.set(entry.input.value, final);
    if (message) {
      entry.input.setAttribute("aria-invalid", "true");
      entry.input.setAttribute("aria-describedby", this.error.id);
      setText(this.error, message);
    } else {
      entry.input.removeAttribute("aria-invalid");
      setText(this.error, "");
      if (final) setValue(entry.input, format(entry.field.get()));
    }
  }
}

/** Up to 6 significant digits, no exponent for ordinary magnitudes, no "-0". */
export function format(v: number): string {
  if (!Number.isFinite(v)) return "";
  if (Object.is(v, -0) || Math.abs(v) < 1e-12) return "0";
  const abs = Math.abs(v);
  if (abs >= 1e6 || abs < 1e-4) return v.toExponential(4);
  return String(Number(v.toPrecision(6)));
}

function setValue(input: HTMLInputElement, value: string): void {
  if (input.value !== value) input.value = value;
}
