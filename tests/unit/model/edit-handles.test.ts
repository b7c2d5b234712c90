import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { moveHandle, setHandlePosition, setKnotValue } from "../../../src/model/edit-handles";
import { handleIds, handlePosition } from "../../../src/model/handles";
import { parseState } from "../../../src/model/parse-state";
import type { HandleId } from "../../../src/model/state";
import { PROPERTY_TIMEOUT, deepFreeze, expectClose, stateArb, vec2Arb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

describe("moveHandle", () => {
  test("a position handle carries its vector handles", () => {
    const s = deepFreeze(defaultState());
    const m = moveHandle(s, { knot: 0, kind: "p" }, [1, 1]);
    expect(m.knots[0]).toEqual({ t: 0, p: [1, 1], v: [1, 5], a: [3, -3] });
    expect(handlePosition(m, { knot: 0, kind: "v" })).toEqual([2, 6]);
    expect(handlePosition(m, { knot: 0, kind: "a" })).toEqual([4, -2]);
    expect(m.knots[1]).toBe(s.knots[1]);
  });

  test("a vector handle changes only its vector", () => {
    const s = deepFreeze(defaultState());
    const v = moveHandle(s, { knot: 1, kind: "v" }, [6, 1]);
    expect(v.knots[1]).toEqual({ t: 1, p: [4, 0], v: [2, 1], a: [-3, 3] });
    const a = moveHandle(s, { knot: 0, kind: "a" }, [0, -1]);
    expect(a.knots[0]).toEqual({ t: 0, p: [0, 0], v: [1, 5], a: [0, -1] });
  });

  test("the moved handle ends up at the pointer, others stay, input unchanged", () => {
    fc.assert(
      fc.property(stateArb, fc.nat(), vec2Arb, (s0, pick, pos) => {
        const before = JSON.stringify(s0);
        const s = deepFreeze(s0);
        const ids = handleIds(s);
        const id = ids[pick % ids.length];
        const m = moveHandle(s, id, pos);
        expect(JSON.stringify(s)).toBe(before);
        expectClose(handlePosition(m, id), pos, 1e-12);
        for (const other of ids) {
          if (other.knot === id.knot && other.kind === id.kind) continue;
          const carried = other.knot === id.knot && id.kind === "p";
          if (!carried) expect(handlePosition(m, other)).toEqual(handlePosition(s, other));
        }
        expect(parseState(m).ok).toBe(true);
      }),
    );
  });

  test("an unknown knot leaves the state as it is", () => {
    const s = defaultState();
    expect(moveHandle(s, { knot: 5, kind: "p" }, [1, 1])).toBe(s);
    expect(setKnotValue(s, -1, "v", [1, 1])).toBe(s);
    expect(setKnotValue(s, 0.5, "v", [1, 1])).toBe(s);
  });

  test("setHandlePosition follows the same rules", () => {
    const s = defaultState();
    const id: HandleId = { knot: 0, kind: "v" };
    expect(setHandlePosition(s, id, [2, 2])).toEqual(moveHandle(s, id, [2, 2]));
  });
});

describe("setKnotValue", () => {
  test("sets one vector and clamps to the coordinate bound", () => {
    const s = deepFreeze(defaultState());
    expect(setKnotValue(s, 1, "a", [7, 8]).knots[1].a).toEqual([7, 8]);
    expect(setKnotValue(s, 1, "p", [1e20, -1e20]).knots[1].p).toEqual([1e9, -1e9]);
    expect(setKnotValue(s, 1, "v", [NaN, 2]).knots[1].v).toEqual([1, 2]);
    expect(Object.is(setKnotValue(s, 0, "p", [-0, 0]).knots[0].p[0], -0)).toBe(false);
  });

  test("the septic's jerk j: set on one knot (absent counts as [0, 0], so a NaN coordinate keeps 0), the rest untouched", () => {
    const s = deepFreeze(defaultState());
    const j = setKnotValue(s, 1, "j", [4, NaN]);
    expect(j.knots[1].j).toEqual([4, 0]);
    expect(j.knots[1].a).toBe(s.knots[1].a);
    expect(j.knots[0]).toBe(s.knots[0]);
    expect(setKnotValue(j, 1, "j", [1e20, 1]).knots[1].j).toEqual([1e9, 1]);
  });
});
