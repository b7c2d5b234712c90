import { describe, expect, it } from "vitest";
import { describeCurve, QuinticSpline } from "../../../src/core/index";
import { presetById } from "../../../src/model/presets";
import { decimalsFor, describeText, headingWords, namedPoints, spokenNumber } from "../../../src/view/describe-text";

const curveOf = (id: string) => new QuinticSpline(presetById(id)!.state().knots);

describe("describe-text: numbers and headings", () => {
  it("about three significant digits for the curve's size, the typeset minus, no −0", () => {
    expect(decimalsFor(5)).toBe(2);
    expect(decimalsFor(0.05)).toBe(4);
    expect(decimalsFor(500)).toBe(0);
    expect(spokenNumber(-0.0001, 2)).toBe("0");
    expect(spokenNumber(-1.25, 2)).toBe("−1.25");
    expect(spokenNumber(2, 2)).toBe("2");
  });

  it("eight directions by the nearest 45°, with the angle", () => {
    expect(headingWords([1, 0])).toBe("right (0°)");
    expect(headingWords([Math.SQRT1_2, Math.SQRT1_2])).toBe("up and to the right (45°)");
    expect(headingWords([0, -1])).toBe("down (−90°)");
    expect(headingWords([-1, 0.01])).toBe("left (179°)");
    expect(headingWords([Math.SQRT1_2, -Math.SQRT1_2])).toBe("down and to the right (−45°)");
  });
});

describe("describe-text: the known curves in words", () => {
  it("a straight segment says so, from p0 to p1, with its length √20 ≈ 4.47", () => {
    const t = describeText(describeCurve(curveOf("straight")), "segment");
    expect(t.summary).toBe("Straight line from (0, 0) to (4, 2), length 4.47.");
    expect(t.details[0]).toBe("Starts at p0 (0, 0) heading up and to the right (27°); ends at p1 (4, 2) arriving up and to the right (27°).");
    expect(t.details).toContain("No turning points in x: x only grows (left to right).");
    expect(t.details).toContain("Does not cross itself.");
  });

  it("a loop: its crossing on x = 0.5, the turning points in x and its top", () => {
    const t = describeText(describeCurve(curveOf("loop")), "segment");
    expect(t.summary).toMatch(/^Curve from \(0, 0\) to \(1, 0\), length 6\.87; 3 turning points, crosses itself at \(0\.5, 0\.51\)\.$/);
    // t(1 − t) = √(8/210) (see the core's test); the top: y(1/2) = 8·H1(1/2) − 8·H4(1/2) = 8·5/32 + 8·5/32 = 2.5
    expect(t.details).toContain("Turning points in x: rightmost at (1.28, 1.87), t = 0.266 and leftmost at (−0.28, 1.87), t = 0.734.");
    expect(t.details.find((s) => s.startsWith("Turning points in y"))).toBe("Turning points in y: top at (0.5, 2.5), t = 0.5.");
    expect(t.details.find((s) => s.startsWith("Crosses itself"))).toBe("Crosses itself at (0.5, 0.51), at t = 0.065 and t = 0.935: a loop.");
  });

  it("an S: one inflection at its centre (1.5, 1)", () => {
    const t = describeText(describeCurve(curveOf("s-curve")), "segment");
    expect(t.details).toContain("Inflections (the bend changes side): (1.5, 1), t = 0.5.");
    expect(t.details).toContain("No turning points in y: y only grows (upwards).");
  });

  it("a cusp is named with its place", () => {
    const t = describeText(describeCurve(curveOf("cusp")), "segment");
    expect(t.summary).toContain("1 cusp");
    expect(t.details.find((s) => s.startsWith("Cusps"))).toMatch(/^Cusps \(it stops and turns back\): \(1, [0-9.]+\), t = 0\.5\.$/);
  });

  it("a chain: knots for ends, closed, and one line per segment", () => {
    const t = describeText(describeCurve(curveOf("figure-8")), "piecewise");
    expect(t.summary).toMatch(/^Chain of 8 segments from \(0, 0\) to \(0, 0\), closed \(it ends where it starts\), length 12\.19; 6 turning points, crosses itself at \(0, 0\)\.$/);
    expect(t.details[0]).toMatch(/^Starts at knot 0 \(0, 0\) heading up and to the right \(45°\); ends at knot 8 \(0, 0\) arriving up and to the right \(45°\)\.$/);
    const segs = t.details.filter((s) => s.startsWith("Segment "));
    expect(segs).toHaveLength(8);
    // a turn at a knot belongs to the segment that starts there: x turns at knots 2 and 6, y at 1, 3, 5, 7
    expect(segs[1]).toMatch(/^Segment 2, knot 1 to knot 2: \(1\.41, 1\) to \(2, 0\), length 1\.28; turns 0 in x, 1 in y\.$/);
    expect(segs[2]).toMatch(/^Segment 3, knot 2 to knot 3: \(2, 0\) to \(1\.41, −1\), length 1\.28; turns 1 in x, 0 in y\.$/);
  });

  it("a single point", () => {
    const c = new QuinticSpline([{ t: 0, p: [1, 2], v: [0, 0], a: [0, 0] }, { t: 1, p: [1, 2], v: [0, 0], a: [0, 0] }]);
    expect(describeText(describeCurve(c), "segment").summary).toBe("The curve is a single point at (1, 2).");
  });
});

describe("describe-text: named points", () => {
  it("sorted by t, the names at one t joined, knots as the canvas names them", () => {
    const d = describeCurve(curveOf("loop"));
    const pts = namedPoints(d, [0, 1], "segment");
    expect(pts[0]).toEqual({ t: 0, name: "start, p0, lowest point" });
    expect(pts[pts.length - 1].name).toBe("end, p1");
    const times = pts.map((p) => p.t);
    expect([...times].sort((a, b) => a - b)).toEqual(times);
    expect(pts.find((p) => p.name.includes("highest point"))!.t).toBeCloseTo(0.5, 12);
    expect(pts.filter((p) => p.name.includes("crossing"))).toHaveLength(2);
    const chain = namedPoints(describeCurve(curveOf("figure-8")), [0, 1, 2, 3, 4, 5, 6, 7, 8], "piecewise");
    expect(chain.find((p) => p.t === 4)!.name).toMatch(/^knot 4, .*crossing/);
  });
});
