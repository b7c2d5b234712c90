import { readFileSync } from "node:fs";
import { expect, test, type Locator, type Page } from "@playwright/test";
import { QuinticSpline, interpolateSixPoints, limitViolations, type Knot, type Vec2 } from "../../src/core/index";
import { exportJson, importJson } from "../../src/model/export-json";
import { EXERCISE1_POINTS, PRESETS, presetById } from "../../src/model/presets";
import type { AppState } from "../../src/model/state";
import { applet, getState, handleCenter, mouseDrag, settle, watchErrors, openSections } from "./helpers";

// The Exercises side panel, used as a student would on the standalone page.

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  await openSections(page);
});

function panel(page: Page): Locator {
  return applet(page).getByRole("region", { name: "Exercises" });
}

function sub(page: Page, name: string): Locator {
  return panel(page).getByRole("region", { name, exact: true });
}

/** Same knots up to `tol` relative to the data's size (and the same count and times). */
function expectKnotsClose(actual: readonly Knot[], expected: readonly Knot[], tol = 1e-12): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((k, i) => {
    const e = expected[i];
    expect(Math.abs(k.t - e.t)).toBeLessThanOrEqual(tol * (1 + Math.abs(e.t)));
    for (const f of ["p", "v", "a"] as const) {
      for (const d of [0, 1]) {
        const scale = 1 + Math.abs(e[f][d]);
        expect(Math.abs(k[f][d] - e[f][d]), `knot ${i} ${f}[${d}]`).toBeLessThanOrEqual(tol * scale);
      }
    }
  });
}

/** Types into a field and ends the edit (Enter → change, as when leaving it). */
async function typeValue(field: Locator, text: string): Promise<void> {
  await field.fill(text);
  await field.press("Enter");
}

/** Reads "(x, y)" text (typeset minus) as numbers. */
function parseVec(text: string): Vec2 {
  const m = /\(([^,]+), ([^)]+)\)/.exec(text.replace(/−/g, "-"));
  expect(m, `"${text}" is a vector`).not.toBeNull();
  return [Number(m![1]), Number(m![2])];
}

/** 4 significant digits, as shown. */
function expectShown(shown: Vec2, exact: Vec2): void {
  for (const d of [0, 1]) expect(Math.abs(shown[d] - exact[d])).toBeLessThanOrEqual(5e-4 * Math.abs(exact[d]) + 1e-12);
}

async function cellVec(table: Locator, row: string, col = 0): Promise<Vec2> {
  return parseVec(await table.getByRole("row", { name: new RegExp(`^${row}\\b`) }).getByRole("cell").nth(col).innerText());
}

test("each preset loads its state, shows its description, and Undo returns", async ({ page }) => {
  const watch = watchErrors(page);
  const select = sub(page, "Presets").getByRole("combobox", { name: "Preset" });
  // Start from something that is none of the presets, so even "default" is a visible change.
  await typeValue(applet(page).getByRole("textbox", { name: "v0 x", exact: true }), "2.5");
  for (const preset of PRESETS) {
    const before = await getState(page);
    const expected = preset.state();
    await select.selectOption(preset.id);
    await settle(page);
    const after = await getState(page);
    expectKnotsClose(after.knots, expected.knots, 0);
    expect(after.mode).toBe(expected.mode);
    expect(after.sixPoints).toEqual(expected.sixPoints);
    expect(after.limits).toEqual(expected.limits);
    expect(after.obstacles).toEqual(expected.obstacles);
    expect(after.figure7 !== null).toBe(expected.figure7 !== null);
    await expect(sub(page, "Presets")).toContainText(preset.description);
    await applet(page).getByRole("button", { name: "Undo", exact: true }).click();
    await settle(page);
    const undone = await getState(page);
    expectKnotsClose(undone.knots, before.knots, 0);
    expect(undone.mode).toBe(before.mode);
    // Undone away from the preset, the select offers its prompt again.
    await expect(select).toHaveValue("");
  }
  watch.expectClean();
});

