/**
 * The lesson page doesn't move under the reader: an applet still waiting to near the viewport
 * is laid out at the height it has once started, so scrolling through (or a test's flush())
 * changes no applet's height, and a jump to a section stays put without scroll anchoring
 * (Safari has none) while the applets round it start. In a 720 px column, `controls="minimal"`
 * keeps under 800 px and the full applet under 1050 px, as the README promises (1000 until the
 * Description and sound section and the explaining views' summaries, issues 27 and 28, added 46 px).
 */
import { expect, test, type Page } from "@playwright/test";
import { watchErrors } from "./helpers";

/** Every lesson applet's id, height (CSS px) and frames drawn so far. */
function applets(page: Page): Promise<{ id: string; height: number; frames: number; controls: string | null }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll("quintic-hermite-applet")].map((el) => ({
      id: el.id,
      height: el.getBoundingClientRect().height,
      frames: (el as unknown as { drawStats(): { frames: number } }).drawStats().frames,
      controls: el.getAttribute("controls"),
    })),
  );
}

for (const [w, hgt] of [[760, 900], [1280, 800], [390, 844]]) {
  test(`at ${w}×${hgt} no lesson applet changes height when it starts (scrolled to, or flushed)`, async ({ page }) => {
    const errors = watchErrors(page);
    await page.setViewportSize({ width: w, height: hgt });
    await page.goto("/lesson.html");
    await expect(page.locator("#cubic-applet").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
    const before = await applets(page);
    expect(before.some((a) => a.frames === 0), "some applets are still waiting").toBe(true);
    const pageHeight = await page.evaluate(() => document.documentElement.scrollHeight);
    for (let i = 0; i < before.length; i++) {
      const el = page.locator("quintic-hermite-applet").nth(i);
      await el.scrollIntoViewIfNeeded();
      await expect.poll(async () => (await applets(page))[i].frames).toBeGreaterThan(0);
    }
    await page.evaluate(() => new Promise((r) => setTimeout(r, 100)));
    await page.evaluate(() => document.querySelectorAll("quintic-hermite-applet").forEach((el) => (el as unknown as { flush(): number }).flush()));
    const after = await applets(page);
    for (let i = 0; i < before.length; i++) expect(Math.abs(after[i].height - before[i].height), `${before[i].id}: ${before[i].height} → ${after[i].height}`).toBeLessThanOrEqual(2);
    expect(Math.abs((await page.evaluate(() => document.documentElement.scrollHeight)) - pageHeight)).toBeLessThanOrEqual(2 * before.length);
    errors.expectClean();
  });
}

test("a jump to #piecewise stays at the section's heading without scroll anchoring while the applets near it start", async ({ page }) => {
  await page.setViewportSize({ width: 760, height: 900 });
  await page.goto("/lesson.html");
  await expect(page.locator("#cubic-applet").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  expect(await page.locator("#piecewise-applet").evaluate((el) => (el as unknown as { drawStats(): { frames: number } }).drawStats().frames)).toBe(0);
  await page.evaluate(() => document.documentElement.style.setProperty("overflow-anchor", "none"));
  // Scrolled straight there, as a page without Chromium's fragment anchoring (which keeps
  // re-scrolling to a followed link's target until the reader scrolls) would leave it.
  await page.locator("#piecewise").evaluate((s) => s.scrollIntoView());
  const started = (id: string) => page.locator(`#${id}`).evaluate((el) => (el as unknown as { drawStats(): { frames: number } }).drawStats().frames);
  for (const id of ["animation-applet", "piecewise-applet", "exercises-applet"]) await expect.poll(() => started(id)).toBeGreaterThan(0);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 200))));
  const top = await page.locator("#piecewise").evaluate((s) => s.getBoundingClientRect().top);
  expect(Math.abs(top), `the section's top at ${top} px`).toBeLessThanOrEqual(2);
});

test("in the lesson's 720 px column every applet keeps its promised height: minimal ≤ 800 px, full ≤ 1050 px", async ({ page }) => {
  await page.setViewportSize({ width: 760, height: 900 });
  await page.goto("/lesson.html");
  await page.evaluate(() => document.querySelectorAll("quintic-hermite-applet").forEach((el) => (el as unknown as { flush(): number }).flush()));
  const width = await page.locator("#cubic-applet").evaluate((el) => el.getBoundingClientRect().width);
  expect(width).toBeGreaterThanOrEqual(700);
  for (const a of await applets(page)) expect(a.height, `${a.id} (controls ${a.controls ?? "full"})`).toBeLessThanOrEqual(a.controls === "minimal" ? 800 : 1050);
});
