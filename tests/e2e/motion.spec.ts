import { expect, test } from "@playwright/test";
import { QuinticSpline, obstacleHits } from "../../src/core/index";
import { applet, getState, setState, settle, watchErrors, worldToPage, openSections } from "./helpers";

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
});

test("Play runs the cursor from start to end over the duration and stops there", async ({ page }) => {
  const watch = watchErrors(page);
  await page.getByRole("spinbutton", { name: "Duration (s)" }).fill("1.5");
  await page.getByRole("spinbutton", { name: "Duration (s)" }).press("Enter");
  expect((await getState(page)).play.duration).toBe(1.5);
  const slider = page.getByRole("slider", { name: "t" });
  await slider.fill("0");
  const play = page.getByRole("button", { name: "Play" });
  await play.click();
  await expect(page.getByRole("button", { name: "Pause" })).toHaveAttribute("aria-pressed", "true");
  // It ends by itself at t = end (no loop) and the button reads "Play" again.
  await expect(page.getByRole("button", { name: "Play" })).toBeVisible({ timeout: 5000 });
  expect((await getState(page)).t).toBe(1);
  watch.expectClean();
});

test("Loop keeps playing; Pause stops where it is", async ({ page }) => {
  await page.getByRole("checkbox", { name: "Loop", exact: true }).check();
  expect((await getState(page)).play.loop).toBe(true);
  await page.getByRole("button", { name: "Play" }).click();
  const a = (await getState(page)).t;
  // it moves on (polled: frames come when the machine gives them, not on a schedule)
  await expect.poll(async () => (await getState(page)).t).not.toBe(a);
  await page.getByRole("button", { name: "Pause" }).click();
  const c = (await getState(page)).t;
  await page.waitForTimeout(300);
  expect((await getState(page)).t).toBe(c);
});

test("with prefers-reduced-motion nothing moves by itself", async ({ browser }) => {
  const context = await browser.newContext({ reducedMotion: "reduce" });
  const page = await context.newPage();
  await page.goto("/");
  await settle(page);
  await expect(page.getByRole("button", { name: "Play" })).toBeDisabled();
  await context.close();
});

test("drawing an obstacle by dragging adds it; the curve through it is reported; Delete removes it", async ({ page }) => {
  const s0 = await getState(page);
  const spline = new QuinticSpline(s0.knots);
  const c = spline.point(0.5);
  // A rectangle around c(0.5): the curve must pass through it.
  const from = await worldToPage(page, [c[0] - 0.4, c[1] + 0.4]);
  const to = await worldToPage(page, [c[0] + 0.4, c[1] - 0.4]);
  await page.getByRole("button", { name: "Draw obstacle" }).click();
  await expect(page.getByRole("button", { name: "Draw obstacle" })).toHaveAttribute("aria-pressed", "true");
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 5 });
  await page.mouse.up();
  await expect(page.getByRole("button", { name: "Draw obstacle" })).toHaveAttribute("aria-pressed", "false");
  const s1 = await getState(page);
  expect(s1.obstacles).toHaveLength(1);
  const r = s1.obstacles[0];
  expect(Math.abs(r.xmin - (c[0] - 0.4))).toBeLessThan(0.05);
  expect(Math.abs(r.ymax - (c[1] + 0.4))).toBeLessThan(0.05);
  expect(obstacleHits(spline, s1.obstacles).length).toBeGreaterThan(0);

  // Drag inside it (away from handles) moves it.
  const inside = await worldToPage(page, [r.xmin + 0.05, r.ymin + 0.05]);
  await page.mouse.move(inside.x, inside.y);
  await page.mouse.down();
  await page.mouse.move(inside.x + 40, inside.y, { steps: 4 });
  await page.mouse.up();
  const s2 = await getState(page);
  expect(s2.obstacles[0].xmin).toBeGreaterThan(r.xmin);
  expect(s2.obstacles[0].ymin).toBeCloseTo(r.ymin, 9);

  // The selected obstacle goes with Delete while the canvas has focus.
  await page.keyboard.press("Delete");
  expect((await getState(page)).obstacles).toHaveLength(0);
  await page.getByRole("button", { name: "Undo" }).click();
  expect((await getState(page)).obstacles).toHaveLength(1);
});

test("curvature comb and motion limits change only what is drawn", async ({ page }) => {
  const before = await getState(page);
  const png = async () => applet(page).locator("canvas.scene").screenshot();
  const plain = await png();
  await page.getByRole("checkbox", { name: "Curvature comb" }).check();
  await settle(page);
  expect((await getState(page)).comb).toBe(true);
  const combed = await png();
  expect(combed.equals(plain)).toBe(false);
  const s = await getState(page);
  expect(await setState(page, { ...s, comb: false, limits: { speed: 1, acceleration: null } })).toBeNull();
  await settle(page);
  const limited = await png();
  expect(limited.equals(plain)).toBe(false);
  expect((await getState(page)).knots).toEqual(before.knots);
});

