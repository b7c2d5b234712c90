// Exercise 3 in the basis plot (drawBasisPlot with `time`): on t ∈ [t0, t1] the plot's axis is t
// and, scaled, it draws the weights in t h^k·H(τ). Checked against the notes' polynomials typed
// in here and against the curve point core computes: Σ weight · (data w.r.t. t) = c(t).
import { describe, expect, it } from "vitest";
import { QuinticSpline, knotsFromHandles } from "../../../src/core/index";
import { DEFAULT_HANDLES } from "../../../src/model/defaults";
import { timeCaption, timeLabel, type BasisTime } from "../../../src/view/basis-weights";
import { basisPlotLayout, basisValueRange, drawBasisPlot } from "../../../src/view/draw-basis-plot";
import { lightPalette } from "../../../src/view/palette";
import { recordingCtx, type Op } from "./fake-ctx";

/** Notes §9.2 and §9.1, written out (not the app's coefficient tables). */
const H = [
  (s: number) => 1 - 10 * s ** 3 + 15 * s ** 4 - 6 * s ** 5,
  (s: number) => s - 6 * s ** 3 + 8 * s ** 4 - 3 * s ** 5,
  (s: number) => 0.5 * s ** 2 - 1.5 * s ** 3 + 1.5 * s ** 4 - 0.5 * s ** 5,
  (s: number) => 0.5 * s ** 3 - s ** 4 + 0.5 * s ** 5,
  (s: number) => -4 * s ** 3 + 7 * s ** 4 - 3 * s ** 5,
  (s: number) => 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5,
];
const H3 = [(s: number) => 1 - 3 * s ** 2 + 2 * s ** 3, (s: number) => s - 2 * s ** 2 + s ** 3, (s: number) => -(s ** 2) + s ** 3, (s: number) => 3 * s ** 2 - 2 * s ** 3];
/** The chain rule's power of h: H0..H5 weight p0, v0, a0, a1, v1, p1; H0³..H3³ weight p0, v0, v1, p1. */
const K = [0, 1, 2, 2, 1, 0];
const K3 = [0, 1, 1, 0];

const W = 480, HT = 220;
const ALL = [true, true, true, true, true, true];

function draw(time: BasisTime | null, t: number, cubic = false, quintic = ALL) {
  const { ctx, ops } = recordingCtx();
  const lines = drawBasisPlot(ctx, { width: W, height: HT, palette: lightPalette, quintic, cubic, t, time });
  const L = basisPlotLayout(W, HT, basisValueRange(quintic, cubic, time));
  return { ops, lines, L, texts: ops.filter((o) => o.name === "fillText").map((o) => String(o.args[0])) };
}

/** Each stroked polyline (more than 20 segments): its colour|dash and its points. */
function strokes(ops: readonly Op[]): [string, [number, number][]][] {
  const out: [string, [number, number][]][] = [];
  let pts: [number, number][] = [];
  for (const op of ops) {
    if (op.name === "beginPath") pts = [];
    if (op.name === "moveTo" || op.name === "lineTo") pts.push([op.args[0] as number, op.args[1] as number]);
    if (op.name === "stroke" && pts.length > 20) out.push([`${op.strokeStyle}|${op.dash.join(",")}`, pts]);
  }
  return out;
}
/** The quintic curves by colour|dash (each unique). */
const curves = (ops: readonly Op[]) => new Map(strokes(ops));

const p = lightPalette;
/** colour|dash of quintic H_i and cubic H_j³ as drawn (role colours; H3–H5 dashed 7,4; cubic dotted 2,3). */
const QKEY = [`${p.position}|`, `${p.velocity}|`, `${p.acceleration}|`, `${p.acceleration}|7,4`, `${p.velocity}|7,4`, `${p.position}|7,4`];

