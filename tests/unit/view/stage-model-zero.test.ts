import { describe, expect, it } from "vitest";
import { hitTest } from "../../../src/input/hit-test";
import { presetById } from "../../../src/model/presets";
import { recordingCtx } from "./fake-ctx";
import { drawHandles } from "../../../src/view/draw-handles";
import { lightPalette } from "../../../src/view/palette";
import { handleButton, stageModel } from "../../../src/view/stage-model";
import { NO_STAGE_UI } from "../../../src/view/stage-ui";
import { viewportFromView } from "../../../src/view/viewport";
import { ZERO_OFFSET_PX } from "../../../src/view/zero-vector";

const config = { readonly: false, isLocked: () => false };
const vp = viewportFromView({ xmin: 0, xmax: 4, ymin: -1, ymax: 3 }, 400, 400);

describe("zero vectors (exercise 5: a0 = a1 = 0) are drawn, hit and focused off their anchors", () => {
  const state = presetById("exercise-5")!.state();
  const m = stageModel(state, NO_STAGE_UI, vp, config);
  const pick = (label: string) => {
    const sp = m.sprites.find((s) => s.label === label)!;
    return { sp, pt: m.pickable.find((p) => p.id.knot === sp.id.knot && p.id.kind === sp.id.kind)! };
  };

  it("puts q2 and q5 down-left of q0 and q3, marked zero, with a press there picking them up", () => {
    for (const [a, p] of [["q2", "q0"], ["q5", "q3"]] as const) {
      const { sp, pt } = pick(a);
      const anchor = pick(p).sp.screen;
      expect(sp.zero).toBe(true);
      expect(sp.from).toEqual(anchor);
      expect(Math.hypot(sp.screen[0] - anchor[0], sp.screen[1] - anchor[1])).toBeCloseTo(ZERO_OFFSET_PX, 9);
      expect(sp.screen[0]).toBeLessThan(anchor[0]);
      expect(sp.screen[1]).toBeGreaterThan(anchor[1]);
      expect(pt.screen).toEqual(sp.screen);
      expect(hitTest(m.pickable, sp.screen)).toEqual(sp.id);
      // The anchor itself still picks the position.
      expect(hitTest(m.pickable, anchor)?.kind).toBe("p");
      // Its button sits where it is drawn.
      expect(handleButton(state, sp.id, vp, config).screen).toEqual(sp.screen);
    }
  });

  it("leaves nonzero vectors at p + v (not zero), and draws a dashed stub only for zero ones", () => {
    const { sp } = pick("q1");
    expect(sp.zero).toBeUndefined();
    expect(sp.screen).toEqual([200, 200]);
    const { ctx, ops } = recordingCtx();
    drawHandles(ctx, m.sprites, lightPalette);
    expect(ops.filter((o) => o.name === "setLineDash" && (o.args[0] as number[]).length > 0)).toHaveLength(2);
  });
});
