import { expect, test, type Page } from "@playwright/test";
import { encodeHash } from "../../src/model/hash";
import type { AppState } from "../../src/model/state";
import { applet, getState, handleCenter, mouseDrag, settle, watchErrors, openSections } from "./helpers";

// Saved work kept like a document app keeps it: each tab or opened link is its own piece of
// work with its own saved copy; "Recent work" lists them; a bad link offers the last work;
// frames keep theirs apart; a failed save says so; Undo starts at what was opened.

/** The index of saved documents the page keeps in local storage (newest first). */
async function savedIndex(page: Page): Promise<{ id: string; summary: string }[]> {
  return page.evaluate(() => JSON.parse(localStorage.getItem("quintic-hermite-applet:docs") ?? "[]"));
}

/** Waits until the URL hash holds the applet's current state (the idle write has happened). */
async function written(page: Page): Promise<AppState> {
  await settle(page);
  const state = await getState(page);
  await expect.poll(() => page.evaluate(() => location.hash.slice(1))).toBe(encodeHash(state));
  return state;
}

/** Drags q0 by (dx, dy) px and waits for the write. */
async function dragQ0(page: Page, dx: number, dy: number): Promise<AppState> {
  const from = await handleCenter(page, "q0");
  await mouseDrag(page, from, { x: from.x + dx, y: from.y + dy });
  return written(page);
}

/** On "/": a chain of 7 knots, written. */
async function sevenKnots(page: Page): Promise<AppState> {
  await page.goto("/");
  await settle(page);
  await openSections(page);
  await applet(page).getByRole("checkbox", { name: "Piecewise" }).check();
  for (let i = 0; i < 5; i++) await applet(page).getByRole("button", { name: "Add segment" }).click();
  const s = await written(page);
  expect(s.knots).toHaveLength(7);
  return s;
}

const undoButton = (page: Page) => applet(page).locator("button.tool[title^='Undo']");

