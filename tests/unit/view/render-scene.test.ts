import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { runs } from "../runs";
import { CubicHermiteSpline, QuinticSpline, type Knot } from "../../../src/core/index";
import { darkPalette, lightPalette } from "../../../src/view/palette";
import { defaultState } from "../../../src/model/defaults";
import { stageModel } from "../../../src/view/stage-model";
import { renderScene, type Scene } from "../../../src/view/render-scene";
import { MAX_PX } from "../../../src/view/safe";
import { viewportFromView } from "../../../src/view/viewport";
import { numbersIn, recordingCtx } from "./fake-ctx";

const coord = fc.oneof(
  fc.double({ min: -5, max: 5, noNaN: true }),
  fc.constantFrom(0, 1e9, -1e9, 1e-12, 3e8),
  fc.double({ min: -1e9, max: 1e9, noNaN: true }),
);
const vec = fc.tuple(coord, coord);
const zero = fc.constant([0, 0] as [number, number]);

const knotsArb = fc
  .record({
    count: fc.integer({ min: 2, max: 5 }),
    gaps: fc.array(fc.oneof(fc.double({ min: 1e-3, max: 5, noNaN: true }), fc.constant(1)), { minLength: 4, maxLength: 4 }),
    p: fc.array(fc.oneof(vec, zero), { minLength: 5, maxLength: 5 }),
    v: fc.array(fc.oneof(vec, zero), { minLength: 5, maxLength: 5 }),
    a: fc.array(fc.oneof(vec, zero), { minLength: 5, maxLength: 5 }),
    t0: fc.double({ min: -10, max: 10, noNaN: true }),
  })
  .map(({ count, gaps, p, v, a, t0 }) => {
    const knots: Knot[] = [];
    let t = t0;
    for (let i = 0; i < count; i++) {
      knots.push({ t, p: p[i], v: v[i], a: a[i] });
      t += gaps[i % gaps.length];
    }
    return knots;
  });

const viewArb = fc.oneof(
  fc.constant({ xmin: -1, xmax: 3, ymin: -2, ymax: 2 }),
  fc.constant({ xmin: -1e-7, xmax: 1e-7, ymin: -1e-7, ymax: 1e-7 }),
  fc.constant({ xmin: -5e9, xmax: 5e9, ymin: -3e9, ymax: 3e9 }),
  fc.record({ xmin: fc.double({ min: -100, max: 0, noNaN: true }), ymin: fc.double({ min: -100, max: 0, noNaN: true }) }).map(({ xmin, ymin }) => ({ xmin, ymin, xmax: xmin + 7, ymax: ymin + 4 })),
);

function sceneOf(knots: Knot[], view: { xmin: number; xmax: number; ymin: number; ymax: number }, opts: { cubic: boolean; dark: boolean; u: number; w: number; h: number }): Scene {
  const spline = new QuinticSpline(knots);
  const vp = viewportFromView(view, opts.w, opts.h, 2);
  const last = knots.length - 1;
  return {
    viewport: vp,
    palette: opts.dark ? darkPalette : lightPalette,
    spline,
    cubic: opts.cubic ? new CubicHermiteSpline(knots) : null,
    handles: stageModel(
      { ...defaultState(), mode: knots.length === 2 ? "segment" : "piecewise", knots },
      { hovered: { knot: 0, kind: "v" }, focused: { knot: last, kind: "p" }, dragged: { knot: 0, kind: "a" }, detailKnot: 0 },
      vp,
      { readonly: false, isLocked: (id) => id.knot === 1 && id.kind === "p" },
    ).sprites,
    cursorT: spline.start + opts.u * (spline.end - spline.start),
    piecewise: knots.length > 2,
    cursorVectors: true,
  };
}

const COORD_METHODS = new Set(["moveTo", "lineTo", "arc", "rect", "fillRect", "fillText", "strokeText"]);

describe("renderScene", () => {
  it("never passes a non-finite or huge number to the context", () => {
    fc.assert(
      fc.property(
        knotsArb,
        viewArb,
        fc.record({ cubic: fc.boolean(), dark: fc.boolean(), u: fc.double({ min: 0, max: 1, noNaN: true }), w: fc.integer({ min: 1, max: 1200 }), h: fc.integer({ min: 1, max: 900 }) }),
        (knots, view, opts) => {
          const { ctx, ops } = recordingCtx();
          renderScene(ctx, sceneOf(knots, view, opts));
          for (const n of numbersIn(ops)) expect(Number.isFinite(n)).toBe(true);
          for (const op of ops) {
            if (!COORD_METHODS.has(op.name)) continue;
            for (const a of op.args) if (typeof a === "number") expect(Math.abs(a)).toBeLessThanOrEqual(MAX_PX);
          }
        },
      ),
      runs(150),
    );
  });

  it("draws background first, then the curve in palette.curve and every handle's colour", () => {
    const knots: Knot[] = [
      { t: 0, p: [0, 0], v: [1, 1], a: [1, -1] },
      { t: 1, p: [2, 0], v: [1, -1], a: [0, 1] },
    ];
    const { ctx, ops } = recordingCtx();
    const scene = sceneOf(knots, { xmin: -1, xmax: 3, ymin: -2, ymax: 2 }, { cubic: true, dark: false, u: 0.5, w: 800, h: 600 });
    renderScene(ctx, scene);
    const first = ops.find((o) => o.name === "fillRect");
    expect(first?.args).toEqual([0, 0, 800, 600]);
    expect(first?.fillStyle).toBe(lightPalette.background);
    const strokes = ops.filter((o) => o.name === "stroke");
    expect(strokes.some((o) => o.strokeStyle === lightPalette.curve && o.dash.length === 0)).toBe(true);
    expect(strokes.some((o) => o.strokeStyle === lightPalette.cubic && o.dash.length > 0)).toBe(true);
    const fills = ops.filter((o) => o.name === "fill").map((o) => o.fillStyle);
    for (const c of [lightPalette.position, lightPalette.velocity, lightPalette.acceleration, lightPalette.cursor]) expect(fills).toContain(c);
    expect(strokes.some((o) => o.strokeStyle === lightPalette.focus)).toBe(true);
    const texts = ops.filter((o) => o.name === "fillText").map((o) => o.args[0]);
    for (const q of ["q0", "q1", "q2", "q3", "q4", "q5"]) expect(texts).toContain(q);
  });

  it("does not change its inputs and draws the same thing twice", () => {
    const knots: Knot[] = [
      { t: 0, p: [0, 0], v: [1, 1], a: [1, -1] },
      { t: 1, p: [1, 1], v: [0, 2], a: [3, 0] },
      { t: 2.5, p: [2, 0], v: [1, -1], a: [0, 1] },
    ];
    const scene = sceneOf(knots, { xmin: -1, xmax: 3, ymin: -2, ymax: 2 }, { cubic: true, dark: true, u: 0.3, w: 640, h: 480 });
    const before = JSON.stringify(scene);
    const a = recordingCtx();
    const b = recordingCtx();
    renderScene(a.ctx, scene);
    renderScene(b.ctx, scene);
    expect(JSON.stringify(scene)).toBe(before);
    expect(JSON.stringify(a.ops)).toBe(JSON.stringify(b.ops));
  });
});
