import { describe, expect, it } from "vitest";
import { keyMove, keyStep, keyStepSize, snapToStep } from "../../../src/input/keyboard";

const none = { shift: false, alt: false };
const shift = { shift: true, alt: false };
const alt = { shift: false, alt: true };

describe("keyStepSize", () => {
  it("is 1/100 of the view rounded to 1, 2 or 5 × 10^k", () => {
    expect(keyStepSize(none, 10)).toBe(0.1);
    expect(keyStepSize(none, 1)).toBe(0.01);
    expect(keyStepSize(none, 1000)).toBe(10);
    expect(keyStepSize(none, 20)).toBe(0.2);
    expect(keyStepSize(none, 13)).toBe(0.1);
    expect(keyStepSize(none, 16)).toBe(0.2);
    expect(keyStepSize(none, 40)).toBe(0.5);
    expect(keyStepSize(none, 80)).toBe(1);
    expect(keyStepSize(none, 6e-4)).toBe(5e-6);
  });

  it("scales by 10 with Shift and by 1/10 with Alt", () => {
    expect(keyStepSize(shift, 10)).toBe(1);
    expect(keyStepSize(alt, 10)).toBe(0.01);
    expect(keyStepSize(alt, 20)).toBe(0.02);
    expect(keyStepSize({ shift: true, alt: true }, 10)).toBe(0.1);
  });

  it("always yields 1, 2 or 5 × 10^k within a factor √5 of span/100", () => {
    for (let e = -6; e <= 6; e += 0.037) {
      const span = 10 ** e;
      const s = keyStepSize(none, span);
      const m = Number(s.toExponential(14).split("e")[0]);
      expect([1, 2, 5]).toContain(m);
      const r = s / (span / 100);
      expect(r).toBeGreaterThan(1 / Math.sqrt(5));
      expect(r).toBeLessThan(Math.sqrt(5));
    }
  });

  it("treats a bad span as 1", () => {
    expect(keyStepSize(none, 0)).toBe(0.01);
    expect(keyStepSize(none, NaN)).toBe(0.01);
  });
});

describe("keyStep", () => {
  it("maps arrows to world deltas with +y up", () => {
    expect(keyStep("ArrowUp", none, 10)).toEqual([0, 0.1]);
    expect(keyStep("ArrowDown", none, 10)).toEqual([0, -0.1]);
    expect(keyStep("ArrowLeft", shift, 10)).toEqual([-1, 0]);
    expect(keyStep("ArrowRight", alt, 10)).toEqual([0.01, 0]);
  });

  it("returns null for other keys", () => {
    expect(keyStep("a", none, 10)).toBeNull();
    expect(keyStep("Enter", none, 10)).toBeNull();
  });
});

describe("snapToStep", () => {
  it("rounds to multiples without binary noise", () => {
    expect(snapToStep(0.30000000000000004, 0.1)).toBe(0.3);
    expect(snapToStep(0.37, 0.1)).toBe(0.4);
    expect(snapToStep(-0.04, 0.1)).toBe(0);
    expect(Object.is(snapToStep(-0.04, 0.1), -0)).toBe(false);
    expect(snapToStep(1.26, 0.05)).toBe(1.25);
    expect(snapToStep(7, 0)).toBe(7);
  });
});

describe("keyMove", () => {
  it("moves the arrow's axis and snaps it to the step", () => {
    expect(keyMove([0.37, 0.123], "ArrowRight", none, 10)).toEqual([0.5, 0.123]);
    expect(keyMove([0.37, 0.123], "ArrowLeft", none, 10)).toEqual([0.3, 0.123]);
    expect(keyMove([0.2, 0.1], "ArrowUp", none, 10)).toEqual([0.2, 0.2]);
    let p: readonly [number, number] = [0, 0];
    for (let i = 0; i < 7; i++) p = keyMove(p, "ArrowUp", none, 10)!;
    expect(p).toEqual([0, 0.7]);
    expect(keyMove([0, 0], "x", none, 10)).toBeNull();
  });
});
