// exportSvg (src/view/export-svg.ts) draws the canvas's scene through SvgCtx: well-formed,
// with the canvas's grid labels, curve and handles, and finite and quick for extreme states;
// exportFigureSvg stacks it with the legend and the basis plot (view/figure.ts).
import { describe, expect, test } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { PRESETS } from "../../../src/model/presets";
import type { AppState } from "../../../src/model/state";
import { clampView } from "../../../src/model/view-span";
import { drawGrid } from "../../../src/view/draw-grid";
import { exportFigureSvg, exportSvg } from "../../../src/view/export-svg";
import { FIGURE_BASIS_HEIGHT, type FigureSpec } from "../../../src/view/figure";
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

describe("exportFigureSvg: the stage, the legend and the basis plot in one document", () => {
  const spec = (s: AppState, o: Partial<FigureSpec> = {}): FigureSpec => ({ state: s, spline: new QuinticSpline(s.knots), palette: lightPalette, width: 640, height: 400, basis: true, legend: [{ shape: "p", text: "position p0, p1 (q0, q3)" }, { shape: "cubic", text: "cubic Hermite (same p, v)" }], ...o });
  const groups = (svg: string): string[] => [...svg.matchAll(/<g transform="translate\(([^)]*)\)" clip-path="url\(#(\w+)\)">/g)].map((m) => `${m[2]} ${m[1]}`);

  test("three parts stacked at the stage's width: the stage as exportSvg draws it, the legend's keys and texts, the basis plot of the panel", () => {
    const s = defaultState();
    const svg = exportFigureSvg(spec(s));
    expect(xmlProblem(svg)).toBeNull();
    const g = groups(svg);
    expect(g[0]).toBe("stage 0 0");
    expect(g[1]).toBe("legend 0 400");
    const legendHeight = Number(g[2].split(" ")[2]) - 400;
    expect(g).toEqual(["stage 0 0", "legend 0 400", `basis 0 ${400 + legendHeight}`]);
    expect(legendHeight).toBeGreaterThanOrEqual(30);
    expect(svg).toContain(`width="640" height="${400 + legendHeight + FIGURE_BASIS_HEIGHT}"`);
    // the stage part's elements are those of the stage-only export at the same size
    const stageOnly = exportSvg(s, new QuinticSpline(s.knots), 640, 400);
    const inner = svg.slice(svg.indexOf('clip-path="url(#stage)">') + 24, svg.indexOf("</g>")).trim();
    expect(inner).toBe(stageOnly.slice(stageOnly.indexOf("</title>") + 9, stageOnly.lastIndexOf("</svg>")).trim());
    const t = texts(svg);
    expect(t).toEqual(expect.arrayContaining(["position p0, p1 (q0, q3)", "cubic Hermite (same p, v)", "H0", "H5", "τ = 0.500"]));
    // the legend's cubic key is dashed in the cubic's colour
    expect(svg).toContain(`stroke="${lightPalette.cubic}" stroke-width="2.5" stroke-miterlimit="10" stroke-dasharray="3 2"`);
  });

  test("without the legend and the plot it is the stage alone; a hidden basis plot is left out even when asked for", () => {
    const s = defaultState();
    const alone = exportFigureSvg(spec(s, { basis: false, legend: null }));
    expect(groups(alone)).toEqual(["stage 0 0"]);
    expect(alone).toContain('width="640" height="400"');
    const hidden = exportFigureSvg(spec({ ...s, basis: { ...s.basis, visible: false } }, { legend: [] }));
    expect(groups(hidden)).toEqual(["stage 0 0"]);
  });

  test("a narrow figure wraps the legend into more rows; ids stay unique in every preset", () => {
    const s = defaultState();
    const entries = Array.from({ length: 6 }, (_, i) => ({ shape: "v" as const, text: `a fairly long legend entry ${i}` }));
    const rows = (w: number): number => {
      const g = groups(exportFigureSvg(spec(s, { width: w, legend: entries })));
      return Number(g[2].split(" ")[2]) - 400;
    };
    expect(rows(320)).toBeGreaterThan(rows(1200));
    for (const p of PRESETS) {
      const svg = exportFigureSvg(spec(p.state()));
      expect(xmlProblem(svg), p.id).toBeNull();
      const ids = [...svg.matchAll(/ id="([^"]+)"/g)].map((m) => m[1]);
      expect(new Set(ids).size, p.id).toBe(ids.length);
      for (const ref of svg.matchAll(/url\(#([^)]+)\)/g)) expect(ids, p.id).toContain(ref[1]);
    }
  });
});
