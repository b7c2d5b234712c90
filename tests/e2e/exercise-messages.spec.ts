import { expect, test } from "@playwright/test";
import { applet, settle, watchErrors, openSections } from "./helpers";

// A student's refused values in the Exercises panel: each message sits beside the field typed in
// and says what to do in the student's own terms.

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  await openSections(page);
});

test("a refused exercise value is explained beside the field typed in, in the student's words", async ({ page }) => {
  const watch = watchErrors(page);
  const p = applet(page).getByRole("region", { name: "Exercises" });
  /** The message the field's aria-describedby names. */
  const message = async (name: string) => {
    const field = p.getByRole("textbox", { name, exact: true });
    await expect(field).toHaveAttribute("aria-invalid", "true");
    const id = (await field.getAttribute("aria-describedby"))!;
    return (await p.locator(`[id="${id}"]`).textContent())!;
  };
  // Exercise 1: time 2 typed past time 3 (0.6) names time 2 and time 3, not "times[2]".
  const time2 = p.getByRole("textbox", { name: "time 2", exact: true });
  await time2.fill("0.7");
  await time2.press("Enter");
  expect(await message("time 2")).toBe("time 2: must be less than time 3 (0.6), got 0.7. In use: 0.4.");
  // Exercise 3: t0 typed past t1 is t0's fault.
  const t0 = p.getByRole("textbox", { name: "interval t0", exact: true });
  await t0.fill("5");
  await t0.press("Enter");
  expect(await message("interval t0")).toMatch(/^interval t0: must be less than t1 \(1\)/);
  // Motion limits: a student leaves the box empty; there is no "null" to type.
  const speed = p.getByRole("textbox", { name: "max speed", exact: true });
  await speed.fill("-3");
  await speed.press("Enter");
  const m = await message("max speed");
  expect(m).toContain("leave it empty for no limit");
  expect(m).not.toContain("null");
  watch.expectClean();
});
