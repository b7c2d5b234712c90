import type { Knot, Vec2 } from "../core/index";
import { asRecord, describe, readBoolean, readNumber, readVec2 } from "./checks";
import { defaultLimits, defaultPlay, defaultSixTimes } from "./defaults";
import { MAX_COORD, MAX_DURATION, MAX_LIMIT, MAX_OBSTACLES, MIN_DURATION, MIN_INTERVAL } from "./limits";
import { parseKnots } from "./parse-knots";
import { err, ok, type Result } from "./result";
import type { Figure7State, LimitsState, ObstacleState, PlayState, SixPointsState } from "./state";

// Parsers of the "Motion and exercises" fields of AppState. Each takes the raw field (undefined
// when missing: then the default) and returns a fresh value or an error naming the field path.

/** play: {duration (MIN_DURATION..MAX_DURATION seconds), loop}; either may be missing. */
export function parsePlay(value: unknown, path = "play"): Result<PlayState> {
  const def = defaultPlay();
  if (value === undefined) return ok(def);
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected an object {duration, loop}, got ${describe(value)}`);
  let { duration, loop } = def;
  if (rec.duration !== undefined) {
    const r = readNumber(rec.duration, `${path}.duration`, Number.MAX_VALUE);
    if (!r.ok) return r;
    if (r.value < MIN_DURATION || r.value > MAX_DURATION) {
      return err(`${path}.duration: expected ${MIN_DURATION} to ${MAX_DURATION} seconds, got ${r.value}`);
    }
    duration = r.value;
  }
  if (rec.loop !== undefined) {
    const r = readBoolean(rec.loop, `${path}.loop`);
    if (!r.ok) return r;
    loop = r.value;
  }
  return ok({ duration, loop });
}

/** figure7: null or {paths: exactly three two-knot paths at t = 0 and 1 (t may be omitted)}. */
export function parseFigure7(value: unknown, path = "figure7"): Result<Figure7State | null> {
  if (value === undefined || value === null) return ok(null);
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected null or an object {paths}, got ${describe(value)}`);
  const paths = rec.paths;
  if (!Array.isArray(paths) || paths.length !== 3) {
    return err(`${path}.paths: expected exactly 3 paths (one per control point), got ${describe(paths)}`);
  }
  const out: [Knot, Knot][] = [];
  for (let i = 0; i < 3; i++) {
    const r = parseKnots(paths[i], `${path}.paths[${i}]`, "segment");
    if (!r.ok) return r;
    out.push([r.value[0], r.value[1]]);
  }
  return ok({ paths: out });
}

/** Six strictly increasing finite times (|t| ≤ MAX_COORD) with times[5] − times[0] ≥ MIN_INTERVAL. */
export function checkSixTimes(value: unknown, path: string): Result<number[]> {
  if (!Array.isArray(value) || value.length !== 6) return err(`${path}: expected six times, got ${describe(value)}`);
  const out: number[] = [];
  for (let i = 0; i < 6; i++) {
    const r = readNumber(value[i], `${path}[${i}]`, MAX_COORD);
    if (!r.ok) return r;
    if (i > 0 && !(r.value > out[i - 1])) {
      return err(`${path}[${i}]: must be greater than ${path}[${i - 1}] (${out[i - 1]}), got ${r.value}`);
    }
    out.push(r.value);
  }
  if (!(out[5] - out[0] >= MIN_INTERVAL)) {
    return err(`${path}[5]: must exceed ${path}[0] (${out[0]}) by at least ${MIN_INTERVAL}, got ${out[5]}`);
  }
  return ok(out);
}

/** Six points [x, y], |coordinate| ≤ MAX_COORD. */
export function checkSixPoints(value: unknown, path: string): Result<Vec2[]> {
  if (!Array.isArray(value) || value.length !== 6) return err(`${path}: expected six points [x, y], got ${describe(value)}`);
  const out: Vec2[] = [];
  for (let i = 0; i < 6; i++) {
    const r = readVec2(value[i], `${path}[${i}]`, MAX_COORD);
    if (!r.ok) return r;
    out.push(r.value);
  }
  return ok(out);
}

