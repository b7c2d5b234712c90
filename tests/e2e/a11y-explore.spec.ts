/**
 * Exploring without seeing the canvas: the description (its facts on screen, its summary spoken
 * politely after a change ends, never mid-drag), the t slider speaking c(t) and jumping to the
 * named points, handle-to-handle keys, the single-key shortcuts and their list, and exercise 5
 * from page load in at most 10 keystrokes.
 */
import { expect, test, type Page } from "@playwright/test";
import { applet, getState, handleCenter, settle, watchErrors } from "./helpers";

/** c(t) of a segment by the quintic Hermite basis written out (independent of the applet). */
function hermite(k: { p: readonly number[]; v: readonly number[]; a: readonly number[] }[], t: number): [number, number] {
  const H = [1 - 10 * t ** 3 + 15 * t ** 4 - 6 * t ** 5, t - 6 * t ** 3 + 8 * t ** 4 - 3 * t ** 5, (t ** 2 - 3 * t ** 3 + 3 * t ** 4 - t ** 5) / 2, (t ** 3 - 2 * t ** 4 + t ** 5) / 2, -4 * t ** 3 + 7 * t ** 4 - 3 * t ** 5, 10 * t ** 3 - 15 * t ** 4 + 6 * t ** 5];
  const w = [k[0].p, k[0].v, k[0].a, k[1].a, k[1].v, k[1].p];
  return [0, 1].map((j) => w.reduce((s, vec, i) => s + H[i] * vec[j], 0)) as [number, number];
}

/** The name of the element with the focus, through shadow roots. */
async function focusedName(page: Page): Promise<string> {
  return page.evaluate(() => {
    let e: Element | null = document.activeElement;
    while (e?.shadowRoot?.activeElement) e = e.shadowRoot.activeElement;
    return (e?.getAttribute("aria-label") ?? e?.textContent ?? "").trim();
  });
}

/** Opens a side section by its summary (if closed), as a reader would. */
async function openSection(page: Page, name: string): Promise<void> {
  const fold = applet(page).locator(`details.fold[data-name="${name}"]`);
  if (!(await fold.evaluate((d) => (d as HTMLDetailsElement).open))) await fold.locator("summary").click();
}

async function choosePreset(page: Page, id: string): Promise<void> {
  await openSection(page, "Exercises");
  await applet(page).getByRole("combobox", { name: "Preset" }).selectOption(id);
  await settle(page);
}

test("exercise 5 from page load to the Shortest a0 answer in at most 10 keystrokes", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  // skip link, onto the canvas; 5: exercise 5's section; load its data; Tab to Shortest a0; press it
  const keys = ["Tab", "Enter", "5", "Enter", "Tab", "Enter"];
  for (const k of keys) await page.keyboard.press(k);
  expect(keys.length).toBeLessThanOrEqual(10);
  const result = applet(page).getByRole("region", { name: "Shortest curve" }).locator(".ex-result");
  await expect(result).toHaveText(/^a0 = \(−11\.25, −20\.46\)\. Length 2\.4786 → 2\.4589/);
  const s = await getState(page);
  expect(s.knots[0].p).toEqual([1, 0]);
  expect(s.knots[1].p).toEqual([2, 2]);
  expect(await focusedName(page)).toBe("Shortest a0");
  // loaded here as from the Presets list: the task and the comparison beside the canvas
  await expect(applet(page).getByRole("region", { name: "Exercise 5 readout" })).toBeVisible();
  watch.expectClean();
});

