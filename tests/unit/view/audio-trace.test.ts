import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { QuinticSpline } from "../../../src/core/index";
import { presetById } from "../../../src/model/presets";
import { BASIS_GAP, BASIS_RANGE, basisScore, curveScore, panOf, PITCH_HIGH, PITCH_LOW, pitchOf, STEP_RATE } from "../../../src/view/audio-trace";
import { runs } from "../runs";
import { knotsArb } from "../core/helpers";

const view = { xmin: -2, xmax: 2, ymin: -1, ymax: 3 };

describe("audio trace: pitch and pan", () => {
  it("pitch: 220 Hz at the view's bottom, 880 Hz at its top, 440 Hz halfway (equal steps, equal intervals), clamped outside", () => {
    expect(pitchOf(-1, -1, 3)).toBe(PITCH_LOW);
    expect(pitchOf(3, -1, 3)).toBeCloseTo(PITCH_HIGH, 10);
    expect(pitchOf(1, -1, 3)).toBeCloseTo(440, 10);
    expect(pitchOf(0, -1, 3)).toBeCloseTo(220 * Math.SQRT2, 10);
    expect(pitchOf(-50, -1, 3)).toBe(PITCH_LOW);
    expect(pitchOf(50, -1, 3)).toBeCloseTo(PITCH_HIGH, 10);
    expect(pitchOf(7, 2, 2)).toBeCloseTo(440, 10);
  });

  it("pan: −1 at the left edge, 1 at the right, 0 in the middle, clamped", () => {
    expect(panOf(-2, -2, 2)).toBe(-1);
    expect(panOf(2, -2, 2)).toBe(1);
    expect(panOf(0, -2, 2)).toBe(0);
    expect(panOf(1, -2, 2)).toBe(0.5);
    expect(panOf(9, -2, 2)).toBe(1);
  });

  it("pitch rises where y rises, and pan where x moves right (any view)", () => {
    fc.assert(
      fc.property(fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: -100, max: 100, noNaN: true }), fc.double({ min: 0.01, max: 100, noNaN: true }), (a, b, h) => {
        const lo = Math.min(a, b) - h, hi = Math.max(a, b) + h;
        // never the wrong way; strictly up once the step is more than rounding of the range
        if (a < b) expect(pitchOf(a, lo, hi)).toBeLessThanOrEqual(pitchOf(b, lo, hi));
        if (a < b) expect(panOf(a, lo, hi)).toBeLessThanOrEqual(panOf(b, lo, hi));
        if (b - a > 1e-12 * (hi - lo)) {
          expect(pitchOf(a, lo, hi)).toBeLessThan(pitchOf(b, lo, hi));
          expect(panOf(a, lo, hi)).toBeLessThan(panOf(b, lo, hi));
        }
        for (const v of [a, b]) {
          expect(pitchOf(v, lo, hi)).toBeGreaterThanOrEqual(PITCH_LOW);
          expect(pitchOf(v, lo, hi)).toBeLessThanOrEqual(PITCH_HIGH * (1 + 1e-15));
        }
      }),
      runs(200),
    );
  });
});

