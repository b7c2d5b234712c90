import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { IDLE, draggedHandle, step, type DragState } from "../../../src/input/drag-machine";
import type { Effect, InputEvent, PointerKind } from "../../../src/input/events";
import type { Vec2 } from "../../../src/input/types";
import type { HandleId } from "../../../src/model/state";

const P0: HandleId = { knot: 0, kind: "p" };

function run(events: InputEvent[], from: DragState = IDLE): { state: DragState; effects: Effect[] } {
  let state = from;
  const effects: Effect[] = [];
  for (const ev of events) {
    const r = step(state, ev);
    state = r.state;
    effects.push(...r.effects);
  }
  return { state, effects };
}

const down = (
  pos: Vec2,
  hit: HandleId | null = null,
  handleScreen: Vec2 | null = null,
  pointerId = 1,
  pointerType: PointerKind = "mouse",
  button = 0,
): InputEvent => ({ type: "down", pointerId, pos, button, pointerType, hit, handleScreen });
const move = (pos: Vec2, pointerId = 1): InputEvent => ({ type: "move", pointerId, pos });
const up = (pos: Vec2, pointerId = 1): InputEvent => ({ type: "up", pointerId, pos });

const ofType = <T extends Effect["type"]>(effects: Effect[], type: T) =>
  effects.filter((e): e is Extract<Effect, { type: T }> => e.type === type);
const lastDrag = (effects: Effect[]) => ofType(effects, "drag").at(-1)?.handleScreen;

describe("click vs drag", () => {
  it("a press without movement is a click and captures/releases the pointer", () => {
    const { state, effects } = run([down([10, 10], P0, [10, 10]), up([10, 10])]);
    expect(state).toEqual(IDLE);
    expect(effects).toEqual([
      { type: "capture", pointerId: 1 },
      { type: "cursor", cursor: "grabbing" },
      { type: "click", pos: [10, 10], hit: P0 },
      { type: "release", pointerId: 1 },
      { type: "cursor", cursor: "grab" },
    ]);
  });

  it("moving up to the mouse threshold (3 px) is still a click", () => {
    const { effects } = run([down([0, 0], P0, [0, 0]), move([3, 0]), move([0, -3]), up([2, 2])]);
    expect(ofType(effects, "click")).toHaveLength(1);
    expect(ofType(effects, "drag-start")).toHaveLength(0);
  });

  it("exceeding the threshold starts a drag, and the drag includes the full delta", () => {
    const { effects } = run([down([0, 0], P0, [0, 0]), move([3.1, 0])]);
    expect(ofType(effects, "drag-start")).toEqual([{ type: "drag-start", id: P0 }]);
    expect(lastDrag(effects)).toEqual([3.1, 0]);
  });

  it("touch has a 6 px threshold", () => {
    const t = (p: Vec2): InputEvent => down(p, P0, p, 1, "touch");
    expect(ofType(run([t([0, 0]), move([6, 0]), up([6, 0])]).effects, "click")).toHaveLength(1);
    expect(ofType(run([t([0, 0]), move([4, 4.5]), up([4, 4.5])]).effects, "drag-start")).toHaveLength(1);
  });

  it("a click on empty space reports a null hit", () => {
    const { effects } = run([down([5, 5]), up([5, 5])]);
    expect(ofType(effects, "click")).toEqual([{ type: "click", pos: [5, 5], hit: null }]);
    expect(ofType(effects, "pan")).toHaveLength(0);
  });

  it("ignores non-primary buttons", () => {
    const { state, effects } = run([down([0, 0], P0, [0, 0], 1, "mouse", 2), move([50, 50]), up([50, 50])]);
    expect(state).toEqual(IDLE);
    expect(effects).toEqual([]);
  });
});