test("the t slider speaks c(t) as it moves by keyboard, and optionally the speed and curvature", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await applet(page).getByRole("checkbox", { name: "Basis functions" }).focus();
  await page.keyboard.press("t");
  const slider = applet(page).getByRole("slider", { name: "t" });
  await expect(slider).toBeFocused();
  for (let i = 0; i < 3; i++) await page.keyboard.press("ArrowRight");
  await settle(page);
  const s = await getState(page);
  const [x, y] = hermite(s.knots, s.t);
  const text = (await slider.getAttribute("aria-valuetext"))!;
  const m = /^t = (\S+): c\(t\) = \((\S+), (\S+)\)/.exec(text.replace(/−/g, "-"));
  expect(m, text).not.toBeNull();
  expect(Number(m![1])).toBeCloseTo(s.t, 3);
  expect(s.t).toBeGreaterThan(0.5);
  expect(Number(m![2])).toBeCloseTo(x, 3);
  expect(Number(m![3])).toBeCloseTo(y, 3);
  expect(text).not.toContain("speed");
  // the reader asks for speed and curvature too
  await openSection(page, "Description and sound");
  await applet(page).getByRole("checkbox", { name: "t slider: also speak speed and curvature" }).check();
  await slider.focus();
  await page.keyboard.press("ArrowLeft");
  await expect(slider).toHaveAttribute("aria-valuetext", /, speed \d+(\.\d+)?, curvature −?\d+(\.\d+)?$/);
});

test("Page Down on the t slider visits the named points of the loop in order, each named", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await choosePreset(page, "loop");
  const slider = applet(page).getByRole("slider", { name: "t" });
  await slider.focus();
  await page.keyboard.press("Home");
  await settle(page);
  const seen: { t: number; text: string }[] = [];
  for (let i = 0; i < 12; i++) {
    await page.keyboard.press("PageDown");
    await settle(page);
    const t = (await getState(page)).t;
    if (seen.length && seen[seen.length - 1].t === t) break;
    seen.push({ t, text: (await slider.getAttribute("aria-valuetext"))! });
  }
  // crossing at t0 (x = 1/2 first reached), x's turns at t(1 − t) = √(8/210), the top at 1/2, the crossing at 1 − t0, the end
  const r = Math.sqrt(1 - 4 * Math.sqrt(8 / 210));
  const expected = [null, (1 - r) / 2, 0.5, (1 + r) / 2, null, 1];
  expect(seen.map((p) => p.text.split(", ").slice(2).join(", "))).toEqual(["crossing", "rightmost point, turning point in x", "highest point, turning point in y", "leftmost point, turning point in x", "crossing", "end, p1"]);
  expected.forEach((t, i) => t !== null && expect(seen[i].t).toBeCloseTo(t, 9));
  expect(seen[0].t + seen[4].t).toBeCloseTo(1, 9);
  await page.keyboard.press("PageUp");
  await settle(page);
  expect((await getState(page)).t).toBeCloseTo(seen[4].t, 12);
});

test("the description: its facts on screen, the summary spoken after a change ends and never mid-drag", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  await choosePreset(page, "straight");
  await openSection(page, "Description and sound");
  const section = applet(page).getByRole("region", { name: "Description and sound" });
  const straight = "Straight line from (0, 0) to (4, 2), length 4.47.";
  await expect(section.locator(".describe-summary")).toHaveText(straight);
  await expect(section.getByRole("listitem").filter({ hasText: "Does not cross itself." })).toHaveCount(1);
  // the canvas is described by the summary
  await expect(applet(page).getByRole("img", { name: "Quintic Hermite curve with its handles" })).toHaveAccessibleDescription("Straight line from (0, 0) to (4, 2), length 4.47.");
  // choosing the preset was a change the reader made here: its summary was spoken
  const live = applet(page).locator(".describe-live");
  await expect(live).toHaveAttribute("role", "status");
  await expect(live).toHaveText(straight);
  // mid-drag: flush() brings every readout up to date, but the description waits for the end
  const from = await handleCenter(page, "q3");
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 20, from.y - 60, { steps: 6 });
  await applet(page).evaluate((el) => (el as unknown as { flush(): void }).flush());
  await expect(section.locator(".describe-summary")).toHaveText(straight);
  await expect(live).toHaveText(straight);
  await page.mouse.up();
  const s = await getState(page);
  const end = s.knots[1].p.map((v) => String(Number(v.toFixed(2))).replace("-", "−")).join(", ");
  await expect(live).toHaveText(new RegExp(`^Curve from \\(0, 0\\) to \\(${end.replace(/[.()]/g, "\\$&")}\\), length \\d+\\.\\d+`));
  await expect(section.locator(".describe-summary")).toHaveText((await live.textContent())!);
  watch.expectClean();
});