test("figure 7: each control point's path has handles that drag and step like q0..q5", async ({ page }) => {
  const watch = watchErrors(page);
  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("figure-7");
  await settle(page);
  const start = await getState(page);
  const scale = await applet(page).evaluate((el) => {
    const s = (el as unknown as { getState(): AppState }).getState();
    const c = el.shadowRoot!.querySelector("canvas.scene")!;
    return Math.min(c.clientWidth / (s.view.xmax - s.view.xmin), c.clientHeight / (s.view.ymax - s.view.ymin));
  });
  // Drag p2(1), the parabola's third control point at t = 1: only that path's knot moves.
  const from = await handleCenter(page, /^p2\(1\): position of the parabola's control point p2 at t = 1,/);
  await mouseDrag(page, from, { x: from.x + 40, y: from.y - 30 });
  await settle(page);
  const dragged = await getState(page);
  const was = start.figure7!.paths[2][1];
  const now = dragged.figure7!.paths[2][1];
  expect(now.p[0] - was.p[0]).toBeCloseTo(40 / scale, 1);
  expect(now.p[1] - was.p[1]).toBeCloseTo(30 / scale, 1);
  expect(now.v).toEqual(was.v);
  expect(dragged.figure7!.paths[0]).toEqual(start.figure7!.paths[0]);
  expect(dragged.knots).toEqual(start.knots);
  // The keyboard steps a path's velocity handle, and the step is one edit for Undo.
  const velocity = applet(page).getByRole("button", { name: /^p0′\(0\): velocity of the parabola's control point p0 at t = 0,/ });
  await velocity.focus();
  await page.keyboard.press("ArrowRight");
  await settle(page);
  const stepped = await getState(page);
  expect(stepped.figure7!.paths[0][0].v[0]).toBeGreaterThan(start.figure7!.paths[0][0].v[0]);
  expect(stepped.figure7!.paths[0][0].v[1]).toBe(start.figure7!.paths[0][0].v[1]);
  // Dragging q0 moves p1(t)'s path with the curve: paths[1] stays the segment itself.
  const q0 = await handleCenter(page, "q0");
  await mouseDrag(page, q0, { x: q0.x - 25, y: q0.y + 20 });
  await settle(page);
  const moved = await getState(page);
  expect(moved.knots[0].p).not.toEqual(start.knots[0].p);
  expect(moved.figure7!.paths[1]).toEqual(moved.knots);
  await applet(page).getByRole("button", { name: "Undo", exact: true }).click();
  await applet(page).getByRole("button", { name: "Undo", exact: true }).click();
  await settle(page);
  // Two undos: back to just after the first drag, every path and the curve.
  const undone = await getState(page);
  expect(undone.figure7).toEqual(dragged.figure7);
  expect(undone.knots).toEqual(dragged.knots);
  expect(undone.figure7!.paths[1]).toEqual(undone.knots);
  watch.expectClean();
});

test("exercise 1: the notes' six points give the interpolant's Hermite data; Load into handles makes it the curve", async ({ page }) => {
  const watch = watchErrors(page);
  const six = sub(page, "Through six points");
  const times = [0, 0.25, 0.5, 0.6, 0.8, 1.5]; // non-default times, so the interval scaling matters
  for (let i = 0; i < 6; i++) {
    await typeValue(six.getByRole("textbox", { name: `point ${i} x`, exact: true }), String(EXERCISE1_POINTS[i][0]));
    await typeValue(six.getByRole("textbox", { name: `point ${i} y`, exact: true }), String(EXERCISE1_POINTS[i][1]));
  }
  for (let i = 5; i >= 0; i--) await typeValue(six.getByRole("textbox", { name: `time ${i}`, exact: true }), String(times[i]));
  await settle(page);
  const typed = await getState(page);
  expect(typed.sixPoints).toEqual({ points: EXERCISE1_POINTS.map((p) => [p[0], p[1]]), times });

  // The shown data are the core's interpolant w.r.t. the typed times.
  const [k0, k1] = interpolateSixPoints(EXERCISE1_POINTS, times);
  const table = six.getByRole("table", { name: "Hermite data of the quintic through the six points" });
  const exact: Record<string, Vec2> = { p0: k0.p, v0: k0.v, a0: k0.a, p1: k1.p, v1: k1.v, a1: k1.a };
  for (const [row, value] of Object.entries(exact)) expectShown(await cellVec(table, row), value);
  await expect(six).toContainText("misses point");

  // Load into handles: the same geometric curve, stored on τ ∈ [0, 1] with interval [t0, t5].
  const before = await getState(page);
  await six.getByRole("button", { name: "Load into handles" }).click();
  await settle(page);
  const loaded = await getState(page);
  expect(loaded.knots).not.toEqual(before.knots);
  expect(loaded.mode).toBe("segment");
  expect(loaded.interval).toEqual([times[0], times[5]]);
  const curve = new QuinticSpline(loaded.knots);
  const interpolant = new QuinticSpline([k0, k1]);
  const h = times[5] - times[0];
  for (const t of [0, 0.1, 0.33, 0.6, 0.9, 1.2, 1.5]) {
    const a = curve.point((t - times[0]) / h);
    const b = interpolant.point(t);
    expect(Math.hypot(a[0] - b[0], a[1] - b[1]), `c at t = ${t}`).toBeLessThan(1e-9);
  }
  EXERCISE1_POINTS.forEach((p, i) => {
    const q = curve.point((times[i] - times[0]) / h);
    expect(Math.hypot(q[0] - p[0], q[1] - p[1])).toBeLessThan(1e-9);
  });
  await expect(six).toContainText("The curve passes through all six points.");
  watch.expectClean();
});

test("exercise 1: a bad number or a time out of order is marked and not applied", async ({ page }) => {
  const six = sub(page, "Through six points");
  const y2 = six.getByRole("textbox", { name: "point 2 y", exact: true });
  await y2.fill("abc");
  expect((await getState(page)).sixPoints).toBeNull(); // nothing while typing
  await y2.press("Enter");
  await expect(y2).toHaveAttribute("aria-invalid", "true");
  await expect(six).toContainText('point 2 y: "abc" is not a number');
  expect((await getState(page)).sixPoints).toBeNull();

  const t3 = six.getByRole("textbox", { name: "time 3", exact: true });
  await t3.fill("0.1");
  await t3.press("Enter");
  await expect(t3).toHaveAttribute("aria-invalid", "true");
  await expect(six).toContainText("time 3");
  expect((await getState(page)).sixPoints).toBeNull();

  await t3.fill("0.7");
  await t3.press("Enter");
  await expect(t3).not.toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).sixPoints?.times).toEqual([0, 0.2, 0.4, 0.7, 0.8, 1]);
});

test("exercise 3: a new time interval keeps the knots and shows v/h and a/h²", async ({ page }) => {
  const watch = watchErrors(page);
  const sec = sub(page, "Time interval");
  const before = await getState(page);
  await typeValue(sec.getByRole("textbox", { name: "interval t1", exact: true }), "4");
  await typeValue(sec.getByRole("textbox", { name: "interval t0", exact: true }), "2");
  await settle(page);
  const after = await getState(page);
  expect(after.interval).toEqual([2, 4]);
  expect(after.knots).toEqual(before.knots);
  await expect(sec).toContainText("h = t1 − t0 = 4 − 2 = 2");
  await expect(sec).toContainText("v_t = v_τ / h");
  const table = sec.getByRole("table", { name: "Hermite data with respect to τ and to t" });
  const [k0, k1] = before.knots;
  expectShown(await cellVec(table, "v0", 0), k0.v);
  expectShown(await cellVec(table, "v0", 1), [k0.v[0] / 2, k0.v[1] / 2]);
  expectShown(await cellVec(table, "a1", 0), k1.a);
  expectShown(await cellVec(table, "a1", 1), [k1.a[0] / 4, k1.a[1] / 4]);
  expectShown(await cellVec(table, "p1", 1), k1.p);

  // t1 ≤ t0 is refused and marked.
  const t1 = sec.getByRole("textbox", { name: "interval t1", exact: true });
  await t1.fill("1");
  await t1.press("Enter");
  await expect(t1).toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).interval).toEqual([2, 4]);
  watch.expectClean();
});

