import type { Knot, Vec2 } from "../core/index";
import { describe } from "./checks";
import { handleIdFromLabel, handleKey } from "./handles";
import { decodeHash } from "./hash";
import { MAX_KNOTS } from "./limits";
import { parseNumberInput } from "./number-input";
import { parseKnots } from "./parse-knots";
import { err, ok, type Result } from "./result";
import type { AppState, Mode, ViewState } from "./state";

export { handleIdFromLabel, handleKey } from "./handles";

/** Which controls the element shows: all, only the essentials, or none (canvas only). */
export type ControlsMode = "full" | "minimal" | "none";

/** Colour theme; "auto" follows prefers-color-scheme. */
export type Theme = "light" | "dark" | "auto";

/** Whether the applet keeps the reader's work in the browser across reloads ("on", the default) or not. */
export type Remember = "on" | "off";

/** Longest value read for the short attributes (handles, view): six pairs of long numbers fit easily. */
export const MAX_SHORT_ATTRIBUTE = 2000;

function oneOf<T extends string>(name: string, choices: readonly T[], value: string): Result<T> {
  const v = value.trim();
  return (choices as readonly string[]).includes(v)
    ? ok(v as T)
    : err(`${name}: expected ${choices.map((c) => `"${c}"`).join(", ")}, got ${describe(value)}`);
}

/**
 * `handles="0,0 1,5 3,-3 4,0 5,5 1,3"`: six "x,y" pairs (q0..q5) separated by whitespace;
 * spaces around the comma are allowed. Numbers as parseNumberInput reads them.
 */
export function parseHandlesAttr(value: string): Result<Vec2[]> {
  if (value.length > MAX_SHORT_ATTRIBUTE) return err(`handles: too long (${value.length} characters; at most ${MAX_SHORT_ATTRIBUTE})`);
  // Spaces around commas are allowed; split/trim instead of /\s*,\s*/, which backtracks quadratically.
  const text = value
    .split(",")
    .map((part) => part.trim())
    .join(",");
  const pairs = text === "" ? [] : text.split(/\s+/);
  if (pairs.length !== 6) {
    return err(`handles: expected six "x,y" pairs (q0..q5), got ${pairs.length}`);
  }
  const out: Vec2[] = [];
  for (let i = 0; i < 6; i++) {
    const parts = pairs[i].split(",");
    if (parts.length !== 2) return err(`handles: q${i} should be "x,y", got ${describe(pairs[i])}`);
    const x = parseNumberInput(parts[0], `handles: q${i} x`);
    if (!x.ok) return x;
    const y = parseNumberInput(parts[1], `handles: q${i} y`);
    if (!y.ok) return y;
    out.push([x.value, y.value]);
  }
  return ok(out);
}

/**
 * `knots='[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]}, …]'`: a JSON array of 2..MAX_KNOTS knots with
 * t strictly increasing (a chain; implies piecewise mode). Messages name the knot field.
 */
export function parseKnotsAttr(value: string): Result<Knot[]> {
  if (value.length > MAX_KNOTS * 1000) return err("knots: attribute too long");
  let json: unknown;
  try {
    json = JSON.parse(value);
  } catch (e) {
    return err(`knots: not valid JSON (${e instanceof Error ? e.message : String(e)})`);
  }
  try {
    return parseKnots(json, "knots", "piecewise");
  } catch {
    return err("knots: could not be read");
  }
}

/** `mode`: "segment" or "piecewise". */
export function parseModeAttr(value: string): Result<Mode> {
  return oneOf("mode", ["segment", "piecewise"], value);
}

/**
 * `basis`: "all", "none", or the indices of the visible quintic basis functions, 0..5 in the
 * notes' order (H0 p0, H1 v0, H2 a0, H3 a1, H4 v1, H5 p1), separated by whitespace or commas,
 * optionally written "H0". Returns six booleans.
 */
export function parseBasisAttr(value: string): Result<boolean[]> {
  const v = value.trim();
  if (v === "all") return ok([true, true, true, true, true, true]);
  if (v === "none") return ok([false, false, false, false, false, false]);
  const tokens = v === "" ? [] : v.split(/[\s,]+/).filter((s) => s !== "");
  if (tokens.length === 0) return err(`basis: expected "all", "none" or indices 0–5 like "0 1 5", got ${describe(value)}`);
  const out = [false, false, false, false, false, false];
  for (const tok of tokens) {
    const m = /^[hH]?([0-5])$/.exec(tok);
    if (m === null) return err(`basis: expected "all", "none" or indices 0–5 like "0 1 5", got ${describe(tok)}`);
    out[Number(m[1])] = true;
  }
  return ok(out);
}

