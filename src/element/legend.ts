import { h } from "../dom/elements";
import type { AppState } from "../model/state";
import type { LegendEntry } from "../view/figure";

const SVG = "http://www.w3.org/2000/svg";

/** Each legend key's SVG element and its attributes (a 14 × 14 box): the handles' shapes, the curves' lines. */
const SHAPES = {
  p: ["circle", { cx: "7", cy: "7", r: "5", fill: "currentColor" }],
  v: ["rect", { x: "2.5", y: "2.5", width: "9", height: "9", fill: "currentColor" }],
  a: ["polygon", { points: "7,1.5 12.5,12 1.5,12", fill: "currentColor" }],
  curve: ["line", { x1: "1", y1: "7", x2: "13", y2: "7", "stroke-width": "2.5", stroke: "currentColor" }],
  cubic: ["line", { x1: "1", y1: "7", x2: "13", y2: "7", "stroke-width": "2.5", "stroke-dasharray": "3 2", stroke: "currentColor" }],
  septic: ["line", { x1: "0", y1: "7", x2: "14", y2: "7", "stroke-width": "2.5", "stroke-dasharray": "6 2 1.5 2", stroke: "currentColor" }],
} as const;

/** Each key's SVG, built once per page: the legends clone it (cloning is several times cheaper than building). */
const built = new Map<keyof typeof SHAPES, SVGSVGElement>();

function shape(kind: keyof typeof SHAPES): SVGSVGElement {
  let svg = built.get(kind);
  if (!svg) {
    svg = document.createElementNS(SVG, "svg");
    svg.setAttribute("viewBox", "0 0 14 14");
    svg.setAttribute("aria-hidden", "true");
    svg.setAttribute("class", kind.length === 1 ? `role-${kind}` : kind);
    const [tag, attrs] = SHAPES[kind];
    const el = document.createElementNS(SVG, tag);
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    svg.append(el);
    built.set(kind, svg);
  }
  return svg.cloneNode(true) as SVGSVGElement;
}

/** The legend's key to the septic comparison (issue 28). */
const SEPTIC_TEXT = "septic Hermite, C³ (same p, v, a; jerk j)";

/** The legend's key to figure 7's parabola. */
const PARABOLA_TEXT = "figure 7's parabola; rings: its control points p0(t), p1(t), p2(t)";

/** Legend texts per mode: segment handles are q0..q5, a chain's are each knot k's p, v, a. */
export const LEGEND_TEXT = {
  segment: ["position p0, p1 (q0, q3)", "velocity v0, v1 (q1, q4)", "acceleration a0, a1 (q2, q5)", "cubic Hermite (same p, v)"],
  /** Figure 7 (segment mode): the segment is the middle control point p1(t)'s path. */
  figure7: ["p1(t) at t = 0, 1: position (q0, q3)", "p1′(t) at t = 0, 1: velocity (q1, q4)", "p1″(t) at t = 0, 1: acceleration (q2, q5)", "cubic Hermite (same p, v)"],
  piecewise: ["position pₖ of knot k", "velocity vₖ (handle at pₖ + vₖ)", "acceleration aₖ (handle at pₖ + aₖ)", "C¹ cubic Hermite chain (same p, v)"],
} as const;

/** The legend: which shape and colour is a position, a velocity and an acceleration handle. */
export function buildLegend(): { root: HTMLElement; cubic: HTMLElement; septic: HTMLElement; parabola: HTMLElement; segmentNames: HTMLElement[] } {
  const names = LEGEND_TEXT.segment.map((text) => h("span", { text }));
  const cubic = h("span", { class: "key cubic-key", hidden: true }, [shape("cubic"), names[3]]);
  const septic = h("span", { class: "key septic-key", role: "listitem", hidden: true }, [shape("septic"), SEPTIC_TEXT]);
  const parabola = h("span", { class: "key", role: "listitem", hidden: true }, [shape("curve"), PARABOLA_TEXT]);
  const root = h("div", { class: "legend", role: "list", "aria-label": "Legend" }, [
    h("span", { class: "key", role: "listitem" }, [shape("p"), names[0]]),
    h("span", { class: "key", role: "listitem" }, [shape("v"), names[1]]),
    h("span", { class: "key", role: "listitem" }, [shape("a"), names[2]]),
    h("span", { class: "key curve-key", role: "listitem" }, [shape("curve"), "quintic curve"]),
    cubic,
    septic,
    parabola,
  ]);
  cubic.setAttribute("role", "listitem");
  return { root, cubic, septic, parabola, segmentNames: names };
}

/** The legend's entries for `state`, as the side column shows them (for an exported figure). */
export function legendEntries(state: AppState): LegendEntry[] {
  const names = LEGEND_TEXT[state.figure7 && state.mode === "segment" ? "figure7" : state.mode];
  const entries: LegendEntry[] = [
    { shape: "p", text: names[0] },
    { shape: "v", text: names[1] },
    { shape: "a", text: names[2] },
    { shape: "curve", text: "quintic curve" },
  ];
  if (state.basis.cubic) entries.push({ shape: "cubic", text: names[3] });
  if (state.basis.septic) entries.push({ shape: "septic", text: SEPTIC_TEXT });
  if (state.figure7) entries.push({ shape: "curve", text: PARABOLA_TEXT });
  return entries;
}