test("exercise 5: Shortest a0 makes the curve no longer and reports the lengths", async ({ page }) => {
  const watch = watchErrors(page);
  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("exercise-5");
  await settle(page);
  const sec = sub(page, "Shortest curve");
  const before = await getState(page);
  const lenBefore = new QuinticSpline(before.knots).arcLength();
  await expect(sec).toContainText(`Arc length: ${Number(lenBefore.toPrecision(6))}`);
  await sec.getByRole("button", { name: "Shortest a0" }).click();
  await settle(page);
  const after = await getState(page);
  const lenAfter = new QuinticSpline(after.knots).arcLength();
  expect(after.knots[0].a).not.toEqual(before.knots[0].a);
  expect(after.knots[1]).toEqual(before.knots[1]);
  expect(lenAfter).toBeLessThan(lenBefore);
  // A true minimum: nudging a0 either way makes it longer again.
  for (const [dx, dy] of [[0.05, 0], [-0.05, 0], [0, 0.05], [0, -0.05]]) {
    const k = after.knots.map((q) => ({ ...q }));
    k[0] = { ...k[0], a: [k[0].a[0] + dx, k[0].a[1] + dy] };
    expect(new QuinticSpline(k).arcLength()).toBeGreaterThanOrEqual(lenAfter - 1e-12);
  }
  const text = (await sec.getByRole("status").innerText()).replace(/−/g, "-");
  const m = /Length ([\d.]+) → ([\d.]+)/.exec(text);
  expect(m, text).not.toBeNull();
  expect(Number(m![1])).toBeCloseTo(lenBefore, 4);
  expect(Number(m![2])).toBeCloseTo(lenAfter, 4);
  await expect(sec).toContainText(`Arc length: ${Number(lenAfter.toPrecision(6))}`);
  watch.expectClean();
});

