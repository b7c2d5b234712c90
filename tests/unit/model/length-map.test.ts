// Exercise 5's landscape (src/core/length-landscape.ts, src/model/length-map.ts): the map's lengths
// against an independent integral, and its minimum against the core's shortest acceleration.
import fc from "fast-check";
import { describe, expect, test } from "vitest";
import { propertyTimeout, runs } from "../runs";
import { AccelerationLength, QuinticSpline, shortestAcceleration, type Knot, type Vec2 } from "../../../src/core/index";
import { accelerationScale, bowlBottom, fillRows, gridMinimum, gridPoint, mapFrame, type MapFrame } from "../../../src/model/length-map";

// The notes' exercise 5: c(0) = [1, 0], c′(0) = [1, 1], c(1) = [2, 2], c′(1) = [1, −1], c″(1) = 0.
const k0: Knot = { t: 0, p: [1, 0], v: [1, 1], a: [0, 0] };
const k1: Knot = { t: 1, p: [2, 2], v: [1, -1], a: [0, 0] };

/** ∫|c′| by composite Simpson on 4000 panels of the quintic with a0 = a (independent of the core's adaptive rule). */
function simpsonLength(a: Vec2, b: Knot = k1): number {
  const c = new QuinticSpline([{ ...k0, a }, b]);
  const m = 4000, h = 1 / m;
  const speed = (t: number): number => Math.hypot(...c.derivative(t, 1));
  let s = 0;
  for (let j = 0; j < m; j += 2) s += (h / 3) * (speed(j * h) + 4 * speed((j + 1) * h) + speed((j + 2) * h));
  return s;
}

/**
 * Random segments for the properties: knot a at the origin at t = 0, knot b at t = h, their data
 * within ±3 and the chord at least 1 (so a length is no rounding noise); `line`: every datum on
 * the x axis (collinear, so the bottom sits on a cusp of the length).
 */
const segments = (() => {
  const small = fc.double({ min: -3, max: 3, noNaN: true });
  const vec = fc.tuple(small, small);
  return fc.tuple(vec, vec, vec, vec, vec, fc.double({ min: 0.3, max: 3, noNaN: true }), fc.boolean()).map(([p1, v0, v1, a0, a1, h, line]) => {
    const flat = (w: Vec2): Vec2 => (line ? [w[0], 0] : w);
    const a: Knot = { t: 0, p: [0, 0], v: flat(v0), a: flat(a0) }, b: Knot = { t: h, p: flat([1 + Math.abs(p1[0]), p1[1]]), v: flat(v1), a: flat(a1) };
    return { a, b, h };
  });
})();

function grid(f: MapFrame, n: number, relative = 1e-9): Float64Array {
  const out = new Float64Array(n * n);
  fillRows(new AccelerationLength(k0, k1, "a0"), f, n, 0, n, out, relative);
  return out;
}

