/**
 * Start-up: the applet page's first drawn frame against a blank Vite page's first paint, and
 * the lesson page (nine applets, those far below the fold waiting until the reader nears them)
 * against the applet page, loaded in a rotated order in fresh browser contexts from the same
 * server. An applet's frame is the `qh:first-frame` mark (the element's own, else the probe's
 * after the first counted draw); every applet marks its own first frame. Both pages are loaded
 * again with every script blocked: their own HTML's paint, the floor under the lesson's ratio.
 */
import { newPage } from "./browser.mjs";
import { fmt, median, printTable, verdict } from "./harness.mjs";
import { installProbe } from "./probe.mjs";

/** How long a page with applets is left after its first frame, so every applet started at load has drawn. */
const SETTLE_MS = 300;

/** The pages loaded, in the order of the first trial. */
const PAGES = [
  { key: "blank", path: "blank/index.html", applet: false },
  { key: "app", path: "index.html", applet: true },
  { key: "lesson", path: "lesson.html", applet: true },
  // The same two pages with every script blocked: what their own HTML and CSS cost to paint,
  // the floor under the lesson ÷ applet-page ratio (no script can make a page paint sooner).
  { key: "appBare", path: "index.html", applet: false, bare: true },
  { key: "lessonBare", path: "lesson.html", applet: false, bare: true },
];

/**
 * Loads `path` in a fresh context; resolves to its paint and first-frame times (ms from
 * navigation) and, for a page with applets, how many it has, how many drew within SETTLE_MS of
 * the first frame (those that started at load) and when the last of those drew.
 */
async function load(browser, url, path, applet, bare = false) {
  const { context, page } = await newPage(browser);
  try {
    if (bare) await page.route("**/*.js", (route) => route.abort());
    await page.addInitScript(installProbe);
    await page.goto(url + path, { waitUntil: "load" });
    return await page.evaluate(async ([applet, settle]) => {
      const until = async (f) => {
        for (let i = 0; i < 300 && !f(); i++) await new Promise((r) => setTimeout(r, 10));
        return f();
      };
      const paint = (name) => performance.getEntriesByName(name)[0]?.startTime;
      const fcp = await until(() => paint("first-contentful-paint"));
      const mark = () => (performance.getEntriesByName("qh:first-frame")[0] ?? performance.getEntriesByName("qh:first-frame:probe")[0])?.startTime;
      const frame = applet ? await until(mark) : undefined;
      if (!applet) return { fp: paint("first-paint"), fcp };
      await new Promise((r) => setTimeout(r, settle));
      const all = [...document.querySelectorAll("quintic-hermite-applet")];
      const marks = performance.getEntriesByName("qh:first-frame").map((e) => e.startTime);
      return {
        fp: paint("first-paint"),
        fcp,
        frame,
        own: marks.length > 0,
        applets: all.length,
        drawn: all.filter((el) => el.drawStats?.().frames > 0).length,
        lastFrame: Math.max(frame, ...marks),
      };
    }, [applet, SETTLE_MS]);
  } finally {
    await context.close();
  }
}

/** Median and range of a list, as "median (min–max)". */
function spread(xs, digits = 2) {
  return `${fmt(median(xs), digits)} (${fmt(Math.min(...xs), digits)}–${fmt(Math.max(...xs), digits)})`;
}

/**
 * Loads the blank page, the applet page, the lesson and those two with their scripts blocked
 * `trials` times each, in a rotated order; prints the median times and the ratios (the applet's
 * first frame ÷ blank FCP; the lesson's FCP and first frame ÷ the applet page's, per trial, and
 * the same FCP ratio with scripts blocked: the floor the pages' own HTML sets).
 */
export async function runStartupBench(browser, url, opts = {}) {
  const trials = opts.smoke ? 2 : 12;
  const got = Object.fromEntries(PAGES.map((p) => [p.key, []]));
  await load(browser, url, "blank/index.html", false); // warm the server and the browser
  for (let r = 0; r < trials; r++) {
    for (let k = 0; k < PAGES.length; k++) {
      const p = PAGES[(k + r) % PAGES.length];
      got[p.key].push(await load(browser, url, p.path, p.applet, p.bare));
    }
  }
  const { blank, app, lesson, appBare, lessonBare } = got;
  if ([...app, ...lesson].some((x) => x.frame === undefined)) throw new Error("an applet page never drew its first frame");
  const ratio = median(app.map((x, i) => x.frame / blank[i].fcp));
  const fcpRatios = lesson.map((x, i) => x.fcp / app[i].fcp);
  const frameRatios = lesson.map((x, i) => x.frame / app[i].frame);
  const fcpRatio = median(fcpRatios);
  const frameRatio = median(frameRatios);
  const source = [...app, ...lesson].every((x) => x.own) ? "element mark" : "probe (no qh:first-frame mark)";
  const m = (xs, f) => fmt(median(xs.map(f)), 1);
  printTable(`Start-up: median of ${trials} loads in a rotated order, fresh contexts, ms from navigation`, ["page", "first paint", "FCP", "first frame", "× blank FCP", "target", "status"], [
    ["blank Vite page", m(blank, (x) => x.fp), m(blank, (x) => x.fcp), "", "1.00", "baseline", ""],
    ["applet (index.html)", m(app, (x) => x.fp), m(app, (x) => x.fcp), m(app, (x) => x.frame), fmt(ratio), "≤ 1.5×", verdict(ratio <= 1.5)],
    [`lesson (lesson.html, ${lesson[0].applets} applets)`, m(lesson, (x) => x.fp), m(lesson, (x) => x.fcp), m(lesson, (x) => x.frame), fmt(median(lesson.map((x, i) => x.frame / blank[i].fcp))), "", ""],
    ["applet page, scripts blocked", m(appBare, (x) => x.fp), m(appBare, (x) => x.fcp), "", fmt(median(appBare.map((x, i) => x.fcp / blank[i].fcp))), "", ""],
    ["lesson, scripts blocked", m(lessonBare, (x) => x.fp), m(lessonBare, (x) => x.fcp), "", fmt(median(lessonBare.map((x, i) => x.fcp / blank[i].fcp))), "", ""],
  ]);
  const bareRatios = lessonBare.map((x, i) => x.fcp / appBare[i].fcp);
  console.log(`  first frame from: ${source}`);
  console.log(`  lesson ÷ applet page, per trial, median (range): FCP ${spread(fcpRatios)}×, first applet frame ${spread(frameRatios)}×; target ≤ 1×: ${verdict(fcpRatio <= 1)}, ${verdict(frameRatio <= 1)}`);
  console.log(`  the same with every script blocked (the pages' own HTML and CSS): lesson ÷ applet page FCP ${spread(bareRatios)}×, the floor under the ratio above`);
  const drawn = [...new Set(lesson.map((x) => x.drawn))].join(" or ");
  console.log(`  lesson: ${drawn} of ${lesson[0].applets} applets started at load (drew within ${SETTLE_MS} ms of the first); the last of them drew at ${m(lesson, (x) => x.lastFrame)} ms (median)`);
  return {
    blankFcp: median(blank.map((x) => x.fcp)),
    appFrame: median(app.map((x) => x.frame)),
    ratio,
    lesson: { fcp: median(lesson.map((x) => x.fcp)), frame: median(lesson.map((x) => x.frame)), fcpRatio, frameRatio, bareFcpRatio: median(bareRatios), drawnAtLoad: lesson.map((x) => x.drawn) },
    source,
  };
}
