// The motion-and-exercises state fields: parsing, defaults and commands.
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test, vi } from "vitest";
import { QuinticSpline, interpolateSixPoints, type Vec2 } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import {
  addObstacle,
  clearSixPoints,
  figure7Splines,
  loadSixPoints,
  moveObstacle,
  removeObstacle,
  resizeObstacle,
  scaledData,
  setComb,
  setFigure7,
  setFigure7Value,
  setInterval,
  setLimits,
  setPlay,
  setSixPoints,
  setTimeInterval,
  shortestAccelerationCommand,
} from "../../../src/model/commands";
import { setMode } from "../../../src/model/mode";
import { parseState, serializeState } from "../../../src/model/parse-state";
import type { AppState } from "../../../src/model/state";
import { PROPERTY_TIMEOUT, deepFreeze, expectValidState, stateArb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

const base = (): Record<string, unknown> => JSON.parse(JSON.stringify(defaultState()));
function errorOf(input: unknown): string {
  const r = parseState(input);
  expect(r.ok).toBe(false);
  return r.ok ? "" : r.error;
}
const unwrap = <T>(r: { ok: true; value: T } | { ok: false; error: string }): T => {
  if (!r.ok) throw new Error(r.error);
  return r.value;
};
const SIX: Vec2[] = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];

describe("new AppState fields: defaults and parseState", () => {
  test("defaultState has the documented defaults", () => {
    const s = defaultState();
    expect(s.play).toEqual({ duration: 4, loop: false });
    expect(s.comb).toBe(false);
    expect(s.figure7).toBeNull();
    expect(s.sixPoints).toBeNull();
    expect(s.interval).toEqual([0, 1]);
    expect(s.limits).toEqual({ speed: null, acceleration: null });
    expect(s.obstacles).toEqual([]);
    expectValidState(s);
  });

  test("an old state without the new fields still parses, with defaults", () => {
    const old = { version: 1, mode: "segment", knots: defaultState().knots, t: 0.3 };
    const r = unwrap(parseState(old));
    const d = defaultState();
    expect([r.play, r.comb, r.figure7, r.sixPoints, r.interval, r.limits, r.obstacles]).toEqual([d.play, d.comb, d.figure7, d.sixPoints, d.interval, d.limits, d.obstacles]);
  });

  test("valid values are kept; partial play and limits are filled; six-point times default", () => {
    const input = {
      ...base(),
      play: { loop: true },
      comb: true,
      figure7: { paths: [0, 1, 2].map((i) => [{ p: [i, 0], v: [1, 0], a: [0, 0] }, { p: [i, 1], v: [1, 0], a: [0, 0] }]) },
      sixPoints: { points: SIX },
      interval: [-2, 3],
      limits: { acceleration: 5 },
      obstacles: [{ xmin: 0, ymin: 0, xmax: 1, ymax: 2 }],
    };
    const r = unwrap(parseState(input));
    expect(r.play).toEqual({ duration: 4, loop: true });
    expect(r.comb).toBe(true);
    expect(r.figure7!.paths[2][1]).toEqual({ t: 1, p: [2, 1], v: [1, 0], a: [0, 0] });
    expect(r.sixPoints).toEqual({ points: SIX, times: [0, 0.2, 0.4, 0.6, 0.8, 1] });
    expect(r.interval).toEqual([-2, 3]);
    expect(r.limits).toEqual({ speed: null, acceleration: 5 });
    expect(r.obstacles).toEqual([{ xmin: 0, ymin: 0, xmax: 1, ymax: 2 }]);
    expectValidState(r);
  });

  test.each([
    [{ play: { duration: 500 } }, "play.duration: expected 0.5 to 120 seconds"],
    [{ play: { duration: 0.1 } }, "play.duration"],
    [{ play: { loop: "yes" } }, "play.loop: expected true or false"],
    [{ play: 3 }, "play: expected an object"],
    [{ comb: 1 }, "comb: expected true or false"],
    [{ figure7: { paths: [] } }, "figure7.paths: expected exactly 3 paths"],
    [{ figure7: { paths: [[], [], []] } }, "figure7.paths[0]: segment mode needs exactly 2 knots"],
    [{ figure7: { paths: [0, 1, 2].map(() => [{ t: 0, p: [0, 0], v: [0, 0], a: [0, 0] }, { t: 2, p: [0, 0], v: [0, 0], a: [0, 0] }]) } }, "figure7.paths[0][1].t: segment mode needs t = 1"],
    [{ sixPoints: { points: SIX.slice(0, 5) } }, "sixPoints.points: expected six points"],
    [{ sixPoints: { points: [...SIX.slice(0, 5), [1, NaN]] } }, "sixPoints.points[5][1]: expected a finite number"],
    [{ sixPoints: { points: SIX, times: [0, 1, 1, 2, 3, 4] } }, "sixPoints.times[2]: must be greater than sixPoints.times[1]"],
    [{ interval: [1, 1] }, "interval[1]: must exceed t0 (1)"],
    [{ interval: [0, 2e9] }, "interval[1]: too large"],
    [{ interval: [0] }, "interval: expected [t0, t1]"],
    [{ limits: { speed: -1 } }, "limits.speed: must be positive"],
    [{ limits: { speed: 0 } }, "limits.speed: must be positive"],
    [{ limits: { acceleration: "5" } }, "limits.acceleration: expected a finite number"],
    [{ obstacles: {} }, "obstacles: expected an array"],
    [{ obstacles: Array.from({ length: 101 }, () => ({ xmin: 0, ymin: 0, xmax: 1, ymax: 1 })) }, "obstacles: at most 100"],
    [{ obstacles: [{ xmin: 0, ymin: 0, xmax: 1, ymax: 1 }, { xmin: 2, ymin: 0, xmax: 2, ymax: 1 }] }, "obstacles[1].xmax: must be greater than xmin (2)"],
    [{ obstacles: [{ xmin: 0, ymin: 0, xmax: 1 }] }, "obstacles[0].ymax: expected a finite number"],
  ])("rejects %j with a field-named message", (patch, message) => {
    expect(errorOf({ ...base(), ...patch })).toContain(message);
  });

  test("property: serializeState → JSON → parseState is the identity, sharing nothing", () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const copy = serializeState(deepFreeze(s));
        expect(copy).toEqual(s);
        expect(copy.obstacles).not.toBe(s.obstacles);
        expect(copy.limits).not.toBe(s.limits);
        expect(copy.interval).not.toBe(s.interval);
        if (s.figure7 !== null) expect(copy.figure7!.paths[0]).not.toBe(s.figure7.paths[0]);
        expect(unwrap(parseState(JSON.parse(JSON.stringify(copy))))).toEqual(s);
      }),
      runs(100),
    );
  });
});

