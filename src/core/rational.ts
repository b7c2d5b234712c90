/**
 * Exact rational numbers on BigInt, for the answers the notes compute by hand (the power form,
 * exercise 1's Hermite data): every operation is exact, results are in lowest terms.
 */

/** n/d in lowest terms with d > 0 (0 is 0/1). */
export interface Rational {
  readonly n: bigint;
  readonly d: bigint;
}

const gcd = (a: bigint, b: bigint): bigint => {
  if (a < 0n) a = -a;
  if (b < 0n) b = -b;
  while (b !== 0n) [a, b] = [b, a % b];
  return a;
};

/** n/d in lowest terms; RangeError for d = 0. */
export function rational(n: bigint, d: bigint = 1n): Rational {
  if (d === 0n) throw new RangeError("rational: the denominator must not be 0");
  if (d < 0n) [n, d] = [-n, -d];
  const g = gcd(n, d);
  return g > 1n ? { n: n / g, d: d / g } : { n, d };
}

/** The rational 0. */
export const ZERO: Rational = { n: 0n, d: 1n };

/** The integer k (a safe integer) as a rational. */
export const integer = (k: number): Rational => rational(BigInt(k));

/** a + b, exact. */
export const add = (a: Rational, b: Rational): Rational => rational(a.n * b.d + b.n * a.d, a.d * b.d);

/** a − b, exact. */
export const sub = (a: Rational, b: Rational): Rational => rational(a.n * b.d - b.n * a.d, a.d * b.d);

/** a · b, exact. */
export const mul = (a: Rational, b: Rational): Rational => rational(a.n * b.n, a.d * b.d);

/** a / b, exact; RangeError for b = 0. */
export function div(a: Rational, b: Rational): Rational {
  if (b.n === 0n) throw new RangeError("rational: division by 0");
  return rational(a.n * b.d, a.d * b.n);
}

/** Whether a = b (both in lowest terms, so componentwise). */
export const equal = (a: Rational, b: Rational): boolean => a.n === b.n && a.d === b.d;

/** The finite double x exactly (every double is m · 2^e); RangeError for ±Infinity or NaN. */
export function fromDouble(x: number): Rational {
  if (!Number.isFinite(x)) throw new RangeError(`rational: ${x} is not a finite number`);
  if (Number.isInteger(x)) return rational(BigInt(x));
  let e = 0;
  while (!Number.isInteger(x)) {
    x *= 2; // exact: a finite non-integer double has fewer than 1075 binary places
    e++;
  }
  return rational(BigInt(x), 1n << BigInt(e));
}

/**
 * The simplest rational (smallest denominator) among those that round to the double x: 0.2 →
 * 1/5, the double nearest 143/6 → 143/6, 3 → 3. A double typed or stored for a rational with a
 * small denominator stands for that rational. The interval searched is the rounding interval
 * (x − ulp/2, x + ulp/2), less 2⁻⁶⁴ of its width at each end.
 * Algorithm: continued fractions of the interval's ends (Stern–Brocot), exact in BigInt.
 */
export function simplestRational(x: number): Rational {
  const exact = fromDouble(x);
  if (exact.d === 1n || x === 0) return exact;
  // half an ulp either side: the neighbours' midpoints, exact
  const up = fromDouble(nextAfter(x, Infinity)), down = fromDouble(nextAfter(x, -Infinity));
  const lo = div(add(exact, down), integer(2)), hi = div(add(exact, up), integer(2));
  // strictly inside: a midpoint itself rounds to x only when x's significand is even
  const inset = div(sub(hi, lo), rational(1n << 64n));
  return simplestBetween(add(lo, inset), sub(hi, inset));
}

/** The next double after x towards `to` (x finite). */
function nextAfter(x: number, to: number): number {
  const buf = new DataView(new ArrayBuffer(8));
  if (x === 0) return to > 0 ? Number.MIN_VALUE : -Number.MIN_VALUE;
  buf.setFloat64(0, x);
  const bits = buf.getBigUint64(0);
  buf.setBigUint64(0, (x < to) === (x > 0) ? bits + 1n : bits - 1n);
  return buf.getFloat64(0);
}

