/**
 * During a drag, an Exercises sub-section scrolled out of view waits (its readouts would lay out
 * the side column ten times a second for nobody); it is never left stale: the drag's end, or the
 * section scrolling into view, brings it up to date (docs/performance.md, side panels).
 */
import { expect, test, type Locator } from "@playwright/test";
import { getState, handleCenter, settle } from "./helpers";

/** The Motion limits section's first readout (largest speed and where), read in the shadow tree. */
const limitText = (el: Locator): Promise<string> => el.evaluate((host) => host.shadowRoot!.querySelector(".ex-limits .ex-limit")!.textContent ?? "");

/** Whether the Motion limits section is inside the side column's visible part. */
const limitsInView = (el: Locator): Promise<boolean> =>
  el.evaluate((host) => {
    const side = host.shadowRoot!.querySelector(".side")!.getBoundingClientRect();
    const box = host.shadowRoot!.querySelector(".ex-limits")!.getBoundingClientRect();
    return box.bottom > side.top && box.top < side.bottom;
  });

test("an Exercises section out of view waits during a drag and catches up when the drag ends", async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto("/");
  const el = page.locator("quintic-hermite-applet");
  await expect(el.getByRole("button", { name: /^q3[:,]/ })).toBeAttached();
  await el.locator("details.fold[data-name='Exercises'] > summary").click();
  await el.locator("details.fold[data-name='Exercises'] > summary").evaluate((s) => s.scrollIntoView({ block: "start" }));
  await settle(page);
  expect(await limitsInView(el), "the Motion limits section is below the side column's fold").toBe(false);
  const before = await limitText(el);
  expect(before).toMatch(/\d/);

  const start = await getState(page);
  const at = await handleCenter(page, "q3");
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++) await page.mouse.move(at.x + 6 * i, at.y - 4 * i);
  await settle(page);
  await page.waitForTimeout(250); // past the live readouts' 100 ms: the panels in view have followed
  const mid = await getState(page);
  expect(mid.knots[1].p, "the drag moved p1").not.toEqual(start.knots[1].p);
  expect(await limitText(el), "out of view, the section waits while the drag goes on").toBe(before);

  await page.mouse.up();
  await settle(page);
  const after = await limitText(el);
  expect(after, "the drag's end brings it up to date").not.toBe(before);
  await el.evaluate((host) => (host as unknown as { flush(): number }).flush());
  expect(await limitText(el), "and it shows what a full update shows").toBe(after);

  // A second drag: scrolled into view while the pointer is still held, the section catches up.
  const again = await handleCenter(page, "q3");
  await page.mouse.move(again.x, again.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(again.x - 5 * i, again.y + 3 * i);
  await settle(page);
  await page.waitForTimeout(250);
  expect(await limitText(el), "waiting again").toBe(after);
  await el.evaluate((host) => host.shadowRoot!.querySelector(".ex-limits")!.scrollIntoView({ block: "center" }));
  await expect.poll(() => limitText(el), "in view, it follows the drag").not.toBe(after);
  await page.mouse.up();
});
