import type { Vec2 } from "../../core/index";

/**
 * A number for a readout: `digits` significant digits, exponent only for very large or small
 * magnitudes, the typeset minus sign (U+2212), "0" for rounding noise, "–" for non-finite.
 */
export function num(v: number, digits = 4): string {
  if (!Number.isFinite(v)) return "–";
  if (Math.abs(v) < 1e-12) return "0";
  const a = Math.abs(v);
  const text = a >= 1e6 || a < 1e-3 ? v.toExponential(digits - 1) : String(Number(v.toPrecision(digits)));
  return text.replace(/-/g, "−");
}

/** A vector as "(x, y)". */
export function vec(v: Vec2, digits = 4): string {
  return `(${num(v[0], digits)}, ${num(v[1], digits)})`;
}
