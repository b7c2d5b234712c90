/**
 * Binary scaling of doubles: exponents and exact multiplication by powers of two, so that
 * products and quotients of very large or very small numbers can be formed without overflow
 * or underflow in between. Internal to the core.
 */

/** Smallest positive normal double, 2^−1022. */
export const MIN_NORMAL = 2.2250738585072014e-308;

/** Machine epsilon, 2^−52. */
export const EPSILON = Number.EPSILON;

const TWO_52 = 2 ** 52;

/**
 * The binary exponent e of a finite x ≠ 0, 2^e ≤ |x| < 2^(e+1) (−1074 … 1023); 0 for 0 and for
 * non-finite x. Exact (reads the double's bits).
 */
export function exponentOf(x: number): number {
  if (x === 0 || !Number.isFinite(x)) return 0;
  let a = Math.abs(x);
  let shift = 0;
  if (a < MIN_NORMAL) {
    a *= TWO_52;
    shift = 52;
  }
  BITS[0] = a;
  return ((WORDS[1] >>> 20) & 0x7ff) - 1023 - shift;
}
const BITS = new Float64Array(1);
const WORDS = new Uint32Array(BITS.buffer);

/** x · 2^e for finite x and integer e: exact unless the result is subnormal (then one rounding) or out of range (±Infinity, ±0). */
export function ldexp(x: number, e: number): number {
  if (e >= -1022 && e <= 1023) {
    const r = x * (POW2 ??= pow2Table())[e + 1074]; // exact whenever the product is a normal double
    if (Math.abs(r) >= MIN_NORMAL && r - r === 0) return r;
    if (x === 0) return r;
  }
  if (x === 0 || !Number.isFinite(x)) return x;
  const ex = exponentOf(x);
  const m = ex < -1022 ? x * TWO_52 * pow2(-(ex + 52)) : x * pow2(-ex); // |m| ∈ [1, 2), exact
  const total = ex + e;
  if (total > 1023) return m * Infinity;
  if (total >= -1022) return m * pow2(total);
  if (total < -1080) return m * 0;
  return m * pow2(total + 60) * pow2(-60); // exact, then the one rounding into the subnormals
}

/** POW2[e + 1074] = 2^e, e ∈ −1074 … 1023; built at ldexp's first call, not at load. */
let POW2: Float64Array | null = null;

function pow2Table(): Float64Array {
  const t = new Float64Array(2098);
  for (let e = -1074; e <= 1023; e++) t[e + 1074] = e >= -1022 ? 2 ** e : 2 ** (e + 60) * 2 ** -60;
  return t;
}

/** 2^e for integer e in −1074 … 1023, exact. */
function pow2(e: number): number {
  return e >= -1022 ? 2 ** e : 2 ** (e + 60) * 2 ** -60;
}

/** The exponent of the largest |values[offset + j]|, j < count (0 if all are 0). */
export function maxExponent(values: ArrayLike<number>, offset: number, count: number): number {
  let m = 0;
  for (let j = 0; j < count; j++) m = Math.max(m, Math.abs(values[offset + j]));
  return exponentOf(m);
}

/** ±Infinity or NaN: one test for both. */
export function isNonFinite(x: number): boolean {
  return x - x !== 0;
}

/** √(x² + y²) for finite x, y; ±Infinity only if the true value exceeds the double range (Math.hypot can overflow just below it). */
export function hypot(x: number, y: number): number {
  const r = Math.hypot(x, y);
  return r === Infinity ? 2 * Math.hypot(0.5 * x, 0.5 * y) : r;
}
