import { h, setText } from "../dom/elements";
import { segmentTime } from "../model/interval-time";
import type { PanelHost } from "./panel-host";
import { ExactPowerFormView } from "./exact-power-form-view";
import { openByDefault } from "./explain-open";

const SUPERSCRIPTS = ["", "", "²", "³", "⁴", "⁵"];

/**
 * The curve's polynomial in power form, x(t) and y(t) with current coefficients (in piecewise
 * mode: the segment under the cursor, in its local τ), and the arc length, updated live.
 */
export class FormulaPanel {
  readonly root: HTMLElement;
  readonly #caption = h("h3", { text: "Power form" });
  readonly #x = h("p", { class: "formula" });
  readonly #y = h("p", { class: "formula" });
  readonly #length = h("p", { class: "readout arc-length" });
  /** The exact derivation, built at the first update: when the Power form section first opens (or flush(); see SidePanels). */
  #exact: ExactPowerFormView | null = null;

  constructor(private readonly host: PanelHost) {
    this.root = h("section", { class: "panel formula-panel", "aria-label": "Power form and arc length" }, [this.#caption, this.#x, this.#y, this.#length]);
  }

  /** Recomputes the coefficients and the arc length. */
  update(): void {
    if (this.#exact === null) this.root.append((this.#exact = new ExactPowerFormView()).root);
    const s = this.host.state();
    const spline = this.host.spline();
    const i = s.mode === "segment" ? 0 : spline.segmentIndex(s.t);
    const c = spline.coefficients(i);
    // one segment on [0, 1] is a polynomial in t; a chain's segment, or exercise 3's interval, in its local τ
    const m = segmentTime(s);
    const v = s.mode === "segment" && !m ? "t" : "τ";
    const local = m ? `(τ = (t − ${fmt(m.t0)}) / ${fmt(m.h)})` : `(τ = (t − ${fmt(s.knots[i].t)}) / ${fmt(s.knots[i + 1].t - s.knots[i].t)})`;
    setText(this.#caption, v === "t" ? "Power form" : s.mode === "segment" ? `Power form ${local}` : `Power form, segment ${i} ${local}`);
    setText(this.#x, `x(${v}) = ${polynomial(c.x, v)}`);
    setText(this.#y, `y(${v}) = ${polynomial(c.y, v)}`);
    setText(this.#length, `Arc length: ${fmt(spline.arcLength(), 6)}`);
    openByDefault(this.#exact.root);
    this.#exact.update(s.knots[i], s.knots[i + 1], c);
  }
}

/** b0 + b1 v + … + b5 v⁵ with 4 significant digits, zero terms dropped, signs folded. */
export function polynomial(coeffs: ArrayLike<number>, v: string): string {
  const terms: string[] = [];
  for (let k = 0; k < coeffs.length; k++) {
    const c = coeffs[k];
    if (Math.abs(c) < 1e-12) continue;
    const mag = fmt(Math.abs(c));
    const power = k === 0 ? "" : `${v}${SUPERSCRIPTS[k] ?? `^${k}`}`;
    const body = k === 0 ? mag : mag === "1" ? power : `${mag}${power}`;
    terms.push(terms.length === 0 ? (c < 0 ? `−${body}` : body) : `${c < 0 ? "−" : "+"} ${body}`);
  }
  return terms.length ? terms.join(" ") : "0";
}

function fmt(v: number, digits = 4): string {
  if (!Number.isFinite(v)) return "–";
  if (Math.abs(v) < 1e-12) return "0";
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-3) return v.toExponential(digits - 1).replace("-", "−");
  return String(Number(v.toPrecision(digits))).replace("-", "−");
}
