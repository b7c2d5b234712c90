import { describe, expect, test } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { setMode } from "../../../src/model/mode";
import { addSegment } from "../../../src/model/knot-commands";
import {
  handleIdFromLabel,
  handleIds,
  handleKey,
  handleLabel,
  handlePosition,
  handleRole,
  segmentDataNames,
} from "../../../src/model/handles";
import { presetById } from "../../../src/model/presets";

describe("handles", () => {
  const seg = defaultState();

  test("segment mode: q0..q5 in tab order at p, p + v, p + a", () => {
    const ids = handleIds(seg);
    expect(ids.map((id) => handleLabel(seg, id))).toEqual(["q0", "q1", "q2", "q3", "q4", "q5"]);
    expect(ids.map((id) => handlePosition(seg, id))).toEqual([[0, 0], [1, 5], [3, -3], [4, 0], [5, 5], [1, 3]]);
    expect(ids.map(handleRole)).toEqual([
      "position p0", "velocity at p0", "acceleration at p0",
      "position p1", "velocity at p1", "acceleration at p1",
    ]);
  });

  test("piecewise mode: each knot's position, velocity, acceleration", () => {
    const pw = addSegment(seg);
    const ids = handleIds(pw);
    expect(ids).toHaveLength(9);
    expect(handleLabel(pw, ids[0])).toBe("knot 0 position");
    expect(handleLabel(pw, ids[4])).toBe("knot 1 velocity");
    expect(handleLabel(pw, ids[8])).toBe("knot 2 acceleration");
    expect(handleLabel(setMode(seg, "piecewise"), { knot: 1, kind: "a" })).toBe("knot 1 acceleration");
  });

  test("keys and labels", () => {
    expect(handleKey({ knot: 3, kind: "v" })).toBe("v3");
    expect(handleIdFromLabel("q0")).toEqual({ knot: 0, kind: "p" });
    expect(handleIdFromLabel("q2")).toEqual({ knot: 0, kind: "a" });
    expect(handleIdFromLabel("q4")).toEqual({ knot: 1, kind: "v" });
    expect(handleIdFromLabel("a12")).toEqual({ knot: 12, kind: "a" });
    for (const bad of ["q6", "x1", "p", "p01", "p-1", "P1", "p1.5", " p1", "v1234567"]) {
      expect(handleIdFromLabel(bad)).toBeNull();
    }
    for (const id of handleIds(addSegment(seg))) expect(handleIdFromLabel(handleKey(id))).toEqual(id);
  });
});

describe("segmentDataNames: the Hermite data named as the canvas names them", () => {
  test("one segment p0 … a1; a chain's segment 2 its knots' p2 … a3; figure 7's segment p1(t)'s path", () => {
    const seg = defaultState();
    expect(segmentDataNames(seg)).toEqual(["p0", "v0", "a0", "p1", "v1", "a1"]);
    const chain = { ...seg, mode: "piecewise" as const };
    expect(segmentDataNames(chain, 2)).toEqual(["p2", "v2", "a2", "p3", "v3", "a3"]);
    const fig7 = presetById("figure-7")!.state();
    expect(segmentDataNames(fig7)).toEqual(["p1(0)", "p1′(0)", "p1″(0)", "p1(1)", "p1′(1)", "p1″(1)"]);
    expect(segmentDataNames({ ...fig7, mode: "piecewise" }, 0)).toEqual(["p0", "v0", "a0", "p1", "v1", "a1"]);
  });
});
