import { expect, test, type Page } from "@playwright/test";
import type { AppState } from "../../src/model/state";
import { getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";

// The lesson remembers: each applet on a course page keeps the reader's work across reloads, per
// page and applet (its id, else its position), with "Reset to the original" back to what the
// page's attributes say; an instructor's edit of the page starts that applet fresh.

const KEPT = "Your changes are kept in this browser.";

/** The lesson's applet ids, in page order. */
async function appletIds(page: Page): Promise<string[]> {
  return page.locator("quintic-hermite-applet").evaluateAll((els) => els.map((e) => e.id));
}

/** Brings applet `id` into view and waits for it to start and draw. */
async function reach(page: Page, id: string): Promise<void> {
  const el = page.locator(`#${id}`);
  await el.scrollIntoViewIfNeeded();
  await expect.poll(() => el.evaluate((e) => (e as unknown as { drawStats(): { frames: number } }).drawStats().frames)).toBeGreaterThan(0);
  await settle(page, `#${id}`);
}

/** The handle a reader drags in applet `id`: q1 on a segment, knot 1's position on a chain. */
async function dragOne(page: Page, id: string, dx: number, dy: number): Promise<AppState> {
  const el = page.locator(`#${id}`);
  const name = (await getState(page, `#${id}`)).mode === "piecewise" ? /^knot 1 position[:,]/ : /^q1[:,]/;
  const from = await handleCenter(page, name, el);
  await mouseDrag(page, from, { x: from.x + dx, y: from.y + dy });
  return getState(page, `#${id}`);
}

const work = (s: AppState) => ({ mode: s.mode, knots: s.knots, basis: s.basis });

test("lesson.html: a handle dragged in every section is there after a reload, and Reset returns to the page's attributes", async ({ page }) => {
  test.setTimeout(240_000); // nine applets dragged, reloaded and reset, twice over, on a slow machine
  const watch = watchErrors(page);
  await page.goto("/lesson.html");
  const ids = await appletIds(page);
  expect(ids).toHaveLength(9);
  const original: Record<string, AppState> = {};
  const dragged: Record<string, AppState> = {};
  for (const id of ids) {
    await reach(page, id);
    original[id] = await getState(page, `#${id}`);
    dragged[id] = await dragOne(page, id, 24, -18);
    expect(dragged[id].knots, id).not.toEqual(original[id].knots);
    await expect(page.locator(`#${id}`).getByRole("status").filter({ hasText: KEPT }), id).toBeVisible();
  }
  await page.reload();
  for (const id of ids) {
    await reach(page, id);
    expect(work(await getState(page, `#${id}`)), `${id} after the reload`).toEqual(work(dragged[id]));
    await expect(page.locator(`#${id}`).getByRole("status").filter({ hasText: KEPT })).toBeVisible();
  }
  // Reset: back to what the page says, the note gone; a reload shows the page's curve too.
  for (const id of ids) {
    await reach(page, id);
    await page.locator(`#${id}`).getByRole("button", { name: "Reset to the original" }).click();
    expect(work(await getState(page, `#${id}`)), `${id} reset`).toEqual(work(original[id]));
    await expect(page.locator(`#${id}`).getByRole("status").filter({ hasText: KEPT })).toBeHidden();
  }
  await page.reload();
  for (const id of ids) {
    await reach(page, id);
    expect(work(await getState(page, `#${id}`)), `${id} after Reset and a reload`).toEqual(work(original[id]));
  }
  watch.expectClean();
});

test("challenge progress survives a reload: started and done as they were, and the count", async ({ page }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  await page.goto("/lesson.html");
  await reach(page, "exercises-applet");
  const el = page.locator("#exercises-applet");
  for (const section of ["Data", "Exercises"]) await el.locator("summary").filter({ hasText: section }).click();
  const exercises = el.getByRole("region", { name: "Exercises" });
  const sec = exercises.getByRole("region", { name: "Challenges", exact: true });
  await exercises.getByRole("combobox", { name: "Preset" }).selectOption("straight");
  await sec.getByRole("button", { name: "Start: Make a straight line" }).click();
  await sec.getByRole("button", { name: "Start: Make a loop" }).click();
  const straight = sec.getByRole("listitem").filter({ hasText: "Make a straight line" });
  const loop = sec.getByRole("listitem").filter({ hasText: "Make a loop" });
  await expect(straight).toContainText("✓ done: already met at Start");
  await expect(loop).toContainText("not yet");
  await expect(sec).toContainText("1 of 6 done");
  // Bent and straightened again by the student: done as the student's own.
  const v0y = el.getByRole("textbox", { name: "v0 y", exact: true });
  const y = (await getState(page, "#exercises-applet")).knots[0].v[1];
  await v0y.fill("3");
  await v0y.press("Enter");
  await expect(straight).toContainText("not yet");
  await v0y.fill(String(y));
  await v0y.press("Enter");
  await expect(straight).toContainText("✓ done");
  const before = await getState(page, "#exercises-applet");
  await page.reload();
  await reach(page, "exercises-applet");
  await el.evaluate((e) => (e as unknown as { flush(): number }).flush());
  expect(work(await getState(page, "#exercises-applet"))).toEqual(work(before));
  await expect(sec).toContainText("1 of 6 done");
  await expect(straight.getByRole("checkbox")).toBeChecked();
  await expect(straight).toContainText("✓ done");
  await expect(loop).toContainText("not yet");
  await expect(sec.getByRole("button", { name: "Start: Make a loop" })).toHaveText("Restart");
  await expect(sec.getByRole("listitem").filter({ hasText: "Make a cusp" })).toContainText("not started");
  // Reset: the page's curve, on which the started challenges start over (the page's curve is not the student's).
  await el.getByRole("button", { name: "Reset to the original" }).click();
  await expect(sec).toContainText("0 of 6 done");
  watch.expectClean();
});

test("an instructor's edit of the page starts that applet fresh; the others keep the reader's work", async ({ page, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  await page.goto("/lesson.html");
  await reach(page, "handles-applet");
  const handles = await dragOne(page, "handles-applet", 30, 20);
  await reach(page, "cubic-applet");
  const cubic = await dragOne(page, "cubic-applet", 20, -20);
  // The instructor changes the handles of one applet in lesson.html.
  const edited = "0,0 1,2 1,-1 4,0 5,1 3,1";
  await page.route(`${baseURL}/lesson.html`, async (route) => {
    const res = await route.fetch();
    const html = (await res.text()).replace('handles="0,0 1.5,2 1,-1.5 4,0 5.5,1 3,1.5"', `handles="${edited}"`);
    expect(html).toContain(edited);
    await route.fulfill({ response: res, body: html });
  });
  await page.reload();
  await reach(page, "handles-applet");
  const fresh = await getState(page, "#handles-applet");
  expect(fresh.knots).not.toEqual(handles.knots);
  expect(fresh.knots[0].v).toEqual([1, 2]); // q1 − q0 of the new attribute
  await expect(page.locator("#handles-applet").getByRole("status").filter({ hasText: KEPT })).toBeHidden();
  await reach(page, "cubic-applet");
  expect((await getState(page, "#cubic-applet")).knots).toEqual(cubic.knots);
  watch.expectClean();
});
