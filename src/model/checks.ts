import type { Vec2 } from "../core/index";
import { err, ok, type Result } from "./result";

/** A short description of any value for an error message: `"abc"`, `NaN`, `an array of 3 items`. */
export function describe(value: unknown): string {
  if (value === undefined) return "nothing";
  if (value === null) return "null";
  if (typeof value === "string") {
    const s = value.length > 40 ? `${value.slice(0, 40)}…` : value;
    return JSON.stringify(s);
  }
  if (typeof value === "number") return Object.is(value, -0) ? "-0" : String(value);
  if (typeof value === "boolean" || typeof value === "bigint") return String(value);
  if (Array.isArray(value)) return `an array of ${value.length} item${value.length === 1 ? "" : "s"}`;
  if (typeof value === "object") return "an object";
  return `a ${typeof value}`;
}

/** A plain (non-array, non-null) object, or null. */
export function asRecord(value: unknown): Record<string, unknown> | null {
  return typeof value === "object" && value !== null && !Array.isArray(value)
    ? (value as Record<string, unknown>)
    : null;
}

/** A finite number with |x| ≤ `bound`; −0 becomes 0. The message names `path`. */
export function readNumber(value: unknown, path: string, bound: number): Result<number> {
  if (typeof value !== "number" || !Number.isFinite(value)) {
    return err(`${path}: expected a finite number, got ${describe(value)}`);
  }
  if (Math.abs(value) > bound) {
    return err(`${path}: too large (magnitude at most ${bound.toExponential()}), got ${value}`);
  }
  return ok(value === 0 ? 0 : value);
}

/** An array of exactly two finite numbers within `bound`. */
export function readVec2(value: unknown, path: string, bound: number): Result<Vec2> {
  if (!Array.isArray(value) || value.length !== 2) {
    return err(`${path}: expected [x, y] (two numbers), got ${describe(value)}`);
  }
  const x = readNumber(value[0], `${path}[0]`, bound);
  if (!x.ok) return x;
  const y = readNumber(value[1], `${path}[1]`, bound);
  if (!y.ok) return y;
  return ok([x.value, y.value]);
}

/** A boolean. */
export function readBoolean(value: unknown, path: string): Result<boolean> {
  return typeof value === "boolean" ? ok(value) : err(`${path}: expected true or false, got ${describe(value)}`);
}
