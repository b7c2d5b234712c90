import { MAX_COORD } from "./limits";
import { err, ok, type Result } from "./result";

/**
 * Decimal with optional sign, fraction and exponent; no hex, no "Infinity", no thousands
 * separators. Unambiguous (each character has one way to match), so it runs in linear time.
 */
const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?$/i;

/** Longest number text read (more digits than a double holds, with room for sign and exponent). */
export const MAX_NUMBER_TEXT = 64;

/**
 * Reads a number typed by the user into the input labelled `field` (e.g. "v0 x").
 * Trims; accepts "1", "-2.5", ".5", "1e-3", "+3" and "−1" (U+2212 minus sign, as typeset).
 * Rejects empty text, anything else non-numeric, and magnitudes above `bound` (MAX_COORD).
 * −0 becomes 0. Messages: `v0 x: "abc" is not a number`.
 */
export function parseNumberInput(text: string, field: string, bound: number = MAX_COORD): Result<number> {
  const s = text.trim().replace(/^\u2212/, "-").replace(/e\u2212/i, "e-");
  if (s === "") return err(`${field}: enter a number`);
  const shown = s.length > 40 ? `${s.slice(0, 40)}…` : s;
  if (s.length > MAX_NUMBER_TEXT) return err(`${field}: "${shown}" is too long for a number (at most ${MAX_NUMBER_TEXT} characters)`);
  if (!NUMBER.test(s)) return err(`${field}: "${shown}" is not a number`);
  const x = Number(s);
  if (!Number.isFinite(x) || Math.abs(x) > bound) {
    return err(`${field}: ${shown} is too large (magnitude at most ${bound.toExponential()})`);
  }
  return ok(x === 0 ? 0 : x);
}
