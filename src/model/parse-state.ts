import type { Knot } from "../core/index";
import { asRecord, describe, readBoolean, readNumber } from "./checks";
import { defaultBasis } from "./defaults";
import { fittedView } from "./fit-view";
import { MAX_VIEW } from "./limits";
import { parseKnots } from "./parse-knots";
import { parseFigure7, parseInterval, parseLimits, parseObstacles, parsePlay, parseSixPoints } from "./parse-extras";
import { err, ok, type Result } from "./result";
import type { AppState, BasisState, Mode, ViewState } from "./state";
import { clampView } from "./view-span";

function parseMode(value: unknown): Result<Mode> {
  return value === "segment" || value === "piecewise"
    ? ok(value)
    : err(`mode: expected "segment" or "piecewise", got ${describe(value)}`);
}

/** basis: every field optional (filled from defaultBasis); quintic is exactly six booleans, derivative 0, 1 or 2. */
function parseBasis(value: unknown): Result<BasisState> {
  const def = defaultBasis();
  if (value === undefined) return ok(def);
  const rec = asRecord(value);
  if (rec === null) return err(`basis: expected an object {visible, quintic, cubic, scaled, derivative, septic}, got ${describe(value)}`);
  const flags = { visible: def.visible, cubic: def.cubic, scaled: def.scaled, septic: def.septic };
  let derivative = def.derivative;
  if (rec.derivative !== undefined) {
    const d = rec.derivative;
    if (d !== 0 && d !== 1 && d !== 2) return err(`basis.derivative: expected 0 (H), 1 (H′) or 2 (H″), got ${describe(d)}`);
    derivative = d;
  }
  for (const key of ["visible", "cubic", "scaled", "septic"] as const) {
    if (rec[key] === undefined) continue;
    const r = readBoolean(rec[key], `basis.${key}`);
    if (!r.ok) return r;
    flags[key] = r.value;
  }
  let quintic = def.quintic;
  if (rec.quintic !== undefined) {
    const q = rec.quintic;
    if (!Array.isArray(q) || q.length !== 6) {
      return err(`basis.quintic: expected six booleans (H0..H5), got ${describe(q)}`);
    }
    quintic = [];
    for (let i = 0; i < 6; i++) {
      const r = readBoolean(q[i], `basis.quintic[${i}]`);
      if (!r.ok) return r;
      quintic.push(r.value);
    }
  }
  return ok({ visible: flags.visible, quintic, cubic: flags.cubic, scaled: flags.scaled, derivative, septic: flags.septic });
}

/**
 * view: all four numbers, finite, |x| ≤ MAX_VIEW, xmin < xmax and ymin < ymax; a view too small
 * for its distance from the origin is widened around its centre (see clampView), not refused.
 */