describe("the basis plot on exercise 3's interval [2, 4] (h = 2)", () => {
  const time: BasisTime = { t0: 2, h: 2, scaled: true };

  it("draws h^k·H_i(τ) as functions of t: every plotted point (t, w) has w = h^k·H_i((t − 2)/2) within 1e-9", () => {
    const { ops, L } = draw(time, 0.5);
    const drawn = curves(ops);
    for (let i = 0; i < 6; i++) {
      const pts = drawn.get(QKEY[i])!;
      expect(pts.length, `H${i} drawn`).toBeGreaterThan(30);
      for (const [x, y] of pts) {
        const t = 2 + 2 * L.xToTau(x);
        expect(L.value.fromPx(y)).toBeCloseTo(2 ** K[i] * H[i]((t - 2) / 2), 9);
      }
    }
  });

  it("Σ weight · data in t (p, v/h, a/h²) at each plotted t is the curve point core computes there (1e-9 relative)", () => {
    const knots = knotsFromHandles(DEFAULT_HANDLES);
    const spline = new QuinticSpline(knots);
    const h = 2;
    // The data with respect to t, in the weights' order p0, v0, a0, a1, v1, p1.
    const data = [knots[0].p, knots[0].v.map((x) => x / h), knots[0].a.map((x) => x / h / h), knots[1].a.map((x) => x / h / h), knots[1].v.map((x) => x / h), knots[1].p];
    const { ops, L } = draw(time, 0.5);
    const drawn = curves(ops);
    const pts = QKEY.map((key) => drawn.get(key)!);
    for (let k = 0; k < pts[0].length; k++) {
      const tau = L.xToTau(pts[0][k][0]);
      const c = [0, 1].map((d) => pts.reduce((sum, curve, i) => sum + L.value.fromPx(curve[k][1]) * data[i][d], 0));
      const expected = spline.point(tau);
      for (const d of [0, 1]) expect(Math.abs(c[d] - expected[d])).toBeLessThanOrEqual(1e-9 * (1 + Math.abs(expected[d])));
    }
  });

  it("names the weights h·H1, h²·H2, h²·H3, h·H4 (H0, H5 as they are), numbers the axis 2, 3, 4 and lists t and the weights at the cursor", () => {
    const { ops, L, texts, lines } = draw(time, 0.5);
    for (const name of ["H0", "h·H1", "h²·H2", "h²·H3", "h·H4", "H5"]) expect(texts).toContain(name);
    expect(texts).not.toContain("H1");
    const axis = ops.filter((o) => o.name === "fillText" && o.args[2] === L.rect.bottom + 4).map((o) => String(o.args[0]));
    expect(axis).toEqual(["2", "3", "4"]);
    expect(texts).toContain("weights in t, h = 2");
    expect(lines[0]).toBe("t = 3.000");
    expect(lines).toContain(`h·H1 = ${(2 * H[1](0.5)).toFixed(3)}`);
    expect(lines).toContain(`h²·H2 = ${(4 * H[2](0.5)).toFixed(3)}`);
    expect(lines).toContain(`h·H4 = ${(2 * H[4](0.5)).toFixed(3)}`);
  });

  it("puts the cursor where the slider's t is: x of τ = (t − t0)/h, a dot on each weight at its value", () => {
    const t = 2.6;
    const { ops, L } = draw(time, (t - 2) / 2);
    const dots = ops.filter((o) => o.name === "arc" && o.args[2] === 3.5);
    expect(dots).toHaveLength(6);
    const x = L.rect.left + ((t - 2) / 2) * (L.rect.right - L.rect.left);
    for (const d of dots) expect(d.args[0]).toBeCloseTo(x, 9);
    const values = dots.map((d) => L.value.fromPx(d.args[1] as number)).sort((a, b) => a - b);
    expect(values.map((v) => v.toFixed(9))).toEqual(H.map((f, i) => 2 ** K[i] * f(0.3)).sort((a, b) => a - b).map((v) => v.toFixed(9)));
  });

  it("scales the vertical axis to what is shown: h·H1 alone reaches 2·max H1", () => {
    const only1 = [false, true, false, false, false, false];
    const r = basisValueRange(only1, false, time);
    const peak = Math.max(...Array.from({ length: 1001 }, (_, k) => H[1](k / 1000)));
    expect(r.max).toBeGreaterThan(2 * peak);
    expect(r.max).toBeLessThan(2 * peak * 1.1);
    expect(basisValueRange(only1, false, { ...time, scaled: false }).max).toBeLessThan(peak * 1.1);
  });

  it("unscaled: the same H_i(τ) over an axis in t, captioned with τ = (t − 2)/2", () => {
    const { ops, L, texts } = draw({ ...time, scaled: false }, 0.25);
    for (const [x, y] of curves(ops).get(QKEY[2])!) expect(L.value.fromPx(y)).toBeCloseTo(H[2](L.xToTau(x)), 9);
    expect(texts).toContain("H2");
    expect(texts).toContain("H(τ), τ = (t − 2)/2");
    expect(texts).toContain("t = 2.500");
  });

  it("the cubic comparison too: h·H1³, h·H2³ (v0, v1), H0³, H3³, each labelled and drawn at h^k·H_j³", () => {
    const { ops, L, texts } = draw(time, 0.5, true, [false, false, false, false, false, false]);
    for (const name of ["H0³", "h·H1³", "h·H2³", "H3³"]) expect(texts).toContain(name);
    const dotted = strokes(ops).filter(([key]) => key.endsWith("|2,3"));
    expect(dotted).toHaveLength(4);
    // Each dotted curve is one of the four scaled cubic weights at every point.
    for (const [, pts] of dotted) {
      const errs = H3.map((f, j) => Math.max(...pts.map(([x, y]) => Math.abs(L.value.fromPx(y) - 2 ** K3[j] * f(L.xToTau(x))))));
      expect(Math.min(...errs)).toBeLessThan(1e-9);
    }
  });
});

describe("time labels and captions (basis-weights.ts)", () => {
  it("tell t0, the midpoint and t1 apart, whatever the interval", () => {
    for (const [t0, h] of [[2, 2], [0.3, 1.4], [0, 0.25], [-5, 1e-9], [1e6, 1e-3], [-1e15, 1e15]]) {
      const time = { t0, h, scaled: false };
      const labels = [0, 0.5, 1].map((v) => timeLabel(t0 + v * h, time));
      expect(new Set(labels).size, labels.join(" ")).toBe(3);
      for (const l of labels) expect(Number.isFinite(Number(l))).toBe(true);
    }
    expect([0, 0.5, 1].map((v) => timeLabel(0.3 + v * 1.4, { t0: 0.3, h: 1.4, scaled: false }))).toEqual(["0.3", "1", "1.7"]);
  });

  it("write the substitution with the sign of t0", () => {
    expect(timeCaption({ t0: -1, h: 3, scaled: false })).toBe("H(τ), τ = (t + 1)/3");
    expect(timeCaption({ t0: 0, h: 3, scaled: false })).toBe("H(τ), τ = t/3");
    expect(timeCaption({ t0: 0, h: 0.5, scaled: true })).toBe("weights in t, h = 0.5");
  });
});
