/**
 * Exercise 3 (chain rule) for the basis plot: on t ∈ [t0, t1], h = t1 − t0, τ = (t − t0)/h, the
 * curve is c(t) = H0(τ) p0 + h·H1(τ) v0 + h²·H2(τ) a0 + h²·H3(τ) a1 + h·H4(τ) v1 + H5(τ) p1 with
 * p, v, a its data with respect to t (notes' order p0, v0, a0, a1, v1, p1).
 */

/** The plot's time axis t = t0 + h·τ; `scaled`: plot the weights in t, h^k·H(τ). */
export interface BasisTime {
  t0: number;
  h: number;
  scaled: boolean;
}

/**
 * Power of h in each weight: quintic H0..H5 (p0, v0, a0, a1, v1, p1), cubic H0³..H3³ (p0, v0, v1,
 * p1), septic H0⁷..H7⁷ (p0, v0, a0, j0, j1, a1, v1, p1).
 */
const POWER = { q: [0, 1, 2, 2, 1, 0], c: [0, 1, 1, 0], s: [0, 1, 2, 3, 3, 2, 1, 0] } as const;

/** The factor h^k of function i (1 unless `time.scaled`). */
export function weightFactor(kind: "q" | "c" | "s", i: number, time: BasisTime | null | undefined): number {
  return time?.scaled ? time.h ** POWER[kind][i] : 1;
}

/** Marks of the derivative shown: H, H′, H″. */
const PRIMES = ["", "′", "″"];

/** The plotted function's name: "H1", "H2³", "H3⁷", scaled "h·H1", "h²·H2", "h·H1³", and with `order` 1 or 2 a prime: "H2″". */
export function weightName(kind: "q" | "c" | "s", i: number, scaled: boolean, order = 0): string {
  const k = scaled ? POWER[kind][i] : 0;
  return `${k === 3 ? "h³·" : k === 2 ? "h²·" : k === 1 ? "h·" : ""}H${i}${kind === "c" ? "³" : kind === "s" ? "⁷" : ""}${PRIMES[order] ?? ""}`;
}

/** The plot's function f (0–5 quintic H0..H5, 6–9 cubic H0³..H3³, 10–17 septic H0⁷..H7⁷): its factor h^k (see weightFactor). */
export function plotFactor(f: number, time: BasisTime | null | undefined): number {
  return f < 6 ? weightFactor("q", f, time) : f < 10 ? weightFactor("c", f - 6, time) : weightFactor("s", f - 10, time);
}

/** The plot's function f (see plotFactor): its name, with the derivative's prime (see weightName). */
export function plotName(f: number, scaled: boolean, order = 0): string {
  return f < 6 ? weightName("q", f, scaled, order) : f < 10 ? weightName("c", f - 6, scaled, order) : weightName("s", f - 10, scaled, order);
}

/** The time t = t0 + h·τ of a curve parameter τ on the plot's axis. */
export function timeAt(time: BasisTime, tau: number): number {
  return time.t0 + tau * time.h;
}

/**
 * A time on the axis as short text that still tells t0, the midpoint and t1 apart: as many
 * significant digits as max(|t0|, |t1|)/h needs, plus three (12 at most).
 */
export function timeLabel(t: number, time: BasisTime): string {
  const ratio = Math.max(Math.abs(time.t0), Math.abs(timeAt(time, 1))) / time.h;
  const digits = Math.min(12, Math.max(3, Math.ceil(Math.log10(Math.max(1, ratio))) + 3));
  return String(Number(t.toPrecision(digits)));
}

/** The header over a t axis: "H(τ), τ = (t − 2)/2", or scaled "weights in t, h = 2". */
export function timeCaption(time: BasisTime): string {
  const h = timeLabel(time.h, time);
  if (time.scaled) return `weights in t, h = ${h}`;
  const shift = time.t0 === 0 ? "t" : `(t ${time.t0 < 0 ? "+" : "−"} ${timeLabel(Math.abs(time.t0), time)})`;
  return `H(τ), τ = ${shift}/${h}`;
}