export function parseView(value: unknown, path = "view"): Result<ViewState> {
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected an object {xmin, xmax, ymin, ymax}, got ${describe(value)}`);
  const out: Record<string, number> = {};
  for (const key of ["xmin", "xmax", "ymin", "ymax"] as const) {
    const r = readNumber(rec[key], `${path}.${key}`, MAX_VIEW);
    if (!r.ok) return r;
    out[key] = r.value;
  }
  const v = out as unknown as ViewState;
  if (!(v.xmin < v.xmax)) return err(`${path}.xmax: must be greater than xmin (${v.xmin}), got ${v.xmax}`);
  if (!(v.ymin < v.ymax)) return err(`${path}.ymax: must be greater than ymin (${v.ymin}), got ${v.ymax}`);
  return ok(clampView(v).view);
}

function parseUnchecked(input: unknown): Result<AppState> {
  const rec = asRecord(input);
  if (rec === null) return err(`state: expected an object, got ${describe(input)}`);
  if (rec.version !== 1) {
    return rec.version === undefined
      ? err("version: missing (expected 1)")
      : err(`version: unsupported version ${describe(rec.version)} (this applet reads version 1)`);
  }
  const mode = parseMode(rec.mode);
  if (!mode.ok) return mode;
  const knots = parseKnots(rec.knots, "knots", mode.value);
  if (!knots.ok) return knots;

  let chain: Knot[] | null = null;
  if (rec.chain !== undefined && rec.chain !== null) {
    const c = parseKnots(rec.chain, "chain", "piecewise");
    if (!c.ok) return c;
    // The chain only means something in segment mode; in piecewise mode the knots are the chain.
    chain = mode.value === "segment" ? c.value : null;
  }

  const basis = parseBasis(rec.basis);
  if (!basis.ok) return basis;

  let view: ViewState;
  if (rec.view === undefined) {
    view = fittedView(knots.value);
  } else {
    const v = parseView(rec.view);
    if (!v.ok) return v;
    view = v.value;
  }

  const k = knots.value;
  const t0 = k[0].t, t1 = k[k.length - 1].t;
  let t = (t0 + t1) / 2;
  if (rec.t !== undefined) {
    const r = readNumber(rec.t, "t", Number.MAX_VALUE);
    if (!r.ok) return r;
    t = Math.min(t1, Math.max(t0, r.value));
  }

  let motion = false;
  if (rec.motion !== undefined) {
    const r = readBoolean(rec.motion, "motion");
    if (!r.ok) return r;
    motion = r.value;
  }

  const play = parsePlay(rec.play);
  if (!play.ok) return play;
  let comb = false;
  if (rec.comb !== undefined) {
    const r = readBoolean(rec.comb, "comb");
    if (!r.ok) return r;
    comb = r.value;
  }
  let arrows = false;
  if (rec.arrows !== undefined) {
    const r = readBoolean(rec.arrows, "arrows");
    if (!r.ok) return r;
    arrows = r.value;
  }
  const figure7 = parseFigure7(rec.figure7);
  if (!figure7.ok) return figure7;
  const sixPoints = parseSixPoints(rec.sixPoints);
  if (!sixPoints.ok) return sixPoints;
  const interval = parseInterval(rec.interval);
  if (!interval.ok) return interval;
  const limits = parseLimits(rec.limits);
  if (!limits.ok) return limits;
  const obstacles = parseObstacles(rec.obstacles);
  if (!obstacles.ok) return obstacles;

  return ok({
    version: 1,
    mode: mode.value,
    knots: k,
    chain,
    basis: basis.value,
    view,
    t,
    motion,
    play: play.value,
    comb,
    arrows,
    figure7: figure7.value,
    sixPoints: sixPoints.value,
    interval: interval.value,
    limits: limits.value,
    obstacles: obstacles.value,
  });
}

/**
 * Validates any value (from JSON, a URL hash, setState, a file) as an AppState, version 1.
 * Strict: wrong types, non-finite or too-large numbers (MAX_COORD), wrong lengths and unsorted
 * knot times are errors whose message starts with the field path, e.g.
 * `knots[1].v[0]: expected a finite number, got "abc"`.
 * Lenient where it is harmless: `basis` (or any of its fields), `view` (fitted to the curve),
 * `t` (middle of the range), `motion` (false) and `chain` (null) may be missing, and so may the
 * motion-and-exercises fields (defaults: play {duration 4, loop false}, comb false, arrows false, figure7 null,
 * sixPoints null (its times default to 0, 0.2, …, 1), interval [0, 1], limits {speed null,
 * acceleration null}, obstacles []; play and limits may be partial); segment-mode
 * knots may omit t; `t` is clamped into the knots' range; `chain` is dropped in piecewise mode;
 * unknown fields are ignored; −0 becomes 0. Never throws; the result shares nothing with `input`.
 */
export function parseState(input: unknown): Result<AppState> {
  try {
    return parseUnchecked(input);
  } catch (e) {
    // Only exotic inputs get here (throwing getters, proxies, revoked objects).
    return err(`state: could not be read (${e instanceof Error ? e.message : String(e)})`);
  }
}

function copyKnots(knots: readonly Knot[]): Knot[] {
  return knots.map((k) => {
    const out: Knot = { t: k.t, p: [k.p[0], k.p[1]], v: [k.v[0], k.v[1]], a: [k.a[0], k.a[1]] };
    if (k.j) out.j = [k.j[0], k.j[1]];
    return out;
  });
}

/** A plain-JSON deep copy of `state` (fresh arrays and objects, no shared references, no extra fields). */
export function serializeState(state: AppState): AppState {
  return {
    version: 1,
    mode: state.mode,
    knots: copyKnots(state.knots),
    chain: state.chain === null ? null : copyKnots(state.chain),
    basis: {
      visible: state.basis.visible,
      quintic: [...state.basis.quintic],
      cubic: state.basis.cubic,
      scaled: state.basis.scaled,
      derivative: state.basis.derivative,
      septic: state.basis.septic,
    },
    view: { xmin: state.view.xmin, xmax: state.view.xmax, ymin: state.view.ymin, ymax: state.view.ymax },
    t: state.t,
    motion: state.motion,
    play: { duration: state.play.duration, loop: state.play.loop },
    comb: state.comb,
    arrows: state.arrows,
    figure7: state.figure7 === null ? null : { paths: state.figure7.paths.map((p) => copyKnots(p) as [Knot, Knot]) },
    sixPoints:
      state.sixPoints === null
        ? null
        : { points: state.sixPoints.points.map((p) => [p[0], p[1]] as const), times: [...state.sixPoints.times] },
    interval: [state.interval[0], state.interval[1]],
    limits: { speed: state.limits.speed, acceleration: state.limits.acceleration },
    obstacles: state.obstacles.map((o) => ({ xmin: o.xmin, ymin: o.ymin, xmax: o.xmax, ymax: o.ymax })),
  };
}