test("a bad link → edit → reload still offers the earlier work through Recent work", async ({ page }) => {
  const watch = watchErrors(page);
  const chain = await sevenKnots(page);
  await page.goto("about:blank");
  await page.goto(`/#${encodeHash(chain).slice(0, 300)}`); // a truncated link
  await settle(page);
  const alert = page.locator("#page-error");
  await expect(alert).toContainText("This link could not be read (");
  await expect(alert.getByRole("button", { name: /^Restore last work \(chain, 7 knots, / })).toBeVisible();
  const edited = await dragQ0(page, 40, -30);
  expect(edited.knots).toHaveLength(2);
  await page.reload();
  await settle(page);
  expect((await getState(page)).knots, "the edit after the bad link is its own work").toEqual(edited.knots);

  await page.getByRole("button", { name: "Recent work" }).click();
  const dialog = page.getByRole("dialog", { name: "Recent work" });
  await expect(dialog).toBeVisible();
  await expect(dialog.getByRole("listitem")).toHaveCount(2);
  await expect(dialog.getByRole("button", { name: /^Restore segment, 2 knots, / })).toBeVisible();
  await dialog.getByRole("button", { name: /^Restore chain, 7 knots, / }).click();
  await expect(dialog).toBeHidden();
  await settle(page);
  expect((await getState(page)).knots, "the earlier work, not overwritten").toEqual(chain.knots);
  await expect(undoButton(page)).toBeDisabled();
  // Restored, it is this tab's document again: a reload keeps it.
  await written(page);
  await page.reload();
  await settle(page);
  expect((await getState(page)).knots).toEqual(chain.knots);
  watch.expectClean();
});

test("a bad link's Restore last work brings the earlier work back", async ({ page }) => {
  const chain = await sevenKnots(page);
  await page.goto("about:blank");
  await page.goto("/#%7B%22version%22%3A2");
  await page.locator("#page-error").getByRole("button", { name: /^Restore last work/ }).click();
  await settle(page);
  await expect(page.locator("#page-error")).toBeHidden();
  expect((await getState(page)).knots).toEqual(chain.knots);
});

test("two tabs keep two pieces of work", async ({ context }) => {
  const a = await context.newPage();
  await a.goto("/");
  const workA = await dragQ0(a, 50, -40);
  const b = await context.newPage();
  await b.goto("/");
  await settle(b);
  expect((await getState(b)).knots, "a new tab shows the newest work").toEqual(workA.knots);
  const workB = await dragQ0(b, -60, 50);
  expect(workB.knots).not.toEqual(workA.knots);
  for (const [tab, work] of [[a, workA], [b, workB]] as const) {
    await tab.goto("about:blank");
    await tab.goto("/");
    await settle(tab);
    expect((await getState(tab)).knots).toEqual(work.knots);
  }
  expect((await savedIndex(a)).map((e) => e.summary)).toEqual(["segment, 2 knots", "segment, 2 knots"]);
});

test("a duplicated tab (same URL, sessionStorage copied) edits a document of its own", async ({ context }) => {
  const a = await context.newPage();
  await a.goto("/");
  const workA = await dragQ0(a, 50, -40);
  const tabDoc = await a.evaluate(() => sessionStorage.getItem("quintic-hermite-applet:tab-doc"));
  expect(tabDoc).toBeTruthy();
  // What the browser's "Duplicate tab" does: the same address, a copy of the tab's sessionStorage.
  const b = await context.newPage();
  await b.addInitScript((id) => {
    if (!sessionStorage.getItem("quintic-hermite-applet:tab-doc")) sessionStorage.setItem("quintic-hermite-applet:tab-doc", id);
  }, tabDoc!);
  await b.goto(a.url());
  await settle(b);
  expect((await getState(b)).knots, "the duplicate shows the same curve").toEqual(workA.knots);
  await expect.poll(() => b.evaluate(() => sessionStorage.getItem("quintic-hermite-applet:tab-doc")), { message: "and edits another document" }).not.toBe(tabDoc);
  const workB = await dragQ0(b, -60, 50);
  const saved = await a.evaluate((id) => localStorage.getItem(`quintic-hermite-applet:doc:${id}`), tabDoc!);
  expect(saved, "the original tab's saved copy is untouched").toBe(encodeHash(workA));
  expect((await savedIndex(a)).length).toBe(2);
  await a.reload();
  await settle(a);
  expect((await getState(a)).knots, "a reload of the original tab shows its own work").toEqual(workA.knots);
  expect(workB.knots).not.toEqual(workA.knots);
});

test("a shared link opened and edited keeps the student's own work", async ({ page }) => {
  const chain = await sevenKnots(page);
  const shared = { version: 1, mode: "segment", knots: [{ t: 0, p: [0, 0], v: [1, 1], a: [0, 0] }, { t: 1, p: [2, 0], v: [1, -1], a: [0, 0] }] };
  await page.goto(`/#${encodeURIComponent(JSON.stringify(shared))}`);
  await settle(page);
  await expect(undoButton(page), "history starts at the opened link").toBeDisabled();
  await dragQ0(page, 30, 30);
  await expect(undoButton(page)).toBeEnabled();
  const index = await savedIndex(page);
  expect(index.map((e) => e.summary)).toEqual(["segment, 2 knots", "chain, 7 knots"]);
  const kept = await page.evaluate((id) => localStorage.getItem(`quintic-hermite-applet:doc:${id}`), index[1].id);
  expect(kept).toBe(encodeHash(chain));
});

test("Undo is disabled after opening a link or saved work", async ({ page }) => {
  await page.goto("/");
  const work = await dragQ0(page, 40, 40);
  await expect(undoButton(page)).toBeEnabled();
  await page.goto("about:blank");
  await page.goto(`/#${encodeHash(work)}`);
  await settle(page);
  await expect(undoButton(page)).toBeDisabled();
  await page.goto("about:blank");
  await page.goto("/");
  await settle(page);
  await openSections(page);
  expect((await getState(page)).knots).toEqual(work.knots);
  await expect(undoButton(page)).toBeDisabled();
});

test("a typed value survives a reload (saved once Enter applies it, before the field is left)", async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const v0x = applet(page).getByRole("textbox", { name: "v0 x" });
  await v0x.click();
  await page.keyboard.press("ControlOrMeta+A");
  await page.keyboard.type("2.75");
  expect((await getState(page)).knots[0].v[0], "nothing is applied while typing").not.toBe(2.75);
  await page.keyboard.press("Enter");
  await expect(v0x, "still in the field").toBeFocused();
  expect((await getState(page)).knots[0].v[0]).toBe(2.75);
  await written(page);
  await page.reload();
  await settle(page);
  expect((await getState(page)).knots[0].v[0]).toBe(2.75);
  await page.goto("about:blank");
  await page.goto("/");
  await settle(page);
  await openSections(page);
  expect((await getState(page)).knots[0].v[0], "and the saved copy has it").toBe(2.75);
});

