import type { Knot } from "../core/index";
import { asRecord, describe, readNumber, readVec2 } from "./checks";
import { MAX_COORD, MAX_KNOTS } from "./limits";
import { err, ok, type Result } from "./result";
import type { Mode } from "./state";

/** One knot {t, p, v, a} (and optionally j, the jerk) at `path`; `defaultT` is used when t is missing (segment mode), else t is required. */
function parseKnot(value: unknown, path: string, defaultT: number | null): Result<Knot> {
  const rec = asRecord(value);
  if (rec === null) return err(`${path}: expected a knot {t, p, v, a}, got ${describe(value)}`);
  let t: number;
  if (rec.t === undefined && defaultT !== null) {
    t = defaultT;
  } else {
    const r = readNumber(rec.t, `${path}.t`, MAX_COORD);
    if (!r.ok) return r;
    t = r.value;
  }
  const p = readVec2(rec.p, `${path}.p`, MAX_COORD);
  if (!p.ok) return p;
  const v = readVec2(rec.v, `${path}.v`, MAX_COORD);
  if (!v.ok) return v;
  const a = readVec2(rec.a, `${path}.a`, MAX_COORD);
  if (!a.ok) return a;
  const knot: Knot = { t, p: p.value, v: v.value, a: a.value };
  // the jerk, for the septic comparison: optional (absent = [0, 0]), as strict as the rest
  if (rec.j !== undefined) {
    const j = readVec2(rec.j, `${path}.j`, MAX_COORD);
    if (!j.ok) return j;
    knot.j = j.value;
  }
  return ok(knot);
}

/**
 * A knot list at `path` (e.g. "knots", "chain") under the rules of `mode`:
 * segment — exactly two knots at t = 0 and t = 1 (t may be omitted);
 * piecewise — 2 to MAX_KNOTS knots with t strictly increasing.
 * Coordinates and times are finite with magnitude ≤ MAX_COORD. Fresh arrays; −0 becomes 0.
 */
export function parseKnots(value: unknown, path: string, mode: Mode): Result<Knot[]> {
  if (!Array.isArray(value)) return err(`${path}: expected an array of knots, got ${describe(value)}`);
  const n = value.length;
  if (mode === "segment" && n !== 2) {
    return err(`${path}: segment mode needs exactly 2 knots, got ${n}`);
  }
  if (n < 2) return err(`${path}: needs at least 2 knots, got ${n}`);
  if (n > MAX_KNOTS) return err(`${path}: at most ${MAX_KNOTS} knots, got ${n}`);
  const knots: Knot[] = [];
  for (let i = 0; i < n; i++) {
    const at = `${path}[${i}]`;
    const k = parseKnot(value[i], at, mode === "segment" ? i : null);
    if (!k.ok) return k;
    if (mode === "segment" && k.value.t !== i) {
      return err(`${at}.t: segment mode needs t = ${i}, got ${k.value.t}`);
    }
    if (i > 0 && !(k.value.t > knots[i - 1].t)) {
      return err(`${at}.t: must be greater than ${path}[${i - 1}].t (${knots[i - 1].t}), got ${k.value.t}`);
    }
    knots.push(k.value);
  }
  return ok(knots);
}