describe("play, comb, limits, figure 7 commands", () => {
  const s0 = deepFreeze(defaultState());

  test("setPlay clamps the duration into [0.5, 120] and ignores NaN", () => {
    expect(setPlay(s0, { duration: 10 }).play).toEqual({ duration: 10, loop: false });
    expect(setPlay(s0, { duration: 0 }).play.duration).toBe(0.5);
    expect(setPlay(s0, { duration: 1e9 }).play.duration).toBe(120);
    expect(setPlay(s0, { duration: NaN, loop: true }).play).toEqual({ duration: 4, loop: true });
  });

  test("setComb", () => {
    expect(setComb(s0, true).comb).toBe(true);
    expect(s0.comb).toBe(false);
  });

  test("setLimits validates each given field and keeps the others", () => {
    const a = unwrap(setLimits(s0, { speed: 3 }));
    expect(a.limits).toEqual({ speed: 3, acceleration: null });
    expect(unwrap(setLimits(a, { acceleration: 2 })).limits).toEqual({ speed: 3, acceleration: 2 });
    expect(unwrap(setLimits(a, { speed: null })).limits).toEqual({ speed: null, acceleration: null });
    for (const bad of [0, -1, NaN, Infinity, 1e13]) {
      const r = setLimits(s0, { speed: bad });
      expect(r.ok).toBe(false);
      expect(!r.ok && r.error).toMatch(/^limits\.speed: /);
    }
  });

  test("setFigure7 validates; setFigure7Value edits one vector; figure7Splines builds the paths", () => {
    const paths = [0, 1, 2].map((i) => [
      { t: 0, p: [i, 0] as Vec2, v: [1, 0] as Vec2, a: [0, 0] as Vec2 },
      { t: 1, p: [i, 2] as Vec2, v: [0, 1] as Vec2, a: [0, 0] as Vec2 },
    ]) as never;
    const s = unwrap(setFigure7(s0, { paths }));
    expect(s.figure7!.paths).toHaveLength(3);
    expect(setFigure7(s0, { paths: [] } as never).ok).toBe(false);
    expect(unwrap(setFigure7(s, null)).figure7).toBeNull();
    const e = setFigure7Value(s, 1, 1, "v", [5, 6]);
    expect(e.figure7!.paths[1][1].v).toEqual([5, 6]);
    expect(s.figure7!.paths[1][1].v).toEqual([0, 1]);
    expect(setFigure7Value(s, 3, 0, "p", [0, 0])).toBe(s);
    expect(setFigure7Value(s0, 0, 0, "p", [0, 0])).toBe(s0);
    expect(setFigure7Value(s, 0, 0, "p", [2e9, NaN]).figure7!.paths[0][0].p).toEqual([1e9, 0]);
    const splines = figure7Splines(e)!;
    expect(splines).toHaveLength(3);
    expect(splines[1].point(1)).toEqual([1, 2]);
    expect(figure7Splines(s0)).toBeNull();
  });
});

