import { expect, test } from "@playwright/test";
import { applet, getState, mouseDrag, setState, settle, touchDrag, watchErrors, worldToPage } from "./helpers";

// Obstacles as a student handles them without a mouse: the keyboard alone, or a finger.

test("keyboard alone: add an obstacle, select it, move it, resize it, remove it", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  const draw = a.getByRole("button", { name: "Draw obstacle", exact: true });
  await draw.focus();
  await page.keyboard.press("Enter");
  await settle(page);
  let s = await getState(page);
  expect(s.obstacles).toHaveLength(1);
  const first = a.getByRole("button", { name: "Obstacle 1", exact: true });
  await expect(first).toBeFocused();
  const hint = a.locator(".stage-hint");
  await expect(hint).toBeVisible();
  await expect(hint).toContainText("Obstacle 1: drag or arrows move, Shift+arrows resize");

  // A second one; then back to the first with Shift+Tab and move it right.
  await draw.focus();
  await page.keyboard.press("Enter");
  await expect(a.getByRole("button", { name: "Obstacle 2", exact: true })).toBeFocused();
  await page.keyboard.press("Shift+Tab");
  await expect(first).toBeFocused();
  s = await getState(page);
  const o = s.obstacles[0];
  await page.keyboard.press("ArrowRight");
  s = await getState(page);
  const moved = s.obstacles[0];
  expect(moved.xmin).toBeGreaterThan(o.xmin);
  expect(moved.xmax - moved.xmin).toBeCloseTo(o.xmax - o.xmin, 9);
  expect(moved.ymin).toBe(o.ymin);
  // Shift+ArrowUp makes it taller (its bottom stays), Shift+ArrowLeft narrower.
  await page.keyboard.press("Shift+ArrowUp");
  await page.keyboard.press("Shift+ArrowLeft");
  s = await getState(page);
  expect(s.obstacles[0].ymax).toBeGreaterThan(moved.ymax);
  expect(s.obstacles[0].ymin).toBe(moved.ymin);
  expect(s.obstacles[0].xmax).toBeLessThan(moved.xmax);
  expect(s.obstacles[0].xmin).toBe(moved.xmin);
  // Delete removes it; the other one is left and takes the focus.
  await page.keyboard.press("Delete");
  s = await getState(page);
  expect(s.obstacles).toHaveLength(1);
  await expect(a.getByRole("button", { name: "Obstacle 1", exact: true })).toBeFocused();
  await page.keyboard.press("Delete");
  expect((await getState(page)).obstacles).toEqual([]);
  // Ctrl+Z brings it back.
  await page.keyboard.press("Control+z");
  expect((await getState(page)).obstacles).toHaveLength(1);
  watch.expectClean();
});

test("Draw obstacle says on screen what to do, and Escape cancels it", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  const draw = a.getByRole("button", { name: "Draw obstacle", exact: true });
  await draw.click();
  const hint = a.locator(".stage-hint");
  await expect(hint).toBeVisible();
  await expect(hint).toContainText("Drag out a rectangle (Esc: cancel)");
  await page.keyboard.press("Escape");
  await expect(draw).toHaveAttribute("aria-pressed", "false");
  await expect(hint).toBeHidden();
});

test("a script's click() arms Draw obstacle as a mouse click does; Space, like Enter, adds one in the middle", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  const draw = a.getByRole("button", { name: "Draw obstacle", exact: true });
  await draw.evaluate((b: HTMLButtonElement) => b.click());
  await expect(draw).toHaveAttribute("aria-pressed", "true");
  expect((await getState(page)).obstacles).toEqual([]);
  await draw.evaluate((b: HTMLButtonElement) => b.click());
  await expect(draw).toHaveAttribute("aria-pressed", "false");
  await draw.focus();
  await page.keyboard.press(" ");
  await settle(page);
  expect((await getState(page)).obstacles).toHaveLength(1);
  await expect(draw).toHaveAttribute("aria-pressed", "false");
  // A key on the button that no click follows (Tab away) leaves the next script click a click.
  await draw.focus();
  await page.keyboard.down(" ");
  await page.keyboard.press("Tab");
  await page.keyboard.up(" ");
  await draw.evaluate((b: HTMLButtonElement) => b.click());
  await expect(draw).toHaveAttribute("aria-pressed", "true");
  expect((await getState(page)).obstacles).toHaveLength(1);
});

test("an obstacle moved by the mouse reads short (one pixel's worth of digits) and follows the pointer; a typed one stays exact", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const typed = { xmin: 2.2, xmax: 3.2, ymin: 2.5, ymax: 3.5 };
  const exact = { xmin: -1.23456789, xmax: -0.5, ymin: -2.5, ymax: -1.987654321 };
  const s0 = await getState(page);
  expect(await setState(page, { ...s0, obstacles: [typed, exact] })).toBeNull();
  await settle(page);
  expect((await getState(page)).obstacles[1]).toEqual(exact);
  const from = await worldToPage(page, [2.7, 3]);
  await mouseDrag(page, from, { x: from.x + 37.3, y: from.y + 11.6 }, 7);
  await settle(page);
  const [moved, untouched] = (await getState(page)).obstacles;
  expect(untouched).toEqual(exact);
  for (const x of Object.values(moved)) expect(Math.abs(x).toExponential().split("e")[0].replace(".", "").length, String(x)).toBeLessThanOrEqual(6);
  const to = await worldToPage(page, [moved.xmin + 0.5, moved.ymin + 0.5]);
  expect(Math.abs(to.x - (from.x + 37.3))).toBeLessThanOrEqual(1);
  expect(Math.abs(to.y - (from.y + 11.6))).toBeLessThanOrEqual(1);
  expect(moved.xmax - moved.xmin).toBeCloseTo(1, 9);
  expect(moved.ymax - moved.ymin).toBeCloseTo(1, 9);
});

test.describe("by touch", () => {
  test.use({ hasTouch: true });
  test("draw an obstacle with a finger, then remove it with the visible Remove button", async ({ page }) => {
    await page.goto("/");
    await settle(page);
    const a = applet(page);
    await a.getByRole("button", { name: "Draw obstacle", exact: true }).tap();
    await expect(a.locator(".stage-hint")).toContainText("Drag out a rectangle");
    const box = (await a.locator("canvas.scene").boundingBox())!;
    await touchDrag(page, { x: box.x + 30, y: box.y + 30 }, { x: box.x + 120, y: box.y + 100 });
    await settle(page);
    const [drawn] = (await getState(page)).obstacles;
    expect(drawn).toBeDefined();
    // Its corners read short: one pixel's worth of digits.
    for (const x of Object.values(drawn)) expect(Math.abs(x).toExponential().split("e")[0].replace(".", "").length).toBeLessThanOrEqual(6);
    const remove = a.locator(".stage-hint").getByRole("button", { name: "Remove" });
    await expect(remove).toBeVisible();
    // A moment later, as a finger does (a tap right after the drag can count as a double tap).
    await page.waitForTimeout(400);
    await remove.tap();
    // The click a tap makes comes a moment after the touch.
    await expect.poll(async () => (await getState(page)).obstacles).toEqual([]);
    await expect(a.locator(".stage-hint")).toBeHidden();
  });
});
