// exportTikz (src/view/export-tikz.ts): a TikZ picture of the curve and its handles. Its structure
// is checked line by line against the TikZ forms it may use; the curve is read back from the path
// and compared with the quintic (QuinticSpline, sampled densely), the handles with the state.
import { describe, expect, test } from "vitest";
import fc from "fast-check";
import { CubicHermiteSpline, QuinticSpline, type Vec2 } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { PRESETS } from "../../../src/model/presets";
import type { AppState, ViewState } from "../../../src/model/state";
import { exportTikz, TIKZ_TOLERANCE, TIKZ_WIDTH_CM } from "../../../src/view/export-tikz";
import { lightPalette } from "../../../src/view/palette";
import { knotsArb } from "../core/helpers";
import { runs } from "../runs";

const NUM = String.raw`-?\d+(?:\.\d+)?`;
const PT = String.raw`\((${NUM}),(${NUM})\)`;
const COLOR = String.raw`qh(?:curve|cubic|position|velocity|acceleration)`;
/** Every line a picture may hold, as TikZ source. */
const FORMS: RegExp[] = [
  /^% .*$/,
  /^\\begin\{tikzpicture\}$/,
  /^\\end\{tikzpicture\}$/,
  new RegExp(String.raw`^\\definecolor\{qh(?:curve|cubic|position|velocity|acceleration|text)\}\{HTML\}\{[0-9A-F]{6}\}$`),
  new RegExp(String.raw`^\\clip \(0,0\) rectangle ${PT};$`),
  new RegExp(String.raw`^\\draw\[qh(?:curve|cubic), [^\]]*\] ${PT}(?: (?:\.\. controls ${PT} and ${PT} \.\. ${PT}|${PT}))*;$`),
  new RegExp(String.raw`^\\draw\[${COLOR}, line width=0\.8pt(?:, -latex)?\] ${PT} -- ${PT};$`),
  new RegExp(String.raw`^\\fill\[${COLOR}\] ${PT} circle \(2\.4pt\);$`),
  new RegExp(String.raw`^\\fill\[${COLOR}\] ${PT} \+\+\(-2\.2pt,-2\.2pt\) rectangle \+\+\(4\.4pt,4\.4pt\);$`),
  new RegExp(String.raw`^\\fill\[${COLOR}\] ${PT} \+\+\(0pt,3pt\) -- \+\+\(-2\.6pt,-4\.5pt\) -- \+\+\(5\.2pt,0pt\) -- cycle;$`),
  new RegExp(String.raw`^\\node\[above right, inner sep=2pt, font=\\footnotesize, text=qhtext\] at ${PT} \{\$[qpva]_\{\d+\}\$\};$`),
];

/** The picture's problems: a line of no known form, unbalanced braces, no begin/end, a coordinate TeX can't take. */
function tikzProblems(tex: string): string[] {
  const lines = tex.trimEnd().split("\n");
  const problems = lines.filter((l) => !FORMS.some((f) => f.test(l))).map((l) => `unknown: ${l.slice(0, 80)}`);
  let depth = 0;
  for (const ch of tex.replace(/\\[{}]/g, "")) {
    depth += ch === "{" ? 1 : ch === "}" ? -1 : 0;
    if (depth < 0) problems.push("a } closes nothing");
  }
  if (depth !== 0) problems.push("unbalanced braces");
  if (lines.filter((l) => l === "\\begin{tikzpicture}").length !== 1 || lines[lines.length - 1] !== "\\end{tikzpicture}") problems.push("not one tikzpicture");
  // TeX dimensions end at 16383.99 pt ≈ 575 cm.
  for (const m of tex.matchAll(new RegExp(PT, "g"))) if (Math.abs(Number(m[1])) > 500 || Math.abs(Number(m[2])) > 500) problems.push(`too far: ${m[0]}`);
  return problems;
}

const points = (s: string): Vec2[] => [...s.matchAll(new RegExp(PT, "g"))].map((m) => [Number(m[1]), Number(m[2])]);

/** The cubic pieces of the picture's `\draw[qhcurve…]` (or qhcubic) path, in cm. */
function pathPieces(tex: string, name = "qhcurve"): Vec2[][] {
  const line = tex.split("\n").find((l) => l.startsWith(`\\draw[${name},`));
  if (!line) return [];
  const pieces: Vec2[][] = [];
  let last: Vec2 | null = null;
  for (const part of line.slice(line.indexOf("]") + 1).split(" .. controls ")) {
    const pts = points(part);
    if (last && pts.length >= 3) pieces.push([last, pts[0], pts[1], pts[2]]);
    last = pts[pts.length - 1];
  }
  return pieces;
}