describe("audio trace: the curve's score", () => {
  it("t runs from start to end at a constant rate over the chosen time; each step's tone is c(t)'s", () => {
    const curve = new QuinticSpline(presetById("loop")!.state().knots);
    const score = curveScore(curve, view, 4);
    const steps = score.sweeps[0].steps;
    expect(score.seconds).toBe(4);
    expect(steps).toHaveLength(4 * STEP_RATE + 1);
    expect(steps[0]).toMatchObject({ time: 0, t: 0 });
    expect(steps[steps.length - 1]).toMatchObject({ time: 4, t: 1 });
    for (const s of steps) {
      expect(s.time).toBeCloseTo(4 * s.t, 12);
      const [x, y] = curve.point(s.t);
      expect(s.frequency).toBe(pitchOf(y, view.ymin, view.ymax));
      expect(s.pan).toBe(panOf(x, view.xmin, view.xmax));
      expect(s.below).toBe(y < 0);
    }
    expect(score.clicks).toEqual([0, 4]);
  });

  it("flags where y < 0 and where the curve leaves the view (the exercise 5 curve in a small view)", () => {
    const curve = new QuinticSpline(presetById("exercise-5")!.state().knots);
    const small = { xmin: 0.5, xmax: 1.5, ymin: -0.5, ymax: 1 };
    const steps = curveScore(curve, small, 2).sweeps[0].steps;
    for (const s of steps) {
      const [x, y] = curve.point(s.t);
      expect(s.outside).toBe(x < 0.5 || x > 1.5 || y < -0.5 || y > 1);
    }
    expect(steps.some((s) => s.outside)).toBe(true);
    expect(steps.some((s) => !s.outside)).toBe(true);
    // exercise 5 starts on the x axis, heading up and right, and never goes below it
    expect(steps.some((s) => s.below)).toBe(false);
    // the loop preset moved down by 1 runs below the axis at its ends
    const low = new QuinticSpline(presetById("loop")!.state().knots.map((k) => ({ ...k, p: [k.p[0], k.p[1] - 1] as const })));
    const lowSteps = curveScore(low, view, 2).sweeps[0].steps;
    expect(lowSteps[0].below).toBe(true);
    expect(lowSteps.find((s) => Math.abs(s.t - 0.5) < 1e-9)!.below).toBe(false);
  });

  it("a click at each knot of a chain, at its share of the time", () => {
    const curve = new QuinticSpline(presetById("figure-8")!.state().knots);
    expect(curveScore(curve, view, 8).clicks).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8]);
  });

  it("on random curves, the pitch goes up between two steps exactly when y does (within the view)", () => {
    fc.assert(
      fc.property(knotsArb(4), (ks) => {
        const curve = new QuinticSpline(ks);
        const b = curve.bounds();
        const v = { xmin: b.xmin - 1, xmax: b.xmax + 1, ymin: b.ymin - 1, ymax: b.ymax + 1 };
        const steps = curveScore(curve, v, 1).sweeps[0].steps;
        for (let k = 1; k < steps.length; k++) {
          const dy = curve.point(steps[k].t)[1] - curve.point(steps[k - 1].t)[1];
          const df = steps[k].frequency - steps[k - 1].frequency;
          if (dy > 0) expect(df).toBeGreaterThanOrEqual(0);
          if (dy < 0) expect(df).toBeLessThanOrEqual(0);
        }
      }),
      runs(40),
    );
  });
});

describe("audio trace: the basis functions' score", () => {
  it("each H_i a sweep of τ over [0, 1] with its own label, pitch following H_i over the plot's range, a gap between", () => {
    const score = basisScore([0, 5], 1.5);
    expect(score.sweeps.map((s) => s.label)).toEqual(["H0", "H5"]);
    expect(score.seconds).toBeCloseTo(2 * 1.5 + BASIS_GAP, 12);
    expect(score.clicks).toEqual([0, 1.5 + BASIS_GAP]);
    const [h0, h5] = score.sweeps.map((s) => s.steps);
    // H0 falls from 1 to 0, H5 rises from 0 to 1 (notes, figure 3)
    expect(h0[0].frequency).toBeCloseTo(pitchOf(1, ...BASIS_RANGE), 12);
    expect(h0[h0.length - 1].frequency).toBeCloseTo(pitchOf(0, ...BASIS_RANGE), 12);
    expect(h5[0].frequency).toBeCloseTo(pitchOf(0, ...BASIS_RANGE), 12);
    expect(h5[h5.length - 1].frequency).toBeCloseTo(pitchOf(1, ...BASIS_RANGE), 12);
    expect(h5[0].time).toBeCloseTo(1.5 + BASIS_GAP, 12);
    for (let k = 1; k < h5.length; k++) expect(h5[k].frequency).toBeGreaterThanOrEqual(h5[k - 1].frequency);
    expect(h0[0].pan).toBe(-1);
    expect(h0[h0.length - 1].pan).toBe(1);
  });

  it("H4 (v1's weight) is negative inside (0, 1): below the axis throughout", () => {
    const steps = basisScore([4], 1).sweeps[0].steps;
    expect(steps.slice(1, -1).every((s) => s.below)).toBe(true);
    expect(basisScore([], 1)).toEqual({ seconds: 0, sweeps: [], clicks: [] });
  });
});
