import { describe, expect, test } from "vitest";
import { QuinticSpline } from "../../../src/core/index";
import { moveHandle, syncFigure7 } from "../../../src/model/commands";
import { handleAnchor, handleIds, handleKey, handleLabel, handlePosition, handleRole, sameHandle } from "../../../src/model/handles";
import { setMode } from "../../../src/model/mode";
import { PRESETS } from "../../../src/model/presets";
import type { AppState, HandleId } from "../../../src/model/state";

const figure7 = (): AppState => PRESETS.find((p) => p.id === "figure-7")!.state();

describe("figure 7: every control point's path has handles", () => {
  test("segment mode lists q0..q5, then p0(t)'s and p2(t)'s six handles each", () => {
    const s = figure7();
    const ids = handleIds(s);
    expect(ids).toHaveLength(18);
    expect(ids.slice(6).map((id) => handleLabel(s, id))).toEqual([
      "p0(0)", "p0′(0)", "p0″(0)", "p0(1)", "p0′(1)", "p0″(1)",
      "p2(0)", "p2′(0)", "p2″(0)", "p2(1)", "p2′(1)", "p2″(1)",
    ]);
    expect(new Set(ids.map(handleKey)).size).toBe(18);
    expect(handleRole({ knot: 1, kind: "v", path: 2 })).toBe("velocity of the parabola's control point p2 at t = 1");
    // Piecewise mode and states without figure 7 have only the curve's own handles.
    expect(handleIds(setMode(s, "piecewise"))).toHaveLength(6);
    expect(handleIds({ ...s, figure7: null })).toHaveLength(6);
  });

  test("path handles sit at p, p + v, p + a of their path's knots", () => {
    const s = figure7();
    for (const path of [0, 2] as const) {
      for (const knot of [0, 1]) {
        const k = s.figure7!.paths[path][knot];
        expect(handlePosition(s, { knot, kind: "p", path })).toEqual(k.p);
        expect(handlePosition(s, { knot, kind: "v", path })).toEqual([k.p[0] + k.v[0], k.p[1] + k.v[1]]);
        expect(handlePosition(s, { knot, kind: "a", path })).toEqual([k.p[0] + k.a[0], k.p[1] + k.a[1]]);
        expect(handleAnchor(s, { knot, kind: "a", path })).toEqual(k.p);
      }
    }
  });

  test("dragging a path handle edits only that path; its vectors travel with its position", () => {
    const s = figure7();
    const id: HandleId = { knot: 1, kind: "p", path: 2 };
    const before = s.figure7!.paths[2][1];
    const moved = moveHandle(s, id, [9, -1]);
    expect(moved.figure7!.paths[2][1].p).toEqual([9, -1]);
    expect(moved.figure7!.paths[2][1].v).toEqual(before.v);
    expect(handlePosition(moved, { knot: 1, kind: "v", path: 2 })).toEqual([9 + before.v[0], -1 + before.v[1]]);
    expect(moved.figure7!.paths[0]).toEqual(s.figure7!.paths[0]);
    expect(moved.knots).toBe(s.knots);
    // A velocity handle sets v = pos − p; the path's spline then has that derivative at t = 0.
    const v = moveHandle(s, { knot: 0, kind: "v", path: 0 }, [4, 4]);
    const p0 = v.figure7!.paths[0][0].p;
    const spline = new QuinticSpline(v.figure7!.paths[0]);
    const d = spline.derivative(0, 1);
    expect(d[0]).toBeCloseTo(4 - p0[0], 12);
    expect(d[1]).toBeCloseTo(4 - p0[1], 12);
    expect(sameHandle(id, { knot: 1, kind: "p" })).toBe(false);
  });

  test("syncFigure7 keeps p1(t)'s path equal to the segment, and is a no-op otherwise", () => {
    const s = figure7();
    expect(syncFigure7(s)).toBe(s);
    // The commands keep p1(t)'s path with the segment themselves (the element no longer syncs).
    const dragged = moveHandle(s, { knot: 0, kind: "p" }, [1, 1]);
    expect(dragged.figure7!.paths[1][0].p).toEqual([1, 1]);
    expect(dragged.figure7!.paths[1]).toEqual(dragged.knots);
    const stale = { ...dragged, figure7: s.figure7 };
    expect(stale.figure7!.paths[1][0].p).not.toEqual([1, 1]);
    const synced = syncFigure7(stale);
    expect(synced.figure7!.paths[1]).toEqual(stale.knots);
    expect(synced.figure7!.paths[0]).toBe(stale.figure7!.paths[0]);
    const pw = setMode(dragged, "piecewise");
    expect(syncFigure7(pw)).toBe(pw);
    const none = { ...dragged, figure7: null };
    expect(syncFigure7(none)).toBe(none);
  });
});