test("motion limits: a speed limit below the top speed is over, above it within; empty removes it", async ({ page }) => {
  const watch = watchErrors(page);
  const sec = sub(page, "Motion limits");
  const state = await getState(page);
  const worst = limitViolations(new QuinticSpline(state.knots), { speed: null, acceleration: null });
  const top = worst.worstSpeed.value;
  const speed = sec.getByRole("textbox", { name: "max speed", exact: true });
  await expect(sec).toContainText(`max |c′| = ${Number(top.toPrecision(4))}`);
  await expect(sec).toContainText("(no limit)");

  await typeValue(speed, String(Math.floor(top * 0.8)));
  await expect(sec.getByText(/^max \|c′\| = /)).toContainText("over the limit");
  expect((await getState(page)).limits.speed).toBe(Math.floor(top * 0.8));

  await typeValue(speed, String(Math.ceil(top * 1.2)));
  await expect(sec.getByText(/^max \|c′\| = /)).toContainText("within the limit");
  expect((await getState(page)).limits.speed).toBe(Math.ceil(top * 1.2));

  const acc = sec.getByRole("textbox", { name: "max acceleration", exact: true });
  await typeValue(acc, "1");
  await expect(sec.getByText(/^max \|c″\| = /)).toContainText("over the limit");
  await acc.fill("-3");
  await acc.press("Enter");
  await expect(acc).toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).limits.acceleration).toBe(1);

  await typeValue(speed, "");
  await expect(sec.getByText(/^max \|c′\| = /)).toContainText("(no limit)");
  expect((await getState(page)).limits.speed).toBeNull();
  watch.expectClean();
});

test("Export JSON downloads the state", async ({ page }) => {
  const watch = watchErrors(page);
  await sub(page, "Presets").getByRole("combobox", { name: "Preset" }).selectOption("loop");
  await settle(page);
  const state = await getState(page);
  const files = sub(page, "Files");
  const [json] = await Promise.all([page.waitForEvent("download"), files.getByRole("button", { name: "Export JSON" }).click()]);
  expect(json.suggestedFilename()).toBe("quintic-hermite.json");
  const text = readFileSync(await json.path(), "utf8");
  const back = importJson(text);
  expect(back.ok).toBe(true);
  if (back.ok) expect(back.value.knots).toEqual(state.knots);
  expect(JSON.parse(text).knots).toEqual(state.knots);

  // Pictures moved to the toolbar's Export (export.spec.ts): Files has none.
  await expect(files.getByRole("button", { name: "Export SVG" })).toHaveCount(0);
  watch.expectClean();
});

test("Import JSON: a bad file shows an alert and keeps the state; a good file applies it (undoable)", async ({ page }) => {
  const watch = watchErrors(page);
  const files = sub(page, "Files");
  const before = await getState(page);
  const choose = async (name: string, text: string): Promise<void> => {
    const [chooser] = await Promise.all([page.waitForEvent("filechooser"), files.getByRole("button", { name: "Import JSON" }).click()]);
    await chooser.setFiles({ name, mimeType: "application/json", buffer: Buffer.from(text) });
  };

  await choose("broken.json", '{ "version": 1, "knots": [ ');
  const alert = files.getByRole("alert");
  await expect(alert).toBeVisible();
  await expect(alert).toContainText("Could not import broken.json");
  await expect(alert).toContainText("not valid JSON");
  expect((await getState(page)).knots).toEqual(before.knots);

  await choose("wrong.json", JSON.stringify({ version: 1, mode: "segment", knots: [] }));
  await expect(alert).toContainText("Could not import wrong.json");
  expect((await getState(page)).knots).toEqual(before.knots);

  const good = presetById("s-curve")!.state();
  await choose("s.json", exportJson(good));
  await expect(alert).toBeHidden();
  await expect(files.getByRole("status")).toContainText("Imported s.json");
  await settle(page);
  expect((await getState(page)).knots).toEqual(good.knots);
  await applet(page).getByRole("button", { name: "Undo", exact: true }).click();
  await settle(page);
  expect((await getState(page)).knots).toEqual(before.knots);
  watch.expectClean();
});

test("read-only: the exercise controls are disabled and typing changes nothing", async ({ page }) => {
  await applet(page).evaluate((el) => el.setAttribute("readonly", ""));
  await settle(page);
  const p = panel(page);
  await expect(p.getByRole("combobox", { name: "Preset" })).toBeDisabled();
  for (const name of ["Load into handles", "Shortest a0", "Shortest a1", "Import JSON"]) await expect(p.getByRole("button", { name })).toBeDisabled();
  await expect(p.getByRole("button", { name: "Export JSON" })).toBeEnabled();
  const before = await getState(page);
  for (const name of ["point 0 x", "interval t1", "max speed"]) {
    const field = p.getByRole("textbox", { name, exact: true });
    await expect(field).not.toBeEditable();
  }
  expect(await getState(page)).toEqual(before);
});
