/**
 * WCAG 2.2 AA, criterion by criterion where a browser can check it (docs/accessibility.md names
 * each test): axe's WCAG 2.0–2.2 A/AA rules find nothing in any state (every section open,
 * dialogs, piecewise, figure 7, light, dark, forced colours, 320 px); a handle moves with clicks
 * only (2.5.7); every target is at least 24 × 24 px (2.5.8).
 */
import AxeBuilder from "@axe-core/playwright";
import { expect, test, type Browser, type Page } from "@playwright/test";
import { applet, getState, handleCenter, openAllSections, settle, watchErrors, worldToPage } from "./helpers";

const WCAG_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"];

type Look = { colorScheme: "light" | "dark"; forcedColors: "none" | "active" };
const LOOKS: [string, Look][] = [
  ["light", { colorScheme: "light", forcedColors: "none" }],
  ["dark", { colorScheme: "dark", forcedColors: "none" }],
  ["forced colours", { colorScheme: "dark", forcedColors: "active" }],
];

async function open(browser: Browser, url: string, look: Look, viewport = { width: 1280, height: 800 }): Promise<{ page: Page; close(): Promise<void> }> {
  const context = await browser.newContext({ ...look, viewport });
  const page = await context.newPage();
  await page.goto(url);
  await expect(applet(page)).toBeVisible();
  await settle(page);
  return { page, close: () => context.close() };
}

/** axe with the WCAG 2.0, 2.1 and 2.2 A and AA rules: no violation of any impact. */
async function expectNoViolations(page: Page, what: string): Promise<void> {
  const results = await new AxeBuilder({ page }).withTags(WCAG_TAGS).analyze();
  const report = results.violations
    .map((v) => `  [${v.impact}] ${v.id}: ${v.help}\n${v.nodes.slice(0, 6).map((n) => `      - ${n.target.map(String).join(" ")}\n        ${(n.failureSummary ?? "").replace(/\n/g, "\n        ")}`).join("\n")}`)
    .join("\n");
  expect(results.violations.length, `${what}: axe found:\n${report}`).toBe(0);
}

for (const [name, look] of LOOKS) {
  // every state in light; the states that change the canvas and the side column in dark and forced colours too
  const every = name === "light";
  test(`axe, WCAG 2.2 AA: the standalone page ${every ? "in every state" : "in segment, figure 7 and piecewise"}, ${name}`, async ({ browser }) => {
    test.setTimeout(400_000);
    const { page, close } = await open(browser, "/", look);
    const watch = watchErrors(page);
    const a = applet(page);
    await openAllSections(page);
    await expectNoViolations(page, `segment, every section open, ${name}`);
    await a.getByRole("combobox", { name: "Preset" }).selectOption("figure-7");
    await openAllSections(page);
    await expectNoViolations(page, `figure 7, ${name}`);
    await a.getByRole("checkbox", { name: "Piecewise" }).check();
    await a.getByRole("button", { name: "Add segment" }).click();
    await a.getByRole("checkbox", { name: "Motion plots" }).check();
    await openAllSections(page);
    await expectNoViolations(page, `piecewise with motion plots, ${name}`);
    if (every) {
      // a handle picked up (its hint on the stage)
      const knot1 = await handleCenter(page, /^knot 1 position/);
      await page.mouse.click(knot1.x, knot1.y);
      await expect(a.locator(".place-hint")).toBeVisible();
      await expectNoViolations(page, `a handle picked up, ${name}`);
      await page.keyboard.press("Escape");
      await a.getByRole("button", { name: "Fit" }).focus();
      await page.keyboard.press("?");
      await expect(a.getByRole("dialog", { name: "Keyboard shortcuts" })).toBeVisible();
      await expectNoViolations(page, `the Keyboard shortcuts dialog, ${name}`);
      await page.keyboard.press("Escape");
      await a.getByRole("button", { name: "Export", exact: true }).click();
      await expect(a.getByRole("dialog", { name: "Export figure" })).toBeVisible();
      await expectNoViolations(page, `the Export dialog, ${name}`);
      await page.keyboard.press("Escape");
      await page.getByRole("button", { name: "Embed" }).click();
      await expect(page.getByRole("dialog", { name: "Embed this applet" })).toBeVisible();
      await expectNoViolations(page, `the Embed dialog, ${name}`);
    }
    watch.expectClean();
    await close();
  });
}

