import { expect, test, type Locator, type Page } from "@playwright/test";
import { QuinticSpline } from "../../src/core/index";
import { applet, getState, handleCenter, mouseDrag, openSections, settle, watchErrors, worldToPage } from "./helpers";

// Issue 26, as a student acts (real typing, clicks and drags; no setState): every number typed is
// applied whole or not at all, every field shows the value in use, readouts name what the canvas
// names, Undo holds edits (not the view), and exercise 5 can be followed.

/** Clicks into a field, selects what it holds and types `text` key by key (Enter, Tab or nothing after). */
async function typeInto(page: Page, field: Locator, text: string, end: "Enter" | "Tab" | null = "Enter"): Promise<void> {
  await field.click();
  await field.press("ControlOrMeta+a");
  await page.keyboard.type(text);
  if (end) await page.keyboard.press(end);
}

/** The message shown under a field (the element its aria-describedby names), or null. */
async function messageOf(field: Locator): Promise<string | null> {
  return field.evaluate((f: HTMLInputElement) => {
    const id = f.getAttribute("aria-describedby");
    const m = id ? (f.getRootNode() as ShadowRoot).getElementById(id) : null;
    return m && m.isConnected ? m.textContent : null;
  });
}

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
});

test("a typed number is applied whole or not at all: 143/6 and −1000/3 exactly, 2.5.1 and 1e999 refused with nothing changed", async ({ page }) => {
  const watch = watchErrors(page);
  const data = applet(page).getByRole("region", { name: "Data" });
  const v0x = data.getByRole("textbox", { name: "v0 x", exact: true });
  const start = await getState(page);
  // Nothing moves while typing: "143" is not the number being typed.
  await typeInto(page, v0x, "143/6", null);
  expect((await getState(page)).knots).toEqual(start.knots);
  await page.keyboard.press("Enter");
  let s = await getState(page);
  expect(s.knots[0].v[0]).toBe(143 / 6);
  expect(s.knots[0].v[1]).toBe(start.knots[0].v[1]);
  await expect(v0x).toHaveValue("23.8333");
  await expect(v0x).not.toHaveAttribute("aria-invalid", "true");
  // A typeset minus, as the notes print it.
  await typeInto(page, data.getByRole("textbox", { name: "a0 x", exact: true }), "\u22121000/3");
  s = await getState(page);
  expect(s.knots[0].a[0]).toBe(-1000 / 3);
  const applied = s;
  // Refused whole: nothing changes, the field stays marked with what was expected and the value in use.
  const v0y = data.getByRole("textbox", { name: "v0 y", exact: true });
  await typeInto(page, v0y, "2.5.1");
  expect((await getState(page)).knots).toEqual(applied.knots);
  await expect(v0y).toHaveAttribute("aria-invalid", "true");
  expect(await messageOf(v0y)).toBe(`v0 y: "2.5.1" is not a number (expected a number such as 2.5, −1000/3 or 1e-3). In use: ${applied.knots[0].v[1]}.`);
  await typeInto(page, v0y, "1e999", "Tab");
  expect((await getState(page)).knots).toEqual(applied.knots);
  await expect(v0y).toHaveValue("1e999");
  expect(await messageOf(v0y)).toContain("v0 y: 1e999 is too large (magnitude at most 1e+9)");
  // Escape shows the value in use again, unmarked.
  await v0y.press("Escape");
  await expect(v0y).toHaveValue(String(applied.knots[0].v[1]));
  expect(await messageOf(v0y)).toBeNull();
  // Each committed field was one undo step: two Undos take back −1000/3, then 143/6.
  const undo = applet(page).getByRole("button", { name: "Undo", exact: true });
  await undo.click();
  expect((await getState(page)).knots[0].a[0]).toBe(start.knots[0].a[0]);
  expect((await getState(page)).knots[0].v[0]).toBe(143 / 6);
  await undo.click();
  expect((await getState(page)).knots).toEqual(start.knots);
  await expect(undo).toBeDisabled();
  await applet(page).screenshot({ path: test.info().outputPath("refused-1e999.png") });
  watch.expectClean();
});

