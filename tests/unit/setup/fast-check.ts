// Property-test settings for every unit test file (vitest's setupFiles), see docs/testing.md.
// - `npm test` / CI: one fixed, recorded seed, so the same commit gives the same result every run.
// - `npm run test:fuzz` (FC_FUZZ=k): a fresh random seed per property and k × its runs; every
//   property's cases are counted into $FC_FUZZ_LOG and a failure prints its seed.
// - FC_SEED=n reproduces a seed (with FC_FUZZ=k when the failure came from the fuzz run).
import fc from "fast-check";
import { appendFileSync } from "node:fs";
import { expect } from "vitest";
import { CI_SEED, fuzzFactor } from "../runs";

const seedText = process.env.FC_SEED;
const seed = seedText !== undefined && seedText !== "" ? Number(seedText) : fuzzFactor > 1 ? undefined : CI_SEED;
if (seed !== undefined && !Number.isInteger(seed)) throw new Error(`FC_SEED must be an integer (got ${seedText})`);
const log = process.env.FC_FUZZ_LOG;

fc.configureGlobal({
  numRuns: 100 * fuzzFactor,
  ...(seed !== undefined ? { seed } : {}),
  ...(log
    ? {
        reporter(details: fc.RunDetails<unknown>): void {
          const name = expect.getState().currentTestName ?? "?";
          appendFileSync(log, `${JSON.stringify({ test: `${expect.getState().testPath} › ${name}`, runs: details.numRuns, skipped: details.numSkips, seed: details.seed, failed: details.failed })}\n`);
          if (details.failed) throw new Error(fc.defaultReportMessage(details) ?? `property failed (seed ${details.seed})`);
        },
      }
    : {}),
});
