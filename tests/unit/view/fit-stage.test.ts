import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { fitViewPadded } from "../../../src/model/fit-view";
import { VIEW_MARGIN } from "../../../src/model/limits";
import { presetById } from "../../../src/model/presets";
import type { AppState } from "../../../src/model/state";
import { FIT_PAD_PX, fitStage } from "../../../src/view/fit-stage";
import { stageModel } from "../../../src/view/stage-model";
import { NO_STAGE_UI } from "../../../src/view/stage-ui";
import { viewportFromView } from "../../../src/view/viewport";
import { PROPERTY_TIMEOUT, deepFreeze, stateArb } from "../model/helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

const config = { readonly: false, isLocked: () => false };

/** The least distance (CSS px) from a drawn handle's centre to the canvas edge, and whether that handle is a zero vector's. */
function nearestEdge(s: AppState, width: number, height: number): { px: number; zero: boolean } {
  const m = stageModel(s, NO_STAGE_UI, viewportFromView(s.view, width, height), config);
  let best = { px: Infinity, zero: false };
  for (const sp of m.sprites) {
    const px = Math.min(sp.screen[0], sp.screen[1], width - sp.screen[0], height - sp.screen[1]);
    if (px < best.px) best = { px, zero: !!sp.zero };
  }
  return best;
}

/**
 * Fit's least room round the content: the pad plus the margin, VIEW_MARGIN of the content's larger
 * span, which is at least VIEW_MARGIN / (1 + 2 VIEW_MARGIN) of the inner box's shorter side.
 */
const room = (width: number, height: number): number => FIT_PAD_PX + (VIEW_MARGIN / (1 + 2 * VIEW_MARGIN)) * (Math.min(width, height) - 2 * FIT_PAD_PX);

describe("fitStage", () => {
  test("exercise 5 (a0 = a1 = 0): the zero vectors' handles, drawn off their anchors, get Fit's margin like every handle", () => {
    const s = presetById("exercise-5")!.state();
    for (const [w, h] of [[372, 279], [318, 240], [478, 358], [1000, 750]]) {
      const fitted = fitStage(deepFreeze(s), w, h);
      const near = nearestEdge(fitted, w, h);
      expect(near.px, `${w}×${h}`).toBeGreaterThanOrEqual(room(w, h) - 1);
      // Without them the plain padded fit leaves q2 nearer the edge than the margin.
      expect(nearestEdge(fitViewPadded(s, w, h, FIT_PAD_PX), w, h)).toMatchObject({ zero: true });
    }
  });

  test("any state with some vectors zeroed: every drawn handle at least the pad and margin inside", () => {
    fc.assert(
      fc.property(stateArb, fc.integer({ min: 320, max: 1600 }), fc.integer({ min: 240, max: 1200 }), fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }), (s0, w, h, zero) => {
        const knots = s0.knots.map((k, i) => ({ ...k, v: zero[(2 * i) % 6] ? [0, 0] as [number, number] : k.v, a: zero[(2 * i + 1) % 6] ? [0, 0] as [number, number] : k.a }));
        const s = fitStage(deepFreeze({ ...s0, knots }), w, h);
        for (const x of [s.view.xmin, s.view.xmax, s.view.ymin, s.view.ymax]) expect(Number.isFinite(x)).toBe(true);
        const span = Math.max(s.view.xmax - s.view.xmin, s.view.ymax - s.view.ymin);
        if (span < 1e10) expect(nearestEdge(s, w, h).px).toBeGreaterThanOrEqual(room(w, h) - 1);
      }),
    );
  });
});
