// drawGrid (src/view/draw-grid.ts): its tick loops are bounded by construction, even far from
// the origin where k·step stops changing from one k to the next.
import { describe, expect, test } from "vitest";
import { drawGrid } from "../../../src/view/draw-grid";
import { lightPalette } from "../../../src/view/palette";
import { viewportFromView } from "../../../src/view/viewport";
import { numbersIn, recordingCtx } from "./fake-ctx";

/** More than any grid draws: 4 line families of at most 401 lines each, plus the two axes. */
const BOUND = 4 * 401 + 2;

const grid = (xmin: number, xmax: number, ymin: number, ymax: number, w = 800, h = 600) => {
  const { ctx, ops } = recordingCtx();
  drawGrid(ctx, viewportFromView({ xmin, xmax, ymin, ymax }, w, h), lightPalette);
  return ops;
};

describe("drawGrid", () => {
  test("a usual view: major and minor lines, labels on the axes", () => {
    const ops = grid(-2, 2, -1.5, 1.5);
    const moves = ops.filter((o) => o.name === "moveTo").length;
    expect(moves).toBeGreaterThan(20);
    const labels = ops.filter((o) => o.name === "fillText").map((o) => o.args[0]);
    expect(labels).toEqual(expect.arrayContaining(["-1.0", "1.0", "0"]));
  });

  test("x ≈ 5e8 with a step below an ulp there: bounded, finite, and it returns", () => {
    // scale 800 / 1e-6 px per unit: a major step of ~1e-7, below ulp(5e8) ≈ 6e-8 — the old loop
    // `for (k = k0; k <= k1; k++)` with k ≈ 5e15..1e16 never advanced (k + 1 === k beyond 2^53).
    const ops = grid(5e8, 5e8 + 1e-6, -5e-7, 5e-7);
    expect(ops.filter((o) => o.name === "moveTo").length).toBeLessThanOrEqual(BOUND);
    for (const x of numbersIn(ops)) expect(Number.isFinite(x)).toBe(true);
  });

  test("a view at 1e12 with span 1e-6 (the parser's largest coordinate): bounded and returns", () => {
    const ops = grid(1e12, 1e12 + 1e-6, 1e12, 1e12 + 1e-6);
    expect(ops.filter((o) => o.name === "moveTo").length).toBeLessThanOrEqual(BOUND);
    for (const x of numbersIn(ops)) expect(Number.isFinite(x)).toBe(true);
  });

  test("ticks too close for the doubles at their magnitude (safe indices, uneven spacing): no grid lines or labels", () => {
    // At 1e4 a step of 1e-10 is ~55 ulps: k ≈ 1e14 is a safe integer, but the lines would wobble.
    const ops = grid(1e4, 1e4 + 8e-10, 1e4, 1e4 + 6e-10);
    const gridMoves = ops.filter((o) => o.name === "moveTo" && (o.strokeStyle === lightPalette.grid || o.strokeStyle === lightPalette.gridMajor));
    expect(gridMoves).toEqual([]);
    expect(ops.filter((o) => o.name === "fillText" && o.args[0] !== "0")).toEqual([]);
  });
});
