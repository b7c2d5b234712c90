import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { runs } from "../runs";
import { hermiteBasis, quinticBasis } from "../../../src/core/index";
import { basisPlotLayout, basisValueRange, drawBasisPlot } from "../../../src/view/draw-basis-plot";
import { darkPalette, lightPalette, type Palette } from "../../../src/view/palette";
import { numbersIn, recordingCtx } from "./fake-ctx";

function draw(quintic: boolean[], cubic: boolean, palette: Palette = lightPalette, t = 0.3) {
  const { ctx, ops } = recordingCtx();
  drawBasisPlot(ctx, { width: 480, height: 220, palette, quintic, cubic, t, segmentLabel: "segment 1 of 1" });
  return ops;
}

/** Strokes of curves (many lineTo since the last beginPath) grouped as colour|dash. */
function curveStrokes(ops: ReturnType<typeof draw>): string[] {
  const out: string[] = [];
  let lines = 0;
  for (const op of ops) {
    if (op.name === "beginPath") lines = 0;
    if (op.name === "lineTo") lines++;
    if (op.name === "stroke" && lines > 20) out.push(`${op.strokeStyle}|${op.dash.join(",")}`);
  }
  return out;
}

describe("drawBasisPlot", () => {
  it("draws each shown quintic function once in its role colour, hidden ones not at all", () => {
    fc.assert(
      fc.property(fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }), fc.constantFrom(lightPalette, darkPalette), (shown, p) => {
        const strokes = curveStrokes(draw(shown, false, p));
        const role = [p.position, p.velocity, p.acceleration, p.acceleration, p.velocity, p.position];
        const expected = shown.flatMap((on, i) => (on ? [`${role[i]}|${i <= 2 ? "" : "7,4"}`] : [])).sort();
        expect(strokes.sort()).toEqual(expected);
        const texts = draw(shown, false, p).filter((o) => o.name === "fillText").map((o) => String(o.args[0]));
        for (let i = 0; i < 6; i++) {
          expect(texts.includes(`H${i}`)).toBe(shown[i]);
          expect(texts.some((s) => s.startsWith(`H${i} = `))).toBe(shown[i]);
        }
      }),
      runs(40),
    );
  });

  it("adds four dotted cubic functions (p, v, v, p colours) when cubic is on", () => {
    const strokes = curveStrokes(draw([false, false, false, false, false, false], true));
    const p = lightPalette;
    expect(strokes.sort()).toEqual([p.position, p.velocity, p.velocity, p.position].map((c) => `${c}|2,3`).sort());
  });

  it("prints the cursor values", () => {
    const texts = draw([true, true, false, false, false, false], false, lightPalette, 0.5)
      .filter((o) => o.name === "fillText")
      .map((o) => String(o.args[0]));
    expect(texts).toContain("H0 = 0.500");
    expect(texts).toContain(`H1 = ${quinticBasis(0.5)[1].toFixed(3)}`);
    expect(texts).toContain("τ = 0.500");
  });

  it("over a narrow plot lists only τ, and beside a wide one fits every line in the panel", () => {
    const narrow = recordingCtx();
    drawBasisPlot(narrow.ctx, { width: 300, height: 190, palette: lightPalette, quintic: [true, true, true, true, true, true], cubic: true, t: 0.5 });
    const texts = narrow.ops.filter((o) => o.name === "fillText").map((o) => String(o.args[0]));
    expect(texts).toContain("τ = 0.500");
    expect(texts.some((t) => t.startsWith("H0 ="))).toBe(false);
    const wide = recordingCtx();
    drawBasisPlot(wide.ctx, { width: 480, height: 190, palette: lightPalette, quintic: [true, true, true, true, true, true], cubic: true, t: 0.5 });
    const list = wide.ops.filter((o) => o.name === "fillText" && /=/.test(String(o.args[0])));
    expect(list.length).toBe(11); // τ, six quintic and four cubic values
    for (const op of list) expect(op.args[2] as number).toBeLessThan(190 - 10);
  });

  it("labels the cubic curves H0³..H3³ on a plot with room (190 px), and on a phone's 130 px plot lists all 11 values inside it", () => {
    const all = [true, true, true, true, true, true];
    const texts = (w: number, h: number) => {
      const { ctx, ops } = recordingCtx();
      drawBasisPlot(ctx, { width: w, height: h, palette: lightPalette, quintic: all, cubic: true, t: 0.5 });
      return ops.filter((o) => o.name === "fillText").map((o) => ({ s: String(o.args[0]), y: Number(o.args[2]) }));
    };
    for (const w of [318, 480]) for (let j = 0; j < 4; j++) expect(texts(w, 190).map((x) => x.s)).toContain(`H${j}³`);
    const phone = texts(356, 130);
    const list = phone.filter((x) => / = /.test(x.s));
    expect(list.map((x) => x.s.split(" = ")[0])).toEqual(["τ", "H0", "H1", "H2", "H3", "H4", "H5", "H0³", "H1³", "H2³", "H3³"]);
    const lineH = list[1].y - list[0].y;
    for (const x of list) expect(x.y + lineH).toBeLessThanOrEqual(130);
  });

  it("places the dot of a shown function at its value", () => {
    const ops = draw([true, false, false, false, false, false], false, lightPalette, 0.25);
    const L = basisPlotLayout(480, 220, basisValueRange([true, false, false, false, false, false], false));
    const dot = ops.find((o) => o.name === "arc" && o.args[2] === 3.5);
    expect(dot).toBeDefined();
    expect(dot!.args[0]).toBeCloseTo(L.tauToX(0.25), 9);
    expect(dot!.args[1]).toBeCloseTo(L.value.toPx(quinticBasis(0.25)[0]), 9);
  });

  it("passes only finite numbers, whatever t and size", () => {
    for (const t of [NaN, -5, 0, 1, 7, Infinity]) {
      for (const [w, h] of [[0, 0], [100, 60], [1000, 400]]) {
        const { ctx, ops } = recordingCtx();
        drawBasisPlot(ctx, { width: w, height: h, palette: darkPalette, quintic: [true, true, true, true, true, true], cubic: true, t });
        for (const n of numbersIn(ops)) expect(Number.isFinite(n)).toBe(true);
      }
    }
  });
});

