import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import {
  beginMark,
  canRedo,
  canUndo,
  cancelMark,
  commitMark,
  createHistory,
  History,
  push,
  redo,
  replace,
  undo,
} from "../../../src/model/history";
import { PROPERTY_TIMEOUT, deepFreeze } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

describe("History", () => {
  test("push, undo, redo", () => {
    let h = createHistory("a");
    expect(canUndo(h)).toBe(false);
    h = push(push(h, "b"), "c");
    expect(h.present).toBe("c");
    h = undo(h);
    expect(h.present).toBe("b");
    expect(canRedo(h)).toBe(true);
    h = undo(h);
    expect(h.present).toBe("a");
    expect(canUndo(h)).toBe(false);
    expect(undo(h)).toEqual(h);
    h = redo(redo(h));
    expect(h.present).toBe("c");
    expect(canRedo(h)).toBe(false);
    expect(redo(h)).toBe(h);
  });

  test("a push after undo clears redo; pushing the present is a no-op", () => {
    let h = push(push(createHistory(1), 2), 3);
    h = push(undo(h), 4);
    expect(h.present).toBe(4);
    expect(canRedo(h)).toBe(false);
    expect(push(h, 4)).toBe(h);
    expect(undo(h).present).toBe(2);
  });

  test("the limit drops the oldest entries", () => {
    let h = createHistory(0, 3);
    for (let i = 1; i <= 10; i++) h = push(h, i);
    expect(h.past).toEqual([7, 8, 9]);
    h = undo(undo(undo(h)));
    expect(h.present).toBe(7);
    expect(canUndo(h)).toBe(false);
    h = redo(redo(redo(h)));
    expect(h.present).toBe(10);
    expect(createHistory(0).limit).toBe(1000);
  });

  test("a drag is one entry: begin, replace many times, commit", () => {
    let h = push(createHistory("start"), "before");
    h = beginMark(h);
    for (const s of ["d1", "d2", "d3"]) h = replace(h, s);
    expect(h.present).toBe("d3");
    expect(h.past).toEqual(["start"]);
    h = commitMark(h);
    expect(h.mark).toBeNull();
    expect(h.past).toEqual(["start", "before"]);
    expect(undo(h).present).toBe("before");
    expect(undo(undo(h)).present).toBe("start");
  });

  test("cancel restores the state at drag start without an entry", () => {
    let h = beginMark(push(createHistory("a"), "b"));
    h = replace(replace(h, "x"), "y");
    h = cancelMark(h);
    expect(h.present).toBe("b");
    expect(h.past).toEqual(["a"]);
    expect(h.mark).toBeNull();
    expect(cancelMark(h)).toBe(h);
  });

  test("a drag that changed nothing adds no entry; a second begin keeps the first start", () => {
    let h = commitMark(beginMark(createHistory("a")));
    expect(h.past).toEqual([]);
    h = beginMark(h);
    h = replace(h, "b");
    h = beginMark(h);
    expect(h.mark).toBe("a");
    expect(commitMark(createHistory("z"))).toEqual(createHistory("z"));
  });

  test("undo during a drag reverts the drag, and redo brings it back", () => {
    let h = beginMark(push(createHistory("a"), "b"));
    h = replace(h, "dragging");
    expect(canUndo(h)).toBe(true);
    expect(canRedo(h)).toBe(false);
    h = undo(h);
    expect(h.present).toBe("b");
    expect(h.mark).toBeNull();
    expect(redo(h).present).toBe("dragging");
  });

  test("push during a drag only replaces the present", () => {
    const h = push(beginMark(createHistory("a")), "b");
    expect(h.past).toEqual([]);
    expect(commitMark(h).past).toEqual(["a"]);
  });

  test("never mutates, and n undos then n redos return to the same present", () => {
    fc.assert(
      fc.property(fc.array(fc.integer(), { minLength: 1, maxLength: 30 }), fc.nat(40), (states, n) => {
        let h = deepFreeze(createHistory(-1, 50));
        for (const s of states) h = deepFreeze(push(h, s));
        const top = h.present;
        let k = 0;
        while (k < n && canUndo(h)) { h = deepFreeze(undo(h)); k++; }
        for (let i = 0; i < k; i++) h = deepFreeze(redo(h));
        expect(h.present).toBe(top);
      }),
    );
  });
});

describe("History class", () => {
  test("wraps the same rules with methods", () => {
    const h = new History("a", 5);
    expect(h.canUndo).toBe(false);
    expect(h.undo()).toBeNull();
    h.push("b");
    h.push("c");
    expect(h.present).toBe("c");
    expect(h.undo()).toBe("b");
    expect(h.canRedo).toBe(true);
    expect(h.redo()).toBe("c");
    expect(h.redo()).toBeNull();
    h.beginMark();
    h.replace("d1");
    h.replace("d2");
    expect(h.cancelMark()).toBe("c");
    expect(h.cancelMark()).toBeNull();
    h.beginMark();
    h.replace("d");
    h.commitMark();
    expect(h.value.past).toEqual(["a", "b", "c"]);
    expect(h.undo()).toBe("c");
    h.reset("z");
    expect(h.canUndo).toBe(false);
    expect(h.canRedo).toBe(false);
    expect(h.present).toBe("z");
    expect(h.value.limit).toBe(5);
  });
});
