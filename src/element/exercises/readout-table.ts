import { h, setText } from "../../dom/elements";

/**
 * A read-only table of numbers (class `data`): a header row, then one row per label; cells are
 * text, changed only when their text differs, so per-frame updates cost no DOM work at rest.
 */
export class ReadoutTable {
  readonly root: HTMLTableElement;
  readonly #cells: HTMLTableCellElement[][] = [];
  readonly #heads: HTMLTableCellElement[] = [];

  constructor(caption: string, columns: readonly string[], rows: readonly string[]) {
    this.root = h("table", { class: "data readout-table" }, [h("caption", { class: "sr-only", text: caption })]);
    this.root.append(h("tr", {}, [h("td"), ...columns.map((c) => h("th", { scope: "col", text: c }))]));
    for (const label of rows) {
      const cells = columns.map(() => h("td"));
      this.#cells.push(cells);
      const head = h("th", { scope: "row", text: label });
      this.#heads.push(head);
      this.root.append(h("tr", {}, [head, ...cells]));
    }
  }

  /** Sets the text of row `row`, column `col`. */
  set(row: number, col: number, text: string): void {
    setText(this.#cells[row][col], text);
  }

  /** Renames row `row` (e.g. a chain's segment 2: "p2" for "p0"). */
  setRowLabel(row: number, text: string): void {
    setText(this.#heads[row], text);
  }
}
