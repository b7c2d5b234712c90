import { describe, expect, test } from "vitest";
import { sameEdits } from "../../../src/model/commit";
import { setCursor, setView } from "../../../src/model/commands";
import { moveHandle } from "../../../src/model/commands";
import { defaultState } from "../../../src/model/defaults";

describe("sameEdits: what an undo step is made of", () => {
  const s = defaultState();
  test("moving the t cursor or the view changes no edit", () => {
    expect(sameEdits(s, setCursor(s, 0.7))).toBe(true);
    expect(sameEdits(s, setView(setCursor(s, 0.3), { xmin: -50, xmax: 50, ymin: -40, ymax: 40 }))).toBe(true);
  });
  test("a moved handle, a toggle or an added field is an edit", () => {
    expect(sameEdits(s, moveHandle(s, { knot: 0, kind: "v" }, [3, 3]))).toBe(false);
    expect(sameEdits(s, { ...s, comb: !s.comb })).toBe(false);
    expect(sameEdits(s, { ...s, extra: 1 } as typeof s)).toBe(false);
  });
});
