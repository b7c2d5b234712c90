import fc from "fast-check";
import { expect } from "vitest";
import type { Knot, Vec2 } from "../../../src/core/index";
import { MAX_COORD, MAX_KNOTS, MAX_VIEW } from "../../../src/model/limits";
import type { AppState } from "../../../src/model/state";
import { propertyTimeout } from "../runs";

/** Freezes `value` and everything reachable from it, so a mutating command throws in strict mode. */
export function deepFreeze<T>(value: T): T {
  if (typeof value === "object" && value !== null && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const v of Object.values(value)) deepFreeze(v);
  }
  return value;
}

/** Fails unless `state` satisfies every invariant a parsed AppState promises. */
export function expectValidState(state: AppState): void {
  const finite = (x: unknown, bound: number): void => {
    expect(typeof x).toBe("number");
    expect(Number.isFinite(x)).toBe(true);
    expect(Math.abs(x as number)).toBeLessThanOrEqual(bound);
    expect(Object.is(x, -0)).toBe(false);
  };
  const vec = (v: unknown): void => {
    expect(Array.isArray(v) && v.length === 2).toBe(true);
    for (const x of v as number[]) finite(x, MAX_COORD);
  };
  const chain = (ks: Knot[], segment: boolean): void => {
    expect(ks.length).toBeGreaterThanOrEqual(2);
    expect(ks.length).toBeLessThanOrEqual(segment ? 2 : MAX_KNOTS);
    ks.forEach((k, i) => {
      finite(k.t, MAX_COORD);
      vec(k.p); vec(k.v); vec(k.a);
      if (segment) expect(k.t).toBe(i);
      if (i > 0) expect(k.t).toBeGreaterThan(ks[i - 1].t);
    });
  };
  expect(state.version).toBe(1);
  expect(["segment", "piecewise"]).toContain(state.mode);
  chain(state.knots, state.mode === "segment");
  if (state.chain !== null) {
    expect(state.mode).toBe("segment");
    chain(state.chain, false);
  }
  expect(state.basis.quintic).toHaveLength(6);
  for (const b of [state.basis.visible, state.basis.cubic, ...state.basis.quintic, state.motion]) {
    expect(typeof b).toBe("boolean");
  }
  for (const x of [state.view.xmin, state.view.xmax, state.view.ymin, state.view.ymax]) finite(x, MAX_VIEW);
  expect(state.view.xmin).toBeLessThan(state.view.xmax);
  expect(state.view.ymin).toBeLessThan(state.view.ymax);
  finite(state.t, Infinity);
  expect(state.t).toBeGreaterThanOrEqual(state.knots[0].t);
  expect(state.t).toBeLessThanOrEqual(state.knots[state.knots.length - 1].t);
  // motion and exercises
  expect(state.play.duration).toBeGreaterThanOrEqual(0.5);
  expect(state.play.duration).toBeLessThanOrEqual(120);
  expect(typeof state.play.loop).toBe("boolean");
  expect(typeof state.comb).toBe("boolean");
  if (state.figure7 !== null) {
    expect(state.figure7.paths).toHaveLength(3);
    for (const path of state.figure7.paths) chain(path, true);
  }
  if (state.sixPoints !== null) {
    expect(state.sixPoints.points).toHaveLength(6);
    state.sixPoints.points.forEach(vec);
    expect(state.sixPoints.times).toHaveLength(6);
    state.sixPoints.times.forEach((t, i) => {
      finite(t, MAX_COORD);
      if (i > 0) expect(t).toBeGreaterThan(state.sixPoints!.times[i - 1]);
    });
  }
  expect(state.interval).toHaveLength(2);
  state.interval.forEach((t) => finite(t, MAX_COORD));
  expect(state.interval[1] - state.interval[0]).toBeGreaterThanOrEqual(1e-9);
  for (const l of [state.limits.speed, state.limits.acceleration]) {
    if (l !== null) {
      finite(l, 1e12);
      expect(l).toBeGreaterThan(0);
    }
  }
  expect(state.obstacles.length).toBeLessThanOrEqual(100);
  for (const o of state.obstacles) {
    for (const x of [o.xmin, o.ymin, o.xmax, o.ymax]) finite(x, MAX_COORD);
    expect(o.xmin).toBeLessThan(o.xmax);
    expect(o.ymin).toBeLessThan(o.ymax);
  }
}

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true }).map((x) => (x === 0 ? 0 : x));
/** A world point or vector with moderate coordinates. */
export const vec2Arb: fc.Arbitrary<Vec2> = fc.tuple(coord, coord);

/** A chain of 2..maxKnots knots with increments in [0.25, 4] starting in [−10, 10]. */
export function chainArb(maxKnots = 7): fc.Arbitrary<Knot[]> {
  return fc
    .record({
      t0: fc.double({ min: -10, max: 10, noNaN: true }).map((x) => (x === 0 ? 0 : x)),
      steps: fc.array(fc.double({ min: 0.25, max: 4, noNaN: true }), { minLength: 1, maxLength: maxKnots - 1 }),
      data: fc.array(fc.tuple(vec2Arb, vec2Arb, vec2Arb), { minLength: maxKnots, maxLength: maxKnots }),
    })
    .map(({ t0, steps, data }) => {
      const times = [t0];
      for (const s of steps) times.push(times[times.length - 1] + s);
      return times.map((t, i) => ({ t, p: data[i][0], v: data[i][1], a: data[i][2] }));
    });
}

