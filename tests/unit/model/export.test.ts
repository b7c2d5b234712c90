// exportJson / importJson (src/model/export-json.ts) and exportSvg (src/view/export-svg.ts).
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test, vi } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { MAX_IMPORT_LENGTH, exportJson, importJson, jsonSyntaxError } from "../../../src/model/export-json";
import { PRESETS } from "../../../src/model/presets";
import type { AppState } from "../../../src/model/state";
import { escapeXml, exportSvg, svgNumber } from "../../../src/view/export-svg";
import { lightPalette } from "../../../src/view/palette";
import { PROPERTY_TIMEOUT, stateArb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

const errorOf = (text: string): string => {
  const r = importJson(text);
  expect(r.ok).toBe(false);
  return r.ok ? "" : r.error;
};

describe("exportJson / importJson", () => {
  test("pretty JSON that reads back exactly (property)", () => {
    const text = exportJson(defaultState());
    expect(text).toContain('\n  "version": 1,');
    expect(text.endsWith("}\n")).toBe(true);
    fc.assert(
      fc.property(stateArb, (s) => {
        const r = importJson(exportJson(s));
        expect(r).toEqual({ ok: true, value: s });
      }),
      runs(100),
    );
  });

  test("a byte-order mark is ignored; empty and oversized files are refused", () => {
    expect(importJson(`\ufeff${exportJson(defaultState())}`).ok).toBe(true);
    expect(errorOf("  \n ")).toBe("import: empty file");
    expect(errorOf(" ".repeat(MAX_IMPORT_LENGTH + 1))).toMatch(/^import: file too large \(5000001 characters, at most 5000000\)/);
  });

  test("syntax errors name the line, column and offset", () => {
    expect(errorOf('{"version": 1,}')).toBe(
      "import: not valid JSON at line 1, column 15 (offset 14): expected a property name in double quotes, found \"}\"",
    );
    expect(errorOf('{\n  "version": 1\n  "mode": "segment"\n}')).toBe(
      "import: not valid JSON at line 3, column 3 (offset 19): expected ',' or '}', found \"\\\"\"",
    );
    expect(errorOf("[1, 2")).toMatch(/line 1, column 6 \(offset 5\): expected ',' or '\]', found end of text$/);
    expect(errorOf("{} x")).toMatch(/unexpected text after the JSON value/);
    expect(errorOf('"\\x"')).toMatch(/invalid escape/);
  });

  test("an invalid state gives parseState's field-named message", () => {
    expect(errorOf('{"version": 1, "mode": "segment", "knots": [], "comb": 2}')).toBe("knots: segment mode needs exactly 2 knots, got 0");
    expect(errorOf(JSON.stringify({ ...defaultState(), comb: 2 }))).toBe("comb: expected true or false, got 2");
  });

  test("property: jsonSyntaxError(text) is null exactly when JSON.parse accepts text", () => {
    const token = fc.constantFrom("{", "}", "[", "]", ",", ":", '"a"', '"\\u00e9"', '"\\q"', "1", "-0.5e3", "01", "1.", "true", "nul", "null", " ", "\n", '"x', "-", "2e");
    fc.assert(
      fc.property(fc.array(token, { maxLength: 12 }), (parts) => {
        const text = parts.join("");
        let valid = true;
        try {
          JSON.parse(text);
        } catch {
          valid = false;
        }
        const e = jsonSyntaxError(text);
        expect(e === null).toBe(valid);
        if (e !== null) {
          expect(e.offset).toBeGreaterThanOrEqual(0);
          expect(e.offset).toBeLessThanOrEqual(text.length);
        }
      }),
      runs(2000),
    );
  });

  test("deep nesting does not overflow the scanner", () => {
    const deep = "[".repeat(200_000);
    const e = jsonSyntaxError(deep);
    expect(e?.offset).toBe(200_000);
  });
});

describe("exportSvg", () => {
  const svgOf = (s: AppState, w = 800, h = 600): string => exportSvg(s, new QuinticSpline(s.knots), w, h);

  test("svgNumber and escapeXml", () => {
    expect([svgNumber(1.23456), svgNumber(-0), svgNumber(NaN), svgNumber(Infinity), svgNumber(1e30), svgNumber(-1e-9)]).toEqual(["1.23", "0", "0", "0", "10000000", "0"]);
    expect(escapeXml(`a & b < c > d " e ' f`)).toBe("a &amp; b &lt; c &gt; d &quot; e &#39; f");
  });

  /** The subpaths ("M…") of every <path> filled in `fill`. */
  const filled = (svg: string, fill: string): string[] =>
    [...svg.matchAll(new RegExp(`<path d="([^"]*)" fill="${fill}"`, "g"))].flatMap((m) => m[1].split(/(?=M)/));
  /** The points of an SVG path made of M and L commands only. */
  const points = (d: string): number[][] => [...d.matchAll(/[ML](-?[\d.]+) (-?[\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);

  // The old string renderer drew <circle>, <rect> and <polygon> per handle and 201 curve samples;
  // the canvas's scene code draws each kind of handle as one path (circles as arcs, squares and
  // triangles as closed subpaths) and the curve adaptively: the same checks, on those paths.
  test("a standalone document with curve, handles in role colours, labels and arrows", () => {
    const svg = svgOf(defaultState());
    expect(svg.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="800" height="600"')).toBe(true);
    expect(svg.endsWith("</svg>\n")).toBe(true);
    const circles = filled(svg, "#0b63b6");
    expect(circles).toHaveLength(2); // p0, p1
    for (const c of circles) expect(c.match(/A7 7 /g)).toHaveLength(2);
    const velocity = filled(svg, "#b84a00"); // 2 arrowheads (3 corners) + 2 squares (4 corners)
    expect(velocity.map((d) => points(d).length).sort()).toEqual([3, 3, 4, 4]);
    const acceleration = filled(svg, "#00775a"); // 2 arrowheads + 2 triangles
    expect(acceleration.map((d) => points(d).length)).toEqual([3, 3, 3, 3]);
    for (const q of ["q0", "q1", "q2", "q3", "q4", "q5"]) expect(svg).toContain(`>${q}</text>`);
    expect(svg).toContain(`stroke="${lightPalette.curve}"`);
    // The curve: one path from p0 to p1 (the circles' centres), finely sampled.
    const curve = svg.match(/<path d="([^"]*)" fill="none" stroke="#1f2328" stroke-width="3"/)![1];
    const pts = points(curve);
    expect(pts.length).toBeGreaterThan(20); // adaptively sampled to 0.25 px
    const centre = (c: string): number[] => { const [x, y] = points(c)[0]; return [x - 7, y]; };
    expect(pts[0]).toEqual(centre(circles[0]));
    expect(pts[pts.length - 1]).toEqual(centre(circles[1]));
    expect(svgOf(defaultState()).length).toBe(svg.length); // deterministic
  });

  test("the view maps with equal scale, centred, y up", () => {
    const s: AppState = { ...defaultState(), view: { xmin: 0, xmax: 4, ymin: 0, ymax: 2 }, knots: [
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
      { t: 1, p: [4, 2], v: [1, 0], a: [0, 0] },
    ] };
    const svg = svgOf(s, 400, 400); // scale 100 px per unit, 100 px margin top and bottom
    // position circles of radius 7 round (0, 300) and (400, 100), traced from their rightmost point
    expect(filled(svg, "#0b63b6").map((d) => d.slice(0, d.indexOf("A")))).toEqual(["M7 300", "M407 100"]);
  });

  test("labels and text are escaped; options turn grid and labels off", () => {
    const svg = exportSvg(defaultState(), new QuinticSpline(defaultState().knots), 300, 200, { title: `<script>&"'`, grid: false, labels: false });
    expect(svg).toContain("<title>&lt;script&gt;&amp;&quot;&#39;</title>");
    expect(svg).not.toContain("<text");
    expect(svg).not.toContain(`stroke="${lightPalette.grid}"`);
  });

  test("every preset, extreme data and odd sizes give finite numbers only (no NaN, Infinity or exponents)", () => {
    const extreme: AppState = {
      ...defaultState(),
      knots: [
        { t: 0, p: [-1e9, -1e9], v: [1e9, 1e9], a: [-1e9, 1e9] },
        { t: 1, p: [1e9, 1e9], v: [-1e9, -1e9], a: [1e9, -1e9] },
      ],
      view: { xmin: -1e-6, xmax: 1e-6, ymin: -1e-6, ymax: 1e-6 },
      comb: true,
      obstacles: [{ xmin: -1e9, ymin: -1e9, xmax: 1e9, ymax: 1e9 }],
    };
    const states = [...PRESETS.map((p) => ({ ...p.state(), comb: true })), extreme];
    for (const s of states) {
      for (const [w, h] of [[800, 600], [NaN, Infinity], [0, -5], [1e9, 3]] as const) {
        const whole = svgOf(s, w, h);
        expect(whole).not.toMatch(/NaN|Infinity/);
        // Text content may be a tick label in exponent form ("5e-7", as on the canvas): numbers are checked outside it.
        const svg = whole.replace(/#[0-9a-f]{6}/g, "#colour").replace(/>[^<]*</g, "><");
        expect(svg).not.toMatch(/\de[+-]?\d/);
        const numbers = svg.match(/-?\d+(\.\d+)?/g)!.map(Number);
        for (const x of numbers) expect(Math.abs(x)).toBeLessThanOrEqual(1e7);
      }
    }
  });

  test("figure 7, the six points and the comb are drawn when present", () => {
    const fig = PRESETS.find((p) => p.id === "figure-7")!.state();
    // As on the canvas: the three paths dashed 4 4, the parabola 3 px in the cursor colour,
    // the six points as 6 px rings labelled P0..P5, the comb's teeth at 55 % opacity.
    const svg = svgOf(fig);
    expect(svg.match(/stroke-dasharray="4 4"/g)).toHaveLength(3);
    expect(svg).toContain(`stroke="${lightPalette.cursor}" stroke-width="3"`);
    const six = PRESETS.find((p) => p.id === "exercise-1")!.state();
    expect(svgOf(six).match(new RegExp(`<path d="M[^"]*A6 6 [^"]*" fill="none" stroke="${lightPalette.cursor}" stroke-width="2"`, "g"))).toHaveLength(6);
    for (const p of ["P0", "P1", "P2", "P3", "P4", "P5"]) expect(svgOf(six)).toContain(`>${p}</text>`);
    expect(svgOf({ ...six, comb: true })).toContain(`stroke="${lightPalette.textMuted}" stroke-width="1" stroke-miterlimit="10" opacity="0.55"`);
    expect(svgOf(six)).not.toContain('opacity="0.55"');
  });
});
