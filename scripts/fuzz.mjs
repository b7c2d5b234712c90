#!/usr/bin/env node
// npm run test:fuzz [-- --factor 20] [vitest filters…]: every unit property test with a fresh
// random seed and `factor` × its CI number of cases (tests/unit/runs.ts). Prints the cases tried
// and, for a failure, its seed and the command that reproduces it. Run it before changing the core.
import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const args = process.argv.slice(2);
let factor = 20;
const at = args.indexOf("--factor");
if (at >= 0) {
  factor = Number(args[at + 1]);
  args.splice(at, 2);
}
if (!Number.isInteger(factor) || factor < 1) {
  console.error("fuzz: --factor takes a whole number ≥ 1");
  process.exit(2);
}
const dir = mkdtempSync(join(tmpdir(), "qh-fuzz-"));
const log = join(dir, "runs.jsonl");
const started = Date.now();
const run = spawnSync("npx", ["vitest", "run", `--testTimeout=${30_000 * factor}`, ...args], {
  stdio: "inherit",
  env: { ...process.env, FC_FUZZ: String(factor), FC_FUZZ_LOG: log, FC_SEED: "" },
});
let rows = [];
try {
  rows = readFileSync(log, "utf8").trim().split("\n").filter(Boolean).map((line) => JSON.parse(line));
} catch {
  // no property ran (a filter matched none)
}
rmSync(dir, { recursive: true, force: true });
const cases = rows.reduce((n, r) => n + r.runs, 0), skipped = rows.reduce((n, r) => n + r.skipped, 0);
const failed = rows.filter((r) => r.failed);
console.log(`\nfuzz: ${rows.length} property runs, ${cases} cases tried (${skipped} skipped by their preconditions), ${factor}× the CI counts, fresh seeds; ${((Date.now() - started) / 1000).toFixed(0)} s`);
for (const r of failed) {
  const [file, ...name] = r.test.split(" › ");
  console.log(`  FAILED ${r.test}\n    seed ${r.seed}; reproduce: FC_SEED=${r.seed} FC_FUZZ=${factor} npx vitest run ${file.replace(process.cwd() + "/", "")} -t ${JSON.stringify(name.join(" › ").split(" > ").pop())}`);
}
process.exit(run.status ?? 1);