const clean0 = (x: number): number => (x === 0 ? 0 : x);
const rectArb = fc
  .tuple(coord, coord, fc.double({ min: 0.01, max: 50, noNaN: true }), fc.double({ min: 0.01, max: 50, noNaN: true }))
  .map(([x, y, w, h]) => ({ xmin: x, ymin: y, xmax: x + w, ymax: y + h }));
const limitArb = fc.option(fc.double({ min: 1e-3, max: 1e6, noNaN: true }), { nil: null });

/** Valid values of the motion-and-exercises fields of AppState (random play, comb, interval, limits, obstacles, figure 7, six points). */
export const extrasArb = fc
  .record({
    duration: fc.double({ min: 0.5, max: 120, noNaN: true }),
    loop: fc.boolean(),
    comb: fc.boolean(),
    arrows: fc.boolean(),
    t0: fc.double({ min: -100, max: 100, noNaN: true }).map(clean0),
    span: fc.double({ min: 0.01, max: 100, noNaN: true }),
    speed: limitArb,
    acceleration: limitArb,
    obstacles: fc.array(rectArb, { maxLength: 4 }),
    figure7: fc.option(fc.array(fc.tuple(vec2Arb, vec2Arb, vec2Arb, vec2Arb, vec2Arb, vec2Arb), { minLength: 3, maxLength: 3 }), { nil: null }),
    six: fc.option(fc.array(vec2Arb, { minLength: 6, maxLength: 6 }), { nil: null }),
  })
  .map((r) => ({
    play: { duration: r.duration, loop: r.loop },
    comb: r.comb,
    arrows: r.arrows,
    figure7:
      r.figure7 === null
        ? null
        : {
            paths: r.figure7.map(
              (q) => [{ t: 0, p: q[0], v: q[1], a: q[2] }, { t: 1, p: q[3], v: q[4], a: q[5] }] as [Knot, Knot],
            ),
          },
    sixPoints: r.six === null ? null : { points: r.six, times: [0, 0.2, 0.4, 0.6, 0.8, 1] },
    interval: [r.t0, r.t0 + r.span] as [number, number],
    limits: { speed: r.speed, acceleration: r.acceleration },
    obstacles: r.obstacles,
  }));

/** A valid state in either mode; segment states may carry a chain. */
export const stateArb: fc.Arbitrary<AppState> = fc
  .record({
    mode: fc.constantFrom("segment" as const, "piecewise" as const),
    chain: chainArb(),
    seg: fc.tuple(vec2Arb, vec2Arb, vec2Arb, vec2Arb, vec2Arb, vec2Arb),
    hasChain: fc.boolean(),
    quintic: fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }),
    visible: fc.boolean(),
    cubic: fc.boolean(),
    scaled: fc.boolean(),
    derivative: fc.constantFrom(0 as const, 1 as const, 2 as const),
    septic: fc.boolean(),
    jerk: fc.option(vec2Arb, { nil: null }),
    motion: fc.boolean(),
    tau: fc.double({ min: 0, max: 1, noNaN: true }),
    extras: extrasArb,
  })
  .map((r): AppState => {
    const knots: Knot[] =
      r.mode === "segment"
        ? [
            { t: 0, p: r.seg[0], v: r.seg[1], a: r.seg[2] },
            { t: 1, p: r.seg[3], v: r.seg[4], a: r.seg[5] },
          ]
        : r.chain;
    const t0 = knots[0].t, t1 = knots[knots.length - 1].t;
    const clean = (x: number): number => (x === 0 ? 0 : x);
    const fix = (ks: Knot[]): Knot[] =>
      ks.map((k) => ({ t: clean(k.t), p: [clean(k.p[0]), clean(k.p[1])], v: [clean(k.v[0]), clean(k.v[1])], a: [clean(k.a[0]), clean(k.a[1])] }));
    const fixed = fix(knots);
    // the septic's jerk, on the first knot (the other knots leave it out: absent = [0, 0])
    if (r.jerk) fixed[0].j = [clean(r.jerk[0]), clean(r.jerk[1])];
    return {
      version: 1,
      mode: r.mode,
      knots: fixed,
      chain: r.mode === "segment" && r.hasChain ? fix(r.chain) : null,
      basis: { visible: r.visible, quintic: r.quintic, cubic: r.cubic, scaled: r.scaled, derivative: r.derivative, septic: r.septic },
      view: { xmin: -500, xmax: 500, ymin: -400, ymax: 400 },
      t: clean(Math.min(t1, Math.max(t0, t0 + r.tau * (t1 - t0)))),
      motion: r.motion,
      ...r.extras,
    };
  });

/** |a − b| ≤ tol·(1 + |a| + |b|) for both coordinates. */
export function expectClose(a: Vec2, b: Vec2, tol = 1e-9): void {
  for (let i = 0; i < 2; i++) {
    expect(Math.abs(a[i] - b[i])).toBeLessThanOrEqual(tol * (1 + Math.abs(a[i]) + Math.abs(b[i])));
  }
}

/**
 * Timeout for files with property tests: a few hundred generated cases take well under a second
 * alone, but several times Vitest's 5 s default on a loaded machine running other suites.
 */
export const PROPERTY_TIMEOUT = propertyTimeout(30_000);
