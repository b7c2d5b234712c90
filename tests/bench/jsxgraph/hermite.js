/**
 * The quintic Hermite point c(t) of handles q = [q0..q5]: p0 = q0, v0 = q1 − q0, a0 = q2 − q0,
 * p1 = q3, v1 = q4 − q3, a1 = q5 − q3, c = H0 p0 + H1 v0 + H2 a0 + H3 a1 + H4 v1 + H5 p1.
 */
export function hermite(q, t) {
  const t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  const H0 = 1 - 10 * t3 + 15 * t4 - 6 * t5;
  const H1 = t - 6 * t3 + 8 * t4 - 3 * t5;
  const H2 = 0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5;
  const H3 = 0.5 * t3 - t4 + 0.5 * t5;
  const H4 = -4 * t3 + 7 * t4 - 3 * t5;
  const H5 = 10 * t3 - 15 * t4 + 6 * t5;
  const c = (k) => {
    const p0 = q[0][k], p1 = q[3][k];
    return H0 * p0 + H1 * (q[1][k] - p0) + H2 * (q[2][k] - p0) + H3 * (q[5][k] - p1) + H4 * (q[4][k] - p1) + H5 * p1;
  };
  return [c(0), c(1)];
}