describe("handle drag", () => {
  it("keeps the pickup offset", () => {
    const { effects } = run([down([110, 95], P0, [100, 100]), move([150, 145])]);
    expect(lastDrag(effects)).toEqual([140, 150]);
  });

  it("does not drift over many small moves", () => {
    const events: InputEvent[] = [down([110, 95], P0, [100, 100])];
    let x = 110;
    let y = 95;
    for (let i = 0; i < 1000; i++) {
      x += 0.1;
      y -= 0.07;
      events.push(move([x, y]));
    }
    const { effects } = run(events);
    const h = lastDrag(effects)!;
    expect(h[0]).toBeCloseTo(100 + (x - 110), 9);
    expect(h[1]).toBeCloseTo(100 + (y - 95), 9);
  });

  it("ends with drag-end at the release point", () => {
    const { state, effects } = run([down([0, 0], P0, [0, 0]), move([10, 0]), up([12, 1])]);
    expect(state).toEqual(IDLE);
    expect(effects.slice(-4)).toEqual([
      { type: "drag", id: P0, handleScreen: [12, 1] },
      { type: "drag-end", id: P0 },
      { type: "release", pointerId: 1 },
      { type: "cursor", cursor: "grab" },
    ]);
  });

  it("reports the dragged handle while dragging", () => {
    const r = run([down([0, 0], P0, [0, 0]), move([10, 0])]);
    expect(draggedHandle(r.state)).toBe(P0);
    expect(draggedHandle(IDLE)).toBeNull();
  });

  it("falls back to the pointer position when handleScreen is missing", () => {
    const { effects } = run([down([5, 5], P0, null), move([15, 5])]);
    expect(lastDrag(effects)).toEqual([15, 5]);
  });

  it("Escape cancels the drag and returns to idle", () => {
    const { state, effects } = run([down([0, 0], P0, [0, 0]), move([10, 0]), { type: "escape" }]);
    expect(state).toEqual(IDLE);
    expect(ofType(effects, "drag-cancel")).toEqual([{ type: "drag-cancel", id: P0 }]);
    expect(ofType(effects, "release")).toEqual([{ type: "release", pointerId: 1 }]);
    // The still-pressed pointer no longer drags, and its release is not a click or drag-end.
    const after = run([move([30, 0]), up([30, 0])], state);
    expect(after.effects).toEqual([]);
  });

  it("pointercancel cancels the drag", () => {
    const { state, effects } = run([down([0, 0], P0, [0, 0]), move([10, 0]), { type: "cancel", pointerId: 1 }]);
    expect(state).toEqual(IDLE);
    expect(ofType(effects, "drag-cancel")).toHaveLength(1);
    expect(ofType(effects, "drag-end")).toHaveLength(0);
  });

  it("pointercancel while pointing gives no click", () => {
    const { state, effects } = run([down([0, 0], P0, [0, 0]), { type: "cancel", pointerId: 1 }]);
    expect(state).toEqual(IDLE);
    expect(ofType(effects, "click")).toHaveLength(0);
  });

  it("ignores a second pointer during a handle drag", () => {
    const t = (pos: Vec2, id: number, hit: HandleId | null = null): InputEvent => down(pos, hit, hit ? pos : null, id, "touch");
    const before = run([t([0, 0], 1, P0), move([20, 0], 1)]);
    const during = run(
      [t([200, 200], 2), move([250, 250], 2), up([250, 250], 2), { type: "cancel", pointerId: 2 }],
      before.state,
    );
    expect(during.effects).toEqual([]);
    expect(during.state).toEqual(before.state);
    const rest = run([move([30, 0], 1), up([30, 0], 1)], during.state);
    expect(lastDrag(rest.effects)).toEqual([30, 0]);
    expect(ofType(rest.effects, "drag-end")).toHaveLength(1);
  });

  it("ignores hover events during a drag", () => {
    const before = run([down([0, 0], P0, [0, 0]), move([20, 0])]);
    expect(step(before.state, { type: "hover", pos: [5, 5], hit: null }).effects).toEqual([]);
  });

  it("property: the final position is pickup + (last pos − down pos)", () => {
    const vec = fc.tuple(fc.double({ min: -1e4, max: 1e4, noNaN: true }), fc.double({ min: -1e4, max: 1e4, noNaN: true }));
    fc.assert(
      fc.property(vec, vec, fc.array(vec, { minLength: 1, maxLength: 60 }), (handle, start, moves) => {
        const { effects } = run([down(start, P0, handle), ...moves.map((m) => move(m))]);
        const last = moves[moves.length - 1];
        const drags = ofType(effects, "drag");
        if (drags.length === 0) {
          // Never left the click radius.
          expect(moves.every((m) => Math.hypot(m[0] - start[0], m[1] - start[1]) <= 3)).toBe(true);
          return;
        }
        const h = drags[drags.length - 1].handleScreen;
        // Once dragging, an unchanged final position emits nothing; the last drag is then at `last` anyway.
        expect(h[0]).toBeCloseTo(handle[0] + (last[0] - start[0]), 6);
        expect(h[1]).toBeCloseTo(handle[1] + (last[1] - start[1]), 6);
      }),
    );
  });
});

