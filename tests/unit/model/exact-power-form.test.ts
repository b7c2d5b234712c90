// The power form view's exact numbers (src/model/exact-power-form.ts): the notes' linear system,
// and exercise 1's segment as fractions computed by hand.
import { describe, expect, test } from "vitest";
import { formatRational, type Rational } from "../../../src/core/index";
import { defaultState } from "../../../src/model/defaults";
import { loadSixPoints, setSixPoints } from "../../../src/model/exercise-commands";
import { asTyped, exactSegment, powerFormMatrix } from "../../../src/model/exact-power-form";
import * as T from "../core/rational";

const text = (rows: readonly (readonly Rational[])[]): string[][] => rows.map((r) => r.map(formatRational));

describe("the power form, exactly", () => {
  test("the matrix maps (p0, v0, a0, a1, v1, p1) to b0..b5 as the notes' basis says (b_j = Σ_i H_i's τ^j coefficient · datum i)", () => {
    expect(text(powerFormMatrix())).toEqual([
      ["1", "0", "0", "0", "0", "0"], // b0 = p0
      ["0", "1", "0", "0", "0", "0"], // b1 = v0
      ["0", "0", "1/2", "0", "0", "0"], // b2 = a0/2
      ["-10", "-6", "-3/2", "1/2", "-4", "10"], // b3
      ["15", "8", "3/2", "-1", "7", "-15"], // b4
      ["-6", "-3", "-1/2", "1/2", "-3", "6"], // b5
    ]);
  });

  test("exercise 1 (points [1,0] [2,0] [2,2] [3,1] [3,2] [4,1] at t = 0, 0.2, …, 1): the data and b0..b5 as fractions, by hand", () => {
    const s = loadSixPoints(unwrap(setSixPoints(defaultState(), [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]])));
    const e = exactSegment(s.knots[0], s.knots[1]);
    expect(e.exact).toBe(true);
    if (!e.exact) return;
    expect(e.data.map((d) => [formatRational(d.x), formatRational(d.y)])).toEqual([
      ["1", "0"], ["143/6", "-269/6"], ["-1000/3", "800"], ["1000/3", "-9025/12"], ["143/6", "-563/12"], ["4", "1"],
    ]);
    // b by hand, x: b3 = 10·(4 − 1) − 6·143/6 − 4·143/6 − 3/2·(−1000/3) + 1/2·(1000/3) = 1375/3, and so on
    expect(e.coefficients.map((c) => formatRational(c.x))).toEqual(["1", "143/6", "-500/3", "1375/3", "-3125/6", "625/3"]);
    expect(e.coefficients.map((c) => formatRational(c.y))).toEqual(["0", "-269/6", "400", "-8875/8", "1250", "-11875/24"]);
    // and the polynomial runs through the six points exactly (test-side rationals)
    const pts = [[1, 0], [2, 0], [2, 2], [3, 1], [3, 2], [4, 1]];
    for (const axis of ["x", "y"] as const) {
      const c = e.coefficients.map((b) => T.q(b[axis].n, b[axis].d));
      pts.forEach((p, i) => {
        const v = T.reduce(T.polyAt(c, T.q(BigInt(i), 5n)));
        expect([v.n, v.d]).toEqual([BigInt(p[axis === "x" ? 0 : 1]), 1n]);
      });
    }
  });

  test("a segment over [1, 3] reads its data per unit τ: v·h, a·h² with h = 2, in rationals", () => {
    const e = exactSegment({ t: 1, p: [0, 0.5], v: [1 / 3, 0], a: [0.25, 0] }, { t: 3, p: [1, 0], v: [0, 0], a: [0, -1 / 7] });
    expect(e.exact).toBe(true);
    if (!e.exact) return;
    expect(formatRational(e.data[1].x)).toBe("2/3");
    expect(formatRational(e.data[2].x)).toBe("1");
    expect(formatRational(e.data[3].y)).toBe("-4/7");
    expect(formatRational(e.data[0].y)).toBe("1/2");
  });

  test("a dragged value (no simple fraction) gives decimals only, naming it", () => {
    const e = exactSegment({ t: 0, p: [0, 0], v: [Math.PI, 0], a: [0, 0] }, { t: 1, p: [1, 0], v: [0, 0], a: [0, 0] });
    expect(e).toEqual({ exact: false, reason: `v0 x = ${Math.PI}` });
    expect(asTyped(0.2)).toEqual({ n: 1n, d: 5n });
    expect(asTyped(Math.SQRT2)).toBeNull();
    expect(asTyped(1e17)).toBeNull();
  });
});

function unwrap<T>(r: { ok: true; value: T } | { ok: false; error: string }): T {
  if (!r.ok) throw new Error(r.error);
  return r.value;
}
