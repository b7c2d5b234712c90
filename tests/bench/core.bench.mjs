/**
 * Core speed: QuinticSpline.point(t) and sample() against a hand-written Horner loop, the
 * straightforward six-basis-functions evaluation and bezier-js, all in the same run; then how
 * sampling, arc length and the self-crossing test grow with the number of segments.
 */
import { Bezier } from "bezier-js";
import { fmt, interleave, median, medianRatio, printTable, verdict } from "./harness.mjs";

/** A chain of `segments` quintic segments with varied knot data and unequal spacing. */
export function chainKnots(segments) {
  const knots = [];
  let t = 0;
  for (let i = 0; i <= segments; i++) {
    knots.push({ t, p: [i, Math.sin(i * 0.7) * 3], v: [1 + 0.3 * Math.cos(i), Math.cos(i * 0.7) * 2], a: [0.2 * Math.sin(i), -Math.sin(i * 0.7)] });
    t += 0.75 + 0.5 * ((i * 7919) % 11) / 11;
  }
  return knots;
}

/** `n` sorted times spread evenly over [a, b]. */
function times(a, b, n) {
  const ts = new Float64Array(n);
  for (let k = 0; k < n; k++) ts[k] = a + ((b - a) * k) / (n - 1);
  return ts;
}

/** The baseline: Horner over power-basis coefficients copied out once, segment walked forward. */
function hornerLoop(knotTimes, coef, ts, out) {
  const last = knotTimes.length - 2;
  let i = 0, t0 = knotTimes[0], next = knotTimes[1], h = next - t0, o = 0;
  for (let k = 0; k < ts.length; k++) {
    const t = ts[k];
    while (t >= next && i < last) {
      i++;
      t0 = knotTimes[i];
      next = knotTimes[i + 1];
      h = next - t0;
      o = i * 12;
    }
    const u = (t - t0) / h;
    out[2 * k] = coef[o] + u * (coef[o + 1] + u * (coef[o + 2] + u * (coef[o + 3] + u * (coef[o + 4] + u * coef[o + 5]))));
    out[2 * k + 1] = coef[o + 6] + u * (coef[o + 7] + u * (coef[o + 8] + u * (coef[o + 9] + u * (coef[o + 10] + u * coef[o + 11]))));
  }
}

/** The straightforward way: per point, find the segment, call quinticBasis(τ), weight the data. */
function basisLoop(core, knots, ts, out) {
  const last = knots.length - 2;
  let i = 0;
  for (let k = 0; k < ts.length; k++) {
    const t = ts[k];
    while (i < last && t >= knots[i + 1].t) i++;
    const k0 = knots[i], k1 = knots[i + 1];
    const h = k1.t - k0.t;
    const H = core.quinticBasis((t - k0.t) / h);
    for (let d = 0; d < 2; d++) {
      out[2 * k + d] = H[0] * k0.p[d] + H[1] * k0.v[d] * h + H[2] * k0.a[d] * h * h + H[3] * k1.a[d] * h * h + H[4] * k1.v[d] * h + H[5] * k1.p[d];
    }
  }
}

