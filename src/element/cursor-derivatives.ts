import { HermiteSpline, type PiecewiseCurve, type Vec2 } from "../core/index";
import { knotLimits } from "../core/jumps";
import { setArrows } from "../model/commands";
import { segmentTime, toAppTime } from "../model/interval-time";
import { h, setFlag, setText } from "../dom/elements";
import { checkbox } from "./layout";
import { openByDefault } from "./explain-open";
import type { PanelHost } from "./panel-host";

/** 4 significant digits, an exponent beyond 1e6 or under 1e-3, "−" for minus; "0" near rounding level. */
export function derivativeNumber(v: number, scale = Math.abs(v)): string {
  if (!Number.isFinite(v)) return "–";
  if (Math.abs(v) <= 1e-12 * Math.max(1, scale)) return "0";
  const a = Math.abs(v);
  const text = a >= 1e6 || a < 1e-3 ? v.toExponential(3) : String(Number(v.toPrecision(4)));
  return text.replace("-", "−");
}

/** "(x, y)" and, with `name`, ", |name| = m" for a derivative vector. */
function vectorText(d: Vec2, name?: string): string {
  const m = Math.hypot(d[0], d[1]);
  const xy = `(${derivativeNumber(d[0], m)}, ${derivativeNumber(d[1], m)})`;
  return name ? `${xy}, |${name}| = ${derivativeNumber(m)}` : `${xy}, ${derivativeNumber(m)}`;
}

/**
 * The cursor's derivatives, under the cursor readout (collapsible, see openByDefault): a checkbox "c′ and c″ arrows" (the arrows
 * at the cursor point on the canvas, state.arrows), c′(t) and c″(t) with their components and
 * magnitudes in the applet's time, and — with the cursor on an interior knot in piecewise mode —
 * the left and right limits of c″ and c‴ side by side (the quintic chain is C²: its c″ agree, its
 * c‴ generally don't; with the septic comparison on, the septic's c‴ too, which agree).
 */
export class CursorDerivatives {
  readonly root: HTMLDetailsElement;
  readonly #arrows = checkbox("c′ and c″ arrows");
  readonly #first = h("p", { class: "readout derivative", "data-order": "1" });
  readonly #second = h("p", { class: "readout derivative", "data-order": "2" });
  readonly #caption = h("caption", {});
  readonly #sides = h("table", { class: "data knot-sides", hidden: true });
  readonly #rows = new Map<string, [HTMLTableCellElement, HTMLTableCellElement]>();
  #septicOf: { knots: unknown; spline: HermiteSpline | null } | null = null;

  constructor(private readonly host: PanelHost) {
    this.#arrows.input.addEventListener("change", () => host.commit(setArrows(host.state(), this.#arrows.input.checked), "change"));
    const head = h("tr", {}, [h("td"), h("th", { scope: "col", text: "left (x, y), |·|" }), h("th", { scope: "col", text: "right" })]);
    this.#sides.append(this.#caption, head);
    for (const name of ["c″", "c‴", "septic c‴"]) {
      const cells: [HTMLTableCellElement, HTMLTableCellElement] = [h("td"), h("td")];
      const tr = h("tr", {}, [h("th", { scope: "row", text: name }), ...cells]);
      tr.dataset.row = name;
      this.#rows.set(name, cells);
      this.#sides.append(tr);
    }
    this.root = h("details", { class: "explain cursor-derivatives" }, [h("summary", { text: "Derivatives c′, c″" }), this.#arrows.label, this.#first, this.#second, this.#sides]);
    this.root.addEventListener("toggle", () => this.root.open && this.update());
  }

  /** Syncs the checkbox and the readouts with the state (the cursor panel's update). */
  update(): void {
    openByDefault(this.root);
    const s = this.host.state();
    this.#arrows.input.checked = s.arrows;
    if (!this.root.open) return; // closed: the numbers wait (the toggle brings them)
    const curve = this.host.timeSpline();
    const t = toAppTime(s, s.t);
    setText(this.#first, `c′(t) = ${vectorText(curve.derivative(t, 1), "c′")}`);
    setText(this.#second, `c″(t) = ${vectorText(curve.derivative(t, 2), "c″")}`);
    const k = s.mode === "piecewise" ? curve.knots.findIndex((kn, i) => i > 0 && i < curve.knots.length - 1 && kn.t === t) : -1;
    setFlag(this.#sides, "hidden", k < 0);
    if (k < 0) return;
    setText(this.#caption, `At knot ${k} (t = ${derivativeNumber(t)}): the limits from segment ${k - 1} (left) and segment ${k} (right)`);
    this.#side("c″", curve, k, 2);
    this.#side("c‴", curve, k, 3);
    const septic = s.basis.septic ? this.#septic(curve) : null;
    this.#rows.get("septic c‴")![0].parentElement!.hidden = !septic;
    if (septic) this.#side("septic c‴", septic, k, 3);
  }

  #side(name: string, curve: PiecewiseCurve, k: number, order: number): void {
    const { left, right } = knotLimits(curve, k, order);
    const [l, r] = this.#rows.get(name)!;
    setText(l, vectorText(left));
    setText(r, vectorText(right));
  }

  /** The septic chain of the knots (in piecewise mode the applet's time is the knots' own), built once per knots. */
  #septic(curve: PiecewiseCurve): HermiteSpline | null {
    if (this.#septicOf?.knots !== curve.knots) {
      let spline: HermiteSpline | null = null;
      try {
        spline = segmentTime(this.host.state()) ? null : new HermiteSpline(curve.knots, 3);
      } catch {
        spline = null;
      }
      this.#septicOf = { knots: curve.knots, spline };
    }
    return this.#septicOf.spline;
  }
}
