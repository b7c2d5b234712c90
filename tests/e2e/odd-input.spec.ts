import { expect, test, type Page } from "@playwright/test";
import type { AppState } from "../../src/model/state";
import { expectDrawn, serveHtml } from "./fixtures/pages";
import { applet, getState, openSections, settle, watchErrors, worldToPage } from "./helpers";

// Odd but valid input never throws: a segment a few denormals wide split (refused with a
// message), the focused time field of a knot a host's setState removed, and an applet moved
// into an iframe and back (styled and drawn in each document).

/** On "/": a chain of `n` knots (Piecewise, then Add segment), the sections open. */
async function chain(page: Page, n: number): Promise<void> {
  await page.goto("/");
  await settle(page);
  await openSections(page);
  await applet(page).getByRole("checkbox", { name: "Piecewise" }).check();
  for (let i = 2; i < n; i++) await applet(page).getByRole("button", { name: "Add segment" }).click();
  expect((await getState(page)).knots).toHaveLength(n);
}

test("double-clicking a segment 1e-323 wide is refused with a message, and nothing throws", async ({ page }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  await chain(page, 3);
  const time = applet(page).getByRole("textbox", { name: "knot 1 t", exact: true });
  await time.fill("1e-323");
  await time.press("Enter");
  const s = await getState(page);
  expect(s.knots[1].t).toBe(1e-323);
  // Segment 0 jumps from p0 to p1 in 1e-323 of time: its middle is a point with t inside it.
  const mid: [number, number] = [(s.knots[0].p[0] + s.knots[1].p[0]) / 2, (s.knots[0].p[1] + s.knots[1].p[1]) / 2];
  const at = await worldToPage(page, mid);
  await page.mouse.dblclick(at.x, at.y);
  await settle(page);
  await expect(applet(page).locator("[aria-live]")).toHaveText(/^split: the segment from t = 0 to 1e-323 is too short to split/);
  expect((await getState(page)).knots, "nothing changed").toEqual(s.knots);
  watch.expectClean();
});

test("the focused time field of a knot that a host's setState removed is never read: no error, the field goes", async ({ page }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  await chain(page, 5);
  const last = applet(page).getByRole("textbox", { name: "knot 4 t", exact: true });
  await last.click();
  await expect(last).toBeFocused();
  const s = await getState(page);
  // The host shrinks the chain while the field has the focus (Safari: a click that doesn't move it).
  await applet(page).evaluate((el, st: AppState) => (el as unknown as { setState(s: unknown): void }).setState(st), { ...s, knots: s.knots.slice(0, 2), t: 0 });
  await settle(page);
  await expect(last).toHaveCount(0);
  await page.keyboard.type("7");
  await page.keyboard.press("Enter");
  await page.keyboard.press("Tab");
  await settle(page);
  expect((await getState(page)).knots).toHaveLength(2);
  watch.expectClean();
});

test("an applet moved into a same-origin iframe and back stays styled, drawn and draggable", async ({ page, baseURL }) => {
  test.setTimeout(180_000); // generous: the machine is shared (tests assert behaviour, never speed)
  const watch = watchErrors(page);
  const frameUrl = await serveHtml(page, baseURL!, "/move-frame.html", `<!doctype html><html><head><meta charset="utf-8"><title>Frame</title></head><body style="margin:0"></body></html>`);
  const host = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Host</title><script type="module" src="/quintic-hermite-applet.js"></script></head>
    <body style="margin:0"><div id="home" style="width:720px"><quintic-hermite-applet id="a" controls="minimal" remember="off"></quintic-hermite-applet></div>
    <iframe id="f" src="${frameUrl}" style="width:740px;height:900px;border:0"></iframe></body></html>`;
  await page.goto(await serveHtml(page, baseURL!, "/move-host.html", host));
  await expect(page.locator("#a").getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  const styled = async (where: "home" | "frame") => {
    const loc = where === "home" ? page.locator("#a") : page.frameLocator("#f").locator("#a");
    await expect(loc).toHaveCount(1);
    return loc.evaluate((el) => {
      (el as unknown as { flush(): number }).flush();
      const win = el.ownerDocument.defaultView!;
      return { height: el.getBoundingClientRect().height, toolbar: win.getComputedStyle(el.shadowRoot!.querySelector("[role=toolbar]")!).display };
    });
  };
  const home = await styled("home");
  expect(home.toolbar).toBe("flex");
  expect(home.height).toBeLessThan(900);
  await page.evaluate(() => (document.getElementById("f") as HTMLIFrameElement).contentDocument!.body.append(document.getElementById("a")!));
  const inFrame = await styled("frame");
  expect(inFrame.toolbar, "styled in the iframe's document").toBe("flex");
  expect(Math.abs(inFrame.height - home.height), `${home.height} → ${inFrame.height}`).toBeLessThan(40);
  const framed = page.frameLocator("#f").locator("#a");
  await expectDrawn(framed);
  // Still draws: a drag in the frame moves the handle.
  const before = await framed.evaluate((el) => (el as unknown as { getState(): AppState }).getState());
  const q1 = (await framed.getByRole("button", { name: /^q1[:,]/ }).boundingBox())!;
  await page.mouse.move(q1.x + q1.width / 2, q1.y + q1.height / 2);
  await page.mouse.down();
  await page.mouse.move(q1.x + q1.width / 2 + 30, q1.y + q1.height / 2 + 20, { steps: 6 });
  await page.mouse.up();
  const after = await framed.evaluate((el) => (el as unknown as { getState(): AppState }).getState());
  expect(after.knots[0].v).not.toEqual(before.knots[0].v);
  await page.evaluate(() => document.getElementById("home")!.append((document.getElementById("f") as HTMLIFrameElement).contentDocument!.getElementById("a")!));
  const back = await styled("home");
  expect(back.toolbar, "styled again at home").toBe("flex");
  expect(Math.abs(back.height - home.height)).toBeLessThan(40);
  await expectDrawn(page.locator("#a"));
  watch.expectClean();
});
