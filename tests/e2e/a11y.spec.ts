/**
 * Accessibility: axe finds nothing serious or critical (standalone page and demo page, both
 * modes, light and dark); every control of the applet is reachable with Tab alone; a focused
 * handle and a focused checkbox show a visible focus ring.
 */
import AxeBuilder from "@axe-core/playwright";
import { expect, test, type Browser, type Page } from "@playwright/test";
import { applet, openSections, settle, watchErrors } from "./helpers";

type Scheme = "light" | "dark";

async function openPage(browser: Browser, url: string, colorScheme: Scheme): Promise<{ page: Page; close(): Promise<void> }> {
  const context = await browser.newContext({ colorScheme, viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  await page.goto(url);
  await expect(applet(page)).toBeVisible();
  await settle(page);
  return { page, close: () => context.close() };
}

/** Runs axe; fails on serious/critical violations, listed readably (id, impact, help, nodes). */
async function expectNoSeriousViolations(page: Page, what: string): Promise<void> {
  const results = await new AxeBuilder({ page }).analyze();
  const bad = results.violations.filter((v) => v.impact === "serious" || v.impact === "critical");
  const report = bad
    .map((v) => {
      const nodes = v.nodes
        .slice(0, 8)
        .map((n) => `      - ${n.target.map((t) => (Array.isArray(t) ? t.join(" >>> ") : String(t))).join(" ")}${n.failureSummary ? `\n        ${n.failureSummary.replace(/\n/g, "\n        ")}` : ""}`)
        .join("\n");
      return `  [${v.impact}] ${v.id}: ${v.help} (${v.helpUrl})\n${nodes}${v.nodes.length > 8 ? `\n      … and ${v.nodes.length - 8} more` : ""}`;
    })
    .join("\n");
  expect(bad.length, `${what}: axe found ${bad.length} serious/critical violation(s):\n${report}`).toBe(0);
}

async function demoExists(page: Page): Promise<boolean> {
  const r = await page.request.get("/demo.html");
  return r.ok();
}

for (const scheme of ["light", "dark"] as const) {
  test(`axe: standalone page, segment and piecewise, ${scheme}`, async ({ browser }) => {
    // axe walks every node of a large shadow tree, twice here: slow on a loaded 2-core machine.
    test.setTimeout(120_000);
    const { page, close } = await openPage(browser, "/", scheme);
    const watch = watchErrors(page);
    await expectNoSeriousViolations(page, `standalone page, segment mode, ${scheme}`);
    await page.getByRole("checkbox", { name: "Piecewise" }).check();
    await page.getByRole("button", { name: "Add segment" }).click();
    await page.getByRole("checkbox", { name: "Motion plots" }).check();
    await settle(page);
    await expectNoSeriousViolations(page, `standalone page, piecewise mode with motion plots, ${scheme}`);
    // The embed dialog is part of the page too.
    await page.getByRole("button", { name: "Embed" }).click();
    await expect(page.getByRole("dialog")).toBeVisible();
    await expectNoSeriousViolations(page, `standalone page, embed dialog open, ${scheme}`);
    await page.keyboard.press("Escape");
    watch.expectClean();
    await close();
  });

  test(`axe: demo page (if built), ${scheme}`, async ({ browser }) => {
    // axe walks every node of a large shadow tree, twice here: slow on a loaded 2-core machine.
    test.setTimeout(120_000);
    const { page: probe, close: closeProbe } = await openPage(browser, "/", scheme);
    const exists = await demoExists(probe);
    await closeProbe();
    if (!exists) {
      test.info().annotations.push({ type: "note", description: "no /demo.html in this build; nothing to check" });
      return;
    }
    const { page, close } = await openPage(browser, "/demo.html", scheme);
    const watch = watchErrors(page);
    await expectNoSeriousViolations(page, `demo page, ${scheme}`);
    watch.expectClean();
    await close();
  });
}

/**
 * Tags every focusable control inside the applet (handle buttons, checkboxes, buttons, text
 * inputs, selects, sliders — visible and enabled) with data-a11y-id, then presses Tab from the
 * top of the page until focus has gone round (or `max` presses), recording what got focus.
 * Returns the controls never reached.
 */
async function unreachedByTab(page: Page, max = 250): Promise<{ total: number; unreached: string[]; reached: number }> {
  const total = await applet(page).evaluate((el) => {
    const root = el.shadowRoot!;
    const controls = [...root.querySelectorAll<HTMLElement>("button, input, select, textarea, summary, [tabindex]:not([tabindex='-1'])")].filter((c) => {
      if ((c as HTMLButtonElement).disabled) return false;
      // a radio group is one Tab stop, its checked radio; the others are reached with the arrow keys
      if (c instanceof HTMLInputElement && c.type === "radio" && !c.checked) return false;
      if (c.closest("[hidden]")) return false;
      const r = c.getBoundingClientRect();
      const style = getComputedStyle(c);
      return r.width > 0 && r.height > 0 && style.visibility !== "hidden" && style.display !== "none";
    });
    controls.forEach((c, i) => {
      const name = c.getAttribute("aria-label") || c.textContent?.trim() || (c.closest("label")?.textContent?.trim() ?? "");
      c.dataset.a11yId = `${i}: <${c.tagName.toLowerCase()}${c.getAttribute("type") ? ` type=${c.getAttribute("type")}` : ""}${c.className ? ` class=${c.className}` : ""}> ${name}`.slice(0, 100);
    });
    const seen = new Set<string>();
    (window as unknown as { __seen: Set<string> }).__seen = seen;
    // Focus moving inside one shadow root does not reach the document (target and related
    // target retarget to the same host), so listen on the shadow root as well.
    const record = (ev: Event) => {
      const t = ev.composedPath()[0] as HTMLElement;
      if (t?.dataset?.a11yId) seen.add(t.dataset.a11yId);
    };
    document.addEventListener("focusin", record, true);
    root.addEventListener("focusin", record, true);
    return controls.length;
  });
  // Start from the top of the document.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.evaluate(() => window.scrollTo(0, 0));
  let reached = 0;
  for (let i = 0; i < max; i++) {
    await page.keyboard.press("Tab");
    if (i % 10 === 9) {
      reached = await page.evaluate(() => (window as unknown as { __seen: Set<string> }).__seen.size);
      if (reached >= total) break;
    }
  }
  const result = await applet(page).evaluate((el) => {
    const seen = (window as unknown as { __seen: Set<string> }).__seen;
    const all = [...el.shadowRoot!.querySelectorAll<HTMLElement>("[data-a11y-id]")].map((c) => c.dataset.a11yId!);
    return { unreached: all.filter((id) => !seen.has(id)), reached: seen.size };
  });
  return { total, ...result };
}

test("keyboard alone reaches every control of the applet, in both modes", async ({ page }) => {
  test.setTimeout(60_000);
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  // The side sections open from their summaries (Tab, Enter); open, their controls are in the Tab order.
  await applet(page).locator("summary", { hasText: "Data" }).focus();
  await page.keyboard.press("Enter");
  await expect(page.getByRole("textbox", { name: "p0 x" })).toBeVisible();
  await openSections(page);
  const segment = await unreachedByTab(page);
  expect(segment.total).toBeGreaterThan(20);
  expect(segment.unreached, `segment mode: ${segment.reached}/${segment.total} reached; not reached by Tab`).toEqual([]);
  // The six handles are among them.
  for (const q of ["q0", "q1", "q2", "q3", "q4", "q5"]) {
    const id = await page.getByRole("button", { name: new RegExp(`^${q}:`) }).getAttribute("data-a11y-id");
    expect(id, `${q} was tagged as a control`).not.toBeNull();
  }

  await page.getByRole("checkbox", { name: "Piecewise" }).check();
  await page.getByRole("button", { name: "Add segment" }).click();
  await settle(page);
  await page.reload();
  await settle(page);
  await openSections(page);
  expect(await page.getByRole("checkbox", { name: "Piecewise" }).isChecked()).toBe(true);
  const piecewise = await unreachedByTab(page);
  expect(piecewise.unreached, `piecewise mode: ${piecewise.reached}/${piecewise.total} reached; not reached by Tab`).toEqual([]);
  const handles = await page.getByRole("button", { name: /^knot \d+ (position|velocity|acceleration)/ }).count();
  expect(handles).toBe(9);
  watch.expectClean();
});

/** The computed outline of the deep active element. */
async function focusedOutline(page: Page): Promise<{ label: string; style: string; width: string; color: string }> {
  return page.evaluate(() => {
    let el: Element | null = document.activeElement;
    while (el?.shadowRoot?.activeElement) el = el.shadowRoot.activeElement;
    const cs = getComputedStyle(el as Element);
    return { label: (el as HTMLElement).getAttribute("aria-label") ?? el!.tagName, style: cs.outlineStyle, width: cs.outlineWidth, color: cs.outlineColor };
  });
}

for (const scheme of ["light", "dark"] as const) {
  test(`a visible focus ring on a handle and on a checkbox (${scheme})`, async ({ browser }) => {
    const { page, close } = await openPage(browser, "/", scheme);
    // Keyboard focus (focus-visible): focus the handle before q1, then Tab onto q1.
    await page.getByRole("button", { name: /^q0:/ }).focus();
    await page.keyboard.press("Tab");
    const handle = await focusedOutline(page);
    expect(handle.label).toMatch(/^q1:/);
    expect(handle.style, `focused handle outline: ${JSON.stringify(handle)}`).not.toBe("none");
    expect(parseFloat(handle.width), `focused handle outline width: ${JSON.stringify(handle)}`).toBeGreaterThan(0);

    // A checkbox reached by keyboard: Shift+Tab back from the Cubic basis box's successor.
    await page.getByRole("checkbox", { name: "Basis functions" }).focus();
    await page.keyboard.press("Tab");
    const box = await focusedOutline(page);
    expect(box.label.toLowerCase()).toContain("input");
    expect(box.style, `focused checkbox outline: ${JSON.stringify(box)}`).not.toBe("none");
    expect(parseFloat(box.width), `focused checkbox outline width: ${JSON.stringify(box)}`).toBeGreaterThan(0);
    await close();
  });
}