/** The rational with the smallest denominator in [lo, hi] (lo ≤ hi). */
function simplestBetween(lo: Rational, hi: Rational): Rational {
  if (lo.n < 0n && hi.n > 0n) return ZERO;
  if (hi.n <= 0n) {
    const r = simplestBetween(rational(-hi.n, hi.d), rational(-lo.n, lo.d));
    return rational(-r.n, r.d);
  }
  // 0 < lo ≤ hi: the continued fraction of the interval, term by term
  const fl = lo.n / lo.d; // floor(lo)
  if (fl * lo.d === lo.n) return rational(fl); // lo is an integer
  if ((fl + 1n) * hi.d <= hi.n) return rational(fl + 1n); // an integer lies in (lo, hi]
  // lo and hi share the integer part fl: recurse on the reciprocals of their fractional parts
  const r = simplestBetween(rational(hi.d, hi.n - fl * hi.d), rational(lo.d, lo.n - fl * lo.d));
  return rational(fl * r.n + r.d, r.n);
}

const bitLength = (x: bigint): number => x.toString(2).length;

/** The double nearest n/d, correctly rounded (ties to even), subnormals included; RangeError past ±MAX_VALUE. */
export function toNumber(r: Rational): number {
  if (r.n === 0n) return 0;
  const neg = r.n < 0n, n = neg ? -r.n : r.n, d = r.d;
  // e with 2^e ≤ n/d < 2^(e+1)
  let e = bitLength(n) - bitLength(d);
  if (e >= 0 ? n < d << BigInt(e) : n << BigInt(-e) < d) e--;
  const tooLarge = (): RangeError => new RangeError(`rational: ${formatRational(r)} is beyond the double range (±${Number.MAX_VALUE})`);
  if (e > 1023) throw tooLarge();
  // the value of the last significand bit: 53 bits for a normal double, fewer below 2^-1022
  const lsb = Math.max(e - 52, -1074);
  const num = lsb >= 0 ? n : n << BigInt(-lsb), den = lsb >= 0 ? d << BigInt(lsb) : d;
  let q = num / den;
  const rem2 = 2n * (num - q * den);
  if (rem2 > den || (rem2 === den && (q & 1n) === 1n)) q += 1n;
  // q ≤ 2^53 is exact as a double; q · 2^lsb in two exact steps (|lsb| may exceed 1023)
  const half = Math.trunc(lsb / 2);
  const v = Number(q) * 2 ** half * 2 ** (lsb - half);
  if (v === Infinity) throw tooLarge(); // rounded up past MAX_VALUE
  return neg ? -v : v;
}

/** "143/6", "-1000/3", "2", "0": the reduced fraction as text (ASCII minus). */
export function formatRational(r: Rational): string {
  return r.d === 1n ? r.n.toString() : `${r.n}/${r.d}`;
}

/**
 * A decimal or fraction typed as text, exactly: "143/6", "-1000/3", "+2.5", ".5", "1e-3",
 * "2.5e+2/3" — a decimal (optional sign, digits with at most one point, optional exponent of at
 * most 4 digits) optionally over a second, unsigned one. null for anything else (including a
 * zero denominator). The text must already be trimmed, with a minus sign as "-".
 */
export function parseRational(text: string): Rational | null {
  const m = /^([+-]?)((?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d{1,4})?)(?:\/((?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d{1,4})?))?$/i.exec(text);
  if (m === null) return null;
  const num = decimal(m[2]), den = m[3] === undefined ? rational(1n) : decimal(m[3]);
  if (den.n === 0n) return null;
  const q = div(num, den);
  return m[1] === "-" ? rational(-q.n, q.d) : q;
}

/** An unsigned decimal "12.5e-3" as an exact rational. */
function decimal(text: string): Rational {
  const [mant, exp = "0"] = text.toLowerCase().split("e");
  const [whole, frac = ""] = mant.split(".");
  const e = Number(exp) - frac.length;
  const digits = BigInt(`${whole}${frac}` || "0");
  return e >= 0 ? rational(digits * 10n ** BigInt(e)) : rational(digits, 10n ** BigInt(-e));
}
