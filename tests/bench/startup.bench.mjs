/**
 * Start-up: the applet page's first drawn frame against a blank Vite page's first paint,
 * loaded alternately in fresh browser contexts from the same server. The applet's frame is the
 * `qh:first-frame` mark (the element's own, else the probe's after the first counted draw).
 */
import { newPage } from "./browser.mjs";
import { fmt, median, printTable, verdict } from "./harness.mjs";
import { installProbe } from "./probe.mjs";

/** Loads `path` in a fresh context; resolves to its paint and first-frame times (ms from navigation). */
async function load(browser, url, path, applet) {
  const { context, page } = await newPage(browser);
  try {
    await page.addInitScript(installProbe);
    await page.goto(url + path, { waitUntil: "load" });
    return await page.evaluate(async (applet) => {
      const until = async (f) => {
        for (let i = 0; i < 300 && !f(); i++) await new Promise((r) => setTimeout(r, 10));
        return f();
      };
      const paint = (name) => performance.getEntriesByName(name)[0]?.startTime;
      const fcp = await until(() => paint("first-contentful-paint"));
      const mark = () => (performance.getEntriesByName("qh:first-frame")[0] ?? performance.getEntriesByName("qh:first-frame:probe")[0])?.startTime;
      const frame = applet ? await until(mark) : undefined;
      return { fp: paint("first-paint"), fcp, frame, own: !!performance.getEntriesByName("qh:first-frame").length };
    }, applet);
  } finally {
    await context.close();
  }
}

/** Alternates blank and applet loads `trials` times; prints the median times and ratio. */
export async function runStartupBench(browser, url, opts = {}) {
  const trials = opts.smoke ? 2 : 12;
  const blank = [], app = [];
  await load(browser, url, "blank/index.html", false); // warm the server and the browser
  for (let r = 0; r < trials; r++) {
    const order = r % 2 ? ["app", "blank"] : ["blank", "app"];
    for (const which of order) {
      if (which === "blank") blank.push(await load(browser, url, "blank/index.html", false));
      else app.push(await load(browser, url, "index.html", true));
    }
  }
  if (app.some((x) => x.frame === undefined)) throw new Error("the applet never drew its first frame");
  const ratio = median(app.map((x, i) => x.frame / blank[i].fcp));
  const source = app.every((x) => x.own) ? "element mark" : "probe (no qh:first-frame mark)";
  printTable(`Start-up: median of ${trials} alternating loads, fresh contexts, ms from navigation`, ["page", "first paint", "FCP", "first frame", "× blank FCP", "target", "status"], [
    ["blank Vite page", fmt(median(blank.map((x) => x.fp)), 1), fmt(median(blank.map((x) => x.fcp)), 1), "", "1.00", "baseline", ""],
    ["applet (index.html)", fmt(median(app.map((x) => x.fp)), 1), fmt(median(app.map((x) => x.fcp)), 1), fmt(median(app.map((x) => x.frame)), 1), fmt(ratio), "≤ 1.5×", verdict(ratio <= 1.5)],
  ]);
  console.log(`  first frame from: ${source}`);
  return { blankFcp: median(blank.map((x) => x.fcp)), appFrame: median(app.map((x) => x.frame)), ratio, source };
}
