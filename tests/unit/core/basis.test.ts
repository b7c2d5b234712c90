import { describe, expect, it } from "vitest";
import fc from "fast-check";
import { cubicBasis, quinticBasis } from "../../../src/core/index";
import { expectClose } from "./helpers";

// The notes' §9.2 basis, written out here with hand-computed derivatives.
const Q: ((t: number) => number)[][] = [
  // [H, H′, H″, H‴]
  [
    (t) => 1 - 10 * t ** 3 + 15 * t ** 4 - 6 * t ** 5,
    (t) => -30 * t ** 2 + 60 * t ** 3 - 30 * t ** 4,
    (t) => -60 * t + 180 * t ** 2 - 120 * t ** 3,
    (t) => -60 + 360 * t - 360 * t ** 2,
  ],
  [
    (t) => t - 6 * t ** 3 + 8 * t ** 4 - 3 * t ** 5,
    (t) => 1 - 18 * t ** 2 + 32 * t ** 3 - 15 * t ** 4,
    (t) => -36 * t + 96 * t ** 2 - 60 * t ** 3,
    (t) => -36 + 192 * t - 180 * t ** 2,
  ],
  [
    (t) => 0.5 * t ** 2 - 1.5 * t ** 3 + 1.5 * t ** 4 - 0.5 * t ** 5,
    (t) => t - 4.5 * t ** 2 + 6 * t ** 3 - 2.5 * t ** 4,
    (t) => 1 - 9 * t + 18 * t ** 2 - 10 * t ** 3,
    (t) => -9 + 36 * t - 30 * t ** 2,
  ],
  [
    (t) => 0.5 * t ** 3 - t ** 4 + 0.5 * t ** 5,
    (t) => 1.5 * t ** 2 - 4 * t ** 3 + 2.5 * t ** 4,
    (t) => 3 * t - 12 * t ** 2 + 10 * t ** 3,
    (t) => 3 - 24 * t + 30 * t ** 2,
  ],
  [
    (t) => -4 * t ** 3 + 7 * t ** 4 - 3 * t ** 5,
    (t) => -12 * t ** 2 + 28 * t ** 3 - 15 * t ** 4,
    (t) => -24 * t + 84 * t ** 2 - 60 * t ** 3,
    (t) => -24 + 168 * t - 180 * t ** 2,
  ],
  [
    (t) => 10 * t ** 3 - 15 * t ** 4 + 6 * t ** 5,
    (t) => 30 * t ** 2 - 60 * t ** 3 + 30 * t ** 4,
    (t) => 60 * t - 180 * t ** 2 + 120 * t ** 3,
    (t) => 60 - 360 * t + 360 * t ** 2,
  ],
];

// The cubic basis of §9.1 (its basis formulas were right; only a2, a3 in the text were slipped).
const C: ((t: number) => number)[][] = [
  [(t) => 1 - 3 * t ** 2 + 2 * t ** 3, (t) => -6 * t + 6 * t ** 2, (t) => -6 + 12 * t],
  [(t) => t - 2 * t ** 2 + t ** 3, (t) => 1 - 4 * t + 3 * t ** 2, (t) => -4 + 6 * t],
  [(t) => -(t ** 2) + t ** 3, (t) => -2 * t + 3 * t ** 2, (t) => -2 + 6 * t],
  [(t) => 3 * t ** 2 - 2 * t ** 3, (t) => 6 * t - 6 * t ** 2, (t) => 6 - 12 * t],
];

const TS = [0, 0.1, 0.25, 1 / 3, 0.5, 0.7, 0.9, 1, -0.5, 1.75];
// Values are O(1..100) for these t; relative 1e-12 of max(1, |expected|).
const tol = (x: number): number => 1e-12 * Math.max(1, Math.abs(x));