test("handles without 40 Shift+Tabs: Q reaches the first, Page Down / Page Up / End the others (a chain too)", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSection(page, "Exercises");
  await applet(page).getByRole("button", { name: "Export JSON" }).focus();
  await page.keyboard.press("q");
  expect(await focusedName(page)).toMatch(/^q0:/);
  await page.keyboard.press("PageDown");
  expect(await focusedName(page)).toMatch(/^q1:/);
  await page.keyboard.press("End");
  expect(await focusedName(page)).toMatch(/^q5:/);
  await page.keyboard.press("PageUp");
  expect(await focusedName(page)).toMatch(/^q4:/);
  const before = await getState(page);
  await page.keyboard.press("Home");
  expect(await focusedName(page)).toMatch(/^q0:/);
  expect(await getState(page)).toEqual(before); // moving the focus moves no handle
  await choosePreset(page, "figure-8");
  await applet(page).getByRole("button", { name: "Export JSON" }).focus();
  await page.keyboard.press("q");
  await page.keyboard.press("End");
  expect(await focusedName(page)).toMatch(/^knot 8 acceleration/);
});

test("the Keyboard shortcuts list: ? opens it, Escape closes it and the focus returns; the shortcuts can be turned off", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  const fit = applet(page).getByRole("button", { name: "Fit" });
  await fit.focus();
  await page.keyboard.press("?");
  const dialog = applet(page).getByRole("dialog", { name: "Keyboard shortcuts" });
  await expect(dialog).toBeVisible();
  await expect(dialog.getByRole("row", { name: /Shift\+H/ })).toContainText("basis functions");
  await page.keyboard.press("Escape");
  await expect(dialog).toBeHidden();
  await expect(fit).toBeFocused();
  await page.keyboard.press("?");
  await dialog.getByRole("checkbox", { name: /Single-key shortcuts/ }).uncheck();
  await dialog.getByRole("button", { name: "Close" }).click();
  await fit.focus();
  await page.keyboard.press("?");
  await page.keyboard.press("t");
  await expect(dialog).toBeHidden();
  await expect(fit).toBeFocused();
  // back on, from the section's button
  await openSection(page, "Description and sound");
  await applet(page).getByRole("button", { name: "Keyboard shortcuts" }).click();
  await dialog.getByRole("checkbox", { name: /Single-key shortcuts/ }).check();
  await page.keyboard.press("Escape");
  await fit.focus();
  await page.keyboard.press("t");
  await expect(applet(page).getByRole("slider", { name: "t" })).toBeFocused();
});

test("K splits a chain's segment at the t cursor, as a double click on the curve would: one more knot, the same curve", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await choosePreset(page, "figure-8");
  const slider = applet(page).getByRole("slider", { name: "t" });
  await slider.focus();
  await page.keyboard.press("Home");
  for (let i = 0; i < 5; i++) await page.keyboard.press("ArrowRight");
  await settle(page);
  const before = await getState(page);
  expect(before.knots.every((k) => k.t !== before.t)).toBe(true);
  await page.keyboard.press("k");
  await settle(page);
  const after = await getState(page);
  expect(after.knots).toHaveLength(before.knots.length + 1);
  const added = after.knots.find((k) => k.t === before.t)!;
  // the new knot carries the curve's own point there (the figure eight: x = 2 sin θ, y = sin 2θ, θ = πt/4, to the chain's accuracy)
  const th = (Math.PI * before.t) / 4;
  expect(Math.abs(added.p[0] - 2 * Math.sin(th))).toBeLessThan(1e-2);
  expect(Math.abs(added.p[1] - Math.sin(2 * th))).toBeLessThan(1e-2);
  await expect(applet(page).locator("[aria-live=polite]")).toHaveText(/^Knot added at t = /);
});
