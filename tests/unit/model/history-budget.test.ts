import { describe, expect, test } from "vitest";
import { History, createHistory, push, trimToBudget, type HistoryBudget } from "../../../src/model/history";
import { defaultState } from "../../../src/model/defaults";
import { moveHandle } from "../../../src/model/commands";
import { HISTORY_KNOT_BUDGET, stateWeight } from "../../../src/model/state-weight";
import type { AppState } from "../../../src/model/state";

/** A state whose chain has n fresh knots (nothing shared with any other state). */
function chain(n: number, shift = 0): AppState {
  const knots = Array.from({ length: n }, (_, i) => ({ t: i, p: [i + shift, 0] as [number, number], v: [1, 0] as [number, number], a: [0, 0] as [number, number] }));
  return { ...defaultState(), mode: "piecewise", knots };
}

describe("the undo history's memory budget", () => {
  const arrays: HistoryBudget<number[]> = { weigh: (a) => a.length, max: 10 };

  test("drops the oldest entries until the whole history fits, keeping the present", () => {
    let h = createHistory<number[]>([0, 0, 0]);
    for (let i = 1; i <= 5; i++) h = push(h, [i, i, i]);
    const t = trimToBudget(h, arrays);
    expect(t.present).toEqual([5, 5, 5]);
    expect(t.past).toEqual([[3, 3, 3], [4, 4, 4]]);
    expect(trimToBudget(t, arrays)).toBe(t);
  });

  test("a history within budget is returned as it is", () => {
    const h = push(createHistory<number[]>([1]), [2]);
    expect(trimToBudget(h, arrays)).toBe(h);
  });

  test("1000 setStates of a 1000-knot chain keep at most the budget's knots, and undo still works", () => {
    const h = new History<AppState>(chain(1000), 1000, { weigh: stateWeight, max: HISTORY_KNOT_BUDGET });
    for (let i = 1; i <= 1000; i++) h.push(chain(1000, i));
    const v = h.value;
    const held = [...v.past, v.present].reduce((n, s) => n + s.knots.length, 0);
    expect(held).toBeLessThanOrEqual(HISTORY_KNOT_BUDGET * 1.2);
    expect(v.past.length).toBeGreaterThan(50);
    expect(h.undo()!.knots[0].p[0]).toBe(999);
  });

  test("a drag's steps share all knots but one, so a long chain keeps many of them", () => {
    let s = chain(1000);
    const h = new History<AppState>(s, 1000, { weigh: stateWeight, max: HISTORY_KNOT_BUDGET });
    for (let i = 0; i < 500; i++) {
      s = moveHandle(s, { knot: i % 1000, kind: "p" }, [i, 1]);
      h.push(s);
    }
    expect(h.value.past.length).toBe(500);
  });
});
