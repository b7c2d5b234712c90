import { expect, test, type Page } from "@playwright/test";
import { applet, getState, handleCenter, mouseDrag, settle, touchDrag, watchErrors, openSections } from "./helpers";

// A student working exercise 5 (a0 = a1 = 0): q2 sits on q0 and q5 on q3, yet both can be grabbed.

/** Page → world, computed from the canvas box and state.view (independently of the applet's code). */
async function pageToWorld(page: Page, q: { x: number; y: number }): Promise<[number, number]> {
  const { view } = await getState(page);
  const box = (await applet(page).locator("canvas.scene").boundingBox())!;
  const scale = Math.min(box.width / (view.xmax - view.xmin), box.height / (view.ymax - view.ymin));
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  return [(view.xmin + view.xmax) / 2 + (q.x - cx) / scale, (view.ymin + view.ymax) / 2 - (q.y - cy) / scale];
}

async function loadExercise5(page: Page): Promise<void> {
  await page.goto("/");
  await settle(page);
  await openSections(page);
  await applet(page).getByRole("combobox", { name: "Preset" }).selectOption("exercise-5");
  await settle(page);
  const s = await getState(page);
  expect(s.knots.map((k) => k.a)).toEqual([[0, 0], [0, 0]]);
}

for (const how of ["mouse", "touch"] as const) {
  test(`exercise 5: grab q2 (a0 = 0) and q5 (a1 = 0) by ${how}, the positions stay put`, async ({ page }) => {
    const watch = watchErrors(page);
    await loadExercise5(page);
    for (const [a, p, knot] of [["q2", "q0", 0], ["q5", "q3", 1]] as const) {
      const before = await getState(page);
      const from = await handleCenter(page, a);
      const anchor = await handleCenter(page, p);
      // Drawn (and its button placed) a little off its anchor, so it can be told apart.
      expect(Math.hypot(from.x - anchor.x, from.y - anchor.y)).toBeGreaterThan(12);
      const to = { x: from.x + 35, y: from.y - 50 };
      if (how === "mouse") await mouseDrag(page, from, to);
      else await touchDrag(page, from, to);
      await settle(page);
      const after = await getState(page);
      expect(after.knots[knot].p, `${p} did not move`).toEqual(before.knots[knot].p);
      expect(after.knots[knot].v).toEqual(before.knots[knot].v);
      // The vector is pointer − anchor (to within a pixel's worth).
      const [wx, wy] = await pageToWorld(page, to);
      const [px, py] = after.knots[knot].p;
      const px1 = 1 / ((await applet(page).locator("canvas.scene").boundingBox())!.width / (after.view.xmax - after.view.xmin));
      expect(Math.abs(after.knots[knot].a[0] - (wx - px))).toBeLessThan(2 * px1);
      expect(Math.abs(after.knots[knot].a[1] - (wy - py))).toBeLessThan(2 * px1);
      expect(Math.hypot(...after.knots[knot].a)).toBeGreaterThan(0.1);
    }
    watch.expectClean();
  });
}

test("exercise 5: q2 at a = 0 can be moved with the keyboard from its own button", async ({ page }) => {
  await loadExercise5(page);
  const q2 = applet(page).getByRole("button", { name: /^q2[:,]/ });
  await q2.focus();
  await page.keyboard.press("ArrowRight");
  await settle(page);
  const s = await getState(page);
  expect(s.knots[0].p).toEqual([1, 0]);
  expect(s.knots[0].a[0]).toBeGreaterThan(0);
});

test("challenge: Start 'Pass through the target' draws the target; typing p0 onto it ticks it", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const sec = applet(page).getByRole("region", { name: "Challenges", exact: true });
  const item = sec.getByRole("listitem").filter({ hasText: "Pass through the target" });
  await expect(item).toContainText("not started");
  const canvas = applet(page).locator("canvas.scene");
  const box = (await canvas.boundingBox())!;
  const { view } = await getState(page);
  const scale = Math.min(box.width / (view.xmax - view.xmin), box.height / (view.ymax - view.ymin));
  const at = { x: box.width / 2 + (2 - (view.xmin + view.xmax) / 2) * scale, y: box.height / 2 - (1.5 - (view.ymin + view.ymax) / 2) * scale };
  const clip = { x: box.x + at.x - 10, y: box.y + at.y - 10, width: 20, height: 20 };
  const before = await page.screenshot({ clip });
  await sec.getByRole("button", { name: "Start: Pass through the target" }).click();
  await settle(page);
  const after = await page.screenshot({ clip });
  expect(after.equals(before), "the target ring is drawn at (2, 1.5)").toBe(false);
  await expect(item).toContainText("not yet");
  const data = applet(page).getByRole("region", { name: "Data" });
  for (const [name, value] of [["p0 x", "2"], ["p0 y", "1.5"]]) {
    const field = data.getByRole("textbox", { name, exact: true });
    await field.fill(value);
    await field.press("Enter");
  }
  await expect(item).toContainText("✓ done");
  await expect(item.getByRole("checkbox")).toBeChecked();
  watch.expectClean();
});