describe("exercise 1: setSixPoints, loadSixPoints", () => {
  test("setSixPoints validates and stores; loadSixPoints shows the curve through the points", () => {
    const s = unwrap(setSixPoints(deepFreeze(defaultState()), SIX));
    expect(s.knots).toEqual(defaultState().knots); // not loaded yet
    const l = loadSixPoints(s);
    expect(l.mode).toBe("segment");
    expect(l.interval).toEqual([0, 1]);
    const spline = new QuinticSpline(l.knots);
    SIX.forEach((p, i) => {
      const q = spline.point(i / 5);
      expect(Math.abs(q[0] - p[0]) + Math.abs(q[1] - p[1])).toBeLessThan(1e-12);
    });
    expectValidState(unwrap(parseState(JSON.parse(JSON.stringify(l)))));
    expect(clearSixPoints(l).sixPoints).toBeNull();
    expect(loadSixPoints(defaultState())).toEqual(defaultState());
  });

  test("exercise 1 loads exactly: each stored v, a is the double nearest the hand-computed fraction (v0 = (143/6, −269/6), …)", () => {
    const l = loadSixPoints(unwrap(setSixPoints(defaultState(), SIX)));
    const [k0, k1] = l.knots;
    // by hand (the notes' exercise 1; see tests/unit/core/exact.test.ts): h = 1, so unit data = data in t
    const want = [k0.p, k0.v, k0.a, k1.p, k1.v, k1.a];
    const fractions = [[1, 0], [143 / 6, -269 / 6], [-1000 / 3, 800], [4, 1], [143 / 6, -563 / 12], [1000 / 3, -9025 / 12]];
    want.forEach((w, i) => expect(w, `datum ${i}`).toEqual(fractions[i]));
    // with times in another unit (h = 5): v·h and a·h² exactly rounded too
    const slow = loadSixPoints(unwrap(setSixPoints(defaultState(), SIX, [0, 1, 2, 3, 4, 5])));
    expect(slow.knots[0].v).toEqual([143 / 6, -269 / 6]);
    expect(slow.knots[1].a).toEqual([1000 / 3, -9025 / 12]);
  });

  test("with other times: the same geometric curve on t = 0..1; scaledData gives interpolateSixPoints' data", () => {
    const times = [2, 2.5, 3.5, 4, 5, 6];
    const l = loadSixPoints(unwrap(setSixPoints(defaultState(), SIX, times)));
    expect(l.interval).toEqual([2, 6]);
    const spline = new QuinticSpline(l.knots);
    SIX.forEach((p, i) => {
      const q = spline.point((times[i] - 2) / 4);
      expect(Math.hypot(q[0] - p[0], q[1] - p[1])).toBeLessThan(1e-11);
    });
    const [k0, k1] = interpolateSixPoints(SIX, times);
    const d = scaledData(l);
    for (const [a, b] of [[d.v0, k0.v], [d.a0, k0.a], [d.v1, k1.v], [d.a1, k1.a], [d.p0, k0.p], [d.p1, k1.p]] as const) {
      expect(Math.abs(a[0] - b[0])).toBeLessThan(1e-9 * (1 + Math.abs(b[0])));
      expect(Math.abs(a[1] - b[1])).toBeLessThan(1e-9 * (1 + Math.abs(b[1])));
    }
  });

  test("from piecewise mode: switches to segment mode and keeps the chain", () => {
    const pw = setMode(defaultState(), "piecewise");
    const l = loadSixPoints(unwrap(setSixPoints(pw, SIX)));
    expect(l.mode).toBe("segment");
    expect(l.chain).toEqual(pw.knots);
  });

  test("setSixPoints rejects bad data with field names", () => {
    const s = defaultState();
    const msg = (r: ReturnType<typeof setSixPoints>): string => (r.ok ? "" : r.error);
    expect(msg(setSixPoints(s, SIX.slice(0, 5)))).toMatch(/^points: expected six points/);
    expect(msg(setSixPoints(s, [...SIX.slice(0, 5), [Infinity, 0]]))).toMatch(/^points\[5\]\[0\]/);
    expect(msg(setSixPoints(s, SIX, [0, 1, 2, 3, 3, 4]))).toMatch(/^times\[4\]: must be greater/);
    expect(msg(setSixPoints(s, SIX, [0, 1e-12, 2e-12, 3e-12, 4e-12, 5e-12]))).toMatch(/^times\[5\]: must exceed/);
  });
});

