import { formatRational, rationalToNumber, type Knot, type Rational } from "../core/index";
import { DATA_NAMES, exactSegment, powerFormMatrix } from "../model/exact-power-form";
import { h, setText } from "../dom/elements";

const POWERS = ["1", "τ", "τ²", "τ³", "τ⁴", "τ⁵"];

/** A fraction as the notes print it: "−1000/3", "143/6", "2". */
function fraction(r: Rational): string {
  return formatRational(r).replace("-", "−");
}

/** A decimal with 6 significant digits ("−333.333"), "0" for zero. */
function decimal(x: number): string {
  if (x === 0) return "0";
  const a = Math.abs(x);
  return (a >= 1e7 || a < 1e-4 ? x.toExponential(5) : String(Number(x.toPrecision(6)))).replace("-", "−");
}

/**
 * The derivation, exact (beside the power form's decimals): the 6 × 6 matrix M of §9.2 that maps
 * the data p0, v0, a0, a1, v1, p1 to the coefficients b0..b5 of 1, τ, …, τ⁵, and the current
 * segment's data and coefficients as exact fractions — each stored number read as the simplest
 * fraction it stands for, as typed (143/6, not 23.833333333333332) — and as decimals; when a
 * number is no simple fraction (a dragged value) only the decimals, saying which.
 */
export class ExactPowerFormView {
  readonly root: HTMLDetailsElement;
  readonly #note = h("p", { class: "readout exact-note" });
  readonly #values = h("table", { class: "data exact-values" });
  readonly #cells: [HTMLTableCellElement, HTMLTableCellElement][] = [];
  #shown: { k0: Knot; k1: Knot } | null = null;

  constructor() {
    const matrix = h("table", { class: "data matrix" }, [h("caption", { text: "b = M · (p0, v0, a0, a1, v1, p1): row j gives b_j, the coefficient of τ^j" })]);
    matrix.append(h("tr", {}, [h("td"), ...DATA_NAMES.map((n) => h("th", { scope: "col", text: n }))]));
    powerFormMatrix().forEach((row, j) => {
      matrix.append(h("tr", {}, [h("th", { scope: "row", text: `b${j}`, title: `coefficient of ${POWERS[j]}` }), ...row.map((c) => h("td", { class: c.n === 0n ? "zero" : undefined, text: fraction(c) }))]));
    });
    this.#values.append(h("caption", { text: "This segment: its data, then b0…b5" }), h("tr", {}, [h("td"), h("th", { scope: "col", text: "x" }), h("th", { scope: "col", text: "y" })]));
    const rows = [...DATA_NAMES.map((n) => `${n}`), ...POWERS.map((_, j) => `b${j}`)];
    rows.forEach((name, r) => {
      const cells: [HTMLTableCellElement, HTMLTableCellElement] = [h("td"), h("td")];
      this.#cells.push(cells);
      this.#values.append(h("tr", { class: r === DATA_NAMES.length ? "sep" : undefined }, [h("th", { scope: "row", text: name }), ...cells]));
    });
    this.root = h("details", { class: "explain power-exact" }, [h("summary", { text: "The linear system, exactly" }), matrix, this.#note, this.#values]);
  }

  /**
   * Shows segment k0 → k1 (its data per unit τ: v·h, a·h²) with `coefficients` its double-precision
   * power form (x then y), recomputed only when the knots changed.
   */
  update(k0: Knot, k1: Knot, coefficients: { x: ArrayLike<number>; y: ArrayLike<number> }): void {
    if (this.#shown?.k0 === k0 && this.#shown.k1 === k1) return;
    this.#shown = { k0, k1 };
    const e = exactSegment(k0, k1);
    const h0 = k1.t - k0.t;
    const unit = h0 === 1 ? "" : ` (per unit τ: v·h, a·h², h = ${decimal(h0)})`;
    setText(this.#note, e.exact ? `Exact: each number read as the simplest fraction it stands for, as typed (${example(e.data)})${unit}.` : `Decimals only: ${e.reason} is no simple fraction (a dragged value)${unit}.`);
    const doubles = [k0.p, [k0.v[0] * h0, k0.v[1] * h0], [k0.a[0] * h0 * h0, k0.a[1] * h0 * h0], [k1.a[0] * h0 * h0, k1.a[1] * h0 * h0], [k1.v[0] * h0, k1.v[1] * h0], k1.p];
    this.#cells.forEach(([cx, cy], r) => {
      const isData = r < DATA_NAMES.length;
      const dx = isData ? doubles[r][0] : coefficients.x[r - DATA_NAMES.length];
      const dy = isData ? doubles[r][1] : coefficients.y[r - DATA_NAMES.length];
      const ex = e.exact ? (isData ? e.data[r] : e.coefficients[r - DATA_NAMES.length]) : null;
      setText(cx, cell(ex?.x ?? null, dx));
      setText(cy, cell(ex?.y ?? null, dy));
    });
  }

}

/** One of the segment's data as its double and as typed, for the note ("e.g. 23.8333 as 143/6"). */
function example(data: readonly { x: Rational; y: Rational }[]): string {
  const d = data.find((p) => p.x.d !== 1n || p.y.d !== 1n);
  if (!d) return "here all whole numbers";
  const r = d.x.d !== 1n ? d.x : d.y;
  return `e.g. ${decimal(rationalToNumber(r))} as ${fraction(r)}`;
}

/** "143/6 ≈ 23.8333" (a whole number alone), or "≈ 23.8333" without an exact value. */
function cell(exact: Rational | null, x: number): string {
  if (exact === null) return `≈ ${decimal(x)}`;
  return exact.d === 1n ? fraction(exact) : `${fraction(exact)} ≈ ${decimal(rationalToNumber(exact))}`;
}
