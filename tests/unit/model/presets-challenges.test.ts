// Presets (one-click examples) and challenges: states built here that pass and fail each.
import { describe, expect, test } from "vitest";
import { QuinticSpline, chordDeviation, handlesFromKnots, interiorMinSpeed, obstacleHits, selfIntersects, type Knot, type Vec2 } from "../../../src/core/index";
import { CHALLENGES, loopSamples, reversesAt } from "../../../src/model/challenges";
import { defaultState } from "../../../src/model/defaults";
import { parseState } from "../../../src/model/parse-state";
import { PRESETS, presetById } from "../../../src/model/presets";
import type { AppState } from "../../../src/model/state";
import { expectValidState } from "./helpers";

const k = (t: number, p: Vec2, v: Vec2, a: Vec2): Knot => ({ t, p, v, a });
const seg = (k0: Knot, k1: Knot, extra: Partial<AppState> = {}): AppState => ({ ...defaultState(), knots: [k0, k1], ...extra });
const preset = (id: string): AppState => presetById(id)!.state();
const spline = (s: AppState): QuinticSpline => new QuinticSpline(s.knots);

describe("PRESETS", () => {
  test("unique ids; every state passes parseState unchanged, frames its curve, and is fresh each call", () => {
    expect(new Set(PRESETS.map((p) => p.id)).size).toBe(PRESETS.length);
    for (const p of PRESETS) {
      expect(p.name.length).toBeGreaterThan(0);
      expect(p.description.length).toBeGreaterThan(0);
      const s = p.state();
      const r = parseState(JSON.parse(JSON.stringify(s)));
      expect(r.ok, `${p.id}: ${r.ok ? "" : r.error}`).toBe(true);
      if (r.ok) expect(r.value).toEqual(s);
      expectValidState(s);
      const b = spline(s).bounds();
      expect(b.xmin).toBeGreaterThanOrEqual(s.view.xmin);
      expect(b.xmax).toBeLessThanOrEqual(s.view.xmax);
      expect(b.ymin).toBeGreaterThanOrEqual(s.view.ymin);
      expect(b.ymax).toBeLessThanOrEqual(s.view.ymax);
      const again = p.state();
      expect(again).toEqual(s);
      expect(again.knots).not.toBe(s.knots);
    }
    expect(presetById("nope")).toBeUndefined();
  });

  test("default is the applet's start", () => {
    expect(preset("default")).toEqual(defaultState());
  });

  test("exercise-1 passes through the six points at t = 0, 0.2, …, 1", () => {
    const s = preset("exercise-1");
    expect(s.sixPoints!.points).toEqual([[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]]);
    const c = spline(s);
    s.sixPoints!.points.forEach((p, i) => {
      const q = c.point(i / 5);
      expect(Math.hypot(q[0] - p[0], q[1] - p[1])).toBeLessThan(1e-12);
    });
  });

  test("exercise-5 has the exercise's data with a0 = 0", () => {
    expect(preset("exercise-5").knots).toEqual([k(0, [1, 0], [1, 1], [0, 0]), k(1, [2, 2], [1, -1], [0, 0])]);
  });

  test("figure-7 has three paths; the view holds every path", () => {
    const s = preset("figure-7");
    expect(s.figure7!.paths).toHaveLength(3);
    for (const p of s.figure7!.paths) {
      const b = new QuinticSpline(p).bounds();
      expect(b.xmin).toBeGreaterThanOrEqual(s.view.xmin);
      expect(b.xmax).toBeLessThanOrEqual(s.view.xmax);
      expect(b.ymin).toBeGreaterThanOrEqual(s.view.ymin);
      expect(b.ymax).toBeLessThanOrEqual(s.view.ymax);
    }
  });

  test("figure-8 is a closed piecewise chain that crosses itself near the origin", () => {
    const s = preset("figure-8");
    expect(s.mode).toBe("piecewise");
    expect(s.knots.length).toBe(9);
    const c = spline(s);
    expect(c.point(0)[0]).toBeCloseTo(c.point(8)[0], 12);
    expect(selfIntersects(c)).toBe(true);
    // the chain follows the Lissajous curve x = 2 sin θ, y = sin 2θ closely between knots
    const th = (Math.PI / 4) * 0.5;
    expect(c.point(0.5)[0]).toBeCloseTo(2 * Math.sin(th), 3);
    expect(c.point(0.5)[1]).toBeCloseTo(Math.sin(2 * th), 3);
  });

  test("shapes: the loop loops, the cusp stops and reverses at t = 1/2, the line stays straight, the S does not loop", () => {
    expect(selfIntersects(spline(preset("loop")))).toBe(true);
    const cusp = spline(preset("cusp"));
    const m = interiorMinSpeed(cusp)!;
    expect(m.t).toBeCloseTo(0.5, 9);
    expect(m.value).toBeLessThan(1e-9);
    expect(reversesAt(cusp, m.t)).toBe(true);
    const line = chordDeviation(spline(preset("straight")));
    expect(line.maxOffset).toBeLessThan(1e-12);
    expect(selfIntersects(spline(preset("s-curve")))).toBe(false);
  });

  test("every segment preset opens with its six handles and its obstacles in view (exercise 1 frames its points: its accelerations run to hundreds)", () => {
    for (const p of PRESETS) {
      const s = p.state();
      if (s.mode !== "segment" || p.id === "exercise-1") continue;
      const inside = ([x, y]: readonly number[]) => x >= s.view.xmin && x <= s.view.xmax && y >= s.view.ymin && y <= s.view.ymax;
      for (const q of handlesFromKnots(s.knots[0], s.knots[1])) expect(inside(q), `${p.id}: handle ${q}`).toBe(true);
      for (const o of s.obstacles) expect(inside([o.xmin, o.ymin]) && inside([o.xmax, o.ymax]), `${p.id}: obstacle`).toBe(true);
    }
  });

  test("obstacle-course: the straight start runs through the obstacle", () => {
    const s = preset("obstacle-course");
    expect(obstacleHits(spline(s), s.obstacles).length).toBe(1);
  });
});

