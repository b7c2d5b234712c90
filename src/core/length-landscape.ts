/**
 * Exercise 5's landscape: a quintic segment's arc length as a function of one end acceleration,
 * all other data fixed — a convex bowl (the length is a convex function of that acceleration)
 * whose bottom `shortestAcceleration` finds.
 */

import { QUINTIC_BASIS } from "./basis";
import { checkKnot, type Knot } from "./knot";
import { gaussSpeed, segmentArcLength } from "./measure";
import { writeQuinticCoefficients } from "./segment";
import { describe, requireFinite } from "./validate";

/**
 * The length L(a) of the segment k0 → k1 with the acceleration at one end (`which` = "a0" at k0,
 * "a1" at k1) replaced by a (per unit global t²). The segment is linear in that acceleration:
 * c = c_rest + H2 (or H3) · a·h², so the coefficients without it are written once and each
 * evaluation adds the basis row and runs the core's adaptive arc length (`segmentArcLength`).
 */
export class AccelerationLength {
  /** Which end's acceleration varies. */
  readonly which: "a0" | "a1";
  readonly #rest = new Float64Array(12);
  readonly #trial = new Float64Array(12);
  readonly #row: readonly number[];
  readonly #h2: number;

  /**
   * k0, k1: valid knots (see `checkKnot`) with k1.t > k0.t and h² finite and normal; `which`:
   * "a0" or "a1". RangeError/TypeError otherwise, naming the field.
   */
  constructor(k0: Knot, k1: Knot, which: "a0" | "a1") {
    const where = "AccelerationLength";
    const a = checkKnot(k0, "k0", where), b = checkKnot(k1, "k1", where);
    if (!(b.t > a.t)) throw new RangeError(`${where}: k1.t must be greater than k0.t (got ${describe(b.t)} after ${describe(a.t)})`);
    if (which !== "a0" && which !== "a1") throw new RangeError(`${where}: which must be "a0" or "a1" (got ${describe(which)})`);
    const h = b.t - a.t;
    this.#h2 = h * h;
    if (!Number.isFinite(this.#h2) || this.#h2 === 0) throw new RangeError(`${where}: (k1.t − k0.t)² must be finite and non-zero (got h = ${describe(h)})`);
    this.which = which;
    this.#row = QUINTIC_BASIS[which === "a0" ? 2 : 3];
    const zero: [number, number] = [0, 0];
    writeQuinticCoefficients(which === "a0" ? { ...a, a: zero } : a, which === "a1" ? { ...b, a: zero } : b, this.#rest, 0);
  }

  /**
   * L(a) for a = (ax, ay): ∫₀¹ |dc/dτ| dτ to relative accuracy ~`relative` (default 1e-9; a map
   * may ask for 1e-4, several times cheaper; see roughLength for coarser still). RangeError if a
   * coefficient overflows.
   */
  length(ax: number, ay: number, relative = 1e-9): number {
    const c = this.#load(ax, ay, "length");
    const estimate = gaussSpeed(c, 0, 6, 5, 0, 1);
    return this.#finite(segmentArcLength(c, 0, 6, 5, 0, 1, relative * estimate + Number.MIN_VALUE));
  }

  /**
   * L(a) by a fixed rule, for coarse maps: 8-point Gauss–Legendre on each eighth of [0, 1]
   * (64 speeds, no root finding, no bisection: about 13× cheaper than `length` at 1e-3). Relative
   * error within 1e-2 (2.5e-3 the worst seen over 24,300 random points of coarse maps' grids),
   * within 1e-3 where the speed stays above a tenth of its mean (1.2e-4 seen): what it misses is
   * a cusp's or near-cusp's kink in the speed. RangeError as `length`.
   */
  roughLength(ax: number, ay: number): number {
    const c = this.#load(ax, ay, "roughLength");
    let sum = 0;
    for (let q = 0; q < 8; q++) sum += gaussSpeed(c, 0, 6, 5, q / 8, (q + 1) / 8);
    return this.#finite(sum);
  }

  /** The segment's coefficients with the varying acceleration a = (ax, ay), written into the scratch. */
  #load(ax: number, ay: number, what: string): Float64Array {
    const where = (this.#where = `AccelerationLength.${what}`);
    const x = requireFinite(ax, "ax", where) * this.#h2;
    const y = requireFinite(ay, "ay", where) * this.#h2;
    const c = this.#trial;
    for (let j = 0; j < 6; j++) {
      c[j] = this.#rest[j] + this.#row[j] * x;
      c[6 + j] = this.#rest[6 + j] + this.#row[j] * y;
      if (!Number.isFinite(c[j]) || !Number.isFinite(c[6 + j])) {
        throw new RangeError(`${where}: a·h² = (${describe(x)}, ${describe(y)}) overflows the segment's coefficients`);
      }
    }
    this.#x = x;
    this.#y = y;
    return c;
  }

  /** The last #load's method name and a·h², for #finite's message. */
  #where = "";
  #x = 0;
  #y = 0;

  /** `length`, checked: coefficients in range can still give a speed past the double range (fuzz seed −1923366712). */
  #finite(length: number): number {
    if (!Number.isFinite(length)) throw new RangeError(`${this.#where}: at a·h² = (${describe(this.#x)}, ${describe(this.#y)}) the length overflows the double range`);
    return length;
  }
}