describe("basisPlotLayout", () => {
  it("maps τ ↔ x and value ↔ y as inverses, τ = 0 at the left, value up", () => {
    const L = basisPlotLayout(400, 200);
    expect(L.tauToX(0)).toBe(L.rect.left);
    expect(L.tauToX(1)).toBe(L.rect.right);
    expect(L.value.toPx(1)).toBeLessThan(L.value.toPx(0));
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: -0.3, max: 1.2, noNaN: true }), (tau, v) => {
        expect(L.xToTau(L.tauToX(tau))).toBeCloseTo(tau, 12);
        expect(L.value.fromPx(L.value.toPx(v))).toBeCloseTo(v, 12);
      }),
    );
    expect(L.xToTau(-100)).toBe(0);
    expect(L.xToTau(10000)).toBe(1);
  });

  it("has a value range covering [0, 1] and the extrema of the shown functions", () => {
    const all = basisValueRange([true, true, true, true, true, true], true);
    let lo = 0;
    for (let k = 0; k <= 1000; k++) lo = Math.min(lo, ...quinticBasis(k / 1000));
    expect(lo).toBeLessThan(-0.15); // H4's minimum
    expect(all.min).toBeLessThan(lo);
    expect(all.max).toBeGreaterThan(1);
    const p = basisValueRange([true, false, false, false, false, true], false);
    expect(p.min).toBeLessThan(0);
    expect(p.min).toBeGreaterThan(all.min);
  });
});

describe("the basis plot scales to what is shown (H2 and H3 peak near 0.017)", () => {
  it("gives H2 and H3 alone an axis of their own, labelled with true values", () => {
    const r = basisValueRange([false, false, true, true, false, false], false);
    expect(r.max).toBeGreaterThan(0.017);
    expect(r.max).toBeLessThan(0.02);
    expect(r.min).toBeLessThan(0);
    expect(r.min).toBeGreaterThan(-0.002);
    const { ctx, ops } = recordingCtx();
    drawBasisPlot(ctx, { width: 480, height: 220, palette: lightPalette, quintic: [false, false, true, true, false, false], cubic: false, t: 0.4 });
    const texts = ops.filter((o) => o.name === "fillText").map((o) => String(o.args[0]));
    expect(texts).toContain("0.010");
    expect(texts).toContain("0.015");
    expect(texts).toContain("H2 = 0.0173");
  });
});

