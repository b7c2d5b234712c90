import { fromDouble, parseRational, toNumber, type Rational } from "../core/rational";
import { MAX_COORD } from "./limits";
import { err, ok, type Result } from "./result";

/** Longest number text read (more digits than a double holds, with room for sign and exponent). */
export const MAX_NUMBER_TEXT = 64;

/** What a refused text is told it should look like. */
export const EXPECTED_NUMBER = "expected a number such as 2.5, −1000/3 or 1e-3";

/** A typed number: the double stored (correctly rounded) and the rational the text spells exactly. */
export interface TypedNumber {
  value: number;
  exact: Rational;
}

/** Minus signs as typeset (U+2212, U+2013 en dash, U+FE63, U+FF0D) and fraction slashes (U+2044, U+2215), as ASCII. */
function normalise(text: string): string {
  return text
    .trim()
    .replace(/[\u2212\u2013\ufe63\uff0d]/g, "-")
    .replace(/[\u2044\u2215]/g, "/")
    .replace(/\s*\/\s*/, "/");
}

/** An exponent of five or more digits (parseRational reads at most four; 1e9999 is far past any bound). */
const LONG_EXPONENT = /e[+-]?\d{5}/i;

/** A zero denominator: "/0", "/0.0", "/.0e3". */
const ZERO_DENOMINATOR = /\/(?:0+\.?0*|\.0+)(?:e[+-]?\d+)?$/i;

/**
 * Reads a number typed by the user into the input labelled `field` (e.g. "v0 x"), exactly: the
 * whole text or nothing. Trims; accepts "1", "-2.5", ".5", "+3", "1e-3", a fraction "143/6" or
 * "-1000/3" (either part a decimal), and a typeset minus "−1" (U+2212). The value is the double
 * nearest the rational the text spells (ties to even; nearer 0 than the smallest double: 0);
 * `exact` is that rational. Refused, with a message naming the field and what was expected:
 * empty text, anything else ("2.5.1", "1,5", "NaN", "0x10"), a zero denominator, an exponent of
 * more than four digits, and magnitudes above `bound` (MAX_COORD), "1e999" included. −0 becomes 0.
 */
export function parseExactInput(text: string, field: string, bound: number = MAX_COORD): Result<TypedNumber> {
  const trimmed = text.trim();
  if (trimmed === "") return err(`${field}: enter a number`);
  if (trimmed.length > MAX_NUMBER_TEXT) return err(`${field}: "${trimmed.slice(0, 40)}…" is too long for a number (at most ${MAX_NUMBER_TEXT} characters)`);
  const s = normalise(trimmed);
  const shown = s.length > 40 ? `${s.slice(0, 40)}…` : s;
  const exact = parseRational(s);
  if (exact === null) {
    if (ZERO_DENOMINATOR.test(s)) return err(`${field}: "${shown}" divides by zero`);
    if (LONG_EXPONENT.test(s)) return err(`${field}: "${shown}" has an exponent of more than 4 digits (${EXPECTED_NUMBER})`);
    return err(`${field}: "${shown}" is not a number (${EXPECTED_NUMBER})`);
  }
  if (exceeds(exact, bound)) return err(tooLarge(field, shown, bound));
  const value = toNumber(exact);
  return ok({ value: value === 0 ? 0 : value, exact });
}

/** parseExactInput's double alone (see there): `v0 x: "abc" is not a number (expected …)`. */
export function parseNumberInput(text: string, field: string, bound: number = MAX_COORD): Result<number> {
  const r = parseExactInput(text, field, bound);
  return r.ok ? ok(r.value.value) : r;
}

function tooLarge(field: string, shown: string, bound: number): string {
  return `${field}: ${shown} is too large (magnitude at most ${bound.toExponential()})`;
}

/** |r| > bound, exactly (bound a positive double, Infinity meaning none). */
function exceeds(r: Rational, bound: number): boolean {
  if (!Number.isFinite(bound)) return !Number.isFinite(safeNumber(r));
  const b = fromDouble(bound);
  const n = r.n < 0n ? -r.n : r.n;
  return n * b.d > b.n * r.d;
}

/** toNumber, or Infinity beyond the double range. */
function safeNumber(r: Rational): number {
  try {
    return toNumber(r);
  } catch {
    return Infinity;
  }
}
