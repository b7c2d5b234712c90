import { expect, test } from "@playwright/test";
import { openSections, setState, settle } from "./helpers";

// The Motion section's jump table as a student reads it, with the long numbers a steep chain gives.

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
});

test("the jump table keeps each number on one line and inside its panel, at 1280×800 and 390×844", async ({ page }) => {
  // A chain of short segments with large data: rounding leaves "5e-10 ≈ 0" in the first columns
  // and the jerk jumps reach 1e18 (the numbers that wrapped at 1280 px).
  let x = 99;
  const r = () => (x = (x * 16807) % 2147483647) / 2147483647 - 0.5;
  let t = 0;
  const knots = Array.from({ length: 5 }, (_, i) => ({ t: i === 0 ? 0 : (t += 0.001 + r() * 0.0015), p: [r() * 3e7, r() * 3e7], v: [r() * 1e8, r() * 1e8], a: [r() * 1e9, r() * 1e9] }));
  expect(await setState(page, { version: 1, mode: "piecewise", knots, motion: true })).toBeNull();
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await settle(page);
    const table = page.locator("quintic-hermite-applet table.jumps");
    await table.scrollIntoViewIfNeeded();
    const m = await table.evaluate((el) => ({
      cells: [...el.querySelectorAll("td")].map((c) => ({ text: c.textContent!, height: c.getBoundingClientRect().height, line: parseFloat(getComputedStyle(c).lineHeight) || 1.5 * parseFloat(getComputedStyle(c).fontSize) })),
      width: el.getBoundingClientRect().width,
      room: el.parentElement!.clientWidth,
    }));
    expect(m.cells.some((c) => c.text.includes("≈ 0")), "the case has a near-zero jump").toBe(true);
    expect(Math.max(...m.cells.map((c) => Number(c.text) || 0)), "and a large one").toBeGreaterThan(1e15);
    for (const c of m.cells) expect(c.height, `${width}px: "${c.text}" on one line`).toBeLessThan(1.6 * c.line + 4);
    expect(m.width, `${width}px: the table fits its panel`).toBeLessThanOrEqual(m.room + 0.5);
  }
});
