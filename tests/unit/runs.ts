// How many cases a property test runs: its CI count, times FC_FUZZ in the fuzz run (scripts/fuzz.mjs).

/** The seed every property uses under `npm test` and CI (fixed, so results repeat run to run). */
export const CI_SEED = 20261222;

/** The fuzz run's factor on every property's count (1 under `npm test` and CI). */
export const fuzzFactor: number = (() => {
  const text = process.env.FC_FUZZ;
  if (text === undefined || text === "") return 1;
  const k = Number(text);
  if (!Number.isInteger(k) || k < 1) throw new Error(`FC_FUZZ must be a whole number ≥ 1 (got ${text})`);
  return k;
})();

/** fast-check parameters for a property that runs `numRuns` cases in CI. */
export const runs = (numRuns: number): { numRuns: number } => ({ numRuns: numRuns * fuzzFactor });

/** A property test's time limit: `ms` in CI, times FC_FUZZ in the fuzz run (results, never speed, are asserted). */
export const propertyTimeout = (ms: number): number => ms * fuzzFactor;
