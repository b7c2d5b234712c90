import { MAX_COORD } from "./limits";
import { err, ok, type Result } from "./result";

/** Decimal with optional sign, fraction and exponent; no hex, no "Infinity", no thousands separators. */
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/**
 * Reads a number typed by the user into the input labelled `field` (e.g. "v0 x").
 * Trims; accepts "1", "-2.5", ".5", "1e-3", "+3" and "−1" (U+2212 minus sign, as typeset).
 * Rejects empty text, anything else non-numeric, and magnitudes above `bound` (MAX_COORD).
 * −0 becomes 0. Messages: `v0 x: "abc" is not a number`.
 */
export function parseNumberInput(text: string, field: string, bound: number = MAX_COORD): Result<number> {
  const s = text.trim().replace(/^\u2212/, "-").replace(/e\u2212/i, "e-");
  if (s === "") return err(`${field}: enter a number`);
  const shown = text.trim().length > 40 ? `${text.trim().slice(0, 40)}…` : text.trim();
  if (!NUMBER.test(s)) return err(`${field}: "${shown}" is not a number`);
  const x = Number(s);
  if (!Number.isFinite(x) || Math.abs(x) > bound) {
    return err(`${field}: ${shown} is too large (magnitude at most ${bound.toExponential()})`);
  }
  return ok(x === 0 ? 0 : x);
}
