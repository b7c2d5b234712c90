/**
 * Argument checks shared by the core. Every check throws at the boundary, with a message
 * that names the function, the field and the offending value, so that no NaN travels on.
 * `TypeError` when the value has the wrong type, `RangeError` when it is a number (or a
 * list) outside what is allowed.
 */

import type { Vec2 } from "./vec";

/** A short, human-readable rendering of any value for an error message. */
export function describe(value: unknown): string {
  if (typeof value === "number") return Object.is(value, -0) ? "-0" : String(value);
  if (typeof value === "string") return JSON.stringify(value);
  if (value === null || value === undefined || typeof value === "boolean") return String(value);
  if (typeof value === "bigint") return `${value}n`;
  if (Array.isArray(value)) {
    const items = value.slice(0, 6).map(describe).join(", ");
    return `[${value.length > 6 ? `${items}, … (${value.length} items)` : items}]`;
  }
  if (typeof value === "function") return "a function";
  return "an object";
}

function prefix(where: string): string {
  return where === "" ? "" : `${where}: `;
}

/** Throws unless `value` is a finite number; returns it. */
export function requireFinite(value: unknown, field: string, where: string): number {
  if (typeof value !== "number") {
    throw new TypeError(`${prefix(where)}${field} must be a finite number (got ${describe(value)})`);
  }
  if (!Number.isFinite(value)) {
    throw new RangeError(`${prefix(where)}${field} must be a finite number (got ${describe(value)})`);
  }
  return value;
}

/** Throws unless `value` is a pair `[x, y]` of finite numbers; returns a new frozen pair. */
export function requireVec2(value: unknown, field: string, where: string): Vec2 {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value)) {
    throw new TypeError(`${prefix(where)}${field} must be an [x, y] pair (got ${describe(value)})`);
  }
  const list = value as ArrayLike<unknown>;
  if (list.length !== 2) {
    throw new RangeError(`${prefix(where)}${field} must be an [x, y] pair (got ${list.length} items)`);
  }
  const x = requireFinite(list[0], `${field}[0]`, where);
  const y = requireFinite(list[1], `${field}[1]`, where);
  return Object.freeze([x, y] as const);
}

/** Throws unless `value` is a whole number ≥ 0 (a derivative order); returns it. */
export function requireOrder(value: unknown, field: string, where: string): number {
  if (typeof value !== "number") {
    throw new TypeError(`${prefix(where)}${field} must be a whole number ≥ 0 (got ${describe(value)})`);
  }
  if (!Number.isInteger(value) || value < 0) {
    throw new RangeError(`${prefix(where)}${field} must be a whole number ≥ 0 (got ${describe(value)})`);
  }
  return value;
}

/** Throws unless `value` is an array (or array-like) with exactly / at least `count` items. */
export function requireList(
  value: unknown,
  field: string,
  where: string,
  count: number,
  exactly: boolean,
): ArrayLike<unknown> {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value)) {
    throw new TypeError(`${prefix(where)}${field} must be an array (got ${describe(value)})`);
  }
  const list = value as ArrayLike<unknown>;
  if (exactly ? list.length !== count : list.length < count) {
    const want = exactly ? `exactly ${count}` : `at least ${count}`;
    throw new RangeError(`${prefix(where)}${field} must have ${want} items (got ${list.length})`);
  }
  return list;
}
