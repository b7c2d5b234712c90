import type { AppState } from "./state";

/**
 * Undo history's memory budget for states, in knots: a state costs the knots it does not share
 * (by identity, index by index) with the older state next to it in the history, plus 1/8 of its
 * knot arrays' length for the arrays themselves — so a drag's steps, which share all knots but
 * one, are cheap, and 1000 setStates of a 1000-knot chain (nothing shared) are not.
 */
export function stateWeight(newer: AppState, older: AppState | null): number {
  const fresh = (a: readonly unknown[], b: readonly unknown[] | undefined): number => {
    if (a === b) return 0;
    if (!b) return a.length;
    let n = 0;
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++;
    return n;
  };
  const chain = newer.chain ?? [];
  const arrays = (newer.knots === older?.knots ? 0 : newer.knots.length) + (newer.chain === (older?.chain ?? null) ? 0 : chain.length);
  return 1 + arrays / 8 + fresh(newer.knots, older?.knots) + fresh(chain, older?.chain ?? undefined);
}

/** About 150 bytes a knot (measured: 1000 states of 1000 knots held 170 MB): 150 000 knots keep the history near 25 MB. */
export const HISTORY_KNOT_BUDGET = 150_000;
