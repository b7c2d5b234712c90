import { expect, test, type BrowserContext, type Locator, type Page } from "@playwright/test";
import type { AppState } from "../../src/model/state";
import { decodeCopy } from "../../src/store/saved-copy";
import { serveHtml } from "./fixtures/pages";
import { getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";

// Any course page's applets keep the reader's work (by id, else position); remember="off"
// switches it off; a script's own state wins; two tabs of one page never let the stale one win.

const KEPT = "Your changes are kept in this browser.";
/** The kept-work note of the applet `scope` (a status, as the description's live line is too). */
const memoryNote = (scope: Locator): Locator => scope.getByRole("status").and(scope.locator(".memory-note"));
const MODULE = '<script type="module" src="/quintic-hermite-applet.js"></script>';
const page_ = (body: string) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course page</title>${MODULE}</head><body style="max-width:760px">${body}</body></html>`;

async function open(page: Page, base: string, body: string, path = "/course/day09.html"): Promise<void> {
  await page.goto(await serveHtml(page, base, path, page_(body)));
  await expect(page.locator("quintic-hermite-applet").last().getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
}

async function drag(page: Page, selector: string, name: string, dx: number, dy: number): Promise<AppState> {
  await page.locator(selector).getByRole("button", { name: new RegExp(`^${name}[:,]`) }).scrollIntoViewIfNeeded();
  const from = await handleCenter(page, name, page.locator(selector));
  await mouseDrag(page, from, { x: from.x + dx, y: from.y + dy });
  return getState(page, selector);
}

/** The applets' saved copies in this origin's localStorage: key → revision. */
async function copies(page: Page): Promise<Record<string, number>> {
  const raw: [string, string][] = await page.evaluate(() => Object.entries(localStorage).filter(([k]) => k.startsWith("quintic-hermite-applet:applet:")));
  return Object.fromEntries(raw.map(([k, v]) => [k, decodeCopy(v)?.rev ?? -1]));
}

test("applets without an id are kept by position; remember=\"off\" keeps nothing", async ({ page, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  const body = `<quintic-hermite-applet controls="minimal"></quintic-hermite-applet>
    <quintic-hermite-applet controls="minimal" handles="0,0 1,1 0,1 3,0 4,1 3,1"></quintic-hermite-applet>
    <quintic-hermite-applet id="off" controls="minimal" remember="off"></quintic-hermite-applet>`;
  await open(page, baseURL!, body);
  const second = "quintic-hermite-applet >> nth=1";
  const first = await getState(page);
  const moved = await drag(page, second, "q4", 20, 20);
  const off0 = await getState(page, "#off");
  await drag(page, "#off", "q1", -20, 20);
  await expect(page.locator(second).getByRole("status").filter({ hasText: KEPT })).toBeVisible();
  await expect(memoryNote(page.locator("#off"))).toBeHidden();
  await expect.poll(() => copies(page)).toEqual({ "quintic-hermite-applet:applet:/course/day09.html|n:1": expect.any(Number) });
  await page.reload();
  await expect(page.locator("#off").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  expect((await getState(page)).knots, "the first, untouched").toEqual(first.knots);
  expect((await getState(page, second)).knots, "the second, by its position").toEqual(moved.knots);
  expect((await getState(page, "#off")).knots, "remember=off: the page's curve").toEqual(off0.knots);
  watch.expectClean();
});

test("a host's own setState before the applet starts wins over the kept work", async ({ page, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  await open(page, baseURL!, `<quintic-hermite-applet id="a"></quintic-hermite-applet>`);
  const moved = await drag(page, "#a", "q1", 30, -10);
  await expect.poll(() => copies(page)).not.toEqual({});
  const scripted = { ...moved, knots: [{ t: 0, p: [0, 0], v: [2, 2], a: [0, 0] }, { t: 1, p: [3, 0], v: [2, -2], a: [0, 0] }] };
  const script = `<script type="module">const el = document.createElement("quintic-hermite-applet"); el.id = "a"; el.setState(${JSON.stringify(scripted)}); document.body.append(el);</script>`;
  await page.goto(await serveHtml(page, baseURL!, "/course/day09.html", page_(script)));
  await expect(page.locator("#a").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  expect((await getState(page, "#a")).knots).toEqual(scripted.knots);
});

/** Two tabs of one course page (one applet, id "a"), both opened before any edit. */
async function twoTabs(context: BrowserContext, base: string): Promise<[Page, Page]> {
  const tabs: Page[] = [];
  for (let i = 0; i < 2; i++) {
    const tab = await context.newPage();
    await open(tab, base, `<quintic-hermite-applet id="a" controls="minimal"></quintic-hermite-applet>`);
    tabs.push(tab);
  }
  return [tabs[0], tabs[1]];
}

test("two tabs of a course page: the stale tab's edit is not written over the newer work; it says so and offers both", async ({ context, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const [tab1, tab2] = await twoTabs(context, baseURL!);
  const key = "quintic-hermite-applet:applet:/course/day09.html|id:a";
  await tab1.bringToFront();
  let work1 = await drag(tab1, "#a", "q1", 30, -20);
  work1 = await drag(tab1, "#a", "q5", -20, 15);
  await expect.poll(() => copies(tab1)).toEqual({ [key]: expect.any(Number) });
  const saved = async () => decodeCopy(await tab1.evaluate((k) => localStorage.getItem(k), key))!;
  const savedKnots = async () => JSON.parse(decodeURIComponent((await saved()).body)).knots;
  // Each drag is written when the page is next idle: wait for the copy of the second.
  await expect.poll(savedKnots, "tab 1's second drag is written").toEqual(work1.knots);
  const note2 = memoryNote(tab2.locator("#a"));
  await expect(note2, "the other tab hears of it at once").toContainText("This applet was changed in another tab.");
  await tab2.bringToFront();
  const work2 = await drag(tab2, "#a", "q4", 25, 25);
  await expect(note2).toContainText("your latest change here is not saved");
  expect(await savedKnots(), "the newer work is what is kept").toEqual(work1.knots);
  await tab1.bringToFront();
  await tab1.reload();
  await expect(tab1.locator("#a").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  expect((await getState(tab1, "#a")).knots, "tab 1 reloads to its own work").toEqual(work1.knots);
  // Tab 2's reader chooses: the newer work comes in (Undo brings theirs back), or Keep mine.
  await tab2.bringToFront();
  await note2.getByRole("button", { name: "Keep mine" }).click();
  await expect(note2).toContainText(KEPT);
  await tab2.reload();
  await expect(tab2.locator("#a").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  expect((await getState(tab2, "#a")).knots, "kept by choice").toEqual(work2.knots);
  await expect(memoryNote(tab1.locator("#a"))).toContainText("This applet was changed in another tab.");
  await tab1.locator("#a").getByRole("button", { name: "Show the newer work" }).click();
  expect((await getState(tab1, "#a")).knots).toEqual(work2.knots);
});

test("moving t and Fit keep no changes of the reader's; Reset to the original is one undo step, and Undo's work is kept", async ({ page, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  await open(page, baseURL!, `<quintic-hermite-applet id="a"></quintic-hermite-applet>`);
  const a = page.locator("#a");
  const note = a.getByRole("status").filter({ hasText: KEPT });
  const original = await getState(page, "#a");
  // Looking around is not work (issue 26: no undo step either): no note, nothing to reset.
  const slider = a.getByRole("slider", { name: "t" });
  await slider.focus();
  for (let i = 0; i < 3; i++) await slider.press("ArrowRight");
  await a.getByRole("button", { name: "Fit", exact: true }).click();
  expect((await getState(page, "#a")).t).not.toBe(original.t);
  await expect(note).toBeHidden();
  await expect(a.getByRole("button", { name: "Reset to the original" })).toHaveCount(0);
  // An edit is: the note offers Reset; Reset is one undo step; Undo brings the edit back, kept.
  const moved = await drag(page, "#a", "q1", 30, -20);
  expect(moved.knots).not.toEqual(original.knots);
  await expect(note).toBeVisible();
  await a.getByRole("button", { name: "Reset to the original" }).click();
  expect((await getState(page, "#a")).knots, "Reset: the page's curve").toEqual(original.knots);
  await expect(note).toBeHidden();
  await a.getByRole("button", { name: "Undo", exact: true }).click();
  expect((await getState(page, "#a")).knots, "Undo: the reader's edit back").toEqual(moved.knots);
  await expect(note).toBeVisible();
  await page.reload();
  await expect(a.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  expect((await getState(page, "#a")).knots, "what Undo brought back is what is kept").toEqual(moved.knots);
  watch.expectClean();
});
