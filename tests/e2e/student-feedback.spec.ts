import { expect, test } from "@playwright/test";
import { applet, getState, openSections, setState, settle, watchErrors, worldToPage } from "./helpers";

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

for (const size of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
  test(`a bad number in the Data panel's last row shows its message right under the field, in view (${size.width}×${size.height})`, async ({ page }) => {
    await page.setViewportSize(size);
    await page.goto("/");
    await settle(page);
    await openSections(page);
    const data = applet(page).getByRole("region", { name: "Data" });
    const before = await getState(page);
    const field = data.getByRole("textbox", { name: "a1 y", exact: true });
    await field.scrollIntoViewIfNeeded();
    await field.fill("2..5");
    await field.press("Enter");
    await expect(field).toHaveAttribute("aria-invalid", "true");
    const message = data.locator(".field-error");
    await expect(message).toContainText("a1 y");
    await expect(message).toBeInViewport();
    const f = (await field.boundingBox())!;
    const m = (await message.boundingBox())!;
    expect(m.y).toBeGreaterThanOrEqual(f.y + f.height - 1);
    expect(m.y - (f.y + f.height)).toBeLessThan(24);
    expect((await getState(page)).knots).toEqual(before.knots);
    // Escape puts the value back and the message goes.
    await field.press("Escape");
    await expect(message).toHaveCount(0);
    expect(Number(await field.inputValue())).toBe(before.knots[1].a[1]);
  });
}

/** Whether world point `p` is drawn inside the stage's canvas (from state.view and the canvas box). */
async function onCanvas(page: import("@playwright/test").Page, p: readonly [number, number]): Promise<boolean> {
  const box = (await applet(page).locator("canvas.scene").boundingBox())!;
  const q = await worldToPage(page, p);
  return q.x >= box.x && q.x <= box.x + box.width && q.y >= box.y && q.y <= box.y + box.height;
}

test("Add segment brings each new segment into view", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  await a.getByRole("checkbox", { name: "Piecewise" }).check();
  for (let i = 0; i < 5; i++) {
    await a.getByRole("button", { name: "Add segment" }).click();
    await settle(page);
    const s = await getState(page);
    expect(s.knots).toHaveLength(3 + i);
    const last = s.knots[s.knots.length - 1];
    expect(await onCanvas(page, last.p), `knot ${s.knots.length - 1} on the canvas`).toBe(true);
    expect(await onCanvas(page, [last.p[0] + last.v[0], last.p[1] + last.v[1]])).toBe(true);
  }
  // One undo takes the segment and the view change back together.
  const before = await getState(page);
  await page.keyboard.press("Control+z");
  expect((await getState(page)).knots).toHaveLength(before.knots.length - 1);
});

test("arrow keys that walk q3 off the canvas make the view follow it", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const q3 = applet(page).getByRole("button", { name: /^q3[:,]/ });
  await q3.focus();
  const start = await getState(page);
  for (let i = 0; i < 12; i++) await page.keyboard.press("Shift+ArrowRight");
  await settle(page);
  const s = await getState(page);
  expect(s.knots[1].p[0]).toBeGreaterThan(start.view.xmax);
  expect(await onCanvas(page, s.knots[1].p)).toBe(true);
  expect(s.view.xmin).toBeGreaterThan(start.view.xmin);
  expect(s.view.xmax - s.view.xmin).toBeCloseTo(start.view.xmax - start.view.xmin, 9);
  await expect(q3).toBeFocused();
});

test('basis="none" hides the plot; turning Basis functions on says how to show one; ticking H2 brings the plot back', async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  await a.evaluate((el) => el.setAttribute("basis", "none"));
  const panel = a.getByRole("region", { name: "Basis functions" });
  await expect(panel).toBeHidden();
  await a.getByRole("checkbox", { name: "Basis functions" }).check();
  await openSections(page);
  await expect(panel.locator("canvas.plot")).toBeHidden();
  await expect(panel).toContainText("None shown: tick H0–H5 below to plot them.");
  await panel.getByRole("checkbox", { name: "H2" }).check();
  await expect(panel.locator("canvas.plot")).toBeVisible();
  await expect(panel.getByText("None shown")).toBeHidden();
  expect((await getState(page)).basis.quintic).toEqual([false, false, true, false, false, false]);
});

test('basis="none": the legend stays in view, outside any section, and no empty "Basis functions" section is left behind', async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  await a.evaluate((el) => el.setAttribute("basis", "none"));
  await settle(page);
  const legend = a.getByRole("list", { name: "Legend" });
  await expect(legend).toBeVisible();
  await expect(legend).toContainText("position p0, p1 (q0, q3)");
  expect(await legend.evaluate((el) => el.closest("details")?.dataset.name ?? null), "the legend is in no section").toBeNull();
  await expect(a.getByRole("heading", { name: "Basis functions" })).toBeHidden();
  // The toolbar's box brings the section back, with its heading.
  await a.getByRole("checkbox", { name: "Basis functions" }).check();
  await expect(a.getByRole("heading", { name: "Basis functions" })).toBeVisible();
  await expect(legend).toBeVisible();
});

test("during Play the t slider keeps up with the cursor the basis plot draws (within one slider step)", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const a = applet(page);
  // A long, looping run, so it is still playing however slowly the machine samples it.
  const s0 = await getState(page);
  expect(await setState(page, { ...s0, play: { duration: 30, loop: true } })).toBeNull();
  await a.getByRole("button", { name: "Play" }).click();
  const seen: number[] = [];
  // sampled until it has moved through four values (a slow machine just takes more samples)
  for (let k = 0; k < 200 && (k < 12 || new Set(seen).size <= 3); k++) {
    const { slider, step, t } = await a.evaluate((el) => {
      const input = el.shadowRoot!.querySelector('input[type="range"][aria-label="t"]') as HTMLInputElement;
      return { slider: Number(input.value), step: Number(input.step), t: (el as unknown as { getState(): { t: number } }).getState().t };
    });
    expect(Math.abs(slider - t), `slider ${slider} vs t ${t}`).toBeLessThanOrEqual(step / 2 + 1e-9);
    seen.push(t);
    await page.waitForTimeout(120);
  }
  expect(new Set(seen).size).toBeGreaterThan(3); // it was playing
});
