// Exact rational arithmetic on BigInt, for reference answers independent of the code under test.
// Every finite double is a rational m·2^e, so data given as doubles convert without error.

export interface Q {
  readonly n: bigint;
  readonly d: bigint; // > 0
}

const gcd = (a: bigint, b: bigint): bigint => {
  a = a < 0n ? -a : a;
  b = b < 0n ? -b : b;
  while (b !== 0n) [a, b] = [b, a % b];
  return a;
};

export function q(n: bigint, d = 1n): Q {
  if (d === 0n) throw new Error("rational: division by zero");
  if (d < 0n) [n, d] = [-n, -d];
  // only cheap reductions (common powers of two): Euclid on thousand-bit numbers is the slow part
  if (n === 0n) return { n, d: 1n };
  let z = 0n;
  while (((n >> z) & 1n) === 0n && ((d >> z) & 1n) === 0n) z++;
  return z > 0n ? { n: n >> z, d: d >> z } : { n, d };
}

/** Fully reduced form (Euclid). */
export function reduce(a: Q): Q {
  const g = gcd(a.n, a.d);
  return g > 1n ? { n: a.n / g, d: a.d / g } : a;
}

/** The exact value of a finite double. */
export function fromDouble(x: number): Q {
  if (!Number.isFinite(x)) throw new Error(`rational: ${x} is not finite`);
  if (x === 0) return q(0n);
  const buf = new DataView(new ArrayBuffer(8));
  buf.setFloat64(0, x);
  const bits = buf.getBigUint64(0);
  const sign = bits >> 63n ? -1n : 1n;
  const exp = Number((bits >> 52n) & 0x7ffn);
  const frac = bits & ((1n << 52n) - 1n);
  const mant = exp === 0 ? frac : frac | (1n << 52n);
  const e = (exp === 0 ? 1 : exp) - 1075;
  return e >= 0 ? q(sign * mant * (1n << BigInt(e))) : q(sign * mant, 1n << BigInt(-e));
}

/** a + b, over the larger denominator when one divides the other (the common case for doubles' powers of two). */
export function add(a: Q, b: Q): Q {
  if (a.d === b.d) return q(a.n + b.n, a.d);
  if (a.d > b.d && a.d % b.d === 0n) return q(a.n + b.n * (a.d / b.d), a.d);
  if (b.d > a.d && b.d % a.d === 0n) return q(a.n * (b.d / a.d) + b.n, b.d);
  return q(a.n * b.d + b.n * a.d, a.d * b.d);
}
export const sub = (a: Q, b: Q): Q => add(a, q(-b.n, b.d));
export const mul = (a: Q, b: Q): Q => q(a.n * b.n, a.d * b.d);
export const div = (a: Q, b: Q): Q => q(a.n * b.d, a.d * b.n);
export const neg = (a: Q): Q => q(-a.n, a.d);
export const isZero = (a: Q): boolean => a.n === 0n;
export const cmp = (a: Q, b: Q): number => {
  const s = a.n * b.d - b.n * a.d;
  return s < 0n ? -1 : s > 0n ? 1 : 0;
};
export const abs = (a: Q): Q => (a.n < 0n ? neg(a) : a);

const bitLength = (x: bigint): number => (x < 0n ? -x : x).toString(2).length;

/** The nearest double to a (within one ulp: the quotient carries 80 bits before Number() rounds it). */
export function toDouble(a: Q): number {
  if (a.n === 0n) return 0;
  const shift = 80 - (bitLength(a.n) - bitLength(a.d)); // so that the quotient has ~80 bits
  const num = shift >= 0 ? a.n << BigInt(shift) : a.n;
  const den = shift >= 0 ? a.d : a.d << BigInt(-shift);
  const quotient = Number(num / den);
  // quotient · 2^−shift in two exact steps (|shift| may exceed 1023)
  const half = Math.trunc(-shift / 2);
  return quotient * 2 ** half * 2 ** (-shift - half);
}

/** Σ c[j] x^j. */
export function polyAt(c: readonly Q[], x: Q): Q {
  let r = q(0n);
  for (let j = c.length - 1; j >= 0; j--) r = add(mul(r, x), c[j]);
  return r;
}

/** Coefficients of the k-th derivative. */
export function polyDiff(c: readonly Q[], k: number): Q[] {
  const out: Q[] = [];
  for (let j = k; j < c.length; j++) {
    let f = 1n;
    for (let r = 0; r < k; r++) f *= BigInt(j - r);
    out.push(mul(c[j], q(f)));
  }
  return out.length ? out : [q(0n)];
}