const bez = (b: readonly Vec2[], u: number): Vec2 => {
  const w = [(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3];
  return [w.reduce((s, wi, i) => s + wi * b[i][0], 0), w.reduce((s, wi, i) => s + wi * b[i][1], 0)];
};

/** Distance from p to the polyline through `line`. */
function toPolyline(p: Vec2, line: readonly Vec2[]): number {
  let best = Infinity;
  for (let i = 1; i < line.length; i++) {
    const [a, b] = [line[i - 1], line[i]];
    const d: Vec2 = [b[0] - a[0], b[1] - a[1]];
    const len2 = d[0] * d[0] + d[1] * d[1];
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2)) : 0;
    best = Math.min(best, Math.hypot(p[0] - a[0] - t * d[0], p[1] - a[1] - t * d[1]));
  }
  return best;
}

const cmOf = (view: ViewState) => {
  const s = TIKZ_WIDTH_CM / (view.xmax - view.xmin);
  return (p: Vec2): Vec2 => [(p[0] - view.xmin) * s, (p[1] - view.ymin) * s];
};

/** The quintic in cm, sampled densely (2000 points a segment). */
function curveInCm(state: AppState, view: ViewState): Vec2[] {
  const spline = new QuinticSpline(state.knots);
  const to = cmOf(view);
  const [t0, t1] = [state.knots[0].t, state.knots[state.knots.length - 1].t];
  const n = 2000 * spline.segmentCount;
  return Array.from({ length: n + 1 }, (_, k) => to(spline.point(t0 + ((t1 - t0) * k) / n)));
}

const tikzOf = (s: AppState, view = s.view): string => exportTikz(s, new QuinticSpline(s.knots), view);

describe("exportTikz: structure", () => {
  test("the checker can fail", () => {
    expect(tikzProblems("\\begin{tikzpicture}\n\\draw (0,0) -- (1,1);\n\\end{tikzpicture}")).toEqual([expect.stringMatching(/unknown/)]);
    expect(tikzProblems("\\begin{tikzpicture}\n\\node[above right, inner sep=2pt, font=\\footnotesize, text=qhtext] at (0,0) {$q_{0}$}};\n\\end{tikzpicture}").length).toBeGreaterThan(0);
    expect(tikzProblems("\\begin{tikzpicture}\n\\clip (0,0) rectangle (9000,1);\n\\end{tikzpicture}")).toEqual(["too far: (9000,1)"]);
  });

  test("every preset gives one tikzpicture of known lines, colours defined, clipped to the view", () => {
    for (const p of PRESETS) {
      const s = p.state();
      const tex = tikzOf(s);
      expect(tikzProblems(tex), p.id).toEqual([]);
      expect(tex).toContain(`\\definecolor{qhvelocity}{HTML}{${lightPalette.velocity.slice(1).toUpperCase()}}`);
      const h = ((s.view.ymax - s.view.ymin) * TIKZ_WIDTH_CM) / (s.view.xmax - s.view.xmin);
      expect(tex).toContain(`\\clip (0,0) rectangle (${TIKZ_WIDTH_CM},${Number(h.toFixed(4))});`);
    }
  });

  test("the default segment: its curve from q0 to q3, four arrows with their markers, two dots, labels q0…q5 where the handles are", () => {
    const s = defaultState();
    const tex = tikzOf(s);
    const to = cmOf(s.view);
    const pieces = pathPieces(tex);
    const close = (a: Vec2, b: Vec2): number => Math.hypot(a[0] - b[0], a[1] - b[1]);
    expect(close(pieces[0][0], to(s.knots[0].p))).toBeLessThan(1e-4);
    expect(close(pieces[pieces.length - 1][3], to(s.knots[1].p))).toBeLessThan(1e-4);
    expect(tex.match(/-latex\]/g)).toHaveLength(4);
    expect(tex.match(/circle \(2\.4pt\)/g)).toHaveLength(2);
    expect(tex.match(/rectangle \+\+/g)).toHaveLength(2);
    expect(tex.match(/-- cycle/g)).toHaveLength(2);
    const q: Vec2[] = [[0, 0], [1, 5], [3, -3], [4, 0], [5, 5], [1, 3]];
    q.forEach((h, i) => {
      const m = new RegExp(String.raw`at ${PT} \{\$q_\{${i}\}\$\}`).exec(tex);
      expect(m, `q${i}`).not.toBeNull();
      expect(close([Number(m![1]), Number(m![2])], to(h))).toBeLessThan(1e-4);
    });
    expect(tex).not.toContain("qhcubic,");
  });

  test("a chain's handles are p_k, v_k, a_k; the cubic comparison is its exact Bézier form, dashed", () => {
    const base = PRESETS.find((p) => p.id === "figure-8")!.state();
    const s: AppState = { ...base, basis: { ...base.basis, cubic: true } };
    expect(s.mode).toBe("piecewise");
    const tex = tikzOf(s);
    expect(tikzProblems(tex)).toEqual([]);
    for (let k = 0; k < s.knots.length; k++) for (const kind of ["p", "v", "a"]) expect(tex).toContain(`{$${kind}_{${k}}$}`);
    const to = cmOf(s.view);
    const want = new CubicHermiteSpline(s.knots).bezier().map((b) => b.map(to));
    const got = pathPieces(tex, "qhcubic");
    expect(got).toHaveLength(want.length);
    got.forEach((b, i) => b.forEach((p, j) => expect(Math.hypot(p[0] - want[i][j][0], p[1] - want[i][j][1])).toBeLessThanOrEqual(1e-4)));
  });
});