/** sixPoints: null or {points: six [x, y], times: six increasing numbers (missing: 0, 0.2, …, 1)}. */
export function parseSixPoints(value: unknown, path = "sixPoints"): Result<SixPointsState | null> {
  if (value === undefined || value === null) return ok(null);
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected null or an object {points, times}, got ${describe(value)}`);
  const points = checkSixPoints(rec.points, `${path}.points`);
  if (!points.ok) return points;
  let times = defaultSixTimes();
  if (rec.times !== undefined) {
    const r = checkSixTimes(rec.times, `${path}.times`);
    if (!r.ok) return r;
    times = r.value;
  }
  return ok({ points: points.value, times });
}

/** interval: [t0, t1], finite, |t| ≤ MAX_COORD, t1 − t0 ≥ MIN_INTERVAL. */
export function parseInterval(value: unknown, path = "interval"): Result<[number, number]> {
  if (value === undefined) return ok([0, 1]);
  if (!Array.isArray(value) || value.length !== 2) return err(`${path}: expected [t0, t1] (two numbers), got ${describe(value)}`);
  const a = readNumber(value[0], `${path}[0]`, MAX_COORD);
  if (!a.ok) return a;
  const b = readNumber(value[1], `${path}[1]`, MAX_COORD);
  if (!b.ok) return b;
  if (!(b.value - a.value >= MIN_INTERVAL)) {
    return err(`${path}[1]: must exceed t0 (${a.value}) by at least ${MIN_INTERVAL}, got ${b.value}`);
  }
  return ok([a.value, b.value]);
}

/** One limit: null, or a positive finite number ≤ MAX_LIMIT. */
export function checkLimit(value: unknown, path: string): Result<number | null> {
  if (value === null) return ok(null);
  const r = readNumber(value, path, MAX_LIMIT);
  if (!r.ok) return err(`${r.error} (or null for no limit)`);
  if (!(r.value > 0)) return err(`${path}: must be positive (or null for no limit), got ${r.value}`);
  return r;
}

/** limits: {speed, acceleration}, each null or positive; either may be missing (null). */
export function parseLimits(value: unknown, path = "limits"): Result<LimitsState> {
  const out = defaultLimits();
  if (value === undefined) return ok(out);
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected an object {speed, acceleration}, got ${describe(value)}`);
  for (const key of ["speed", "acceleration"] as const) {
    if (rec[key] === undefined) continue;
    const r = checkLimit(rec[key], `${path}.${key}`);
    if (!r.ok) return r;
    out[key] = r.value;
  }
  return ok(out);
}

/** One obstacle {xmin, ymin, xmax, ymax}: finite, |x| ≤ MAX_COORD, xmin < xmax, ymin < ymax. */
export function parseObstacle(value: unknown, path: string): Result<ObstacleState> {
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected a rectangle {xmin, ymin, xmax, ymax}, got ${describe(value)}`);
  const o: Record<string, number> = {};
  for (const key of ["xmin", "ymin", "xmax", "ymax"] as const) {
    const r = readNumber(rec[key], `${path}.${key}`, MAX_COORD);
    if (!r.ok) return r;
    o[key] = r.value;
  }
  if (!(o.xmin < o.xmax)) return err(`${path}.xmax: must be greater than xmin (${o.xmin}), got ${o.xmax}`);
  if (!(o.ymin < o.ymax)) return err(`${path}.ymax: must be greater than ymin (${o.ymin}), got ${o.ymax}`);
  return ok({ xmin: o.xmin, ymin: o.ymin, xmax: o.xmax, ymax: o.ymax });
}

/** obstacles: an array of at most MAX_OBSTACLES rectangles (missing: []). */
export function parseObstacles(value: unknown, path = "obstacles"): Result<ObstacleState[]> {
  if (value === undefined) return ok([]);
  if (!Array.isArray(value)) return err(`${path}: expected an array of rectangles, got ${describe(value)}`);
  if (value.length > MAX_OBSTACLES) return err(`${path}: at most ${MAX_OBSTACLES} obstacles, got ${value.length}`);
  const out: ObstacleState[] = [];
  for (let i = 0; i < value.length; i++) {
    const r = parseObstacle(value[i], `${path}[${i}]`);
    if (!r.ok) return r;
    out.push(r.value);
  }
  return ok(out);
}