test("axe, WCAG 2.2 AA: the standalone page at 320 px, every section open, the More menu open", async ({ browser }) => {
  test.setTimeout(240_000);
  const { page, close } = await open(browser, "/", LOOKS[0][1], { width: 320, height: 640 });
  await openAllSections(page);
  await expectNoViolations(page, "320 px, every section open");
  await applet(page).getByRole("button", { name: "More" }).click();
  await expectNoViolations(page, "320 px, More open");
  await close();
});

for (const [name, look] of LOOKS.slice(0, 2)) {
  test(`axe, WCAG 2.2 AA: the lesson, every applet started with its sections open, and the demo page, ${name}`, async ({ browser }) => {
    test.setTimeout(400_000);
    const { page, close } = await open(browser, "/lesson.html", look, { width: 760, height: 1000 });
    await openAllSections(page);
    await expectNoViolations(page, `lesson, ${name}`);
    await close();
    const demo = await open(browser, "/demo.html", look);
    await expectNoViolations(demo.page, `demo, ${name}`);
    await demo.close();
  });
}

test("2.5.7: a handle moves with clicks only (pick it up, click the destination), by mouse and by touch", async ({ browser }) => {
  for (const hasTouch of [false, true]) {
    const context = await browser.newContext({ hasTouch, viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    const watch = watchErrors(page);
    await page.goto("/");
    await settle(page);
    const before = await getState(page);
    const q1 = await handleCenter(page, "q1");
    const to = await worldToPage(page, [2.5, 3]);
    const click = (p: { x: number; y: number }) => (hasTouch ? page.touchscreen.tap(p.x, p.y) : page.mouse.click(p.x, p.y));
    await click(q1);
    await expect(applet(page).locator(".place-hint")).toContainText("q1 picked up");
    await click(to);
    await settle(page);
    const after = await getState(page);
    // q1 = p0 + v0: v0 is now the destination less p0, to a pixel's worth (rounded as a drag is)
    const px = (before.view.xmax - before.view.xmin) / (await applet(page).locator("canvas.scene").boundingBox())!.width;
    expect(Math.abs(after.knots[0].v[0] - (2.5 - after.knots[0].p[0]))).toBeLessThan(px);
    expect(Math.abs(after.knots[0].v[1] - (3 - after.knots[0].p[1]))).toBeLessThan(px);
    expect(after.knots[0].p).toEqual(before.knots[0].p);
    await expect(applet(page).locator(".place-hint")).toBeHidden();
    // one undo step brings it back
    await applet(page).getByRole("button", { name: "Undo" }).click();
    expect((await getState(page)).knots).toEqual(before.knots);
    // picked up and put down (Put down, or a second click on it): a click elsewhere then moves nothing
    await click(await handleCenter(page, "q4"));
    await applet(page).getByRole("button", { name: "Put down" }).click();
    await click(to);
    await click(await handleCenter(page, "q4"));
    await click(await handleCenter(page, "q4"));
    await click(to);
    await settle(page);
    expect((await getState(page)).knots).toEqual(before.knots);
    watch.expectClean();
    await context.close();
  }
});

/** Every visible target (buttons, fields, lists, summaries, links outside text; a checkbox's target is its label) smaller than 24 × 24 CSS px. */
async function smallTargets(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const roots: (Document | ShadowRoot)[] = [document, ...[...document.querySelectorAll("quintic-hermite-applet")].map((e) => e.shadowRoot!)];
    for (const root of roots) {
      for (const el of root.querySelectorAll<HTMLElement>("button, input, select, summary, a[href], textarea, [tabindex]:not([tabindex='-1'])")) {
        // the handle buttons take no pointer: the canvas picks handles up within HIT_RADIUS (22 px); inline links in text are exempt
        if (el.matches("button.handle, .sr-only, .sr-only *") || el.closest("[hidden], dialog:not([open])")) continue;
        if (el.tagName === "A" && getComputedStyle(el).display === "inline" && el.closest("p, li, td")) continue;
        const target = el.closest("label") ?? el;
        const r = target.getBoundingClientRect();
        if (r.width === 0 || r.height === 0 || getComputedStyle(el).visibility === "hidden") continue;
        if (r.width < 24 || r.height < 24) out.push(`${r.width.toFixed(1)}×${r.height.toFixed(1)} <${target.tagName.toLowerCase()} class="${target.className}"> ${(el.getAttribute("aria-label") ?? target.textContent ?? "").trim().slice(0, 40)}`);
      }
    }
    return out;
  });
}

