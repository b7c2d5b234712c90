import { h, setText } from "../dom/elements";
import { parseNumberInput } from "../model/number-input";
import { err, ok, type Result } from "../model/result";
import type { AppState } from "../model/state";
import type { PanelHost } from "./panel-host";

let gridCount = 0;

/** One editable number: how to read it from the host's state and what a typed text would do. */
export interface NumberField {
  /** Accessible name, e.g. "v0 x". */
  name: string;
  get(): number;
  /**
   * What typing `text` would do, changing nothing yet: a function that makes the edit (one
   * committed "change"), or the message saying why it can't be made and what was expected.
   */
  prepare(text: string): Result<() => void>;
}

/**
 * A field whose typed text `attempt` turns into the next state (or a message); applying it
 * commits that state as one "change" — nothing when it is the state already.
 */
export function numberField(host: Pick<PanelHost, "state" | "commit">, name: string, get: () => number, attempt: (text: string) => Result<AppState>): NumberField {
  return {
    name,
    get,
    prepare: (text) => {
      const r = attempt(text);
      if (!r.ok) return r;
      return ok(() => r.value !== host.state() && host.commit(r.value, "change"));
    },
  };
}

/**
 * A field that edits the state. Refused while the applet is read-only, or when `parse` refuses
 * the whole text (by default: not a number, see parseNumberInput); the value shown already
 * changes nothing; else `next` gives the new state, or an error in the field's words.
 */
export function stateField(
  host: Pick<PanelHost, "readonly" | "commit" | "state">,
  name: string,
  get: () => number,
  next: (value: number) => Result<AppState>,
  parse = (text: string): Result<number> => parseNumberInput(text, name),
): NumberField {
  return numberField(host, name, get, (text) => {
    if (host.readonly()) return err("The applet is read-only.");
    const parsed = parse(text);
    if (!parsed.ok) return parsed;
    return Object.is(parsed.value, get()) ? ok(host.state()) : next(parsed.value);
  });
}

/** A row of the grid: a heading and its fields (usually x and y). */
export interface NumberRow {
  label: string;
  title?: string;
  fields: NumberField[];
  /** A row that starts a new group gets a little space above it. */
  separator?: boolean;
}

/** An input of the grid; `error` is the row with the message of a refused text it still shows. */
interface Entry {
  input: HTMLInputElement;
  field: NumberField;
  /** Its row was rebuilt away (its field may name a knot that is gone): its events are ignored. */
  closed?: boolean;
  /** The text the grid last wrote (the value in use): Enter on it unchanged applies nothing. */
  shown: string;
  /** The refused text, its message, and the stored value it was refused against (a change elsewhere ends it). */
  error: { row: HTMLElement; text: string; value: number } | null;
}

/**
 * A table of number inputs, all or nothing: a field's text is applied when the edit is
 * committed (Enter, or leaving the field), as one undo step, and only when the whole text is a
 * value the field takes; while typing, nothing changes. A refused text is kept, marked
 * (aria-invalid, and a message in a row under the field that describes it and names the value
 * still in use), through refreshes and rebuilds, until Escape (which shows the value in use
 * again), new typing, a valid value, or a change of its value elsewhere (Undo, a preset,
 * setState: the new value is shown). Its message follows the state: when a change elsewhere
 * makes the text acceptable, it says so (Enter applies it), so no message outlives its cause.
 */
export class NumberGrid {
  readonly root: HTMLElement;
  readonly #table = h("table", { class: "data", tabindex: "-1" });
  readonly #id = `qh-field-error-${++gridCount}`;
  #inputs: Entry[] = [];
  #structure = "";

