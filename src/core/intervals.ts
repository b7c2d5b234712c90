/**
 * Time intervals and timed values: the answers of the analyses.
 */

/** A closed interval of global time, t0 ≤ t1 (t0 = t1 for a single instant). */
export interface TInterval {
  t0: number;
  t1: number;
}

/** A time and the value of some quantity there. */
export interface TValue {
  t: number;
  value: number;
}

/** Appends [a, b] to a sorted interval list, merging with the last one if they touch. */
export function pushInterval(list: TInterval[], a: number, b: number): void {
  const last = list[list.length - 1];
  if (last !== undefined && a <= last.t1) last.t1 = Math.max(last.t1, b);
  else list.push({ t0: a, t1: b });
}