test("2.5.8: every target at least 24 × 24 CSS px, on a phone and a desktop, the lesson too", async ({ browser }) => {
  test.setTimeout(180_000);
  for (const [url, viewport] of [["/", { width: 390, height: 844 }], ["/", { width: 1280, height: 800 }], ["/lesson.html", { width: 390, height: 844 }]] as const) {
    const { page, close } = await open(browser, url, LOOKS[0][1], viewport);
    await openAllSections(page);
    // the exercises' challenges started (their Start buttons were 21 px tall on a phone)
    const count = await applet(page).getByRole("button", { name: "Start" }).count();
    if (url === "/") expect(count).toBeGreaterThan(3);
    expect(await smallTargets(page), `${url} at ${viewport.width} px`).toEqual([]);
    if (url === "/") {
      await applet(page).getByRole("button", { name: "Fit" }).focus();
      await page.keyboard.press("?");
      await expect(applet(page).getByRole("dialog", { name: "Keyboard shortcuts" })).toBeVisible();
      expect(await smallTargets(page), `${url} at ${viewport.width} px, dialog`).toEqual([]);
    }
    await close();
  }
});

test("1.3.1, 2.4.1, 2.4.6: landmarks and headings inside the applet — the tools, the stage, each side section", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  await expect(a.getByRole("toolbar", { name: "Applet controls" }).getByRole("heading", { name: "Tools" })).toBeAttached();
  await expect(a.getByRole("region", { name: "Curve and handles" }).getByRole("heading", { name: "Curve and handles" })).toBeAttached();
  await expect(a.getByRole("region", { name: "Curve and handles" }).getByRole("img", { name: "Quintic Hermite curve with its handles" })).toBeVisible();
  await openAllSections(page);
  for (const name of ["Description and sound", "Basis functions", "Cursor", "Data", "Exercises"]) {
    await expect(a.getByRole("region", { name, exact: true }), name).toBeVisible();
    await expect(a.getByRole("heading", { name, exact: true, level: 3 }), name).toBeVisible();
  }
  await expect(a.getByRole("heading", { name: /^Power form/, level: 3 })).toBeVisible();
  // the page: a skip link first, then its landmarks
  await page.keyboard.press("Tab");
  await expect(page.getByRole("link", { name: /^Skip to the applet/ })).toBeFocused();
  await expect(page.getByRole("main")).toBeVisible();
  await expect(page.getByRole("banner")).toBeVisible();
});

test("2.4.5, 3.2.3, 3.2.6: every page links to the others; the lesson has a table of contents; each full applet has the same tools, in the same order, and its keyboard help in the same place", async ({ page }) => {
  const toolbarNames = async (): Promise<string[]> =>
    applet(page, "quintic-hermite-applet:not([controls])").evaluate((el) =>
      [...el.shadowRoot!.querySelectorAll(".toolbar :is(button, input, select)")].map((c) => c.getAttribute("aria-label") ?? c.closest("label")?.textContent?.trim() ?? c.textContent!.trim()),
    );
  // the side column's sections in order (not exercise 5's readout strip, shown first while that exercise is worked)
  const helpPlace = async (): Promise<string[]> =>
    applet(page, "quintic-hermite-applet:not([controls])").evaluate((el) => [...el.shadowRoot!.querySelectorAll(".side > :not(.ex-strip)")].map((c) => (c as HTMLElement).dataset.name ?? c.className));
  await page.goto("/");
  await settle(page);
  await expect(page.getByRole("link", { name: /The lesson/ })).toHaveAttribute("href", "./lesson.html");
  const tools = await toolbarNames();
  const side = await helpPlace();
  expect(tools).toContain("Fit");
  expect(side.slice(0, 2)).toEqual(["legend", "Description and sound"]);
  await page.goto("/lesson.html");
  await expect(page.getByRole("navigation", { name: "Sections" }).getByRole("link")).toHaveCount(7);
  await expect(page.getByRole("link", { name: "the full applet" })).toHaveAttribute("href", "./index.html");
  await page.locator("#exercises-applet").scrollIntoViewIfNeeded();
  await settle(page, "#exercises-applet");
  expect(await toolbarNames()).toEqual(tools);
  expect(await helpPlace()).toEqual(side);
});

