/**
 * Gauss–Legendre quadrature rules.
 */

/** Nodes and weights of an n-point rule on [−1, 1]. */
export interface QuadratureRule {
  readonly nodes: Float64Array;
  readonly weights: Float64Array;
}

/**
 * The n-point Gauss–Legendre rule on [−1, 1] (exact for polynomials of degree ≤ 2n − 1).
 * Nodes are the roots of P_n, found by Newton's method from the Chebyshev-like guess
 * cos(π(i − ¼)/(n + ½)) (Numerical Recipes `gauleg`); nodes and weights to ~1e-16.
 */
export function gaussLegendre(n: number): QuadratureRule {
  if (!Number.isInteger(n) || n < 1 || n > 256) {
    throw new RangeError(`gaussLegendre: n must be a whole number in 1..256 (got ${n})`);
  }
  const nodes = new Float64Array(n);
  const weights = new Float64Array(n);
  for (let i = 0; i < (n + 1) >> 1; i++) {
    let z = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 0;
    for (let iter = 0; iter < 100; iter++) {
      // Legendre recurrence: (k+1) P_{k+1} = (2k+1) z P_k − k P_{k−1}.
      let p0 = 1, p1 = 0;
      for (let k = 0; k < n; k++) {
        const p2 = p1;
        p1 = p0;
        p0 = ((2 * k + 1) * z * p1 - k * p2) / (k + 1);
      }
      dp = (n * (z * p0 - p1)) / (z * z - 1);
      const dz = p0 / dp;
      z -= dz;
      if (Math.abs(dz) <= 1e-16) break;
    }
    nodes[i] = -z;
    nodes[n - 1 - i] = z;
    const w = 2 / ((1 - z * z) * dp * dp);
    weights[i] = w;
    weights[n - 1 - i] = w;
  }
  return { nodes, weights };
}