describe("quinticBasis", () => {
  it("matches the notes' formulas and derivatives (orders 0..3) at many t, |err| ≤ 1e-12·max(1,|H|)", () => {
    for (const t of TS) {
      for (let d = 0; d <= 3; d++) {
        const got = quinticBasis(t, d);
        expect(got).toHaveLength(6);
        for (let i = 0; i < 6; i++) expectClose(got[i], Q[i][d](t), tol(Q[i][d](t)), `H${i}^(${d})(${t})`);
      }
    }
  });

  it("has constant 5th derivatives (H0⁽⁵⁾ = −720) and zero derivatives above 5", () => {
    expect(quinticBasis(0.3, 5).map((x) => Math.round(x))).toEqual([-720, -360, -60, 60, -360, 720]);
    for (const d of [6, 7, 12]) expect(quinticBasis(0.3, d)).toEqual([0, 0, 0, 0, 0, 0]);
    // 4th derivative of H0 = 360 − 720 t
    expectClose(quinticBasis(0.25, 4)[0], 360 - 720 * 0.25, 1e-12);
  });

  it("meets the table of conditions: value/1st/2nd derivative at 0 and 1 is 1 in its own slot, 0 elsewhere", () => {
    // at t = 0, order d selects H_d; at t = 1, order 0,1,2 select H5, H4, H3
    for (let d = 0; d <= 2; d++) {
      const at0 = quinticBasis(0, d);
      const at1 = quinticBasis(1, d);
      for (let i = 0; i < 6; i++) {
        expectClose(at0[i], i === d ? 1 : 0, 1e-14, `H${i}^(${d})(0)`);
        expectClose(at1[i], i === 5 - d ? 1 : 0, 1e-13, `H${i}^(${d})(1)`);
      }
    }
  });

  it("has the symmetries H0(t)=H5(1−t), H1(t)=−H4(1−t), H2(t)=H3(1−t), and H0+H5=1 (random t ∈ [−1, 2])", () => {
    fc.assert(
      fc.property(fc.double({ min: -1, max: 2, noNaN: true }), (t) => {
        const a = quinticBasis(t);
        const b = quinticBasis(1 - t);
        const e = 1e-12 * 200; // terms up to ~30·2⁵ in size
        expectClose(a[0], b[5], e);
        expectClose(a[1], -b[4], e);
        expectClose(a[2], b[3], e);
        expectClose(a[0] + a[5], 1, e);
      }),
    );
  });
});

describe("cubicBasis", () => {
  it("matches the §9.1 formulas and derivatives, and is zero above order 3", () => {
    for (const t of TS) {
      for (let d = 0; d <= 2; d++) {
        const got = cubicBasis(t, d);
        expect(got).toHaveLength(4);
        for (let i = 0; i < 4; i++) expectClose(got[i], C[i][d](t), tol(C[i][d](t)), `H${i}^(${d})(${t})`);
      }
    }
    expect(cubicBasis(0.4, 3)).toEqual([12, 6, 6, -12]);
    expect(cubicBasis(0.4, 4)).toEqual([0, 0, 0, 0]);
  });

  it("meets the cubic table of conditions (order p0, v0, v1, p1)", () => {
    const want0 = [[1, 0, 0, 0], [0, 1, 0, 0]];
    const want1 = [[0, 0, 0, 1], [0, 0, 1, 0]];
    for (let d = 0; d <= 1; d++) {
      cubicBasis(0, d).forEach((x, i) => expectClose(x, want0[d][i], 1e-14));
      cubicBasis(1, d).forEach((x, i) => expectClose(x, want1[d][i], 1e-14));
    }
  });

  it("reproduces the corrected coefficients a2 = 3p1 − 3p0 − 2v0 − v1, a3 = −2p1 + 2p0 + v0 + v1", () => {
    // c(t) = H0 p0 + H1 v0 + H2 v1 + H3 p1 expanded: compare the t² and t³ coefficients, read off
    // by c″(0)/2 and c‴/6, with the header's corrected formulas.
    fc.assert(
      fc.property(fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 4, maxLength: 4 }), ([p0, v0, v1, p1]) => {
        const d2 = cubicBasis(0, 2), d3 = cubicBasis(0, 3);
        const comb = (h: number[]): number => h[0] * p0 + h[1] * v0 + h[2] * v1 + h[3] * p1;
        expectClose(comb(d2) / 2, 3 * p1 - 3 * p0 - 2 * v0 - v1, 1e-12 * 100);
        expectClose(comb(d3) / 6, -2 * p1 + 2 * p0 + v0 + v1, 1e-12 * 100);
      }),
    );
  });
});