describe("CHALLENGES", () => {
  const byId = (id: string) => CHALLENGES.find((c) => c.id === id)!;
  const check = (id: string, s: AppState) => byId(id).check(s, spline(s));

  test("ids are unique and every challenge has a title and hint", () => {
    expect(new Set(CHALLENGES.map((c) => c.id)).size).toBe(CHALLENGES.length);
    for (const c of CHALLENGES) expect(c.title.length * c.hint.length).toBeGreaterThan(0);
  });

  test("target: a line through (2, 1.5) passes; 0.04 off passes; 0.06 off fails", () => {
    const through = seg(k(0, [0, 0], [4, 3], [0, 0]), k(1, [4, 3], [4, 3], [0, 0]));
    expect(check("target", through).done).toBe(true);
    // horizontal line y = 1.5 + d: distance d
    const at = (d: number): AppState => seg(k(0, [0, 1.5 + d], [4, 0], [0, 0]), k(1, [4, 1.5 + d], [4, 0], [0, 0]));
    expect(check("target", at(0.04)).done).toBe(true);
    const miss = check("target", at(0.06));
    expect(miss.done).toBe(false);
    expect(miss.detail).toContain("0.06");
  });

  test("loop: the loop preset passes, the default S fails", () => {
    expect(check("loop", preset("loop")).done).toBe(true);
    expect(check("loop", preset("s-curve")).done).toBe(false);
  });

  test("loop on a long chain: fewer samples per segment (about 8192 in all, at least 16), a one-segment loop still found", () => {
    expect([1, 64, 65, 200, 1000].map(loopSamples)).toEqual([128, 128, 126, 40, 16]);
    // 200 unit segments along the x axis; segment 100 is the loop preset's (steep end velocities
    // that cross), so the curve crosses itself there and nowhere before.
    const knots = Array.from({ length: 201 }, (_, i) => k(i, [i, 0], i === 100 ? [8, 8] : i === 101 ? [8, -8] : [1, 0], [0, 0]));
    const chain: AppState = { ...defaultState(), mode: "piecewise", knots };
    expect(selfIntersects(spline(chain))).toBe(true);
    const result = check("loop", chain);
    expect(result.done).toBe(true);
    expect(result.detail).toMatch(/t = (99|100)\./);
    const straight: AppState = { ...chain, knots: knots.map((kn) => ({ ...kn, v: [1, 0] as Vec2 })) };
    expect(check("loop", straight).done).toBe(false);
  });

  test("cusp: the cusp preset passes; slowing without reversing and a smooth curve fail", () => {
    expect(check("cusp", preset("cusp")).done).toBe(true);
    // x = t³-like stop in the middle without reversal: c(t) = ((2t − 1)³, 0) shifted, v = 0 at t = 1/2
    const pause = seg(k(0, [-1, 0], [6, 0], [-24, 0]), k(1, [1, 0], [6, 0], [24, 0]));
    const m = interiorMinSpeed(spline(pause))!;
    expect(m.value).toBeLessThan(1e-9);
    const r = check("cusp", pause);
    expect(r.done).toBe(false);
    expect(r.detail).toContain("does not reverse");
    expect(check("cusp", preset("s-curve")).done).toBe(false);
  });

  test("cusp: a speed that only rises then falls has no slowest interior point (not its maximum)", () => {
    // the straight line preset: |c′| rises to a peak mid-way and falls; no interior minimum
    const line = spline(preset("straight"));
    const speeds = Array.from({ length: 2001 }, (_, i) => Math.hypot(...line.derivative(i / 2000, 1)));
    const peak = speeds.indexOf(Math.max(...speeds));
    expect(peak).toBeGreaterThan(0);
    expect(peak).toBeLessThan(2000);
    expect(speeds.every((v, i) => i === 0 || (i <= peak ? v >= speeds[i - 1] - 1e-12 : v <= speeds[i - 1] + 1e-12))).toBe(true);
    expect(interiorMinSpeed(line)).toBeNull();
    const r = check("cusp", preset("straight"));
    expect(r.done).toBe(false);
    expect(r.detail).not.toMatch(/Slowest speed/);
  });

  test("interiorMinSpeed is the smallest interior local minimum of a dense sampling (at or below it, within 1e-5), chains included", () => {
    const curves = [preset("s-curve"), preset("loop"), preset("figure-8"), preset("cusp")].map(spline);
    for (const c of curves) {
      const n = 4000 * c.segmentCount;
      const ts = Array.from({ length: n + 1 }, (_, i) => c.start + ((c.end - c.start) * i) / n);
      const v = ts.map((t) => Math.hypot(...c.derivative(t, 1)));
      const minima = v.filter((x, i) => i > 0 && i < n && x <= v[i - 1] && x <= v[i + 1]);
      const m = interiorMinSpeed(c);
      if (minima.length === 0) expect(m).toBeNull();
      else {
        // the exact minimum lies at or below the sampled one; 4000 samples a segment are within 1e-5
        expect(m!.value).toBeLessThanOrEqual(Math.min(...minima) + 1e-12);
        expect(m!.value).toBeGreaterThan(Math.min(...minima) - 1e-5);
      }
    }
  });

  test("straight: collinear data pass; a bend of 1e-2 × chord and an overshoot along the line fail", () => {
    expect(check("straight", preset("straight")).done).toBe(true);
    const bent = seg(k(0, [0, 0], [1, 0], [0, 0]), k(1, [1, 0], [1, 0.06], [0, 0]));
    expect(chordDeviation(spline(bent)).maxOffset).toBeGreaterThan(1e-3);
    expect(check("straight", bent).done).toBe(false);
    const over = seg(k(0, [0, 0], [4, 0], [0, 0]), k(1, [1, 0], [-2, 0], [0, 0]));
    const r = check("straight", over);
    expect(r.done).toBe(false);
    expect(r.detail).toContain("overshoots");
    const point = seg(k(0, [1, 1], [0, 0], [0, 0]), k(1, [1, 1], [0, 0], [0, 0]));
    expect(check("straight", point).done).toBe(false);
  });

  test("short: a straight line passes, the loop fails, a closed curve fails", () => {
    expect(check("short", preset("straight")).done).toBe(true);
    expect(check("short", preset("loop")).done).toBe(false);
    expect(check("short", seg(k(0, [0, 0], [1, 1], [0, 0]), k(1, [0, 0], [1, -1], [0, 0]))).done).toBe(false);
  });

  test("avoid: needs obstacles and limits; hit or limit break fails; a detour within the limits passes", () => {
    expect(check("avoid", preset("straight")).detail).toContain("obstacle");
    const course = preset("obstacle-course");
    expect(check("avoid", { ...course, limits: { speed: null, acceleration: null } }).detail).toContain("limit");
    const hit = check("avoid", course);
    expect(hit.done).toBe(false);
    expect(hit.detail).toContain("hits obstacle 1");
    // a detour below the obstacle: the same ends with the middle pulled down by the accelerations
    const detour = { ...course, knots: [k(0, [0, 0], [4, -4], [0, 0]), k(1, [4, 0], [4, 4], [0, 0])] };
    expect(obstacleHits(spline(detour), detour.obstacles)).toEqual([]);
    const ok = check("avoid", detour);
    expect(ok.detail).toBe("Clear of every obstacle and within the limits.");
    expect(ok.done).toBe(true);
    const tooFast = check("avoid", { ...detour, limits: { speed: 2, acceleration: null } });
    expect(tooFast.done).toBe(false);
    expect(tooFast.detail).toContain("too fast");
  });
});