describe("exercise 3: setInterval, scaledData", () => {
  test("scaledData = v/h, a/h² (closed form) and the rescaled knots draw the same curve (chain rule)", () => {
    fc.assert(
      fc.property(stateArb, fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: 0.05, max: 20, noNaN: true }), (s0, t0, h) => {
        const s = setMode(s0, "segment");
        const st = unwrap(setInterval(s, t0, t0 + h));
        const d = scaledData(st);
        const hh = st.interval[1] - st.interval[0];
        expect(d.h).toBe(hh);
        expect(d.v0).toEqual([s.knots[0].v[0] / hh, s.knots[0].v[1] / hh]);
        expect(d.a1).toEqual([s.knots[1].a[0] / hh / hh, s.knots[1].a[1] / hh / hh]);
        const unit = new QuinticSpline(s.knots);
        const real = new QuinticSpline([
          { t: d.t0, p: d.p0, v: d.v0, a: d.a0 },
          { t: d.t1, p: d.p1, v: d.v1, a: d.a1 },
        ]);
        const scale = 1 + Math.max(...s.knots.flatMap((k) => [...k.p, ...k.v, ...k.a].map(Math.abs)));
        for (const tau of [0, 0.2, 0.5, 0.9, 1]) {
          const a = unit.point(tau), b = real.point(d.t0 + tau * hh);
          expect(Math.hypot(a[0] - b[0], a[1] - b[1])).toBeLessThan(1e-9 * scale);
        }
      }),
      runs(100),
    );
  });

  test("setInterval validates; setTimeInterval is the same function", () => {
    const s = defaultState();
    expect(setTimeInterval).toBe(setInterval);
    expect(unwrap(setInterval(s, -1, 4)).interval).toEqual([-1, 4]);
    for (const [a, b, m] of [[1, 1, /^t1: must exceed t0/], [2, 1, /^t1/], [NaN, 1, /^t0: expected a finite/], [0, 2e9, /^t1: too large/], [0, 1e-10, /^t1: must exceed/]] as const) {
      const r = setInterval(s, a, b);
      expect(r.ok).toBe(false);
      expect(!r.ok && r.error).toMatch(m);
    }
  });

  test("piecewise mode: the segment under the cursor, data as stored", () => {
    const s = unwrap(
      parseState({
        version: 1,
        mode: "piecewise",
        knots: [
          { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
          { t: 2, p: [2, 1], v: [1, 1], a: [0, 3] },
          { t: 5, p: [3, 0], v: [0, -1], a: [1, 0] },
        ],
        t: 3,
      }),
    );
    const d = scaledData(s);
    expect(d).toEqual({ t0: 2, t1: 5, h: 3, p0: [2, 1], v0: [1, 1], a0: [0, 3], p1: [3, 0], v1: [0, -1], a1: [1, 0], segment: 1 });
  });
});

