import { expect, test } from "@playwright/test";
import { QuinticSpline } from "../../src/core/index";
import { applet, getState, settle, watchErrors, openSections } from "./helpers";

// Exercise 3 as a student does it: run the segment over [2, 4]; the cursor and the Data panel follow.

test("exercise 3: with [t0, t1] = [2, 4] the t slider runs over [2, 4] and the Data panel shows v/h, a/h²", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const a = applet(page);
  for (const [name, value] of [["interval t1", "4"], ["interval t0", "2"]]) {
    const f = a.getByRole("textbox", { name, exact: true });
    await f.fill(value);
    await f.press("Enter");
  }
  await settle(page);
  const s = await getState(page);
  expect(s.interval).toEqual([2, 4]);
  const slider = a.getByRole("slider", { name: "t", exact: true });
  await expect(slider).toHaveAttribute("min", "2");
  await expect(slider).toHaveAttribute("max", "4");
  await slider.fill("3");
  await settle(page);
  expect((await getState(page)).t).toBeCloseTo(0.5, 12);
  await expect(slider).toHaveAttribute("aria-valuetext", "t = 3.000 (τ = 0.500)");
  // Keyboard: End goes to t1.
  await slider.focus();
  await page.keyboard.press("End");
  await settle(page);
  expect((await getState(page)).t).toBe(1);

  const data = a.getByRole("region", { name: "Data" });
  await expect(data).toContainText("with respect to t ∈ [2, 4] (h = 2): v/h, a/h²");
  const v0x = data.getByRole("textbox", { name: "v0 x", exact: true });
  const a0x = data.getByRole("textbox", { name: "a0 x", exact: true });
  expect(Number(await v0x.inputValue())).toBeCloseTo(s.knots[0].v[0] / 2, 9);
  expect(Number(await a0x.inputValue())).toBeCloseTo(s.knots[0].a[0] / 4, 9);
  // Typing a t-velocity stores the τ-velocity h·v.
  await v0x.fill("1.5");
  await v0x.press("Enter");
  await settle(page);
  expect((await getState(page)).knots[0].v[0]).toBe(3);
  watch.expectClean();
});

test("exercise 3: with [t0, t1] = [2, 4] the motion limits, their times and the power form speak of t, not τ", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const a = applet(page);
  const ex = a.getByRole("region", { name: "Exercises" });
  const limits = ex.getByRole("region", { name: "Motion limits", exact: true });
  for (const [name, value] of [["interval t1", "4"], ["interval t0", "2"]]) {
    const f = a.getByRole("textbox", { name, exact: true });
    await f.fill(value);
    await f.press("Enter");
  }
  await settle(page);
  const s = await getState(page);
  // Independent answer: the unit segment sampled densely; |dc/dt| = |dc/dτ| / h at t = 2 + 2τ.
  const unit = new QuinticSpline(s.knots);
  let top = 0, at = 0;
  for (let i = 0; i <= 20000; i++) {
    const tau = i / 20000;
    const v = Math.hypot(...unit.derivative(tau, 1)) / 2;
    if (v > top) [top, at] = [v, 2 + 2 * tau];
  }
  const text = (await limits.getByText(/^max \|c′\| = /).textContent())!;
  const m = /max \|c′\| = ([\d.]+) at t = ([\d.]+)/.exec(text);
  expect(m, text).not.toBeNull();
  expect(Number(m![1])).toBeCloseTo(top, 2);
  expect(Math.abs(Number(m![2]) - at)).toBeLessThan(2e-3);
  // A limit between the t-speed and the τ-speed (twice it) is kept: nothing is over.
  const speed = limits.getByRole("textbox", { name: "max speed", exact: true });
  await speed.fill(String(Number((top * 1.5).toPrecision(3))));
  await speed.press("Enter");
  await expect(limits.getByText(/^max \|c′\| = /)).toContainText("within the limit");

  const formula = a.getByRole("region", { name: "Power form and arc length" });
  // the panel's caption heads its section (the summary)
  await expect(a.getByRole("heading", { name: "Power form (τ = (t − 2) / 2)", exact: true })).toBeVisible();
  await expect(formula).toContainText("x(τ) = ");
  watch.expectClean();
});