test("full storage shows a message once, and the URL still holds the work", async ({ page }) => {
  const watch = watchErrors(page);
  await page.addInitScript(() => {
    Storage.prototype.setItem = function () {
      throw new DOMException("The quota has been exceeded.", "QuotaExceededError");
    };
  });
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const notice = page.locator("#page-notice");
  await expect(notice).toBeHidden();
  const first = await dragQ0(page, 30, -30);
  await expect(notice).toBeVisible();
  await expect(notice).toHaveText(/can't be saved in this browser/);
  await expect(page.getByRole("status").filter({ hasText: "can't be saved" })).toHaveCount(1);
  const second = await dragQ0(page, -30, 30);
  expect(second.knots).not.toEqual(first.knots);
  await expect(page.getByRole("status").filter({ hasText: "can't be saved" })).toHaveCount(1);
  await page.reload();
  await settle(page);
  expect((await getState(page)).knots).toEqual(second.knots);
  watch.expectClean();
});

test("an ?embed frame never shows the standalone page's work, and keeps its own apart", async ({ page }) => {
  await page.goto("/");
  const defaults = await getState(page);
  const own = await dragQ0(page, 50, 50);
  await page.goto("about:blank");
  await page.goto("/?embed");
  await settle(page);
  expect((await getState(page)).knots, "a bare frame shows the default curve").toEqual(defaults.knots);
  const framed = await dragQ0(page, -40, -20);
  await page.goto("about:blank");
  await page.goto("/?embed");
  await settle(page);
  expect((await getState(page)).knots, "the frame's own work comes back").toEqual(framed.knots);
  await page.goto("about:blank");
  await page.goto("/");
  await settle(page);
  await openSections(page);
  expect((await getState(page)).knots, "the page's work is untouched").toEqual(own.knots);
  expect(await savedIndex(page)).toHaveLength(1);
});

test("the old single saved copy is kept: it shows up in Recent work", async ({ page }) => {
  const old = { version: 1, mode: "segment", knots: [{ t: 0, p: [1, 1], v: [2, 0], a: [0, 0] }, { t: 1, p: [3, 1], v: [2, 0], a: [0, 0] }] };
  await page.goto("/");
  await page.evaluate((h) => {
    localStorage.clear();
    localStorage.setItem("quintic-hermite-applet:last", h);
    sessionStorage.clear();
  }, encodeURIComponent(JSON.stringify(old)));
  await page.goto("about:blank");
  await page.goto("/");
  await settle(page);
  await openSections(page);
  expect((await getState(page)).knots).toEqual(old.knots);
  await page.getByRole("button", { name: "Recent work" }).click();
  const dialog = page.getByRole("dialog", { name: "Recent work" });
  await expect(dialog.getByRole("button", { name: /^Restore segment, 2 knots, / })).toHaveCount(1);
  await dialog.getByRole("button", { name: "Close" }).click();
  await expect(dialog).toBeHidden();
});
