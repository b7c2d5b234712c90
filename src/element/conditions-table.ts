import { formatRational, hermiteEndValues } from "../core/index";
import { h, setText } from "../dom/elements";

/** The conditions (rows) in the data's order: value, H′, H″ at τ = 0, then H″, H′, value at τ = 1. */
const CONDITIONS = [[0, 0], [1, 0], [2, 0], [2, 1], [1, 1], [0, 1]] as const;
const DATA = ["p0", "v0", "a0", "a1", "v1", "p1"];
const PRIMES = ["", "′", "″"];

/** "H2″(0)": function i's condition r, as the notes write it. */
export function conditionName(i: number, r: number): string {
  const [order, end] = CONDITIONS[r];
  return `H${i}${PRIMES[order]}(${end})`;
}

/**
 * The end conditions that define the six quintic basis functions (notes §9.2): a 6 × 6 table,
 * row r a condition — the value, first or second derivative at τ = 0 or 1, in the data's order
 * p0, v0, a0, a1, v1, p1 — and column i the function H_i, every entry exact from the core
 * (`hermiteEndValues`: 1 on the diagonal, 0 elsewhere). The cell under the pointer or the
 * keyboard focus highlights its row and column and is read out below it ("H2″(0) = 1: …"); the
 * cells are one tab stop, arrow keys (Home, End) move between them. Static: built once, the first
 * time its section opens (or by fill(), for flush()): closed, it has no size and no reader.
 */
export class ConditionsTable {
  readonly root: HTMLDetailsElement;
  readonly #table = h("table", { class: "conditions" });
  // not live: the focused cell's name says as much to a screen reader
  readonly #readout = h("p", { class: "readout conditions-readout" });
  readonly #cells: HTMLTableCellElement[][] = [];
  readonly #rowHeads: HTMLTableCellElement[] = [];
  readonly #colHeads: HTMLTableCellElement[] = [];
  #stop: [number, number] = [2, 2];
  #built = false;

  constructor() {
    this.root = h("details", { class: "explain conditions-fold" }, [h("summary", { text: "End conditions" })]);
    this.root.addEventListener("toggle", () => this.root.open && this.fill());
  }

  /** Builds the table (once); called when the section first opens and by flush(). */
  fill(): void {
    if (this.#built) return;
    this.#built = true;
    const values = hermiteEndValues(2).map((row) => row.map(formatRational));
    this.#table.append(h("caption", { class: "sr-only", text: "End conditions of the quintic basis functions H0 to H5 at τ = 0 and τ = 1" }));
    const head = h("tr", {}, [h("th", { scope: "col", text: "" })]);
    for (let i = 0; i < 6; i++) head.append((this.#colHeads[i] = h("th", { scope: "col", text: `H${i}` })));
    this.#table.append(head);
    CONDITIONS.forEach(([order, end], r) => {
      const th = (this.#rowHeads[r] = h("th", { scope: "row", title: `weight of ${DATA[r]}` }, [`H${PRIMES[order]}(${end})`, h("span", { class: "datum", text: ` ${DATA[r]}` })]));
      const tr = h("tr", {}, [th]);
      this.#cells[r] = values[r].map((v, i) => {
        const td = h("td", { class: v === "0" ? "zero" : "one", tabindex: r === 2 && i === 2 ? "0" : "-1", "aria-label": `${conditionName(i, r)} = ${v}`, text: v });
        td.addEventListener("pointerenter", () => this.highlight(r, i));
        td.addEventListener("focus", () => ((this.#stop = [r, i]), this.highlight(r, i)));
        tr.append(td);
        return td;
      });
      this.#table.append(tr);
    });
    // leaving with the pointer: back to the focused cell, if any
    this.#table.addEventListener("pointerleave", () => {
      const focused = this.#cells.flat().some((cell) => cell.matches(":focus"));
      if (focused) this.highlight(...this.#stop);
      else this.highlight(null, null);
    });
    this.#table.addEventListener("focusout", (ev) => !this.#table.contains(ev.relatedTarget as Node | null) && this.highlight(null, null));
    this.#table.addEventListener("keydown", (ev) => this.#onKey(ev));
    const note = h("p", { class: "ex-note", text: "Each H_i is 1 at one condition and 0 at the other five: its column has one 1, in the row of the datum it weighs." });
    this.root.append(note, this.#table, this.#readout);
  }

  /** Highlights row r and column c (the cell under the cursor) and reads the cell out; null clears. */
  highlight(r: number | null, c: number | null): void {
    for (let rr = 0; rr < 6; rr++) {
      this.#rowHeads[rr].classList.toggle("hl", rr === r);
      this.#colHeads[rr].classList.toggle("hl", rr === c);
      for (let cc = 0; cc < 6; cc++) {
        const cell = this.#cells[rr][cc];
        cell.classList.toggle("hl", rr === r || cc === c);
        cell.classList.toggle("hl-cell", rr === r && cc === c);
      }
    }
    if (r === null || c === null) return setText(this.#readout, "");
    const one = r === c;
    setText(this.#readout, `${conditionName(c, r)} = ${one ? 1 : 0}: ${one ? `the one 1 in H${c}'s column, so H${c} is the weight of ${DATA[r]}` : `H${c} (the weight of ${DATA[c]}) leaves ${DATA[r]} alone`}.`);
  }

  #onKey(ev: KeyboardEvent): void {
    const [r, c] = this.#stop;
    const next: Record<string, [number, number]> = {
      ArrowUp: [Math.max(0, r - 1), c],
      ArrowDown: [Math.min(5, r + 1), c],
      ArrowLeft: [r, Math.max(0, c - 1)],
      ArrowRight: [r, Math.min(5, c + 1)],
      Home: [r, 0],
      End: [r, 5],
    };
    const to = next[ev.key];
    if (!to) return;
    ev.preventDefault();
    this.#cells[r][c].tabIndex = -1;
    const cell = this.#cells[to[0]][to[1]];
    cell.tabIndex = 0;
    cell.focus();
  }
}
