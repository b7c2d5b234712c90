import { expect, test } from "@playwright/test";
import { applet, getState, setState, settle, watchErrors, openSections } from "./helpers";

// Feedback a student (or a page author) can see: controls that can't act say so by being disabled; the keys keep working.

test("readonly disables Add segment, Remove segment, Knot spacing, Draw obstacle and Preset instead of leaving them dead", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const s = await getState(page);
  expect(await setState(page, { ...s, mode: "piecewise", knots: [s.knots[0], { ...s.knots[1], t: 1 }, { ...s.knots[1], t: 2, p: [5, 0] }] })).toBeNull();
  await settle(page);
  const a = applet(page);
  const controls = [
    a.getByRole("button", { name: "Add segment", exact: true }),
    a.getByRole("button", { name: "Remove segment", exact: true }),
    a.getByRole("combobox", { name: "Knot spacing" }),
    a.getByRole("button", { name: "Draw obstacle", exact: true }),
    a.getByRole("combobox", { name: "Preset" }),
  ];
  for (const c of controls) await expect(c).toBeEnabled();
  await a.evaluate((el) => el.setAttribute("readonly", ""));
  await settle(page);
  for (const c of controls) await expect(c).toBeDisabled();
  await a.evaluate((el) => el.removeAttribute("readonly"));
  await settle(page);
  for (const c of controls) await expect(c).toBeEnabled();
  watch.expectClean();
});

test("Ctrl+Z keeps working after clicking Undo until nothing is left (the focus stays in the applet)", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const a = applet(page);
  const v0x = a.getByRole("textbox", { name: "v0 x", exact: true });
  const start = (await getState(page)).knots[0].v[0];
  for (const value of ["2", "3"]) {
    await v0x.fill(value);
    await v0x.press("Enter");
  }
  await settle(page);
  await a.getByRole("button", { name: "Undo", exact: true }).click();
  await settle(page);
  expect((await getState(page)).knots[0].v[0]).toBe(2);
  await page.keyboard.press("Control+z");
  await settle(page);
  expect((await getState(page)).knots[0].v[0]).toBe(start);
  // Undo is now disabled; the focus went to Redo, so Ctrl+Shift+Z / Ctrl+Y still reach the applet.
  await expect(a.getByRole("button", { name: "Undo", exact: true })).toBeDisabled();
  expect(await a.evaluate((el) => el.matches(":focus-within"))).toBe(true);
  await a.getByRole("button", { name: "Redo", exact: true }).click();
  await a.getByRole("button", { name: "Redo", exact: true }).click();
  await settle(page);
  expect((await getState(page)).knots[0].v[0]).toBe(3);
  await expect(a.getByRole("button", { name: "Redo", exact: true })).toBeDisabled();
  expect(await a.evaluate((el) => el.matches(":focus-within"))).toBe(true);
  await page.keyboard.press("Control+z");
  await settle(page);
  expect((await getState(page)).knots[0].v[0]).toBe(2);
  watch.expectClean();
});
