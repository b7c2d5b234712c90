import { describe, expect, it } from "vitest";
import { drawHandles, labelPlacement, type HandleSprite } from "../../../src/view/draw-handles";
import { defaultState } from "../../../src/model/defaults";
import { stageModel } from "../../../src/view/stage-model";
import { NO_STAGE_UI, withFocused } from "../../../src/view/stage-ui";
import { lightPalette } from "../../../src/view/palette";
import { strokePolyline } from "../../../src/view/polyline";
import { MAX_PX } from "../../../src/view/safe";
import { viewportFromView } from "../../../src/view/viewport";
import { recordingCtx } from "./fake-ctx";

const p = lightPalette;

describe("drawHandles", () => {
  it("draws shapes in role colours with arrows, and a focus ring only for the focused one", () => {
    const sprites: HandleSprite[] = [
      { id: { knot: 0, kind: "p" }, kind: "p", screen: [100, 100], label: "q0" },
      { id: { knot: 0, kind: "v" }, kind: "v", screen: [200, 60], from: [100, 100], label: "q1", focused: true },
      { id: { knot: 0, kind: "a" }, kind: "a", screen: [60, 200], from: [100, 100], label: "q2" },
    ];
    const { ctx, ops } = recordingCtx();
    drawHandles(ctx, sprites, p);
    const fills = ops.filter((o) => o.name === "fill").map((o) => o.fillStyle);
    expect(fills).toContain(p.position);
    expect(fills.filter((c) => c === p.velocity).length).toBe(2); // arrowhead + square
    expect(fills.filter((c) => c === p.acceleration).length).toBe(2);
    expect(ops.filter((o) => o.name === "stroke" && o.strokeStyle === p.focus).length).toBe(1);
    expect(ops.filter((o) => o.name === "rect").length).toBe(1); // the velocity square
    const texts = ops.filter((o) => o.name === "fillText").map((o) => o.args[0]);
    expect(texts).toEqual(["q0", "q2", "q1"]); // focused drawn last
  });

  it("dims locked handles and marks them", () => {
    const { ctx, ops } = recordingCtx();
    drawHandles(ctx, [{ id: { knot: 0, kind: "p" }, kind: "p", screen: [50, 50], label: "p₀", locked: true }], p);
    expect(ops.some((o) => o.name === "set:globalAlpha" && (o.args[0] as number) < 0.6)).toBe(true);
    expect(ops.some((o) => o.name === "fill" && o.fillStyle === p.textMuted)).toBe(true);
  });

  it("puts labels off the handle: up-right for p, beyond the tip for vectors", () => {
    const lp = labelPlacement({ id: { knot: 0, kind: "p" }, kind: "p", screen: [100, 100], label: "q0" });
    expect(lp.x).toBeGreaterThan(105);
    expect(lp.y).toBeLessThan(95);
    const lv = labelPlacement({ id: { knot: 0, kind: "v" }, kind: "v", screen: [50, 100], from: [100, 100], label: "q1" });
    expect(lv.x).toBeLessThan(40);
    expect(lv.align).toBe("right");
  });

  it("skips non-finite sprites", () => {
    const { ctx, ops } = recordingCtx();
    drawHandles(ctx, [{ id: { knot: 0, kind: "v" }, kind: "v", screen: [NaN, 1], from: [0, 0], label: "x" }], p);
    expect(ops.filter((o) => o.name !== "save" && o.name !== "restore").length).toBe(0);
  });
});

describe("stageModel's sprites (moved from the dead handleSprites builder)", () => {
  it("puts v at p + v and a at p + a, with q labels in segment mode, positions drawn on top", () => {
    const vp = viewportFromView({ xmin: 0, xmax: 4, ymin: 0, ymax: 4 }, 400, 400);
    const knots = [
      { t: 0, p: [1, 1] as const, v: [1, 0] as const, a: [0, 1] as const },
      { t: 1, p: [3, 3] as const, v: [0, -1] as const, a: [-1, 0] as const },
    ];
    const state = { ...defaultState(), mode: "segment" as const, knots };
    const s = stageModel(state, withFocused(NO_STAGE_UI, { knot: 1, kind: "a" }), vp, { readonly: false, isLocked: () => false }).sprites;
    expect(s.map((x) => x.label)).toEqual(["q1", "q2", "q4", "q5", "q0", "q3"]);
    const byLabel = (l: string) => s.find((x) => x.label === l)!;
    expect(byLabel("q1").screen).toEqual([200, 300]);
    expect(byLabel("q2").screen).toEqual([100, 200]);
    expect(byLabel("q1").from).toEqual([100, 300]);
    expect(s.filter((x) => x.focused).map((x) => x.label)).toEqual(["q5"]);
  });
});

describe("strokePolyline", () => {
  it("breaks at non-finite points and clips huge segments without changing their direction", () => {
    const { ctx, ops } = recordingCtx();
    strokePolyline(ctx, [0, 0, 10, 0, NaN, 5, 20, 0, 30, 0, -1e12, 1e12], { color: "#000000", width: 1 });
    const path = ops.filter((o) => o.name === "moveTo" || o.name === "lineTo").map((o) => [o.name, ...o.args]);
    expect(path.slice(0, 4)).toEqual([
      ["moveTo", 0, 0],
      ["lineTo", 10, 0],
      ["moveTo", 20, 0],
      ["lineTo", 30, 0],
    ]);
    const last = path[4] as [string, number, number];
    expect(last[0]).toBe("lineTo");
    expect(Math.max(Math.abs(last[1]), Math.abs(last[2]))).toBeCloseTo(MAX_PX, 3);
    expect(last[1] + last[2]).toBeCloseTo(30, 3); // still on the line x + y = 30
  });
});