describe("exportTikz: accuracy of the curve", () => {
  const tol = TIKZ_TOLERANCE * TIKZ_WIDTH_CM;
  /** Printed to 4 decimals of a cm: each control point within 5e-5 cm, so each point of a piece too (convex combination). */
  const rounding = 5e-5 * Math.SQRT2;

  test("every point of every piece is within the stated tolerance of the quintic, and the pieces cover it (random curves, their fitted view)", () => {
    fc.assert(
      fc.property(knotsArb(4), (knots) => {
        const s: AppState = { ...defaultState(), mode: "piecewise", knots };
        const xs = knots.flatMap((k) => [k.p[0], k.p[0] + k.v[0]]), ys = knots.flatMap((k) => [k.p[1], k.p[1] + k.v[1]]);
        const span = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 1);
        // a view around the whole curve, so nothing is clipped
        const spline = new QuinticSpline(knots);
        const b = spline.bezier().flat();
        const view: ViewState = {
          xmin: Math.min(...b.map((p) => p[0])) - span,
          xmax: Math.max(...b.map((p) => p[0])) + span,
          ymin: Math.min(...b.map((p) => p[1])) - span,
          ymax: Math.max(...b.map((p) => p[1])) + span,
        };
        const tex = tikzOf(s, view);
        expect(tikzProblems(tex)).toEqual([]);
        const curve = curveInCm(s, view);
        const pieces = pathPieces(tex);
        const sampled = pieces.flatMap((pc) => Array.from({ length: 33 }, (_, k) => bez(pc, k / 32)));
        for (const p of sampled) expect(toPolyline(p, curve)).toBeLessThanOrEqual(tol + rounding + 1e-5);
        // and back: the curve's samples are near the path (no piece left out inside the view)
        for (let k = 0; k < curve.length; k += 97) expect(toPolyline(curve[k], sampled)).toBeLessThanOrEqual(tol + rounding + 0.05);
      }),
      runs(15),
    );
  });

  test("handles and curve far outside a small view: every coordinate stays within reach of TeX", () => {
    const s = defaultState();
    const far: AppState = { ...s, knots: [{ ...s.knots[0], v: [1e9, -1e9] }, { ...s.knots[1], a: [-1e12, 3e11] }] };
    for (const view of [{ xmin: 1.9, xmax: 2.1, ymin: -0.1, ymax: 0.1 }, { xmin: 1e12, xmax: 1e12 + 1e-3, ymin: 0, ymax: 1e-3 }, { xmin: 0, xmax: 1e-300, ymin: 0, ymax: 1e-300 }]) {
      const tex = tikzOf(far, view);
      expect(tikzProblems(tex)).toEqual([]);
      // (the header comment may give the view's numbers with an exponent; TeX skips it)
      expect(tex.split("\n").filter((l) => !l.startsWith("%")).join("\n")).not.toMatch(/NaN|Infinity|e[+-]\d/);
    }
  });
});
