/**
 * Parameter grids for sampling.
 */

import { requireFinite } from "./validate";

/**
 * `count` equally spaced times from `from` to `to` inclusive (count ≥ 2; exactly `from` and
 * `to` at the ends), written into `out` if given (length ≥ count) — e.g. for `sample()`.
 * Domain: any finite from, to (the whole double range: where (to − from)·n overflows, the
 * times are stepped by to/n − from/n from the nearer end); RangeError for a non-finite end, a bad count or a short `out`.
 */
export function uniformTimes(from: number, to: number, count: number, out = new Float64Array(count)): Float64Array {
  const where = "uniformTimes";
  requireFinite(from, "from", where);
  requireFinite(to, "to", where);
  if (!Number.isInteger(count) || count < 2) {
    throw new RangeError(`${where}: count must be a whole number ≥ 2 (got ${String(count)})`);
  }
  if (out.length < count) {
    throw new RangeError(`${where}: out must hold count = ${count} numbers (got length ${out.length})`);
  }
  const n = count - 1;
  const span = to - from;
  if (Number.isFinite(span * n)) {
    for (let i = 0; i <= n; i++) out[i] = i === n ? to : from + (span * i) / n;
  } else {
    // a step that cannot overflow, taken from the nearer end (so no partial sum exceeds |span|/2);
    // for count = 2 the step is the span itself and may be infinite: there are only the ends
    const step = Number.isFinite(span) ? span / n : to / n - from / n;
    for (let i = 0; i <= n; i++) out[i] = i === n ? to : i === 0 ? from : 2 * i <= n ? from + step * i : to - step * (n - i);
  }
  return out;
}
