import { hermiteBasisMatrix, mulRational, simplestRational, subRational, ZERO, addRational, type Knot, type Rational, type RationalMatrix } from "../core/index";

/** The data of a quintic segment in the notes' order (the matrix's columns). */
export const DATA_NAMES = ["p0", "v0", "a0", "a1", "v1", "p1"] as const;

/** Largest denominator (and numerator magnitude) of a number read as "as typed": beyond it, a value is a dragged decimal, not a fraction anyone typed. */
const SIMPLE_DENOMINATOR = 1_000_000n;
const SIMPLE_NUMERATOR = 10n ** 15n;

let matrix: RationalMatrix | null = null;

/**
 * The linear system of §9.2 exactly: entry [j][i] is the coefficient of datum i (p0, v0, a0, a1,
 * v1, p1) in b_j, the coefficient of τ^j (rows b0..b5, from `hermiteBasisMatrix(2)`, transposed:
 * b = M · (p0, v0, a0, a1, v1, p1)). Computed once.
 */
export function powerFormMatrix(): RationalMatrix {
  if (!matrix) {
    const basis = hermiteBasisMatrix(2);
    matrix = basis[0].map((_, j) => basis.map((row) => row[j]));
  }
  return matrix;
}

/** A datum or coefficient, per axis. */
export interface ExactPair {
  x: Rational;
  y: Rational;
}

/** A segment's power form in rationals, or why not. */
export type ExactSegment =
  | { exact: true; data: ExactPair[]; coefficients: ExactPair[] }
  /** `reason` names a number that is no simple fraction, e.g. "v0 x = 1.23456789". */
  | { exact: false; reason: string };

/** The simplest fraction the double x stands for, when it is simple enough to be "as typed"; else null. */
export function asTyped(x: number): Rational | null {
  const r = simplestRational(x);
  const n = r.n < 0n ? -r.n : r.n;
  return r.d <= SIMPLE_DENOMINATOR && n <= SIMPLE_NUMERATOR ? r : null;
}

/**
 * Segment k0 → k1 exactly: each stored number (p, v, a and the times) read as the simplest
 * fraction its double stands for (`simplestRational`: 23.833333333333332 → 143/6), the data
 * per unit τ (v·h, a·h², h = t1 − t0 in rationals), and b = M · data. `exact: false` when some
 * number is no simple fraction (a denominator over 10⁶: a dragged value), naming the first.
 */
export function exactSegment(k0: Knot, k1: Knot): ExactSegment {
  const tt = [asTyped(k0.t), asTyped(k1.t)];
  if (!tt[0] || !tt[1]) return { exact: false, reason: `t = ${(tt[0] ? k1 : k0).t}` };
  const h = subRational(tt[1], tt[0]);
  const h2 = mulRational(h, h);
  const items: [string, Knot, "p" | "v" | "a", Rational][] = [
    ["p0", k0, "p", ZERO], ["v0", k0, "v", h], ["a0", k0, "a", h2], ["a1", k1, "a", h2], ["v1", k1, "v", h], ["p1", k1, "p", ZERO],
  ];
  const data: ExactPair[] = [];
  for (const [name, knot, field, scale] of items) {
    const pair: Rational[] = [];
    for (const axis of [0, 1] as const) {
      const r = asTyped(knot[field][axis]);
      if (!r) return { exact: false, reason: `${name} ${axis ? "y" : "x"} = ${knot[field][axis]}` };
      pair.push(field === "p" ? r : mulRational(r, scale));
    }
    data.push({ x: pair[0], y: pair[1] });
  }
  const m = powerFormMatrix();
  const coefficients = m.map((row) => ({
    x: row.reduce((s, c, i) => addRational(s, mulRational(c, data[i].x)), ZERO),
    y: row.reduce((s, c, i) => addRational(s, mulRational(c, data[i].y)), ZERO),
  }));
  return { exact: true, data, coefficients };
}