describe("the basis plot's header (segment name, and τ over a narrow plot)", () => {
  it("sits above the plot and every H label, so neither covers a curve or H0's label", () => {
    for (const width of [300, 480]) {
      for (const t of [0, 0.3, 1]) {
        const { ctx, ops } = recordingCtx();
        drawBasisPlot(ctx, { width, height: 190, palette: lightPalette, quintic: [true, true, true, true, true, true], cubic: false, t, segmentLabel: "segment 3 (knots 3–4)" });
        const rect = basisPlotLayout(width, 190).rect;
        const texts = ops.filter((o) => o.name === "fillText").map((o) => ({ s: String(o.args[0]), y: Number(o.args[2]) }));
        const header = texts.filter((x) => x.s.startsWith("segment") || (width < 320 && x.s.startsWith("τ")));
        expect(header.length).toBe(width < 320 ? 2 : 1);
        for (const x of header) expect(x.y + 12).toBeLessThanOrEqual(rect.top - 4); // baseline top, 12 px text
        // H labels (baseline bottom above a peak, top below a trough) start below the header.
        for (const x of texts.filter((x) => /^H\d$/.test(x.s))) expect(x.y - 12).toBeGreaterThanOrEqual(16);
      }
    }
  });
});

describe("the derivatives H′, H″ and the septic basis (issue 28)", () => {
  const all = [true, true, true, true, true, true];
  const texts = (ops: ReturnType<typeof draw>): string[] => ops.filter((o) => o.name === "fillText").map((o) => String(o.args[0]));

  it("with derivative 2 plots H_i″ on their own range: H2″(0) = 1 is listed, each dot sits at quinticBasis(τ, 2)", () => {
    for (const tau of [0, 0.25, 0.7]) {
      const { ctx, ops } = recordingCtx();
      const lines = drawBasisPlot(ctx, { width: 480, height: 220, palette: lightPalette, quintic: all, cubic: false, t: tau, derivative: 2 });
      const want = quinticBasis(tau, 2);
      const L = basisPlotLayout(480, 220, basisValueRange(all, false, null, 2));
      const dots = ops.filter((o) => o.name === "arc" && o.args[2] === 3.5);
      expect(dots.map((d) => d.args[1] as number)).toEqual(want.map((v) => expect.closeTo(L.value.toPx(v), 9)));
      for (let i = 0; i < 6; i++) expect(lines).toContain(`H${i}″ = ${want[i].toFixed(3)}`);
      expect(texts(ops)).toContain("H2″");
    }
    const r = basisValueRange(all, false, null, 2);
    expect(r.max).toBeGreaterThan(5.77); // H0″ = −60τ + 180τ² − 120τ³ peaks at ±10/√3 ≈ 5.77
    expect(r.min).toBeLessThan(-5.77);
    const { ctx } = recordingCtx();
    expect(drawBasisPlot(ctx, { width: 480, height: 220, palette: lightPalette, quintic: all, cubic: false, t: 0, derivative: 2 })).toContain("H2″ = 1.000");
  });

  it("with derivative 1, H1′(0) = 1 and H4′(1) = 1, every other value 0", () => {
    const { ctx } = recordingCtx();
    const at0 = drawBasisPlot(ctx, { width: 480, height: 220, palette: lightPalette, quintic: all, cubic: false, t: 0, derivative: 1 });
    expect(at0.slice(1)).toEqual(["H0′ = 0.000", "H1′ = 1.000", "H2′ = 0.000", "H3′ = 0.000", "H4′ = 0.000", "H5′ = 0.000"]);
    const at1 = drawBasisPlot(ctx, { width: 480, height: 220, palette: lightPalette, quintic: all, cubic: false, t: 1, derivative: 1 });
    expect(at1.slice(1)).toEqual(["H0′ = 0.000", "H1′ = 0.000", "H2′ = 0.000", "H3′ = 0.000", "H4′ = 1.000", "H5′ = 0.000"]);
  });

  it("adds the eight septic functions dash-dotted in their roles' colours (the jerk's muted), valued by hermiteBasis(3, τ)", () => {
    const p = lightPalette;
    const { ctx, ops } = recordingCtx();
    const lines = drawBasisPlot(ctx, { width: 480, height: 220, palette: p, quintic: [false, false, false, false, false, false], cubic: false, septic: true, t: 0.3 });
    expect(curveStrokes(ops).sort()).toEqual(
      [p.position, p.velocity, p.acceleration, p.textMuted, p.textMuted, p.acceleration, p.velocity, p.position].map((c) => `${c}|9,3,2,3`).sort(),
    );
    const want = hermiteBasis(3, 0.3);
    expect(lines.slice(1).map((l) => l.split(" = ")[0])).toEqual(want.map((_, i) => `H${i}⁷`));
    lines.slice(1).forEach((l, i) => expect(Math.abs(Number(l.split(" = ")[1]) - want[i])).toBeLessThan(5e-4));
  });
});
