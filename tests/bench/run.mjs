#!/usr/bin/env node
/**
 * `npm run bench` / `npm run bench:smoke` (`--smoke`: tiny iteration counts, to check that
 * every benchmark runs and prints). Builds into a temporary folder, then runs the core, size,
 * drawing, start-up, lesson-scroll and phone start-up benchmarks. Exits non-zero only when a
 * benchmark crashed, never on slowness. `--only=core,size,drag,startup,scroll,phone` runs a subset.
 */
import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import { cpus } from "node:os";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { measure, BUDGET, GOAL } from "../../scripts/check-size.mjs";
import { buildCore, buildSite, makeWorkDir } from "./build.mjs";
import { launch } from "./browser.mjs";
import { runCoreBench } from "./core.bench.mjs";
import { runDragBench } from "./drag.bench.mjs";
import { runPhoneStartupBench } from "./phone-startup.bench.mjs";
import { fmt, printTable, verdict } from "./harness.mjs";
import { serve } from "./serve.mjs";
import { runScrollBench } from "./scroll.bench.mjs";
import { runStartupBench } from "./startup.bench.mjs";

const smoke = process.argv.includes("--smoke");
const only = process.argv.find((a) => a.startsWith("--only="))?.slice(7).split(",");
const wants = (name) => !only || only.includes(name);
/** `--baseline=DIR`: another build's site (its index.html), whose one-segment drag joins the drag table. */
const baselineDir = process.argv.find((a) => a.startsWith("--baseline="))?.slice(11);
if (baselineDir !== undefined && (baselineDir === "" || !existsSync(join(resolve(baselineDir), "index.html")))) {
  console.error(`[bench] --baseline=${baselineDir}: no index.html there (give the folder of another build's standalone page)`);
  process.exit(2);
}
const BROWSER_BENCHES = ["drag", "startup", "scroll", "phone"];
const work = makeWorkDir();
const failures = [];

/** Runs one benchmark, recording a crash instead of stopping the others. */
async function step(name, fn, always = false) {
  if (!always && !wants(name)) return;
  try {
    await fn();
  } catch (e) {
    failures.push(name);
    console.error(`\n[bench] ${name} crashed: ${e?.stack ?? e}`);
  }
}

let nprocs = "?";
try {
  nprocs = execFileSync("nproc", { encoding: "utf8" }).trim();
} catch {
  nprocs = String(cpus().length);
}
console.log(`Machine: ${nprocs} CPUs, ${cpus()[0]?.model ?? "unknown CPU"}, node ${process.version}${smoke ? " — SMOKE run (tiny counts, figures meaningless)" : ""}`);

try {
  await step("core", async () => {
    const core = await import(pathToFileURL(await buildCore(work.dir)).href);
    runCoreBench(core, { smoke });
  });
  let site = null;
  if (["size", ...BROWSER_BENCHES].some(wants)) {
    await step("build", async () => {
      site = await buildSite(work.dir);
    }, true);
  }
  await step("size", async () => {
    if (!site) throw new Error("site build failed");
    const s = measure(join(site, "quintic-hermite-applet.js"));
    printTable("Size: quintic-hermite-applet.js (gzip -9)", ["file", "raw KB", "gzip KB", "budget", "budget status", "goal", "goal status"], [
      ["quintic-hermite-applet.js", fmt(s.raw / 1024, 1), fmt(s.gzip / 1024, 1), `${fmt(BUDGET / 1024, 0)} KB`, s.gzip <= BUDGET ? "within" : "OVER", `${fmt(GOAL / 1024, 0)} KB`, verdict(s.gzip <= GOAL)],
    ]);
    console.log("  budget: npm test fails over it (npm run size); goal: where the element should get to");
  });
  if (site && BROWSER_BENCHES.some(wants)) {
    const server = await serve(site);
    const zipped = await serve(site, { gzip: true }); // the phone start-up's: bytes as a host sends them
    const baseline = baselineDir ? await serve(resolve(baselineDir)) : null;
    let browser = null;
    try {
      await step("browser", async () => {
        const launched = await launch();
        browser = launched.browser;
        console.log(`\nBrowser: Chromium ${launched.version} (headless), served at ${server.url}`);
      }, true);
      if (browser) {
        let drag = null;
        await step("drag", async () => {
          drag = await runDragBench(browser, server.url, { smoke, baseline: baseline?.url });
        });
        await step("startup", () => runStartupBench(browser, server.url, { smoke }));
        await step("scroll", () => runScrollBench(browser, server.url, { smoke, drag }));
        await step("phone", () => runPhoneStartupBench(browser, zipped.url, { smoke }));
      }
    } finally {
      await browser?.close();
      await server.close();
      await zipped.close();
      await baseline?.close();
    }
  }
} finally {
  work.cleanup();
}

if (failures.length) {
  console.error(`\n[bench] crashed: ${failures.join(", ")}`);
  process.exit(1);
}
console.log("\n[bench] all benchmarks ran (figures are printed, not asserted)");
