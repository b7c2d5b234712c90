// exportSvg (src/view/export-svg.ts) draws the canvas's scene through SvgCtx: well-formed,
// with the canvas's grid labels, curve and handles, and finite and quick for extreme states.
import { describe, expect, test } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { PRESETS } from "../../../src/model/presets";
import type { AppState } from "../../../src/model/state";
import { clampView } from "../../../src/model/view-span";
import { drawGrid } from "../../../src/view/draw-grid";
import { exportSvg } from "../../../src/view/export-svg";
import { darkPalette, lightPalette } from "../../../src/view/palette";
import { viewportFromView } from "../../../src/view/viewport";
import { recordingCtx } from "./fake-ctx";
import { xmlProblem } from "./xml-check";

const svgOf = (s: AppState, w = 800, h = 600): string => exportSvg(s, new QuinticSpline(s.knots), w, h);
/** The text contents of the document's <text> elements (XML entities decoded). */
const texts = (svg: string): string[] =>
  [...svg.matchAll(/<text [^>]*>([^<]*)<\/text>/g)].map((m) => m[1].replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&amp;/g, "&"));
/** Paths stroked in `color` at `width` px. */
const strokes = (svg: string, color: string, width: number): string[] =>
  [...svg.matchAll(new RegExp(`<path d="([^"]*)" fill="none" stroke="${color}" stroke-width="${width}"`, "g"))].map((m) => m[1]);

describe("xmlProblem (the test's own checker) can fail", () => {
  test.each([
    ["<svg><g></svg>", /unbalanced/],
    ["<svg a=\"1\" a=\"2\"/>", /repeated/],
    ["<svg>a & b</svg>", /bad text/],
    ["<svg/><svg/>", /2 root/],
    ["<svg x=1/>", /bad tag/],
  ])("%s", (xml, problem) => expect(xmlProblem(xml)).toMatch(problem));
});

describe("exportSvg through the scene code", () => {
  test("every preset gives a well-formed document", () => {
    for (const p of PRESETS) {
      for (const labels of [true, false]) expect(xmlProblem(exportSvg(p.state(), new QuinticSpline(p.state().knots), 800, 600, { labels })), p.id).toBeNull();
    }
  });

  test("the grid's axis numbers are the canvas's: the same labels drawGrid draws for that viewport", () => {
    const s = defaultState();
    const { ctx, ops } = recordingCtx();
    drawGrid(ctx, viewportFromView(s.view, 800, 600), lightPalette);
    const canvasLabels = ops.filter((o) => o.name === "fillText").map((o) => String(o.args[0]));
    expect(canvasLabels.length).toBeGreaterThan(5);
    const svgLabels = texts(exportSvg(s, new QuinticSpline(s.knots), 800, 600, { labels: false }));
    // each label twice: its halo (strokeText), then the text itself
    expect(svgLabels).toEqual(canvasLabels.flatMap((t) => [t, t]));
  });

  test("the curve, handles with labels, arrows and the cursor", () => {
    const svg = svgOf(defaultState());
    expect(strokes(svg, lightPalette.curve, 3)).toHaveLength(1);
    expect(texts(svg)).toEqual(expect.arrayContaining(["q0", "q1", "q2", "q3", "q4", "q5"]));
    expect(strokes(svg, lightPalette.velocity, 2)).toHaveLength(1); // both v arrows in one stroke
    expect(strokes(svg, lightPalette.acceleration, 2)).toHaveLength(1);
    expect(strokes(svg, lightPalette.cursor, 2.5)).toHaveLength(1); // the cursor's ring
  });

  test("options: no grid, no labels, a dark palette", () => {
    const s = defaultState();
    const plain = exportSvg(s, new QuinticSpline(s.knots), 800, 600, { grid: false, labels: false });
    expect(plain).not.toContain("<text");
    expect(plain).not.toContain(`stroke="${lightPalette.gridMajor}"`);
    const dark = exportSvg(s, new QuinticSpline(s.knots), 800, 600, { palette: darkPalette });
    expect(dark).toContain(`<rect x="0" y="0" width="800" height="600" fill="${darkPalette.background}"/>`);
    expect(dark).not.toContain(lightPalette.background);
  });

  test("the cubic comparison is drawn when state.basis.cubic, dashed as on the canvas", () => {
    const s = defaultState();
    expect(svgOf({ ...s, basis: { ...s.basis, cubic: true } })).toContain(`stroke="${lightPalette.cubic}" stroke-width="1.75" stroke-linecap="round" stroke-linejoin="round" stroke-dasharray="7 5"`);
    expect(svgOf({ ...s, basis: { ...s.basis, cubic: false } })).not.toContain('stroke-dasharray="7 5"');
  });
});

describe("exportSvg stays finite and quick far from the origin", () => {
  const check = (s: AppState): string => {
    const svg = svgOf(s);
    expect(xmlProblem(svg)).toBeNull();
    // Numbers outside text content and colours: finite, plain, within ±1e7.
    const outside = svg.replace(/>[^<]*</g, "><").replace(/#[0-9a-f]{6}/g, "#colour");
    expect(svg).not.toMatch(/NaN|Infinity/);
    expect(outside).not.toMatch(/\de[+-]?\d/);
    for (const v of outside.match(/-?\d+(\.\d+)?/g)!) expect(Math.abs(Number(v))).toBeLessThanOrEqual(1e7);
    expect(svg.length).toBeLessThan(2e5);
    return svg;
  };
  const shifted = (dx: number, dy: number): AppState["knots"] =>
    defaultState().knots.map((k) => ({ ...k, p: [k.p[0] + dx, k.p[1] + dy] as [number, number] }));

  test("a curve near x ≈ 5e8 zoomed in to a 1e-6 span: the view is widened, the grid has numbers", () => {
    const view = { xmin: 5e8, xmax: 5e8 + 1e-6, ymin: -5e-7, ymax: 5e-7 };
    const svg = check({ ...defaultState(), knots: shifted(5e8, 0), view });
    expect(clampView(view).clamped).toBe(true);
    expect(texts(svg).some((t) => /^5(\.\d+)?e\+8$/.test(t))).toBe(true);
  });

  test("a view at 1e12 with a span of 1e-3 (the old grid loop hung here: index 1e16, past 2^53)", () => {
    check({ ...defaultState(), view: { xmin: 1e12 - 1e-3, xmax: 1e12, ymin: 1e12 - 1e-3, ymax: 1e12 } });
  });

  test("huge coordinates, all overlays, a tiny view at the origin", () => {
    const s = defaultState();
    check({
      ...s,
      knots: [
        { t: 0, p: [-1e9, -1e9], v: [1e9, 1e9], a: [-1e9, 1e9] },
        { t: 1, p: [1e9, 1e9], v: [-1e9, -1e9], a: [1e9, -1e9] },
      ],
      view: { xmin: -1e-6, xmax: 1e-6, ymin: -1e-6, ymax: 1e-6 },
      comb: true,
      basis: { ...s.basis, cubic: true },
      obstacles: [{ xmin: -1e9, ymin: -1e9, xmax: 1e9, ymax: 1e9 }],
    });
  });
});
