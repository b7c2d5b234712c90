import { describe, expect, it } from "vitest";
import { CubicHermiteSpline, QuinticSpline, type Knot } from "../../../src/core/index";
import { intersects } from "../../../src/view/box";
import { drawHandles } from "../../../src/view/draw-handles";
import { defaultState } from "../../../src/model/defaults";
import { stageModel } from "../../../src/view/stage-model";
import { NO_STAGE_UI, withDragged } from "../../../src/view/stage-ui";
import { lightPalette } from "../../../src/view/palette";
import { isLiveSprite, liveParts, liveRegion, regionSelection, spriteBox, stillSelection } from "../../../src/view/render-region";
import { renderScene, scenePieces, type Scene } from "../../../src/view/render-scene";
import { viewportFromView } from "../../../src/view/viewport";
import { recordingCtx } from "./fake-ctx";

const knots: Knot[] = Array.from({ length: 41 }, (_, i) => ({ t: i, p: [i, Math.sin(i / 3)], v: [1, Math.cos(i / 3) / 3], a: [0, 0.5] }));

function scene(k: number, cursorT: number | null = null): Scene {
  const spline = new QuinticSpline(knots);
  const vp = viewportFromView({ xmin: -1, xmax: 41, ymin: -6, ymax: 6 }, 840, 240);
  return {
    viewport: vp,
    palette: lightPalette,
    spline,
    cubic: new CubicHermiteSpline(knots),
    // 123 handles: only the dragged one is labelled ("p" + k).
    handles: stageModel({ ...defaultState(), mode: "piecewise", knots }, withDragged(NO_STAGE_UI, { knot: k, kind: "p" }), vp, { readonly: false, isLocked: () => false }).sprites,
    cursorT,
    cursorVectors: true,
    piecewise: true,
  };
}

describe("live parts of a chain drag", () => {
  it("are the dragged knot's two segments (one at either end of the chain)", () => {
    expect(liveParts(20, 40)).toEqual({ knot: 20, segFrom: 19, segTo: 21 });
    expect(liveParts(0, 40)).toEqual({ knot: 0, segFrom: 0, segTo: 1 });
    expect(liveParts(40, 40)).toEqual({ knot: 40, segFrom: 39, segTo: 40 });
  });

  it("the still layer leaves out exactly the live segments, tick, handles and the cursor", () => {
    const s = scene(20, 20.5);
    const still = stillSelection(liveParts(20, 40));
    expect([18, 19, 20, 21].map(still.segment)).toEqual([true, false, false, true]);
    expect([19, 20, 21].map(still.tick)).toEqual([true, false, true]);
    expect(still.cursor).toBe(false);
    for (const sp of s.handles) expect(still.sprite(sp)).toBe(sp.id.knot !== 20);
    // A hovered or focused handle elsewhere is live too (its look changes without the knots changing).
    expect(isLiveSprite({ ...s.handles[3], hovered: true }, liveParts(20, 40))).toBe(true);
  });

  it("the region holds every live part, and brings in the still handles and segments it touches, not far ones", () => {
    const s = scene(20, 20.5);
    const live = liveParts(20, 40);
    const pieces = scenePieces(s);
    const region = liveRegion(s, pieces, live)!;
    for (const sp of s.handles.filter((h) => isLiveSprite(h, live))) {
      const b = spriteBox(sp)!;
      expect(b.x0 >= region.x0 && b.x1 <= region.x1 && b.y0 >= region.y0 && b.y1 <= region.y1).toBe(true);
    }
    const sel = regionSelection(s, pieces, live, region);
    for (const sp of s.handles) expect(sel.sprite(sp)).toBe(isLiveSprite(sp, live) || intersects(spriteBox(sp), region));
    expect(s.handles.filter(sel.sprite).length).toBeGreaterThan(3); // neighbours are in
    expect(sel.sprite(s.handles.find((h) => h.id.knot === 2)!)).toBe(false); // the far end is not
    expect(sel.segment(18) && sel.segment(21)).toBe(true);
    expect(sel.segment(2)).toBe(false);
    expect(sel.cursor).toBe(true);
  });

  it("a handle's box holds everything drawHandles paints for it, in every state", () => {
    const s = scene(20, 20.5);
    const variants = s.handles.filter((h) => h.id.knot === 7).flatMap((h) => [
      { ...h, active: false, label: "" },
      { ...h, active: true, label: "p7" },
      { ...h, active: false, hovered: true, focused: true, label: "v7 long label" },
      { ...h, active: false, locked: true, label: "" },
    ]);
    for (const sp of variants) {
      const { ctx, ops } = recordingCtx();
      drawHandles(ctx, [sp], lightPalette);
      const b = spriteBox(sp)!;
      const inside = (x: number, y: number) => x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1;
      for (const op of ops) {
        const a = op.args as number[];
        if (op.name === "moveTo" || op.name === "lineTo") expect(inside(a[0], a[1]), `${op.name} of ${sp.kind}`).toBe(true);
        // A stroked circle reaches its radius plus half the line width (at most 2.25 px here).
        if (op.name === "arc") expect(inside(a[0] - a[2] - 2.25, a[1] - a[2] - 2.25) && inside(a[0] + a[2] + 2.25, a[1] + a[2] + 2.25), `arc r ${a[2]}`).toBe(true);
        if (op.name === "rect") expect(inside(a[0] - 1, a[1] - 1) && inside(a[0] + a[2] + 1, a[1] + a[3] + 1), "rect").toBe(true);
        if (op.name === "fillText") expect(inside(a[1] - 8 * String(a[0]).length, a[2] - 14) && inside(a[1] + 8 * String(a[0]).length, a[2] + 14), "label").toBe(true);
      }
    }
  });

  it("the cursor, wherever it is, and its velocity arrow widen the region", () => {
    // The cursor far right of the dragged knot, its velocity pointing further right.
    const s = scene(20, 35.5);
    const live = liveParts(20, 40);
    const pieces = scenePieces(s);
    const withArrows = liveRegion(s, pieces, live)!;
    const without = liveRegion({ ...s, cursorVectors: false }, pieces, live)!;
    const noCursor = liveRegion({ ...s, cursorT: null }, pieces, live)!;
    const cursorX = s.viewport.originX + 35.5 * s.viewport.scale;
    expect(noCursor.x1).toBeLessThan(cursorX - 100);
    expect(without.x1).toBeGreaterThanOrEqual(cursorX + 12);
    expect(withArrows.x1).toBeGreaterThan(without.x1 + 5);
  });

  it("drawn in parts, the scene draws the same handles as in full (still ∪ region), each once", () => {
    const s = scene(20, 20.5);
    const live = liveParts(20, 40);
    const region = liveRegion(s, scenePieces(s), live)!;
    const count = (sel?: Parameters<typeof renderScene>[2]) => {
      const { ctx, ops } = recordingCtx();
      renderScene(ctx, s, sel);
      return { arcs: ops.filter((o) => o.name === "arc").length, texts: ops.filter((o) => o.name === "fillText").map((o) => o.args[0]) };
    };
    const full = count();
    const still = count(stillSelection(live));
    const part = count(regionSelection(s, scenePieces(s), live, region));
    const inRegion = s.handles.filter((h) => !isLiveSprite(h, live) && intersects(spriteBox(h), region)).filter((h) => h.kind === "p").length;
    // Position circles and the cursor's two rings: the still layer's and the region's add up to
    // the full render's plus the still ones redrawn inside the region.
    expect(still.arcs + part.arcs).toBe(full.arcs + inRegion);
    expect(part.texts).toContain("p20");
    expect(still.texts).not.toContain("p20");
  });
});
