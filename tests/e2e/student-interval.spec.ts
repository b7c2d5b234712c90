import { expect, test, type Locator, type Page } from "@playwright/test";
import { QuinticSpline } from "../../src/core/index";
import { applet, getState, settle, watchErrors, openSections } from "./helpers";

// Exercise 3 as a student does it: run the segment over [2, 4]; the cursor and the Data panel follow.

/** The standalone page, settled, its side sections open; its applet. */
async function open(page: Page): Promise<Locator> {
  await page.goto("/");
  await settle(page);
  await openSections(page);
  return applet(page);
}

/** Types [t0, t1] = [2, 4] into the Exercises' Time interval, as a student does (t1 first: t0 = 2 needs t1 > 2). */
async function typeInterval(a: Locator): Promise<void> {
  for (const [name, value] of [["interval t1", "4"], ["interval t0", "2"]]) {
    const f = a.getByRole("textbox", { name, exact: true });
    await f.fill(value);
    await f.press("Enter");
  }
}

test("exercise 3: with [t0, t1] = [2, 4] the t slider runs over [2, 4] and the Data panel shows v/h, a/h²", async ({ page }) => {
  const watch = watchErrors(page);
  const a = await open(page);
  await typeInterval(a);
  await settle(page);
  const s = await getState(page);
  expect(s.interval).toEqual([2, 4]);
  const slider = a.getByRole("slider", { name: "t", exact: true });
  await expect(slider).toHaveAttribute("min", "2");
  await expect(slider).toHaveAttribute("max", "4");
  await slider.fill("3");
  await settle(page);
  expect((await getState(page)).t).toBeCloseTo(0.5, 12);
  // t and τ, then the point the cursor is on (issue 27: the slider speaks c(t))
  await expect(slider).toHaveAttribute("aria-valuetext", /^t = 3\.000 \(τ = 0\.500\): c\(t\) = \(2, 0\)/);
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
  const a = await open(page);
  const ex = a.getByRole("region", { name: "Exercises" });
  const limits = ex.getByRole("region", { name: "Motion limits", exact: true });
  await typeInterval(a);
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

test("exercise 3: on [2, 4] the basis plot runs over t and, scaled by h, shows the weights in t (h·H1, h²·H2, …) the chain rule gives", async ({ page }) => {
  const watch = watchErrors(page);
  const a = await open(page);
  const panel = a.getByRole("region", { name: "Basis functions" });
  const scaled = panel.getByRole("checkbox", { name: "Scaled by h (weights in t)" });
  // On [0, 1] there is nothing to scale: the box is not offered.
  await expect(scaled).toBeHidden();
  await typeInterval(a);
  await a.getByRole("slider", { name: "t", exact: true }).fill("3");
  await settle(page);
  const plot = panel.getByRole("img");
  const pixels = () => plot.evaluate((c: HTMLCanvasElement) => Array.from(c.getContext("2d")!.getImageData(0, 0, c.width, c.height).data).join(","));
  const plain = await pixels();
  // Unscaled, the plot reads H_i(τ) with τ = (t − 2)/2 over the t axis.
  await expect(plot).toHaveAttribute("aria-label", /^Basis functions of τ = \(t − t0\)\/h on t ∈ \[2, 4\]: t = 3\.000, H0 = 0\.500, H1 = 0\.156, /);
  await scaled.check();
  await settle(page);
  expect((await getState(page)).basis.scaled).toBe(true);
  expect(await pixels(), "the plot is redrawn").not.toBe(plain);
  // The weights at t = 3 (τ = 1/2), from the notes' H_i: H1(½) = 5/32, H2(½) = H3(½) = 1/64, H4(½) = −5/32.
  const h = 2;
  const f = (v: number) => v.toFixed(3);
  const expected = ["t = 3.000", "H0 = 0.500", `h·H1 = ${f(h * (5 / 32))}`, `h²·H2 = ${f(h * h / 64)}`, `h²·H3 = ${f(h * h / 64)}`, `h·H4 = ${f(-h * (5 / 32))}`, "H5 = 0.500"];
  await expect(plot).toHaveAttribute("aria-label", `Weights in t on t ∈ [2, 4]: ${expected.join(", ")}`);
  // The Cursor panel's weights say the same.
  await expect(a.getByRole("region", { name: "Cursor" })).toContainText(`h·H1 = ${f(h * (5 / 32))} (v0) · h²·H2 = ${f(h * h / 64)} (a0)`);
  // The state's shape is kept and it survives a reload of the page (the URL hash).
  const s = await getState(page);
  expect(s.interval).toEqual([2, 4]);
  await page.reload();
  await settle(page);
  expect((await getState(page)).basis.scaled).toBe(true);
  await expect(a.getByRole("region", { name: "Basis functions" }).getByRole("img")).toHaveAttribute("aria-label", /^Weights in t on t ∈ \[2, 4\]: t = 3\.000, /);
  watch.expectClean();
});