/** Runs the speed comparison and the growth table; `opts.smoke` uses tiny counts. */
export function runCoreBench(core, opts = {}) {
  const smoke = !!opts.smoke;
  const N = smoke ? 2000 : 1_000_000;
  const trials = smoke ? 3 : 15;
  const spline = new core.QuinticSpline(chainKnots(10));
  const knots = spline.knots;
  const knotTimes = Float64Array.from(knots, (k) => k.t);
  const coef = new Float64Array(spline.segmentCount * 12);
  for (let i = 0; i < spline.segmentCount; i++) {
    const c = spline.coefficients(i);
    coef.set(c.x, i * 12);
    coef.set(c.y, i * 12 + 6);
  }
  const ts = times(spline.start, spline.end, N);
  const out = new Float64Array(2 * N);
  // bezier-js is ~1000× slower; it evaluates fewer points of segment 0 and is scaled per point.
  const NB = smoke ? 200 : 20_000;
  const bezier = new Bezier(spline.bezier()[0].map(([x, y]) => ({ x, y })));
  const us = times(0, 1, NB);
  let sink = 0;
  const cases = {
    horner: () => hornerLoop(knotTimes, coef, ts, out),
    point: () => {
      for (let k = 0; k < N; k++) {
        const p = spline.point(ts[k]);
        out[2 * k] = p[0];
        out[2 * k + 1] = p[1];
      }
    },
    sample: () => spline.sample(ts, out),
    basis: () => basisLoop(core, knots, ts, out),
    bezierjs: () => {
      for (let k = 0; k < NB; k++) sink += bezier.compute(us[k]).x;
    },
  };
  const ms = interleave(cases, trials);
  if (!Number.isFinite(sink)) throw new Error("bezier-js returned a non-finite point");
  const perPoint = (name) => (median(ms[name]) * 1e6) / (name === "bezierjs" ? NB : N);
  const scaled = ms.bezierjs.map((x) => (x * N) / NB);
  const r = {
    point: medianRatio(ms.point, ms.horner),
    sample: medianRatio(ms.sample, ms.horner),
    basis: medianRatio(ms.basis, ms.horner),
    basisOverPoint: medianRatio(ms.basis, ms.point),
    bezierjs: medianRatio(scaled, ms.horner),
  };
  printTable(`Core speed: ${N.toLocaleString("en")} points along a 10-segment chain, median of ${trials} interleaved trials`, ["case", "ns/point", "× Horner", "target", "status"], [
    ["hand-written Horner loop", fmt(perPoint("horner")), "1.00", "baseline", ""],
    ["QuinticSpline.point(t)", fmt(perPoint("point")), fmt(r.point), "≤ 3×", verdict(r.point <= 3)],
    ["QuinticSpline.sample(ts, out)", fmt(perPoint("sample")), fmt(r.sample), "≤ 1.5×", verdict(r.sample <= 1.5)],
    ["six basis functions (quinticBasis)", fmt(perPoint("basis")), fmt(r.basis), `point ≥ 5× faster: ${fmt(r.basisOverPoint, 1)}×`, verdict(r.basisOverPoint >= 5)],
    ["bezier-js 6 Bezier.compute (1 seg)", fmt(perPoint("bezierjs")), fmt(r.bezierjs, 0), "peer (~3 µs)", ""],
  ]);
  const growth = runGrowth(core, smoke);
  return { perPointNs: Object.fromEntries(Object.keys(cases).map((n) => [n, perPoint(n)])), ratios: r, growth };
}

/** Sampling (32 points per segment) and arcLength() for 10, 100, 1000 segments, per segment. */
function runGrowth(core, smoke) {
  const sizes = [10, 100, 1000];
  const trials = smoke ? 2 : 9;
  const rows = [];
  const result = [];
  for (const n of sizes) {
    const spline = new core.QuinticSpline(chainKnots(n));
    const ts = times(spline.start, spline.end, 32 * n);
    const out = new Float64Array(2 * ts.length);
    // repeat small chains so every timed call is long enough for the clock
    const reps = Math.max(1, Math.round((smoke ? 10 : 3000) / n));
    const ms = interleave(
      {
        sample: () => { for (let r = 0; r < reps; r++) spline.sample(ts, out); },
        arc: () => { for (let r = 0; r < reps; r++) spline.arcLength(); },
        cross: () => { for (let r = 0; r < reps; r++) core.selfIntersects(spline, 32); },
      },
      trials,
      1,
    );
    const sampleUs = (median(ms.sample) * 1e3) / (reps * n);
    const arcUs = (median(ms.arc) * 1e3) / (reps * n);
    const crossUs = (median(ms.cross) * 1e3) / (reps * n);
    result.push({ segments: n, sampleUsPerSegment: sampleUs, arcUsPerSegment: arcUs, crossUsPerSegment: crossUs });
    rows.push([String(n), fmt(sampleUs, 3), fmt(arcUs, 2), fmt(crossUs, 2)]);
  }
  const base = result[0];
  const last = result[result.length - 1];
  rows.push([
    "1000 / 10",
    fmt(last.sampleUsPerSegment / base.sampleUsPerSegment),
    fmt(last.arcUsPerSegment / base.arcUsPerSegment),
    fmt(last.crossUsPerSegment / base.crossUsPerSegment),
  ]);
  printTable("Linear growth: time per segment (µs); ratio ≈ 1 means linear", ["segments", "sample 32 pts", "arcLength()", "selfIntersects (32/seg)"], rows);
  return result;
}