test("the interval's t0/t1 pair: a refused t0 stays marked with a message that follows t1, and Enter applies it once it fits", async ({ page }) => {
  const watch = watchErrors(page);
  const sec = applet(page).getByRole("region", { name: "Time interval", exact: true });
  const t0 = sec.getByRole("textbox", { name: "interval t0", exact: true });
  const t1 = sec.getByRole("textbox", { name: "interval t1", exact: true });
  await typeInto(page, t0, "2");
  expect((await getState(page)).interval).toEqual([0, 1]);
  expect(await messageOf(t0)).toBe("interval t0: must be less than t1 (1) by at least 1e-9, got 2. In use: 0.");
  await typeInto(page, t1, "3.5");
  expect((await getState(page)).interval).toEqual([0, 3.5]);
  // The field still shows what was typed, marked, and says it is not in use; the message no longer names t1 = 1.
  await expect(t0).toHaveValue("2");
  await expect(t0).toHaveAttribute("aria-invalid", "true");
  expect(await messageOf(t0)).toBe('interval t0: "2" is not applied yet (Enter in the field applies it). In use: 0.');
  await expect(sec).toContainText("h = t1 − t0 = 3.5 − 0 = 3.5");
  await applet(page).screenshot({ path: test.info().outputPath("interval-marked.png") });
  await t0.click();
  await page.keyboard.press("Enter");
  expect((await getState(page)).interval).toEqual([2, 3.5]);
  await expect(t0).not.toHaveAttribute("aria-invalid", "true");
  expect(await messageOf(t0)).toBeNull();
  await expect(sec).toContainText("h = t1 − t0 = 3.5 − 2 = 1.5");
  watch.expectClean();
});

test("exercise 1: the Hermite data as exact fractions; a duplicate time is refused and the answer says it is for the times in use", async ({ page }) => {
  const watch = watchErrors(page);
  const six = applet(page).getByRole("region", { name: "Through six points", exact: true });
  const table = six.getByRole("table", { name: "Hermite data of the quintic through the six points" });
  const exact = (row: string) => table.getByRole("row", { name: new RegExp(`^${row}\\b`) }).getByRole("cell").nth(1);
  await expect(exact("v0")).toHaveText("(143/6, −269/6)");
  await expect(exact("a0")).toHaveText("(−1000/3, 800)");
  await expect(exact("v1")).toHaveText("(143/6, −563/12)");
  await expect(exact("a1")).toHaveText("(1000/3, −9025/12)");
  const time2 = six.getByRole("textbox", { name: "time 2", exact: true });
  await typeInto(page, time2, "0.2");
  expect((await getState(page)).sixPoints).toBeNull();
  expect(await messageOf(time2)).toBe("time 2: must be greater than time 1 (0.2), got 0.2. In use: 0.4.");
  await expect(six).toContainText("Not applied: time 2 (see above). This answer is still for the values in use, times 0, 0.2, 0.4, 0.6, 0.8, 1:");
  await expect(exact("v0")).toHaveText("(143/6, −269/6)");
  await six.screenshot({ path: test.info().outputPath("six-points-refused.png") });
  await time2.press("Escape");
  await expect(time2).toHaveValue("0.4");
  await expect(six).toContainText("The quintic through them, on t ∈ [0, 1]:");
  await expect(six).not.toContainText("Not applied");
  // Times and points typed as fractions are used exactly: t = 0, 1/3, …, 5/3 and x = y = t, a straight line at unit speed.
  const enter = async (name: string, text: string) => {
    const field = six.getByRole("textbox", { name, exact: true });
    await field.fill(text);
    await field.press("Enter");
  };
  for (let i = 5; i >= 1; i--) await enter(`time ${i}`, `${i}/3`);
  for (let i = 0; i < 6; i++) for (const axis of ["x", "y"]) await enter(`point ${i} ${axis}`, `${i}/3`);
  await expect(exact("p1")).toHaveText("(5/3, 5/3)");
  await expect(exact("v0")).toHaveText("(1, 1)");
  await expect(exact("a1")).toHaveText("(0, 0)");
  expect((await getState(page)).sixPoints!.times[1]).toBe(1 / 3);
  watch.expectClean();
});

