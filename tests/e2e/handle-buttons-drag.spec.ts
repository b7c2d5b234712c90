/**
 * The focusable buttons over the canvas handles during a pointer drag: the dragged knot's are
 * renamed as it moves (their names carry the coordinates) but not moved — a moved button costs
 * every frame a style recalculation (docs/performance.md, "The handle buttons") — and the drag's
 * end puts every button back over its handle.
 */
import { expect, test } from "@playwright/test";
import { getState, handleCenter, settle, worldToPage } from "./helpers";

test("mid-drag the dragged handle's button is renamed, not moved; at the end it is over the handle again", async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto("/");
  const el = page.locator("quintic-hermite-applet");
  const q3 = el.getByRole("button", { name: /^q3[:,]/ });
  await expect(q3).toBeAttached();
  const from = await handleCenter(page, "q3");
  const nameBefore = await q3.getAttribute("aria-label");
  // count style writes on the handle buttons from the press on
  await el.evaluate((host) => {
    const w = window as unknown as { styleWrites: number };
    w.styleWrites = 0;
    new MutationObserver((records) => (w.styleWrites += records.length)).observe(host.shadowRoot!.querySelector(".handles")!, { attributes: true, attributeFilter: ["style"], subtree: true });
  });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 60, from.y - 40, { steps: 10 });
  await settle(page);
  const mid = await q3.boundingBox();
  expect(await q3.getAttribute("aria-label"), "the name follows the drag").not.toBe(nameBefore);
  expect(mid!.x + mid!.width / 2).toBeCloseTo(from.x, 0);
  expect(mid!.y + mid!.height / 2).toBeCloseTo(from.y, 0);
  expect(await page.evaluate(() => (window as unknown as { styleWrites: number }).styleWrites), "no handle button moved mid-drag").toBe(0);
  await page.mouse.up();
  const p1 = (await getState(page)).knots[1].p;
  const at = await worldToPage(page, p1);
  const end = await handleCenter(page, "q3");
  expect(end.x).toBeCloseTo(at.x, 0);
  expect(end.y).toBeCloseTo(at.y, 0);
  expect(end.x).toBeCloseTo(from.x + 60, 0);
  expect(await page.evaluate(() => (window as unknown as { styleWrites: number }).styleWrites), "the drag's end moved the buttons").toBeGreaterThan(0);
});
