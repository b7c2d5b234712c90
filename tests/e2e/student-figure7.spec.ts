import { expect, test } from "@playwright/test";
import { applet, getState, settle, watchErrors, openSections } from "./helpers";

// Figure 7 as a student reads it: the parabola's control points are p0(t), p1(t), p2(t), never the Hermite p0, p1.

test("figure 7: the legend and the handles' names tell the parabola's control points from the Hermite data, in both modes", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await openSections(page);
  await applet(page).getByRole("combobox", { name: "Preset" }).selectOption("figure-7");
  await settle(page);
  const legend = applet(page).getByRole("list", { name: "Legend" });
  await expect(legend.getByText("control points p0(t), p1(t), p2(t)")).toBeVisible();
  await expect(legend).toContainText("p1(t) at t = 0, 1: position (q0, q3)");
  await expect(legend).not.toContainText("position p0, p1");
  // q0 is where p1(t) starts: its name says so (the magenta ring there is p1(t)).
  await expect(applet(page).getByRole("button", { name: /^q0: position of the parabola's control point p1 at t = 0,/ })).toHaveCount(1);
  await expect(applet(page).getByRole("button", { name: /^p0\(0\): position of the parabola's control point p0 at t = 0,/ })).toHaveCount(1);
  await page.getByRole("checkbox", { name: "Piecewise" }).check();
  await settle(page);
  expect((await getState(page)).mode).toBe("piecewise");
  await expect(legend.getByText("control points p0(t), p1(t), p2(t)")).toBeVisible();
  await page.getByRole("checkbox", { name: "Piecewise" }).uncheck();
  await settle(page);
  await expect(legend).toContainText("p1(t) at t = 0, 1: position (q0, q3)");
  // Another preset: the parabola's entry goes, the Hermite names come back.
  await applet(page).getByRole("combobox", { name: "Preset" }).selectOption("default");
  await settle(page);
  await expect(legend.getByText("control points p0(t), p1(t), p2(t)")).toBeHidden();
  await expect(legend).toContainText("position p0, p1 (q0, q3)");
  watch.expectClean();
});
