import { expect, test, type Locator, type Page } from "@playwright/test";
import { QuinticSpline } from "../../src/core/index";
import { CHALLENGES } from "../../src/model/challenges";
import { applet, getState, settle, watchErrors, openSections } from "./helpers";

// The challenges as a student meets them: only the student's own edits after Start count.

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  await openSections(page);
});

function sub(page: Page, name: string): Locator {
  return applet(page).getByRole("region", { name: "Exercises" }).getByRole("region", { name, exact: true });
}

/** Types into a field and ends the edit (Enter → change, as when leaving it). */
async function typeValue(field: Locator, text: string): Promise<void> {
  await field.fill(text);
  await field.press("Enter");
}

test("challenges: a preset that happens to be straight doesn't tick the straight-line challenge before Start; at Start it counts (a short note says it was already met); straightening it again after a bend does, and the count follows", async ({ page }) => {
  const watch = watchErrors(page);
  const sec = sub(page, "Challenges");
  const straight = sec.getByRole("checkbox", { name: "Make a straight line" });
  const item = sec.getByRole("listitem").filter({ hasText: "Make a straight line" });
  await expect(straight).not.toBeChecked();
  await expect(sec).toContainText(`0 of ${CHALLENGES.length} done`);

  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("straight");
  const s = await getState(page);
  expect(CHALLENGES.find((c) => c.id === "straight")!.check(s, new QuinticSpline(s.knots)).done).toBe(true);
  await expect(item).toContainText("not started");
  await expect(straight).not.toBeChecked();
  await sec.getByRole("button", { name: "Start: Make a straight line" }).click();
  // Already met when started: done, without asking the student to break the curve first.
  await expect(item).toContainText("✓ done: already met at Start");
  await expect(straight).toBeChecked();
  await expect(sec).toContainText(`1 of ${CHALLENGES.length} done`);

  // Bend it, then straighten it again by hand: now it counts.
  const v0y = applet(page).getByRole("textbox", { name: "v0 y", exact: true });
  await typeValue(v0y, "3");
  await expect(item).toContainText("not yet");
  await typeValue(v0y, String(s.knots[0].v[1]));
  await expect(straight).toBeChecked();
  await expect(item).toContainText("✓ done");
  await expect(sec).toContainText(`1 of ${CHALLENGES.length} done`);

  // Bend it: no longer straight.
  await typeValue(v0y, "3");
  await expect(straight).not.toBeChecked();

  // Choosing the preset after Start gives the answer away: it doesn't count either.
  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("default");
  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("straight");
  await expect(item).toContainText("already met: change the curve");
  await expect(straight).not.toBeChecked();
  await expect(sec).toContainText(`0 of ${CHALLENGES.length} done`);
  // Nor does Undo back to it from another preset.
  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("loop");
  await applet(page).getByRole("button", { name: "Undo" }).click();
  await expect(item).toContainText("already met: change the curve");
  await expect(straight).not.toBeChecked();
  watch.expectClean();
});