describe("the length over a0", () => {
  test("AccelerationLength equals the arc length of the curve with that a0 (composite Simpson, 1e-9 relative)", () => {
    const L = new AccelerationLength(k0, k1, "a0");
    for (const a of [[0, 0], [-11, -20], [40, -3], [-80, 60]] as Vec2[]) {
      const want = simpsonLength(a);
      expect(Math.abs(L.length(a[0], a[1]) - want) / want, `a0 = ${a}`).toBeLessThan(1e-9);
    }
    // "a1" varies the other end
    const L1 = new AccelerationLength(k0, k1, "a1");
    const c = new QuinticSpline([k0, { ...k1, a: [5, -7] }]);
    expect(Math.abs(L1.length(5, -7) - c.arcLength())).toBeLessThan(1e-9 * c.arcLength());
  });

  test("property: roughLength (coarse maps' fixed rule) is within 1e-2 of the length on a coarse map's grid, 1e-3 where the speed has no near-cusp", () => {
    fc.assert(
      fc.property(segments, ({ a, b, h }) => {
        const L = new AccelerationLength(a, b, "a0");
        const opt = shortestAcceleration(a, b, "a0");
        const f = mapFrame(a.a, opt, 0.75 * accelerationScale(L.length(opt[0], opt[1]), h));
        for (let i = 0; i < 9; i++) {
          for (let j = 0; j < 9; j++) {
            const [x, y] = gridPoint(f, 9, i, j);
            const error = Math.abs(L.roughLength(x, y) / L.length(x, y, 1e-13) - 1);
            // the speed sampled at 201 points: its least against its mean (a near-cusp dips towards 0)
            const c = new QuinticSpline([{ ...a, a: [x, y] }, b]);
            const speeds = Array.from({ length: 201 }, (_, k) => Math.hypot(...c.derivative((k / 200) * h, 1)));
            const smooth = Math.min(...speeds) > (0.1 * speeds.reduce((s, v) => s + v, 0)) / speeds.length;
            expect(error, `a0 = (${x}, ${y})`).toBeLessThan(smooth ? 1e-3 : 1e-2);
          }
        }
      }),
      runs(40),
    );
    // exercise 5's own grid, against the independent Simpson integral
    for (const a of [[0, 0], [-11, -20], [40, -3], [-80, 60]] as Vec2[]) {
      expect(Math.abs(new AccelerationLength(k0, k1, "a0").roughLength(a[0], a[1]) / simpsonLength(a) - 1), `a0 = ${a}`).toBeLessThan(1e-3);
    }
    expect(() => new AccelerationLength(k0, k1, "a0").roughLength(1e308, 0)).toThrow(/AccelerationLength\.roughLength: (at )?a·h² = /);
    expect(() => new AccelerationLength(k0, k1, "a0").roughLength(NaN, 0)).toThrow(/AccelerationLength\.roughLength.*ax/);
  }, propertyTimeout(60_000));

  test("the map's minimum is exercise 5's optimum (shortestAcceleration): within one cell, and no grid point shorter", () => {
    const opt = shortestAcceleration(k0, k1, "a0");
    const best = new AccelerationLength(k0, k1, "a0").length(opt[0], opt[1]);
    const scale = accelerationScale(best, 1);
    // centred on the current a0 = (0, 0), the optimum somewhere inside; and centred on the optimum
    for (const f of [mapFrame([0, 0], opt, scale), mapFrame(opt, [0, 0], scale)]) {
      const n = 21;
      const values = grid(f, n);
      const m = gridMinimum(values, n, f);
      const cell = (2 * f.half) / (n - 1);
      expect(Math.abs(m.a[0] - opt[0]), "x within a cell").toBeLessThan(cell);
      expect(Math.abs(m.a[1] - opt[1]), "y within a cell").toBeLessThan(cell);
      for (const v of values) expect(v).toBeGreaterThanOrEqual(best * (1 - 1e-9));
      // a bowl with one bottom: exactly one grid point lower than its eight neighbours
      let minima = 0;
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const v = values[j * n + i];
          let lowest = true;
          for (let dj = -1; dj <= 1; dj++) for (let di = -1; di <= 1; di++) {
            const ii = i + di, jj = j + dj;
            if ((di || dj) && ii >= 0 && jj >= 0 && ii < n && jj < n && values[jj * n + ii] <= v) lowest = false;
          }
          if (lowest) minima++;
        }
      }
      expect(minima).toBe(1);
    }
  });

  test("the map's bottom, refined from its grid (bowlBottom), is shortestAcceleration's a0: the notes' data and the default segment", () => {
    const cases: [Knot, Knot][] = [
      [k0, k1],
      [{ t: 0, p: [0, 0], v: [1, 5], a: [3, -3] }, { t: 1, p: [4, 0], v: [1, 5], a: [-3, 3] }],
      [{ t: 0, p: [0, 0], v: [2, 0], a: [0, 0] }, { t: 2, p: [3, 2], v: [2, 1], a: [1, -1] }],
    ];
    for (const [a, b] of cases) {
      const opt = shortestAcceleration(a, b, "a0");
      const L = new AccelerationLength(a, b, "a0");
      const best = L.length(opt[0], opt[1], 1e-12);
      const f = mapFrame(a.a, a.a, accelerationScale(best, b.t - a.t));
      const n = 25;
      const values = new Float64Array(n * n);
      fillRows(L, f, n, 0, n, values, 1e-6);
      const m = gridMinimum(values, n, f);
      const cell = (2 * f.half) / (n - 1);
      const bottom = bowlBottom(L, m.a, cell / 2, 1e-7 * f.half, f.half);
      expect(bottom.length / best - 1, `length at the map's bottom, data ${JSON.stringify([a, b])}`).toBeLessThan(1e-10);
      expect(Math.hypot(bottom.a[0] - opt[0], bottom.a[1] - opt[1]), "a0 at the map's bottom").toBeLessThan(1e-4 * Math.hypot(...opt) + 1e-9);
    }
  });

  test("property: from the map's grid, bowlBottom is never longer than shortestAcceleration's curve by over 1e-4, collinear data included", () => {
    fc.assert(
      fc.property(segments, ({ a, b, h }) => {
        const opt = shortestAcceleration(a, b, "a0");
        const L = new AccelerationLength(a, b, "a0");
        const best = L.length(opt[0], opt[1], 1e-12);
        const f = mapFrame(a.a, opt, accelerationScale(best, h));
        const n = 9, values = new Float64Array(n * n);
        fillRows(L, f, n, 0, n, values, 1e-6);
        const m = gridMinimum(values, n, f);
        const bottom = bowlBottom(L, m.a, f.half / (n - 1), 1e-7 * f.half, f.half);
        // 1e-4 (0.01 %): the map's pattern search, steered by lengths measured coarsely while its
        // steps are wide, can stop in a long, nearly flat valley above the optimum: 1e-9..2e-8 on
        // zero-velocity data (fuzz seeds −1445756898, −2002592489), at worst 3.5e-5 in 6,000 random
        // cases (v0 = (0, −3), p1 = (1, −3), h = 0.34). Exercise 5's own data are within 1e-10 (above);
        // the comparison a student reads ("within 0.1 %") uses shortestAcceleration's length itself.
        expect(bottom.length).toBeLessThanOrEqual(best * (1 + 1e-4));
      }),
      runs(15),
    );
  }, propertyTimeout(60_000));

  test("the map shows its own walls: the rim is longer than the bottom by a visible share", () => {
    const opt = shortestAcceleration(k0, k1, "a0");
    const best = simpsonLength(opt);
    const f = mapFrame(opt, opt, accelerationScale(best, 1));
    const n = 9, values = grid(f, n, 1e-6);
    const rim = Math.min(...[0, n - 1].flatMap((j) => Array.from({ length: n }, (_, i) => values[j * n + i])));
    expect(rim / best).toBeGreaterThan(1.05);
  });

  test("frame and grid: centred, wide enough for the current a0 with a fifth to spare; corners are the grid's ends", () => {
    const f = mapFrame([1, 2], [11, -2], 3);
    expect(f).toEqual({ cx: 1, cy: 2, half: 12 });
    expect(mapFrame([1, 2], [1.5, 2], 3).half).toBe(3);
    expect(gridPoint(f, 5, 0, 0)).toEqual([-11, -10]);
    expect(gridPoint(f, 5, 4, 4)).toEqual([13, 14]);
    expect(accelerationScale(Number.NaN, 1)).toBe(1);
  });

  test("gridMinimum refines inside the cell by a parabola, and stays on the grid point at an edge", () => {
    const f: MapFrame = { cx: 0, cy: 0, half: 2 };
    const n = 5; // points −2, −1, 0, 1, 2
    const values = new Float64Array(n * n);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
      const [x, y] = gridPoint(f, n, i, j);
      values[j * n + i] = (x - 0.3) ** 2 + (y + 0.2) ** 2;
    }
    const m = gridMinimum(values, n, f);
    expect(m.a[0]).toBeCloseTo(0.3, 12);
    expect(m.a[1]).toBeCloseTo(-0.2, 12);
    const edge = new Float64Array(n * n).map((_, k) => k % n); // lowest along the left edge
    expect(gridMinimum(edge, n, f).a[0]).toBe(-2);
  });
});
