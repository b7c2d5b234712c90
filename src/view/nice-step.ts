/**
 * A "nice" grid step (1, 2 or 5 × 10^k) giving about `targetCount` intervals over `span`.
 * Degenerate input (non-finite, ≤ 0) gives 1.
 */
export function niceStep(span: number, targetCount: number): number {
  const raw = Math.abs(span) / Math.max(1, targetCount);
  if (!Number.isFinite(raw) || raw <= 0) return 1;
  const pow = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / pow;
  const m = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
  return m * pow;
}

/**
 * `value` as a tick label for a grid of spacing `step`: as many decimals as the step needs, so
 * 0.1 + 0.2 prints "0.3"; never "-0". Very large or small magnitudes use exponent form ("1e+9").
 */
export function formatTick(value: number, step: number): string {
  if (!Number.isFinite(value)) return "";
  const s = Math.abs(step) > 0 && Number.isFinite(step) ? Math.abs(step) : 1;
  const snapped = Math.round(value / s) * s;
  if (Math.abs(snapped) < s * 1e-6) return "0";
  const decimals = Math.max(0, Math.ceil(-Math.log10(s) - 1e-9));
  const mag = Math.abs(snapped);
  let text: string;
  if (mag >= 1e6 || decimals > 6) {
    const digits = Math.max(0, Math.min(15, Math.ceil(Math.log10(mag / s) - 1e-9)));
    text = snapped.toExponential(Math.min(digits, 6)).replace(/\.?0+e/, "e");
  } else {
    text = snapped.toFixed(decimals);
  }
  return /^-0(\.0*)?$/.test(text) ? "0" : text;
}