  /** `onRefused`: called when a field starts or stops showing a refused text (see refused()). */
  constructor(caption: string, private readonly onRefused: () => void = () => undefined) {
    this.root = h("div", {}, [this.#table]);
    this.#table.append(h("caption", { class: "sr-only", text: caption }));
  }

  /**
   * Rebuilds the rows when their structure (labels) changed; otherwise refreshes values. With
   * `readOnly`, every input is made read-only (or editable) too.
   */
  update(rows: readonly NumberRow[], structureKey: string, readOnly?: boolean): void {
    if (structureKey !== this.#structure) this.#rebuild(rows, structureKey);
    else this.#rebind(rows);
    this.refresh();
    if (readOnly !== undefined) for (const { input } of this.#inputs) if (input.readOnly !== readOnly) input.readOnly = readOnly;
  }

  /** The names of the fields showing a refused text (not the value in use). */
  refused(): string[] {
    return this.#inputs.filter((e) => e.error).map((e) => e.field.name);
  }

  /**
   * Writes the value in use into every input that is neither being edited nor showing a
   * refused text; a refused text's message is brought up to date with the state.
   */
  refresh(): void {
    for (const entry of this.#inputs) {
      const { input, field, error } = entry;
      if (error && Object.is(field.get(), error.value)) {
        this.#mark(entry, error.text, this.#reason(entry, error.text), false);
        continue;
      }
      if (error) this.#mark(entry, "", null);
      if (input.matches(":focus") && input.value !== entry.shown) continue; // being typed in
      this.#show(entry);
    }
  }

  #rebind(rows: readonly NumberRow[]): void {
    const fields = rows.flatMap((r) => r.fields);
    if (fields.length !== this.#inputs.length) return;
    fields.forEach((f, i) => (this.#inputs[i].field = f));
  }

  #rebuild(rows: readonly NumberRow[], key: string): void {
    // The field being typed in keeps the focus, its text and its caret across the rebuild (a
    // typed knot time can shift a long chain's window), and every refused text its text and
    // message; if the focused field is gone, the table takes the focus, so it never falls out of
    // the applet and the applet's keys keep working.
    const active = this.#inputs.find((e) => e.input.matches(":focus"));
    const caret = active?.input.selectionStart ?? null;
    const kept = this.#inputs.filter((e) => e === active || e.error).map((e) => ({ name: e.field.name, text: e.input.value, shown: e.shown, error: e.error }));
    this.#rebuildRows(rows, key);
    for (const k of kept) {
      const again = this.#inputs.find((e) => e.field.name === k.name);
      if (!again) continue;
      again.input.value = k.text;
      again.shown = k.shown;
      if (k.error) {
        this.#mark(again, k.error.text, this.#reason(again, k.error.text), false);
        again.error!.value = k.error.value; // refused against that value: the refresh below compares
      }
    }
    if (!active) return;
    const again = this.#inputs.find((e) => e.field.name === active.field.name);
    if (!again) return this.#table.focus({ preventScroll: true });
    again.input.focus({ preventScroll: true });
    if (caret !== null) again.input.setSelectionRange(caret, caret);
  }

  #rebuildRows(rows: readonly NumberRow[], key: string): void {
    this.#structure = key;
    // Removing a focused input fires its blur (and, in some engines, change): a field bound to a
    // knot that no longer exists must never be read or applied.
    for (const e of this.#inputs) e.closed = true;
    const caption = this.#table.querySelector("caption");
    this.#table.replaceChildren(...(caption ? [caption] : []));
    this.#inputs = [];
    for (const row of rows) {
      const tr = h("tr", { class: row.separator ? "sep" : undefined });
      tr.append(h("th", { scope: "row", title: row.title, text: row.label }));
      for (const field of row.fields) {
        const input = h("input", { type: "text", inputmode: "decimal", autocomplete: "off", spellcheck: "false", "aria-label": field.name });
        const entry: Entry = { input, field, shown: "", error: null };
        // New typing ends the refusal of the old text; nothing is applied until the edit is committed.
        input.addEventListener("input", () => entry.error && !entry.closed && this.#mark(entry, "", null));
        input.addEventListener("change", () => !entry.closed && this.#apply(entry));
        input.addEventListener("keydown", (ev) => {
          if (entry.closed) return;
          if (ev.key === "Enter") this.#apply(entry);
          else if (ev.key === "Escape") {
            this.#mark(entry, "", null);
            this.#show(entry);
          }
        });
        input.addEventListener("blur", () => !entry.error && !entry.closed && this.#show(entry));
        this.#inputs.push(entry);
        tr.append(h("td", {}, [input]));
      }
      this.#table.append(tr);
    }
  }

  /** Commits the field's text: applied whole (the value in use shown), or refused and marked. Unchanged text applies nothing. */
  #apply(entry: Entry): void {
    const text = entry.input.value;
    if (text === entry.shown && !entry.error) return;
    const edit = entry.field.prepare(text);
    if (!edit.ok) return this.#mark(entry, text, edit.error);
    this.#mark(entry, "", null);
    edit.value();
    this.#show(entry);
  }

  /** Why `text` is not in use: the field's refusal now, or (the state changed since) that Enter would apply it. */
  #reason(entry: Entry, text: string): string {
    const edit = entry.field.prepare(text);
    return edit.ok ? `${entry.field.name}: "${text}" is not applied yet (Enter in the field applies it).` : edit.error;
  }

  /** Writes the value in use into the input. */
  #show(entry: Entry): void {
    entry.shown = format(entry.field.get());
    setValue(entry.input, entry.shown);
  }

  /**
   * Marks `entry` refused — aria-invalid, and `message` with the value in use in a row right
   * under the field's row (scrolled into view when `scroll`), which describes it — or, with a
   * null message, unmarks it.
   */
  #mark(entry: Entry, text: string, message: string | null, scroll = true): void {
    const { input } = entry;
    if (message === null) {
      if (!entry.error) return;
      input.removeAttribute("aria-invalid");
      input.removeAttribute("aria-describedby");
      entry.error.row.remove();
      entry.error = null;
      return this.onRefused();
    }
    const fresh = !entry.error;
    const id = `${this.#id}-${this.#inputs.indexOf(entry)}`;
    const row = entry.error?.row ?? h("tr", { class: "err-row" }, [h("td", { colspan: "3" }, [h("div", { class: "field-error", role: "status", id })])]);
    const inUse = format(entry.field.get());
    setText(row.querySelector(".field-error")!, `${message}${message.endsWith(".") ? "" : "."} In use: ${inUse === "" ? "none" : inUse}.`);
    // a new refusal is against the value in use now; a message brought up to date keeps its value
    entry.error = { row, text, value: scroll || !entry.error ? entry.field.get() : entry.error.value };
    input.setAttribute("aria-invalid", "true");
    input.setAttribute("aria-describedby", id);
    const tr = input.closest("tr");
    if (tr && !row.isConnected) tr.after(row);
    if (scroll) row.scrollIntoView?.({ block: "nearest" });
    if (fresh) this.onRefused();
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