test("2.5.3 label in name: every control's visible words are in its accessible name", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openAllSections(page);
  const mismatches = await applet(page).evaluate((el) => {
    const out: string[] = [];
    for (const c of el.shadowRoot!.querySelectorAll<HTMLElement>("button, summary, label.check")) {
      if (c.closest("[hidden], .handles:not(.obstacles)") || !c.getClientRects().length) continue;
      const visible = (c.textContent ?? "").replace(/\s+/g, " ").trim().toLowerCase();
      const label = (c.getAttribute("aria-label") ?? visible).toLowerCase();
      // a symbol alone ("+", "−") is not a text label
      if (/^[^\p{L}\p{N}]*$/u.test(visible)) continue;
      if (!label.includes(visible)) out.push(`"${visible}" vs "${label}"`);
    }
    return out;
  });
  expect(mismatches).toEqual([]);
});

test("1.3.2, 2.4.3, 3.2.1: the reading and focus order follows the layout, and focusing changes nothing", async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto("/");
  await settle(page);
  await openAllSections(page);
  const before = await getState(page);
  // the side sections stack in DOM order; the toolbar comes before the stage, the stage before the side
  const order = await applet(page).evaluate((el) => {
    const r = el.shadowRoot!;
    const top = (s: string) => r.querySelector(s)!.getBoundingClientRect().top;
    const shown = [...r.querySelectorAll(".side > *")].filter((f) => f.getClientRects().length > 0);
    return { toolbar: top(".toolbar"), stage: top(".stage"), folds: shown.map((f) => f.getBoundingClientRect().top) };
  });
  expect(order.toolbar).toBeLessThan(order.stage);
  expect([...order.folds].sort((x, y) => x - y)).toEqual(order.folds);
  for (let i = 0; i < 60; i++) await page.keyboard.press("Tab");
  await settle(page);
  expect(await getState(page)).toEqual(before);
});

test("2.5.1, 2.5.7: zooming and drawing an obstacle with single clicks — Zoom in about the t cursor, Zoom out, an obstacle from two corner clicks", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  const span = (v: { xmin: number; xmax: number }) => v.xmax - v.xmin;
  const before = await getState(page);
  const c = await worldToPage(page, [2, 0]); // c(0.5) of the default curve: the cursor's point
  await a.getByRole("button", { name: "Zoom in" }).click();
  const zoomed = await getState(page);
  expect(span(zoomed.view)).toBeCloseTo(span(before.view) / 1.25, 9);
  // the cursor's point stays where it was on the screen
  const c2 = await worldToPage(page, [2, 0]);
  expect(Math.abs(c2.x - c.x)).toBeLessThan(1);
  expect(Math.abs(c2.y - c.y)).toBeLessThan(1);
  await a.getByRole("button", { name: "Zoom out" }).click();
  expect(span((await getState(page)).view)).toBeCloseTo(span(before.view), 9);
  expect((await getState(page)).knots).toEqual(before.knots);
  // Draw obstacle, then two clicks: opposite corners
  await a.getByRole("button", { name: "Draw obstacle" }).click();
  const p = await worldToPage(page, [6, 1]), q = await worldToPage(page, [8, 3]);
  await page.mouse.click(p.x, p.y);
  await expect(a.locator(".stage-hint").first()).toContainText("Click the opposite corner");
  await page.mouse.click(q.x, q.y);
  await settle(page);
  const [o] = (await getState(page)).obstacles;
  for (const [got, want] of [[o.xmin, 6], [o.ymin, 1], [o.xmax, 8], [o.ymax, 3]]) expect(Math.abs(got - want)).toBeLessThan(0.05);
  await expect(a.getByRole("button", { name: "Draw obstacle" })).toHaveAttribute("aria-pressed", "false");
  watch.expectClean();
});
