/** Most ticks one call of {@link tickValues} returns by default (per axis and line family). */
export const MAX_TICKS = 400;

/** Tick indices k stay below this in magnitude, where k + 1 is still exactly the next integer. */
const MAX_INDEX = 2 ** 52;

/**
 * Ticks closer than this fraction of their magnitude (2^-40 ≈ 9e-13, about 4000 ulps) are not
 * drawn: the doubles there are too coarse to space them evenly.
 */
const MIN_RELATIVE_STEP = 2 ** -40;

/**
 * The multiples k·step inside [lo, hi] (world units), ascending, computed as (k0 + i)·step for
 * i < n with the count n fixed up front — so the loop cannot spin however far from 0 the range
 * lies. Gives [] when the step or range is not finite, step ≤ 0, lo > hi, there would be more
 * than `max` + 1 ticks, an index |k| reaches 2^52, or step < 2^-40 × max(|lo|, |hi|) (ticks
 * that would collapse onto the same double or be spaced unevenly).
 */
export function tickValues(lo: number, hi: number, step: number, max = MAX_TICKS): number[] {
  if (!(step > 0) || !Number.isFinite(step) || !Number.isFinite(lo) || !Number.isFinite(hi) || !(lo <= hi)) return [];
  if (step < MIN_RELATIVE_STEP * Math.max(Math.abs(lo), Math.abs(hi))) return [];
  const k0 = Math.ceil(lo / step);
  const k1 = Math.floor(hi / step);
  if (!(Math.abs(k0) < MAX_INDEX && Math.abs(k1) < MAX_INDEX) || k1 - k0 > max) return [];
  const n = Math.max(0, k1 - k0 + 1);
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    const v = (k0 + i) * step;
    // lo / step rounds: an end multiple may fall just outside the range.
    if (v >= lo && v <= hi) out.push(v + 0);
  }
  return out;
}