/** A boolean attribute `name`: present as "" or "true" → true, "false" → false, anything else an error. */
export function parseBooleanAttr(name: string, value: string): Result<boolean> {
  const v = value.trim();
  if (v === "" || v === "true" || v === name) return ok(true);
  if (v === "false") return ok(false);
  return err(`${name}: expected no value, "true" or "false", got ${describe(value)}`);
}

/** `cubic`: boolean attribute (see parseBooleanAttr). */
export function parseCubicAttr(value: string): Result<boolean> {
  return parseBooleanAttr("cubic", value);
}

/** `septic`: boolean attribute: overlay the septic (degree 7, C³) comparison (see parseBooleanAttr). */
export function parseSepticAttr(value: string): Result<boolean> {
  return parseBooleanAttr("septic", value);
}

/** `readonly`: boolean attribute (see parseBooleanAttr). */
export function parseReadonlyAttr(value: string): Result<boolean> {
  return parseBooleanAttr("readonly", value);
}

/**
 * `locked="q0 q3"` or `"p0 v2"`: handles that cannot be moved, separated by whitespace or commas.
 * Labels: q0..q5 (segment numbering) or pN / vN / aN (knot N's position / velocity /
 * acceleration). Returns the set of handleKey strings ("q1" becomes "v0"). Empty → empty set.
 * Labels for knots that do not exist are kept (they may exist after the chain grows).
 */
export function parseLockedAttr(value: string): Result<Set<string>> {
  const out = new Set<string>();
  for (const tok of value.split(/[\s,]+/)) {
    if (tok === "") continue;
    const id = handleIdFromLabel(tok);
    if (id === null) {
      return err(`locked: expected handle labels q0..q5 or pN, vN, aN (e.g. "q0 v1"), got ${describe(tok)}`);
    }
    out.add(handleKey(id));
  }
  return ok(out);
}

/** `controls`: "full", "minimal" or "none". */
export function parseControlsAttr(value: string): Result<ControlsMode> {
  return oneOf("controls", ["full", "minimal", "none"], value);
}

/** `view="xmin xmax ymin ymax"`: four finite numbers (whitespace or commas) with xmin < xmax, ymin < ymax. */
export function parseViewAttr(value: string): Result<ViewState> {
  if (value.length > MAX_SHORT_ATTRIBUTE) return err(`view: too long (${value.length} characters; at most ${MAX_SHORT_ATTRIBUTE})`);
  const tokens = value.trim().split(/[\s,]+/).filter((s) => s !== "");
  if (tokens.length !== 4) return err(`view: expected four numbers "xmin xmax ymin ymax", got ${describe(value)}`);
  const names = ["xmin", "xmax", "ymin", "ymax"] as const;
  const nums: number[] = [];
  for (let i = 0; i < 4; i++) {
    const r = parseNumberInput(tokens[i], `view: ${names[i]}`);
    if (!r.ok) return r;
    nums.push(r.value);
  }
  const [xmin, xmax, ymin, ymax] = nums;
  if (!(xmin < xmax)) return err(`view: xmax (${xmax}) must be greater than xmin (${xmin})`);
  if (!(ymin < ymax)) return err(`view: ymax (${ymax}) must be greater than ymin (${ymin})`);
  return ok({ xmin, xmax, ymin, ymax });
}

/** `theme`: "light", "dark" or "auto". */
export function parseThemeAttr(value: string): Result<Theme> {
  return oneOf("theme", ["light", "dark", "auto"], value);
}

/** `remember`: "on" (the default: the reader's work is kept across reloads) or "off". */
export function parseRememberAttr(value: string): Result<Remember> {
  return oneOf("remember", ["on", "off"], value);
}

/** `state`: a whole state as getState gives it (JSON, or a share link's hash text); messages say `state: …`. */
export function parseStateAttr(value: string): Result<AppState> {
  const r = decodeHash(value);
  if (r.ok) return r;
  // the hash reader's own messages say "hash…"; a field's ("version: missing") gets the attribute's name
  return err(r.error.startsWith("hash") ? r.error.replace(/^hash/, "state") : `state: ${r.error}`);
}
