// The cross-engine suite: the same checks (checks.mjs) in Chromium, Gecko (Firefox ESR) and
// WebKit (WebKitGTK), one browser at a time, against the built app (dist/) served on
// 127.0.0.1:$ENGINES_PORT (default 4391). Closes with "N passed, N failed"; exits 1 on any failure.
//   node tests/engines/run.mjs [chromium|gecko|webkit ...] [--only=substring]
import { existsSync } from "node:fs";
import { resolve } from "node:path";
import { checks } from "./checks.mjs";
import { ENGINES, launch } from "./driver.mjs";
import { Session, SHOTS } from "./harness.mjs";
import { serve } from "./server.mjs";

const args = process.argv.slice(2);
const engines = args.filter((a) => !a.startsWith("--"));
for (const e of engines) if (!ENGINES.includes(e)) throw new Error(`unknown engine ${e} (know: ${ENGINES.join(", ")})`);
const only = args.find((a) => a.startsWith("--only="))?.slice("--only=".length);
const selected = checks.filter((c) => !only || c.name.includes(only));
const CHECK_TIMEOUT = 120_000;
const LAUNCH_TIMEOUT = 120_000;

if (!existsSync(resolve(import.meta.dirname, "../../dist/quintic-hermite-applet.js"))) {
  console.error("engines: dist/ is missing; run `npm run build` first (npm run test:engines does)");
  process.exit(1);
}

function within(ms, promise, what) {
  let timer;
  return Promise.race([promise, new Promise((_, fail) => (timer = setTimeout(() => fail(new Error(`${what} took over ${ms / 1000} s`)), ms)))]).finally(() => clearTimeout(timer));
}

const port = Number(process.env.ENGINES_PORT || 4391);
const server = await serve(port);
let passed = 0;
let failed = 0;
const failures = [];
const started = Date.now();

for (const engine of engines.length ? engines : ENGINES) {
  const t0 = Date.now();
  let driver = null;
  const start = async () => {
    driver = await within(LAUNCH_TIMEOUT, launch(engine), `starting ${engine}`);
  };
  try {
    await start();
    console.log(`\n${engine}: ${driver.name}`);
  } catch (e) {
    console.log(`\n${engine}: did not start: ${e.message}`);
  }
  for (const check of selected) {
    const c0 = Date.now();
    let t = null;
    try {
      if (!driver) await start();
      t = new Session(driver, engine, server.url);
      await within(CHECK_TIMEOUT, check.run(t), "the check");
      if (t.tabs > 1) throw new Error("the check left tabs open (closeOtherTabs)");
      passed++;
      console.log(`  ok    ${engine} › ${check.name} (${((Date.now() - c0) / 1000).toFixed(1)} s)`);
    } catch (e) {
      failed++;
      failures.push(`${engine} › ${check.name}`);
      console.log(`  FAIL  ${engine} › ${check.name} (${((Date.now() - c0) / 1000).toFixed(1)} s)\n        ${String(e.stack ?? e).split("\n").slice(0, 6).join("\n        ")}`);
      // What the page recorded before the failure often says why.
      const errs = await within(10_000, t?.collectErrors().then(() => t.errors) ?? Promise.resolve([]), "reading errors").catch(() => []);
      if (errs.length) console.log(`        the page recorded:\n          ${errs.slice(0, 5).join("\n          ")}`);
      // A check that failed with tabs open leaves only the first for the next.
      await within(30_000, driver?.closeOtherTabs() ?? Promise.resolve(), "closing tabs").catch(() => {});
      // A timed-out check may have left the browser busy: start the next check on a fresh one.
      if (/took over/.test(String(e.message))) {
        await driver?.close().catch(() => {});
        driver = null;
      }
    }
  }
  await driver?.close().catch((e) => console.log(`  (closing ${engine}: ${e.message})`));
  console.log(`  ${engine}: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
}
await server.close();

console.log(`\nscreenshots: ${SHOTS}; ${((Date.now() - started) / 1000).toFixed(1)} s in all`);
if (failures.length) console.log(`failed:\n  ${failures.join("\n  ")}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed || !passed ? 1 : 0);