test("piecewise: the cursor readout names the segment and its knots as the canvas does (the lesson's chain at t = 2.25)", async ({ page }) => {
  const watch = watchErrors(page);
  await page.goto("/lesson.html#piecewise");
  const el = applet(page, "#piecewise-applet");
  await el.scrollIntoViewIfNeeded();
  await settle(page, "#piecewise-applet");
  // The slider set to 2.25 (as other tests set it), then one step each way with the keys.
  const slider = el.getByRole("slider", { name: "t" });
  await slider.fill("2.25");
  await slider.press("ArrowRight");
  await slider.press("ArrowLeft");
  expect((await getState(page, "#piecewise-applet")).t).toBeCloseTo(2.25, 9);
  const weights = el.locator(".readout.weights");
  await expect(weights).toHaveText(/^segment 2: H0 = 0\.896 \(p2\) · H1 = [-−\d.]+ \(v2\) · H2 = [-−\d.]+ \(a2\) · H3 = [-−\d.]+ \(a3\) · H4 = [-−\d.]+ \(v3\) · H5 = 0\.104 \(p3\)$/);
  // The canvas's own names for those knots: handles p2 and p3 (knot 2's and knot 3's positions).
  await expect(el.getByRole("button", { name: /^knot 2 position/ })).toHaveCount(1);
  await expect(el.getByRole("button", { name: /^knot 3 position/ })).toHaveCount(1);
  await el.screenshot({ path: test.info().outputPath("piecewise-readout.png") });
  watch.expectClean();
});

test("Undo holds edits, not the view: ten slider steps, Fit and a drag of the t marker leave it where it was", async ({ page }) => {
  const watch = watchErrors(page);
  const a = applet(page);
  const undo = a.getByRole("button", { name: "Undo", exact: true });
  await expect(undo).toBeDisabled();
  const start = await getState(page);
  await typeInto(page, a.getByRole("textbox", { name: "p0 x", exact: true }), "0.5");
  const edited = await getState(page);
  expect(edited.knots[0].p[0]).toBe(0.5);
  const slider = a.getByRole("slider", { name: "t" });
  await slider.focus();
  const t0 = edited.t;
  for (let i = 0; i < 10; i++) await page.keyboard.press("ArrowRight");
  expect((await getState(page)).t).toBeGreaterThan(t0);
  await a.getByRole("button", { name: "Fit", exact: true }).click();
  // Drag the t marker along the curve: t follows, the view stays.
  await settle(page);
  const s = await getState(page);
  const spline = new QuinticSpline(s.knots);
  const from = await worldToPage(page, spline.point(s.t));
  const to = await worldToPage(page, spline.point(s.t + 0.2));
  await mouseDrag(page, from, { x: to.x, y: to.y });
  await settle(page);
  const dragged = await getState(page);
  expect(dragged.t).toBeCloseTo(s.t + 0.2, 2);
  expect(dragged.view).toEqual(s.view);
  // One Undo takes back the typed value (the only edit), and then there is nothing left to undo.
  await undo.click();
  expect((await getState(page)).knots).toEqual(start.knots);
  await expect(undo).toBeDisabled();
  watch.expectClean();
});

test("exercise 5: the task stays while the student works; Shortest a0 brings the optimum into view and confirms it", async ({ page }) => {
  const watch = watchErrors(page);
  const a = applet(page);
  const presets = a.getByRole("region", { name: "Presets", exact: true });
  await presets.getByRole("combobox", { name: "Preset" }).selectOption("exercise-5");
  await settle(page);
  const task = "find the a0 that makes it shortest";
  await expect(presets.getByRole("heading", { name: "Exercise 5: shortest path" })).toBeVisible();
  // Drag q2 (a0): the task is still there, and the readout says how far from the shortest the curve is.
  const q2 = await handleCenter(page, "q2");
  await mouseDrag(page, q2, { x: q2.x - 30, y: q2.y + 30 });
  await settle(page);
  await expect(presets).toContainText(task);
  await expect(presets.getByRole("combobox", { name: "Preset" })).toHaveValue("exercise-5");
  const sec = a.getByRole("region", { name: "Shortest curve", exact: true });
  await expect(sec).toContainText(/\d % longer than the shortest length \(2\.45886, a0 free\)\./);
  const strip = a.getByRole("region", { name: "Exercise 5 readout" });
  await expect(strip).toBeVisible();
  await expect(strip).toContainText(task);
  await sec.getByRole("button", { name: "Shortest a0" }).click();
  await settle(page);
  await expect(sec).toContainText("You're within 0.1 % of the shortest length (2.45886, a0 free).");
  await expect(strip).toContainText("You're within 0.1 % of the shortest length");
  // The optimum's handle is on the canvas (it lies about 20 units from the curve).
  const canvas = (await a.locator("canvas.scene").boundingBox())!;
  const handle = await handleCenter(page, "q2");
  expect(handle.x).toBeGreaterThanOrEqual(canvas.x);
  expect(handle.x).toBeLessThanOrEqual(canvas.x + canvas.width);
  expect(handle.y).toBeGreaterThanOrEqual(canvas.y);
  expect(handle.y).toBeLessThanOrEqual(canvas.y + canvas.height);
  await a.screenshot({ path: test.info().outputPath("exercise5-confirmed.png") });
  // Away from it again, by hand: no longer confirmed.
  const q = await handleCenter(page, "q2");
  await mouseDrag(page, q, { x: q.x + 120, y: q.y - 60 });
  await settle(page);
  await expect(sec).toContainText("longer than the shortest length");
  await expect(sec).not.toContainText("You're within");
  watch.expectClean();
});