describe("panning", () => {
  it("starts past the threshold on empty space and pans by the total delta", () => {
    const moves: Vec2[] = [[1, 1], [5, 2], [9, -3], [20, 7], [20, 7], [-4, 30]];
    const { state, effects } = run([down([0, 0]), ...moves.map((m) => move(m)), up([-6, 31])]);
    expect(state).toEqual(IDLE);
    const pans = ofType(effects, "pan");
    const dx = pans.reduce((s, p) => s + p.dx, 0);
    const dy = pans.reduce((s, p) => s + p.dy, 0);
    expect(dx).toBeCloseTo(-6, 12);
    expect(dy).toBeCloseTo(31, 12);
    expect(ofType(effects, "cursor")).toEqual([
      { type: "cursor", cursor: "move" },
      { type: "cursor", cursor: "default" },
    ]);
    expect(ofType(effects, "click")).toHaveLength(0);
  });

  it("property: pan effects sum to the total pointer delta", () => {
    const vec = fc.tuple(fc.integer({ min: -500, max: 500 }), fc.integer({ min: -500, max: 500 }));
    fc.assert(
      fc.property(fc.array(vec, { minLength: 1, maxLength: 40 }), (pts) => {
        const { effects } = run([down([0, 0]), ...pts.map((p) => move(p))]);
        const pans = ofType(effects, "pan");
        if (pans.length === 0) return;
        const last = pts[pts.length - 1];
        expect(pans.reduce((s, p) => s + p.dx, 0)).toBe(last[0]);
        expect(pans.reduce((s, p) => s + p.dy, 0)).toBe(last[1]);
      }),
    );
  });

  it("Escape and pointercancel end a pan", () => {
    const panning = run([down([0, 0]), move([10, 10])]).state;
    expect(panning.kind).toBe("panning");
    expect(run([{ type: "escape" }], panning).state).toEqual(IDLE);
    expect(run([{ type: "cancel", pointerId: 1 }], panning).state).toEqual(IDLE);
  });
});

describe("pinch", () => {
  const t = (pos: Vec2, id: number): InputEvent => down(pos, null, null, id, "touch");

  it("two touches on empty space pinch by the distance ratio about the midpoint", () => {
    const { state, effects } = run([t([100, 100], 1), t([200, 100], 2), move([250, 100], 2)]);
    expect(state.kind).toBe("pinching");
    expect(ofType(effects, "capture").map((c) => c.pointerId)).toEqual([1, 2]);
    const [pinch] = ofType(effects, "pinch");
    expect(pinch.factor).toBeCloseTo(150 / 100, 12);
    expect(pinch.center).toEqual([175, 100]);
    expect(ofType(effects, "pan")).toEqual([{ type: "pan", dx: 25, dy: 0 }]);
  });

  it("factors multiply to the total distance ratio", () => {
    const { effects } = run([
      t([0, 0], 1),
      t([100, 0], 2),
      move([0, 10], 1),
      move([150, 40], 2),
      move([-20, 0], 1),
      move([60, 80], 2),
    ]);
    const product = ofType(effects, "pinch").reduce((s, p) => s * p.factor, 1);
    expect(product).toBeCloseTo(Math.hypot(80, 80) / 100, 12);
  });

  it("one finger on empty space never pans (the page scrolls); a pinch from it, less one finger, pans", () => {
    const one = run([t([0, 0], 1), move([20, 0], 1), move([40, 30], 1)]);
    expect(one.state.kind).toBe("pointing");
    expect(ofType(one.effects, "pan")).toEqual([]);
    const r = run([t([100, 0], 2), up([100, 0], 2)], one.state);
    expect(r.state).toMatchObject({ kind: "panning", pointerId: 1, last: [40, 30] });
    const after = run([move([50, 35], 1), up([50, 35], 1)], r.state);
    expect(ofType(after.effects, "pan")).toEqual([{ type: "pan", dx: 10, dy: 5 }]);
    expect(after.state).toEqual(IDLE);
  });

  it("does not start from a mouse or a handle press", () => {
    const mouse = run([down([0, 0], null, null, 1, "mouse"), t([50, 0], 2)]);
    expect(mouse.state.kind).toBe("pointing");
    const handle = run([down([0, 0], P0, [0, 0], 1, "touch"), t([50, 0], 2)]);
    expect(handle.state.kind).toBe("pointing");
    expect(ofType(handle.effects, "capture")).toHaveLength(1);
  });

  it("skips degenerate (coincident) fingers without dividing by zero", () => {
    const { effects } = run([t([10, 10], 1), t([10, 10], 2), move([20, 10], 2)]);
    expect(ofType(effects, "pinch")).toHaveLength(0);
    expect(effects.every((e) => e.type !== "pinch" || Number.isFinite(e.factor))).toBe(true);
  });

  it("Escape ends a pinch and releases both pointers", () => {
    const r = run([t([0, 0], 1), t([100, 0], 2), { type: "escape" }]);
    expect(r.state).toEqual(IDLE);
    expect(ofType(r.effects, "release").map((e) => e.pointerId)).toEqual([1, 2]);
  });
});