describe("exercise 5: shortestAccelerationCommand", () => {
  const ex5 = (): AppState => ({
    ...defaultState(),
    knots: [
      { t: 0, p: [1, 0], v: [1, 1], a: [0, 0] },
      { t: 1, p: [2, 2], v: [1, -1], a: [0, 0] },
    ],
  });

  test("a0: shorter, and no small move of a0 shortens the curve further (independent local check)", () => {
    const s = deepFreeze(ex5());
    const r = shortestAccelerationCommand(s, "a0");
    expect(r.segment).toBe(0);
    expect(r.knot).toBe(0);
    expect(r.after).toBeLessThan(r.before);
    expect(r.state.knots[1]).toBe(s.knots[1]);
    expect(r.before).toBeCloseTo(new QuinticSpline(s.knots).arcLength(), 12);
    const a = r.state.knots[0].a;
    const len = (ax: number, ay: number): number => new QuinticSpline([{ ...s.knots[0], a: [ax, ay] }, s.knots[1]]).arcLength();
    expect(len(a[0], a[1])).toBeCloseTo(r.after, 12);
    for (let i = 0; i < 8; i++) {
      const th = (i * Math.PI) / 4;
      expect(len(a[0] + 1e-3 * Math.cos(th), a[1] + 1e-3 * Math.sin(th))).toBeGreaterThanOrEqual(r.after * (1 - 1e-9));
    }
  });

  test("a1 sets knot 1's acceleration", () => {
    const r = shortestAccelerationCommand(ex5(), "a1");
    expect(r.knot).toBe(1);
    expect(r.after).toBeLessThanOrEqual(r.before * (1 + 1e-9));
    expect(r.state.knots[0]).toEqual(ex5().knots[0]);
  });

  test("piecewise: the segment under the cursor; a0 → knots[i].a, a1 → knots[i + 1].a", () => {
    const s = unwrap(
      parseState({
        version: 1,
        mode: "piecewise",
        knots: [
          { t: 0, p: [0, 0], v: [1, 0], a: [0, 0] },
          { t: 1, p: [1, 0], v: [1, 1], a: [3, 0] },
          { t: 3, p: [2, 2], v: [1, -1], a: [0, 2] },
        ],
        t: 2,
      }),
    );
    const r0 = shortestAccelerationCommand(s, "a0");
    expect([r0.segment, r0.knot]).toEqual([1, 1]);
    expect(r0.state.knots[2]).toEqual(s.knots[2]);
    expect(r0.state.knots[1].a).not.toEqual(s.knots[1].a);
    expect(r0.after).toBeLessThanOrEqual(r0.before * (1 + 1e-9));
    const r1 = shortestAccelerationCommand(s, "a1");
    expect([r1.segment, r1.knot]).toEqual([1, 2]);
    expect(r1.after).toBeCloseTo(new QuinticSpline(r1.state.knots.slice(1)).arcLength(), 12);
  });
});

describe("obstacle commands", () => {
  const s0 = deepFreeze(defaultState());
  const r = { xmin: 0, ymin: 0, xmax: 1, ymax: 2 };

  test("add (sorting min/max), move, resize, remove", () => {
    const a = unwrap(addObstacle(s0, { xmin: 1, ymin: 2, xmax: 0, ymax: 0 }));
    expect(a.obstacles).toEqual([r]);
    expect(s0.obstacles).toEqual([]);
    const m = moveObstacle(a, 0, 2, -1);
    expect(m.obstacles[0]).toEqual({ xmin: 2, ymin: -1, xmax: 3, ymax: 1 });
    expect(moveObstacle(a, 1, 1, 1)).toBe(a);
    expect(moveObstacle(a, 0, NaN, 1)).toBe(a);
    const far = moveObstacle(a, 0, 1e12, -1e12).obstacles[0];
    expect(far).toEqual({ xmin: 1e9 - 1, ymin: -1e9, xmax: 1e9, ymax: -1e9 + 2 });
    const z = unwrap(resizeObstacle(a, 0, { xmin: -1, ymin: -1, xmax: 5, ymax: 5 }));
    expect(z.obstacles[0]).toEqual({ xmin: -1, ymin: -1, xmax: 5, ymax: 5 });
    expect(removeObstacle(z, 0).obstacles).toEqual([]);
    expect(removeObstacle(z, 3)).toBe(z);
    expectValidState(unwrap(parseState(JSON.parse(JSON.stringify(m)))));
  });

  test("errors: degenerate, non-finite, too many, no such obstacle", () => {
    const msg = (x: ReturnType<typeof addObstacle>): string => (x.ok ? "" : x.error);
    expect(msg(addObstacle(s0, { xmin: 0, ymin: 0, xmax: 0, ymax: 1 }))).toMatch(/^obstacle\.xmax: must be greater/);
    expect(msg(addObstacle(s0, { xmin: 0, ymin: NaN, xmax: 1, ymax: 1 }))).toMatch(/^obstacle\.ymin: expected a finite/);
    let full: AppState = s0;
    for (let i = 0; i < 100; i++) full = unwrap(addObstacle(full, r));
    expect(msg(addObstacle(full, r))).toMatch(/^obstacles: at most 100/);
    expect(msg(resizeObstacle(s0, 0, r))).toBe("obstacles[0]: no such obstacle");
    const a = unwrap(addObstacle(s0, r));
    expect(msg(resizeObstacle(a, 0, { xmin: 0, ymin: 1, xmax: 1, ymax: 1 }))).toMatch(/^obstacles\[0\]\.ymax/);
  });
});
