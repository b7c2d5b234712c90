/**
 * A segment's two power-basis expansions: about its start (τ ∈ [0, 1]) and about its end
 * (u = τ − 1 ∈ [−1, 0]). The second comes from the same coefficient writer applied to the
 * mirrored segment c(1 − τ) — data p1, −v1, a1 (−j1, s1) → p0, −v0, a0 (−j0, s0) over the same h — whose
 * coefficients in s = 1 − τ = −u are those about the end with odd powers negated. So the
 * rounding of both is the same, mirrored, and each end's data enters its own expansion exactly
 * as the start's does: c0 = p, c1 = v·h, c2 = a·h²/2.
 */

import type { Knot } from "./knot";
import type { CoefficientWriter } from "./piecewise";
import { describe } from "./validate";

/** Largest coefficient sum allowed: 2^−7 of the double range, so every derivative inside a piece is finite. */
export const MAX_COEFFICIENT_SUM = Number.MAX_VALUE / 128;

/**
 * Writes segment k0 → k1 at out[o..o + 4(degree + 1)): x then y about the start, then x then y
 * about the end. Throws RangeError (naming the segment `i` and the bound) if a coefficient is
 * not finite or a coefficient sum exceeds `MAX_COEFFICIENT_SUM`.
 */
export function writeExpansions(
  write: CoefficientWriter, k0: Knot, k1: Knot, degree: number, out: Float64Array, o: number, i: number, name: string,
): void {
  const n = degree + 1;
  try {
    write(k0, k1, out, o);
  } catch (e) {
    throw new RangeError(`${name}: segment ${i} (knots[${i}]..knots[${i + 1}]) overflows: ${(e as Error).message}`);
  }
  // odd derivatives change sign under τ → 1 − τ (v and the jerk j), even ones don't (a, the snap s)
  const mirror = (t: number, k: Knot): Knot => ({ t, p: k.p, v: [-k.v[0], -k.v[1]], a: k.a, j: k.j && [-k.j[0], -k.j[1]], s: k.s });
  const mirror0 = mirror(k0.t, k1);
  const mirror1 = mirror(k1.t, k0);
  write(mirror0, mirror1, out, o + 2 * n); // the same sums mirrored: finite if the first were
  for (let j = 1; j < n; j += 2) {
    out[o + 2 * n + j] = -out[o + 2 * n + j];
    out[o + 3 * n + j] = -out[o + 3 * n + j];
  }
  for (let part = 0; part < 4; part++) {
    let sum = 0;
    for (let j = 0; j < n; j++) sum += Math.abs(out[o + part * n + j]);
    if (!(sum <= MAX_COEFFICIENT_SUM)) {
      throw new RangeError(
        `${name}: segment ${i} (knots[${i}]..knots[${i + 1}]) overflows: p, v·h and a·h² must keep its coefficients' sum ≤ ${describe(MAX_COEFFICIENT_SUM)} (got ${describe(sum)}); v·h or a·h² is not finite or too large`,
      );
    }
  }
}