describe("hover", () => {
  it("sets the cursor in idle", () => {
    expect(step(IDLE, { type: "hover", pos: [0, 0], hit: P0 }).effects).toEqual([{ type: "cursor", cursor: "grab" }]);
    expect(step(IDLE, { type: "hover", pos: [0, 0], hit: null }).effects).toEqual([
      { type: "cursor", cursor: "default" },
    ]);
  });

  it("leaves idle unchanged for stray moves and ups", () => {
    expect(run([move([1, 1]), up([1, 1]), { type: "cancel", pointerId: 1 }, { type: "escape" }])).toEqual({
      state: IDLE,
      effects: [],
    });
  });
});

describe("dragging the t cursor's marker", () => {
  const onCursor = (pos: Vec2, pointerType: PointerKind = "mouse"): InputEvent => ({ type: "down", pointerId: 1, pos, button: 0, pointerType, hit: null, handleScreen: null, cursor: true });

  it("a press on the marker that moves scrubs t (mouse and touch alike), never pans; the release ends it", () => {
    for (const kind of ["mouse", "touch", "pen"] as const) {
      const r = run([onCursor([10, 10], kind), move([30, 10]), move([40, 12]), up([40, 12])]);
      expect(r.state).toEqual(IDLE);
      expect(r.effects.map((e) => e.type).filter((t) => t.startsWith("scrub") || t === "pan")).toEqual(["scrub-start", "scrub", "scrub", "scrub-end"]);
      expect(ofType(r.effects, "scrub").map((e) => e.pos)).toEqual([[30, 10], [40, 12]]);
    }
  });

  it("within the click distance it is a click, not a scrub; Escape during a scrub cancels it", () => {
    expect(ofType(run([onCursor([10, 10]), move([11, 11]), up([11, 11])]).effects, "scrub-start")).toEqual([]);
    const r = run([onCursor([10, 10]), move([30, 10]), { type: "escape" }, move([50, 10])]);
    expect(r.state).toEqual(IDLE);
    expect(r.effects.map((e) => e.type).filter((t) => t.startsWith("scrub"))).toEqual(["scrub-start", "scrub", "scrub-cancel"]);
  });

  it("the marker over an obstacle is the marker's: the press scrubs, the obstacle stays", () => {
    const r = run([{ ...onCursor([10, 10]), obstacle: 0 } as InputEvent, move([30, 10]), up([30, 10])]);
    expect(ofType(r.effects, "scrub-start")).toHaveLength(1);
    expect(r.effects.some((e) => e.type.startsWith("obstacle"))).toBe(false);
  });

  it("a handle hit wins over the cursor flag; hovering the marker shows the grab cursor", () => {
    const r = run([{ ...onCursor([10, 10]), hit: P0, handleScreen: [10, 10] } as InputEvent, move([30, 10]), up([30, 10])]);
    expect(ofType(r.effects, "drag-start")).toHaveLength(1);
    expect(ofType(r.effects, "scrub-start")).toHaveLength(0);
    expect(step(IDLE, { type: "hover", pos: [0, 0], hit: null, cursor: true }).effects).toEqual([{ type: "cursor", cursor: "grab" }]);
  });
});
