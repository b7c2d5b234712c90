import { expect, test, type BrowserContext, type FrameLocator, type Page } from "@playwright/test";
import { encodeHash } from "../../src/model/hash";
import type { AppState } from "../../src/model/state";
import { decodeCopy } from "../../src/store/saved-copy";
import { fixture, serveHtml } from "./fixtures/pages";
import { applet, getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";

// Saved work that a stale tab, a quick reload, plain http or a wrong clock can't lose: copies
// carry revisions, the page writes at once as it goes, Recent work is ordered by a counter.

type Index = { id: string; summary: string; seq: number }[];
const index = (page: Page): Promise<Index> => page.evaluate(() => JSON.parse(localStorage.getItem("quintic-hermite-applet:docs") ?? "[]"));

/** The work a state carries (what a reader made), for comparisons. */
const work = (s: AppState) => s.knots;

/** Presses `key` `times` times on handle `name` of the applet in `page` (or in its frame `frame`). */
async function keyEdit(page: Page, name: string, key: string, times = 1, frame?: FrameLocator): Promise<void> {
  await (frame ?? page).locator("quintic-hermite-applet").getByRole("button", { name: new RegExp(`^${name}[:,]`) }).focus();
  for (let i = 0; i < times; i++) await page.keyboard.press(key);
}

/** Waits until the page's saved copy of the tab's document holds `state`. */
async function savedAs(page: Page, state: AppState): Promise<void> {
  await expect
    .poll(async () => {
      const id = await page.evaluate(() => sessionStorage.getItem("quintic-hermite-applet:tab-doc"));
      const raw = await page.evaluate((k) => localStorage.getItem(k), `quintic-hermite-applet:doc:${id}`);
      return decodeCopy(raw)?.body;
    })
    .toBe(encodeHash(state));
}

test("a reload 300 ms after a keyboard or a mouse edit keeps it, in the same document: 10 of 10 each, no extra Recent work entries", async ({ page }) => {
  test.setTimeout(300_000); // twenty reloads on a slow machine
  const watch = watchErrors(page);
  await page.goto("/");
  await settle(page);
  for (const how of ["keyboard", "mouse"] as const) {
    for (let i = 0; i < 10; i++) {
      const before = await getState(page);
      if (how === "keyboard") await keyEdit(page, "q1", i % 2 ? "ArrowUp" : "ArrowRight");
      else {
        const q4 = await handleCenter(page, "q4");
        await mouseDrag(page, q4, { x: q4.x + (i % 2 ? -12 : 14), y: q4.y + 9 }, 4);
      }
      const edited = await getState(page);
      expect(work(edited), `${how} edit ${i + 1} changed the curve`).not.toEqual(work(before));
      await page.waitForTimeout(300); // the reader reloads 300 ms later (not an assertion: the scenario)
      await page.reload();
      await settle(page);
      expect(work(await getState(page)), `${how} edit ${i + 1} survived the reload`).toEqual(work(edited));
    }
  }
  expect(await index(page), "one document, whatever the reloads").toHaveLength(1);
  watch.expectClean();
});

/** A host page with an `?embed#<link>` iframe (the fixture), in a new tab of `context`. */
async function hostTab(context: BrowserContext, base: string, link: AppState): Promise<{ tab: Page; frame: FrameLocator }> {
  const tab = await context.newPage();
  await tab.goto(await serveHtml(tab, base, "/course/week3.html", fixture("host.html", { SRC: `/?embed#${encodeHash(link)}` })));
  const frame = tab.frameLocator("#frame");
  await expect(frame.locator("quintic-hermite-applet").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  return { tab, frame };
}

const frameState = (frame: FrameLocator): Promise<AppState> => frame.locator("quintic-hermite-applet").evaluate((el) => (el as unknown as { getState(): AppState }).getState());

test("the same course page in two tabs: the stale tab's edit of its ?embed frame is held, not written; the newer work survives a reload", async ({ context, baseURL }) => {
  test.setTimeout(180_000);
  await (await context.newPage()).goto("/"); // the origin, for a default curve to link to
  const link = await getState(context.pages()[0]);
  const one = await hostTab(context, baseURL!, link);
  const two = await hostTab(context, baseURL!, link); // opened before tab 1's edits: stale once they land
  await one.tab.bringToFront();
  await keyEdit(one.tab, "q1", "ArrowRight", 10, one.frame);
  const ten = await frameState(one.frame);
  expect(ten.knots[0].v[0]).toBeGreaterThan(link.knots[0].v[0]);
  // Tab 1 leaves the page and comes back (the write is at once); tab 2 hears of it.
  await one.tab.goto(one.tab.url());
  await expect(one.frame.locator("quintic-hermite-applet").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  expect(work(await frameState(one.frame)), "tab 1's ten edits after its reload").toEqual(work(ten));
  const notice = two.frame.locator("#page-notice");
  await expect(notice).toHaveText(/^This work was changed in another tab\./);
  await two.tab.bringToFront();
  await keyEdit(two.tab, "q4", "ArrowLeft", 1, two.frame);
  const stale = await frameState(two.frame);
  await expect(notice).toHaveText(/^This applet was changed in another tab: your latest change here is not saved\./);
  await one.tab.goto(one.tab.url());
  await expect(one.frame.locator("quintic-hermite-applet").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  expect(work(await frameState(one.frame)), "the newer work survives the reload").toEqual(work(ten));
  // Tab 2 takes the newer work when it asks for it.
  await notice.getByRole("button", { name: "Show the newer work" }).click();
  expect(work(await frameState(two.frame))).toEqual(work(ten));
  expect(work(stale)).not.toEqual(work(ten));
});

test("?embed offers Reset to the original (the link's own state) while it shows the student's kept changes", async ({ page }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  await page.goto("/");
  const link = await getState(page);
  await page.goto(`/?embed#${encodeHash(link)}`);
  await settle(page);
  const note = page.locator("#frame-note");
  await expect(note).toBeHidden();
  await keyEdit(page, "q1", "ArrowUp", 3);
  const edited = await getState(page);
  await expect(note).toHaveText(/^Your changes to this applet are kept in this browser\./);
  await page.reload(); // the frame alone reloaded: its URL is still the link
  await settle(page);
  expect(work(await getState(page)), "the student's edits kept").toEqual(work(edited));
  await expect(note).toHaveText(/^Your changes to this applet are kept in this browser\./);
  await page.goto("about:blank");
  await page.goto(`/?embed#${encodeHash(link)}`); // the host page loads the frame again
  await settle(page);
  expect(work(await getState(page)), "the student's edits kept").toEqual(work(edited));
  await note.getByRole("button", { name: "Reset to the original" }).click();
  expect(work(await getState(page)), "back to the link's curve").toEqual(work(link));
  await expect(note).toBeHidden();
  await page.goto("about:blank");
  await page.goto(`/?embed#${encodeHash(link)}`);
  await settle(page);
  expect(work(await getState(page))).toEqual(work(link));
  await expect(note).toBeHidden();
  watch.expectClean();
});

test("on a plain-http origin (no Web Locks), a duplicated tab edits a document of its own", async ({ context, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  // http://school.test/ is served by the test server through a route: an origin that is not a secure context.
  const origin = "http://school.test";
  await context.route(`${origin}/**`, async (route) => route.fulfill({ response: await route.fetch({ url: route.request().url().replace(origin, baseURL!) }) }));
  const a = await context.newPage();
  await a.goto(`${origin}/`);
  await settle(a);
  expect(await a.evaluate(() => ({ secure: isSecureContext, locks: "locks" in navigator }))).toEqual({ secure: false, locks: false });
  await keyEdit(a, "q1", "ArrowRight", 2);
  const workA = await getState(a);
  await savedAs(a, workA);
  const tabDoc = await a.evaluate(() => sessionStorage.getItem("quintic-hermite-applet:tab-doc"));
  // What "Duplicate tab" does: the same address, a copy of the tab's sessionStorage.
  const b = await context.newPage();
  await b.addInitScript((id) => {
    if (!sessionStorage.getItem("quintic-hermite-applet:tab-doc")) sessionStorage.setItem("quintic-hermite-applet:tab-doc", id);
  }, tabDoc!);
  await b.goto(a.url());
  await settle(b);
  expect(work(await getState(b)), "the duplicate shows the same curve").toEqual(work(workA));
  await expect.poll(() => b.evaluate(() => sessionStorage.getItem("quintic-hermite-applet:tab-doc")), { message: "and edits another document" }).not.toBe(tabDoc);
  await keyEdit(b, "q4", "ArrowDown", 3);
  const workB = await getState(b);
  await savedAs(b, workB);
  await keyEdit(a, "q1", "ArrowUp");
  const workA2 = await getState(a);
  await savedAs(a, workA2);
  expect(await index(a), "two documents").toHaveLength(2);
  for (const [tab, mine] of [[a, workA2], [b, workB]] as const) {
    await tab.reload();
    await settle(tab);
    expect(work(await getState(tab)), "each tab reloads to its own work").toEqual(work(mine));
  }
});

test("a clock three years ahead for twenty saves, then corrected: today's work is newest, and the evicted copy is the oldest", async ({ context }) => {
  test.setTimeout(300_000);
  const skewed = await context.newPage();
  await skewed.addInitScript(() => {
    const now = Date.now.bind(Date);
    Date.now = () => now() + 3 * 365 * 86_400_000;
  });
  await skewed.goto("/");
  const base = await getState(skewed);
  for (let i = 0; i < 20; i++) {
    const link = { ...base, knots: [{ ...base.knots[0], p: [i, 0] as [number, number] }, base.knots[1]] };
    await skewed.goto(`/#${encodeHash(link)}`); // each link is a document of its own
    await settle(skewed);
    await keyEdit(skewed, "q1", "ArrowRight");
  }
  await skewed.goto("/"); // the last edit is written as the page goes
  const future = await index(skewed);
  expect(future).toHaveLength(20);
  const oldest = future[future.length - 1].id;
  await skewed.close();
  const today = await context.newPage();
  await today.goto(`/#${encodeHash({ ...base, knots: [{ ...base.knots[0], p: [-5, -5] as [number, number] }, base.knots[1]] })}`);
  await settle(today);
  await keyEdit(today, "q1", "ArrowLeft");
  const mine = await getState(today);
  await savedAs(today, mine);
  const now = await index(today);
  expect(now).toHaveLength(20);
  const todayDoc = await today.evaluate(() => sessionStorage.getItem("quintic-hermite-applet:tab-doc"));
  expect(now[0].id, "today's work is listed first").toBe(todayDoc);
  expect(now.map((e) => e.id), "the oldest copy went, not today's").not.toContain(oldest);
  await expect(today.locator("#page-notice")).toHaveText(/^Recent work keeps the newest 20: the oldest, segment, 2 knots, .*, was removed from this browser\.$/);
  // A fresh tab opens the newest work: today's, not a future-dated one.
  const fresh = await context.newPage();
  await fresh.goto("/");
  await settle(fresh);
  expect(work(await getState(fresh))).toEqual(work(mine));
});

test("a copy saved without its index entry (room for the copy, not the list) is listed in Recent work and restores", async ({ context }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const full = await context.newPage();
  const watch = watchErrors(full);
  await full.addInitScript(() => {
    const set = Storage.prototype.setItem;
    Storage.prototype.setItem = function (key: string, value: string) {
      if (key === "quintic-hermite-applet:docs") throw new DOMException("The quota has been exceeded.", "QuotaExceededError");
      return set.call(this, key, value);
    };
  });
  await full.goto("/");
  await settle(full);
  await keyEdit(full, "q1", "ArrowDown", 4);
  const orphan = await getState(full);
  await expect(full.locator("#page-notice")).toHaveText(/can't be saved in this browser/);
  expect(await index(full)).toEqual([]);
  // Another, hand-made orphan from an older version (plain hash text, no revision) is found too.
  await full.evaluate(([k, v]) => localStorage.setItem(k, v), ["quintic-hermite-applet:doc:legacy-1", encodeHash({ ...orphan, mode: "piecewise", knots: [...orphan.knots, { t: 2, p: [9, 9], v: [1, 0], a: [0, 0] }] })]);
  await full.close();
  watch.expectClean();
  const page = await context.newPage();
  const watch2 = watchErrors(page);
  await page.goto("/");
  await settle(page);
  expect(work(await getState(page)), "a fresh tab opens the newest work: the orphan").toEqual(work(orphan));
  await page.getByRole("button", { name: "Recent work" }).click();
  const dialog = page.getByRole("dialog", { name: "Recent work" });
  await expect(dialog.getByRole("listitem")).toHaveCount(2);
  await expect(dialog.getByRole("button", { name: /^Restore segment, 2 knots, / })).toHaveCount(1);
  await dialog.getByRole("button", { name: /^Restore chain, 3 knots, / }).click();
  expect((await getState(page)).knots).toHaveLength(3);
  watch2.expectClean();
});

test("Recent work seeded with 1000 entries is trimmed to 20 at the next edit, and the page says so", async ({ page }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  await page.goto("/");
  await page.evaluate(() => {
    const seeded = Array.from({ length: 1000 }, (_, i) => ({ id: `old${i}`, updated: Date.now() - i * 1000, summary: "segment, 2 knots", thumb: "" }));
    localStorage.setItem("quintic-hermite-applet:docs", JSON.stringify(seeded));
  });
  await keyEdit(page, "q1", "ArrowRight");
  await expect(page.locator("#page-notice")).toHaveText("Recent work keeps the newest 20: 981 older pieces of work were removed from this browser.");
  expect(await index(page)).toHaveLength(20);
  await expect(applet(page)).toBeVisible();
});