test("figure 7: the Data rows are named as the handles are (p1(0) … for the curve's path, p0′(0) is p0(t)'s velocity itself)", async ({ page }) => {
  const watch = watchErrors(page);
  const a = applet(page);
  await a.getByRole("combobox", { name: "Preset" }).selectOption("figure-7");
  await settle(page);
  const data = a.getByRole("region", { name: "Data" });
  const heads = await data.getByRole("rowheader").allInnerTexts();
  expect(heads.slice(0, 6)).toEqual(["p1(0)", "p1′(0)", "p1″(0)", "p1(1)", "p1′(1)", "p1″(1)"]);
  expect(heads).not.toContain("p0");
  expect(heads).toContain("p0′(1)");
  const s = await getState(page);
  await expect(data.getByRole("textbox", { name: "p1′(0) x", exact: true })).toHaveValue(String(s.knots[0].v[0]));
  await expect(data.getByRole("textbox", { name: "p0′(1) x", exact: true })).toHaveValue(String(s.figure7!.paths[0][1].v[0]));
  await typeInto(page, data.getByRole("textbox", { name: "p0′(1) x", exact: true }), "5/2");
  const after = await getState(page);
  expect(after.figure7!.paths[0][1].v).toEqual([2.5, s.figure7!.paths[0][1].v[1]]);
  expect(after.figure7!.paths[0][1].p).toEqual(s.figure7!.paths[0][1].p);
  watch.expectClean();
});

test("piecewise: a hint on the canvas teaches the double click, and goes once a segment is split", async ({ page }) => {
  const watch = watchErrors(page);
  const a = applet(page);
  const hint = a.locator(".split-hint");
  await expect(hint).toBeHidden();
  await a.getByRole("checkbox", { name: "Piecewise" }).check();
  await settle(page);
  await expect(hint).toBeVisible();
  await expect(hint).toHaveText("Double-click the curve to split a segment there, or empty space to add a knot.");
  await a.screenshot({ path: test.info().outputPath("split-hint.png") });
  const s = await getState(page);
  const spline = new QuinticSpline(s.knots);
  const t = (s.knots[0].t + s.knots[1].t) / 2 + 0.01;
  const at = await worldToPage(page, spline.point(t));
  await page.mouse.dblclick(at.x, at.y);
  await settle(page);
  expect((await getState(page)).knots.length).toBe(s.knots.length + 1);
  await expect(hint).toBeHidden();
  watch.expectClean();
});

test("on a phone the exercise's readouts sit right under the canvas", async ({ page }) => {
  const watch = watchErrors(page);
  await page.setViewportSize({ width: 390, height: 844 });
  await settle(page);
  const a = applet(page);
  await a.getByRole("combobox", { name: "Preset" }).selectOption("exercise-5");
  await a.getByRole("region", { name: "Shortest curve", exact: true }).getByRole("button", { name: "Shortest a0" }).click();
  await settle(page);
  const canvas = (await a.locator("canvas.scene").boundingBox())!;
  const strip = a.getByRole("region", { name: "Exercise 5 readout" });
  const box = (await strip.boundingBox())!;
  expect(box.y - (canvas.y + canvas.height)).toBeGreaterThanOrEqual(0);
  expect(box.y - (canvas.y + canvas.height)).toBeLessThan(40);
  await expect(strip).toContainText("Arc length: 2.45886");
  await expect(strip).toContainText("You're within 0.1 % of the shortest length");
  await a.locator("canvas.scene").evaluate((c) => c.scrollIntoView({ block: "start" }));
  await page.screenshot({ path: test.info().outputPath("phone-strip.png") });
  watch.expectClean();
});
