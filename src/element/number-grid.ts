import { h, setText } from "../dom/elements";
import { parseNumberInput } from "../model/number-input";
import type { Result } from "../model/result";
import type { AppState } from "../model/state";
import type { PanelHost } from "./panel-host";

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

/**
 * A field that edits the state. Refused while the applet is read-only, or when `parse` refuses
 * the text (by default: not a number); else `next` gives the new state, or an error in the
 * field's words, and the state is committed ("input" while typing, "change" when the edit ends).
 */
export function stateField(
  host: Pick<PanelHost, "readonly" | "commit">,
  name: string,
  get: () => number,
  next: (value: number) => Result<AppState>,
  parse = (text: string): Result<number> => parseNumberInput(text, name),
): NumberField {
  return {
    name,
    get,
    set: (text, final) => {
      if (host.readonly()) return "The applet is read-only.";
      const parsed = parse(text);
      const r = parsed.ok ? next(parsed.value) : parsed;
      if (!r.ok) return r.error;
      host.commit(r.value, final ? "change" : "input");
      return null;
    },
  };
}

/** A row of the grid: a heading and its fields (usually x and y). */
export interface NumberRow {
  label: string;
  title?: string;
  fields: NumberField[];
  /** A row that starts a new group gets a little space above it. */
  separator?: boolean;
}

/** An input of the grid; `error` is the row with the message of a rejected value it still shows. */
interface Entry {
  input: HTMLInputElement;
  field: NumberField;
  /** Its row was rebuilt away (its field may name a knot that is gone): its events are ignored. */
  closed?: boolean;
  /** The refusal shown, and the stored value it was refused against (a change elsewhere ends it). */
  error: { row: HTMLElement; message: string; value: number } | null;
}

/**
 * A table of number inputs. A valid entry is applied while typing; a bad one is marked
 * (aria-invalid, and a message in a row under the field that describes it) and not applied. A
 * marked field keeps its text and message, through refreshes and rebuilds, until a valid value,
 * Escape (which shows the current value again) or a change of its value elsewhere (Undo, a
 * preset, setState: the new value is shown); leaving a valid field shows the value as stored.
 */
export class NumberGrid {
  readonly root: HTMLElement;
  private readonly table = h("table", { class: "data", tabindex: "-1" });
  private readonly id = `qh-field-error-${++gridCount}`;
  private inputs: Entry[] = [];
  private structure = "";

  constructor(caption: string) {
    this.root = h("div", {}, [this.table]);
    this.table.append(h("caption", { class: "sr-only", text: caption }));
  }

  /**
   * Rebuilds the rows when their structure (labels) changed; otherwise refreshes values. With
   * `readOnly`, every input is made read-only (or editable) too.
   */
  update(rows: readonly NumberRow[], structureKey: string, readOnly?: boolean): void {
    if (structureKey !== this.structure) this.rebuild(rows, structureKey);
    else this.rebind(rows);
    this.refresh();
    if (readOnly !== undefined) for (const { input } of this.inputs) if (input.readOnly !== readOnly) input.readOnly = readOnly;
  }

  /** Writes current values into every input that is neither being edited nor showing a refused value. */
  refresh(): void {
    for (const entry of this.inputs) {
      const { input, field, error } = entry;
      if (input.matches(":focus")) continue;
      if (error && Object.is(field.get(), error.value)) continue;
      if (error) this.mark(entry, null);
      setValue(input, format(field.get()));
    }
  }

  private rebind(rows: readonly NumberRow[]): void {
    const fields = rows.flatMap((r) => r.fields);
    if (fields.length !== this.inputs.length) return;
    fields.forEach((f, i) => (this.inputs[i].field = f));
  }

  private rebuild(rows: readonly NumberRow[], key: string): void {
    // The field being typed in keeps the focus, its text and its caret across the rebuild (a
    // typed knot time can shift a long chain's window), and every refused value its text and
    // message; if the focused field is gone, the table takes the focus, so it never falls out of
    // the applet and the applet's keys keep working.
    const active = this.inputs.find((e) => e.input.matches(":focus"));
    const caret = active?.input.selectionStart ?? null;
    const kept = this.inputs.filter((e) => e === active || e.error).map((e) => ({ name: e.field.name, text: e.input.value, error: e.error }));
    this.rebuildRows(rows, key);
    for (const k of kept) {
      const again = this.inputs.find((e) => e.field.name === k.name);
      if (!again) continue;
      again.input.value = k.text;
      if (k.error) {
        this.mark(again, k.error.message, false);
        again.error!.value = k.error.value; // refused against that value: the refresh below compares
      }
    }
    if (!active) return;
    const again = this.inputs.find((e) => e.field.name === active.field.name);
    if (!again) return this.table.focus({ preventScroll: true });
    again.input.focus({ preventScroll: true });
    if (caret !== null) again.input.setSelectionRange(caret, caret);
  }

  private rebuildRows(rows: readonly NumberRow[], key: string): void {
    this.structure = key;
    // Removing a focused input fires its blur (and, in some engines, change): a field bound to a
    // knot that no longer exists must never be read or applied.
    for (const e of this.inputs) e.closed = true;
    const caption = this.table.querySelector("caption");
    this.table.replaceChildren(...(caption ? [caption] : []));
    this.inputs = [];
    for (const row of rows) {
      const tr = h("tr", { class: row.separator ? "sep" : undefined });
      tr.append(h("th", { scope: "row", title: row.title, text: row.label }));
      for (const field of row.fields) {
        const input = h("input", { type: "text", inputmode: "decimal", autocomplete: "off", spellcheck: "false", "aria-label": field.name });
        const entry: Entry = { input, field, error: null };
        input.addEventListener("input", () => !entry.closed && this.apply(entry, false));
        input.addEventListener("change", () => !entry.closed && this.apply(entry, true));
        input.addEventListener("blur", () => {
          if (!entry.error && !entry.closed) setValue(input, format(entry.field.get()));
        });
        input.addEventListener("keydown", (ev) => {
          if (ev.key === "Escape" && !entry.closed) {
            setValue(input, format(entry.field.get()));
            this.mark(entry, null);
          }
        });
        this.inputs.push(entry);
        tr.append(h("td", {}, [input]));
      }
      this.table.append(tr);
    }
  }

  private apply(entry: Entry, final: boolean): void {
    const message = entry.field.set(entry.input.value, final);
    this.mark(entry, message);
    if (!message && final) setValue(entry.input, format(entry.field.get()));
  }

  /**
   * Marks `entry` refused with `message` — aria-invalid, and the message in a row right under the
   * field's row (scrolled into view when `scroll`), which describes it — or, with null, unmarks it.
   */
  private mark(entry: Entry, message: string | null, scroll = true): void {
    const { input } = entry;
    if (message === null) {
      input.removeAttribute("aria-invalid");
      input.removeAttribute("aria-describedby");
      entry.error?.row.remove();
      entry.error = null;
      return;
    }
    const id = `${this.id}-${this.inputs.indexOf(entry)}`;
    const row = entry.error?.row ?? h("tr", { class: "err-row" }, [h("td", { colspan: "3" }, [h("div", { class: "field-error", role: "status", id })])]);
    setText(row.querySelector(".field-error")!, message);
    entry.error = { row, message, value: entry.field.get() };
    input.setAttribute("aria-invalid", "true");
    input.setAttribute("aria-describedby", id);
    const tr = input.closest("tr");
    if (tr && !row.isConnected) tr.after(row);
    if (scroll) row.scrollIntoView?.({ block: "nearest" });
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
