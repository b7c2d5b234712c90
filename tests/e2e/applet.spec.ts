import { expect, test } from "@playwright/test";
import { QuinticSpline } from "../../src/core/index";
import { applet, getState, handleCenter, mouseDrag, setState, settle, touchDrag, watchErrors, worldToPage, openSections } from "./helpers";

const close = (a: number, b: number, tol = 1e-6) => Math.abs(a - b) <= tol;

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  await openSections(page);
});

test("dragging q0 with the mouse carries q1 and q2 (v0 and a0 unchanged)", async ({ page }) => {
  const watch = watchErrors(page);
  const before = await getState(page);
  const from = await handleCenter(page, "q0");
  await mouseDrag(page, from, { x: from.x + 60, y: from.y - 40 });
  const after = await getState(page);
  const [k0, k0b] = [before.knots[0], after.knots[0]];
  expect(after.knots[0].v).toEqual(k0.v);
  expect(after.knots[0].a).toEqual(k0.a);
  expect(after.knots[1]).toEqual(before.knots[1]);
  // Moved right and up in world terms by the pixel delta over the scale.
  expect(k0b.p[0]).toBeGreaterThan(k0.p[0]);
  expect(k0b.p[1]).toBeGreaterThan(k0.p[1]);
  const moved = await worldToPage(page, k0b.p);
  expect(Math.abs(moved.x - (from.x + 60))).toBeLessThan(1.5);
  expect(Math.abs(moved.y - (from.y - 40))).toBeLessThan(1.5);
  watch.expectClean();
});

test("dragging q1 changes only v0; dragging q5 changes only a1", async ({ page }) => {
  const before = await getState(page);
  const q1 = await handleCenter(page, "q1");
  await mouseDrag(page, q1, { x: q1.x - 30, y: q1.y + 20 });
  const mid = await getState(page);
  expect(mid.knots[0].p).toEqual(before.knots[0].p);
  expect(mid.knots[0].a).toEqual(before.knots[0].a);
  expect(mid.knots[1]).toEqual(before.knots[1]);
  expect(mid.knots[0].v[0]).toBeLessThan(before.knots[0].v[0]);
  expect(mid.knots[0].v[1]).toBeLessThan(before.knots[0].v[1]);

  const q5 = await handleCenter(page, "q5");
  await mouseDrag(page, q5, { x: q5.x + 25, y: q5.y + 25 });
  const after = await getState(page);
  expect(after.knots[0]).toEqual(mid.knots[0]);
  expect(after.knots[1].p).toEqual(mid.knots[1].p);
  expect(after.knots[1].v).toEqual(mid.knots[1].v);
  expect(after.knots[1].a[0]).toBeGreaterThan(mid.knots[1].a[0]);
});

test("a grabbed handle keeps its offset from the pointer (no jump)", async ({ page }) => {
  const before = await getState(page);
  const q3 = await handleCenter(page, "q3");
  // Grab 8 px off-centre, move by (40, 0): the handle moves by exactly (40, 0) px.
  await mouseDrag(page, { x: q3.x + 8, y: q3.y - 6 }, { x: q3.x + 48, y: q3.y - 6 });
  const after = await getState(page);
  const p = await worldToPage(page, after.knots[1].p);
  expect(Math.abs(p.x - (q3.x + 40))).toBeLessThan(1.5);
  expect(Math.abs(p.y - q3.y)).toBeLessThan(1.5);
  expect(after.knots[1].v).toEqual(before.knots[1].v);
});

test("Escape during a drag puts the handle back", async ({ page }) => {
  const before = await getState(page);
  const q4 = await handleCenter(page, "q4");
  await page.mouse.move(q4.x, q4.y);
  await page.mouse.down();
  await page.mouse.move(q4.x + 50, q4.y + 50, { steps: 5 });
  const during = await getState(page);
  expect(during.knots[1].v).not.toEqual(before.knots[1].v);
  await page.keyboard.press("Escape");
  await page.mouse.up();
  const after = await getState(page);
  expect(after.knots).toEqual(before.knots);
});

test("touch drags a handle and does not scroll the page", async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true });
  const page = await context.newPage();
  await page.goto("/");
  await settle(page);
  const before = await getState(page);
  const q2 = await handleCenter(page, "q2");
  const scrollBefore = await page.evaluate(() => window.scrollY);
  await touchDrag(page, q2, { x: q2.x + 30, y: q2.y + 30 });
  const after = await getState(page);
  expect(after.knots[0].a).not.toEqual(before.knots[0].a);
  expect(after.knots[0].p).toEqual(before.knots[0].p);
  expect(after.knots[0].a[0]).toBeGreaterThan(before.knots[0].a[0]);
  expect(after.knots[0].a[1]).toBeLessThan(before.knots[0].a[1]);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrollBefore);
  await context.close();
});

test("arrow keys move the focused handle; the name and live region follow", async ({ page }) => {
  const before = await getState(page);
  const q1 = page.getByRole("button", { name: /^q1: velocity at p0/ });
  await q1.focus();
  await page.keyboard.press("ArrowRight");
  const one = await getState(page);
  const step = one.knots[0].v[0] - before.knots[0].v[0];
  expect(step).toBeGreaterThan(0);
  expect(one.knots[0].v[1]).toBe(before.knots[0].v[1]);
  await page.keyboard.press("Shift+ArrowUp");
  const two = await getState(page);
  expect(close(two.knots[0].v[1] - one.knots[0].v[1], 10 * step, 1e-9)).toBe(true);
  const q1x = one.knots[0].p[0] + two.knots[0].v[0];
  await expect(q1).toHaveAccessibleName(new RegExp(`^q1: velocity at p0, x ${q1x.toFixed(2)}`));
  await expect(applet(page).locator("[aria-live=polite]")).toContainText("q1");
});

test("tab order runs q0..q5", async ({ page }) => {
  await page.getByRole("button", { name: /^q0:/ }).focus();
  for (const label of ["q1", "q2", "q3", "q4", "q5"]) {
    await page.keyboard.press("Tab");
    const name = await page.evaluate(() => {
      let el: Element | null = document.activeElement;
      while (el?.shadowRoot?.activeElement) el = el.shadowRoot.activeElement;
      return el?.getAttribute("aria-label") ?? "";
    });
    expect(name.startsWith(`${label}:`)).toBe(true);
  }
});

test("the canvas draws the curve at c(0.5) and follows a drag", async ({ page }) => {
  const pixelAt = async (x: number, y: number) =>
    applet(page).evaluate(
      (el, [px, py]) => {
        const canvas = el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
        const r = canvas.getBoundingClientRect();
        const sx = canvas.width / r.width;
        const ctx = canvas.getContext("2d")!;
        const d = ctx.getImageData(Math.round((px - r.left) * sx) - 2, Math.round((py - r.top) * sx) - 2, 5, 5).data;
        let darkest = 765;
        for (let i = 0; i < d.length; i += 4) darkest = Math.min(darkest, d[i] + d[i + 1] + d[i + 2]);
        return darkest;
      },
      [x, y],
    );
  // Light theme: the curve is dark; the background and grid are light.
  const s0 = await getState(page);
  const c0 = new QuinticSpline(s0.knots).point(0.5);
  const at0 = await worldToPage(page, c0);
  expect(await pixelAt(at0.x, at0.y)).toBeLessThan(400);

  const q3 = await handleCenter(page, "q3");
  await mouseDrag(page, q3, { x: q3.x - 20, y: q3.y + 120 });
  await settle(page);
  const s1 = await getState(page);
  const c1 = new QuinticSpline(s1.knots).point(0.5);
  const at1 = await worldToPage(page, c1);
  expect(Math.hypot(at1.x - at0.x, at1.y - at0.y)).toBeGreaterThan(20);
  expect(await pixelAt(at1.x, at1.y)).toBeLessThan(400);
});

test("each basis-function toggle changes only what is shown", async ({ page }) => {
  const before = await getState(page);
  for (let i = 0; i < 6; i++) {
    const box = page.getByRole("checkbox", { name: `H${i}`, exact: true });
    await expect(box).toBeChecked();
    await box.uncheck();
    const s = await getState(page);
    expect(s.basis.quintic[i]).toBe(false);
    expect(s.knots).toEqual(before.knots);
  }
  const panel = page.getByRole("checkbox", { name: "Basis functions" });
  await panel.uncheck();
  expect((await getState(page)).basis.visible).toBe(false);
  await expect(page.getByRole("checkbox", { name: "H0", exact: true })).toBeHidden();
  await panel.check();
  await page.getByRole("checkbox", { name: "Cubic basis" }).check();
  const s = await getState(page);
  expect(s.basis.cubic).toBe(true);
  expect(s.knots).toEqual(before.knots);
});

test("the t slider moves the cursor and shows the weights", async ({ page }) => {
  const slider = page.getByRole("slider", { name: "t" });
  await slider.fill("0.25");
  const s = await getState(page);
  expect(close(s.t, 0.25, 1e-9)).toBe(true);
  await expect(applet(page).locator(".weights")).toContainText("H0 = 0.896");
});

test("a valid typed number applies on Enter (not while typing); a bad one is marked and not applied", async ({ page }) => {
  const v0x = page.getByRole("textbox", { name: "v0 x" });
  const before = (await getState(page)).knots[0].v[0];
  await v0x.fill("2.5");
  expect((await getState(page)).knots[0].v[0]).toBe(before);
  await v0x.press("Enter");
  expect((await getState(page)).knots[0].v[0]).toBe(2.5);
  await v0x.fill("abc");
  await v0x.press("Enter");
  await expect(v0x).toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).knots[0].v[0]).toBe(2.5);
  await expect(applet(page).getByRole("region", { name: "Data" }).locator(".field-error")).toContainText("v0 x");
});

test("the URL hash keeps the state across a reload", async ({ page }) => {
  const q0 = await handleCenter(page, "q0");
  await mouseDrag(page, q0, { x: q0.x + 30, y: q0.y + 30 });
  const state = await getState(page);
  await expect(page).toHaveURL(/#/);
  await page.reload();
  await settle(page);
  const again = await getState(page);
  expect(again.knots).toEqual(state.knots);
});

test("a broken link shows an alert and the default curve", async ({ page }) => {
  const watch = watchErrors(page);
  const fresh = await getState(page);
  await page.goto("/#%7B%22version%22%3A2");
  await page.reload();
  await settle(page);
  await expect(page.getByRole("alert").filter({ hasText: "could not be read" })).toBeVisible();
  const s = await getState(page);
  expect(s.knots).toEqual(fresh.knots);
  watch.expectClean();
});

test("a locked handle cannot be moved by typing either", async ({ page }) => {
  await applet(page).evaluate((el) => el.setAttribute("locked", "q0"));
  const before = await getState(page);
  const p0x = page.getByRole("textbox", { name: "p0 x" });
  await p0x.fill("2.5");
  await p0x.press("Enter");
  await expect(p0x).toHaveAttribute("aria-invalid", "true");
  await expect(applet(page).getByRole("region", { name: "Data" }).locator(".field-error")).toContainText("q0 is locked");
  const q0x = page.getByRole("textbox", { name: "q0 x" });
  await q0x.fill("3");
  await q0x.press("Enter");
  expect((await getState(page)).knots).toEqual(before.knots);
  // An unlocked vector can still be typed.
  await page.getByRole("textbox", { name: "v0 x" }).fill("2");
  await page.getByRole("textbox", { name: "v0 x" }).press("Enter");
  expect((await getState(page)).knots[0].v[0]).toBe(2);
});

test("the page is no taller than its content (nothing hidden grows it)", async ({ page }) => {
  const { pageHeight, contentBottom } = await page.evaluate(() => ({
    pageHeight: document.documentElement.scrollHeight,
    contentBottom: Math.max(...[...document.body.children].map((el) => el.getBoundingClientRect().bottom)) + window.scrollY,
  }));
  expect(pageHeight).toBeLessThanOrEqual(Math.ceil(contentBottom) + 40);
});

test("a bad typed number is described by its message", async ({ page }) => {
  const p0x = page.getByRole("textbox", { name: "p0 x" });
  await p0x.fill("1/0");
  await p0x.press("Enter");
  await expect(p0x).toHaveAccessibleDescription(/p0 x: "1\/0" divides by zero/);
  await p0x.fill("1,3");
  await p0x.press("Enter");
  await expect(p0x).toHaveAccessibleDescription(/p0 x: "1,3" is not a number \(expected a number such as 2\.5, −1000\/3 or 1e-3\)\. In use: 0\./);
});

test("where a zero acceleration puts q5 on q3, a press picks up the position q3", async ({ page }) => {
  const s = await getState(page);
  s.knots[1] = { ...s.knots[1], a: [0, 0] };
  expect(await setState(page, s)).toBeNull();
  const q3 = await handleCenter(page, "q3");
  await mouseDrag(page, q3, { x: q3.x + 30, y: q3.y + 20 });
  const after = await getState(page);
  expect(after.knots[1].a).toEqual([0, 0]);
  expect(after.knots[1].p[0]).toBeGreaterThan(s.knots[1].p[0]);
  // q5 can still be stepped out with the keyboard.
  await page.getByRole("button", { name: /^q5:/ }).focus();
  await page.keyboard.press("ArrowUp");
  expect((await getState(page)).knots[1].a[1]).toBeGreaterThan(0);
});

test("mid-drag the readouts follow the handle, also when the pointer holds still", async ({ page }) => {
  const p1x = page.getByRole("textbox", { name: "p1 x" });
  // In view: a readout scrolled out of sight waits for the drag's end (by design).
  await p1x.scrollIntoViewIfNeeded();
  const q3 = await handleCenter(page, "q3");
  await page.mouse.move(q3.x, q3.y);
  await page.mouse.down();
  await page.mouse.move(q3.x + 40, q3.y - 20, { steps: 5 });
  // Still pressed and no longer moving: within a moment the data panel shows where p1 is now.
  const mid = (await getState(page)).knots[1].p[0];
  expect(mid).not.toBe(4);
  await expect.poll(async () => Number(await p1x.inputValue())).toBeCloseTo(mid, 4);
  await page.mouse.up();
});

test("after a drag, the readouts scrolled out of view catch up by themselves", async ({ page }) => {
  const q3 = await handleCenter(page, "q3");
  await mouseDrag(page, q3, { x: q3.x - 50, y: q3.y + 30 });
  const s = await getState(page);
  const length = new QuinticSpline(s.knots).arcLength();
  const readout = applet(page).locator(".formula-panel .arc-length");
  // The power form lies below the fold of the side column at 1280×800: it waited during the
  // drag and is brought up to date after it, with no scrolling or further input.
  expect(await readout.evaluate((el) => el.getBoundingClientRect().top > el.closest(".side")!.getBoundingClientRect().bottom)).toBe(true);
  await expect(readout).toHaveText(`Arc length: ${Number(length.toPrecision(6))}`);
});

test("Fit frames where zero vectors' handles are drawn (exercise 5: q2 and q5 sit off q0 and q3), with its margin", async ({ page }) => {
  const s = await getState(page);
  s.knots = [{ t: 0, p: [1, 0], v: [1, 1], a: [0, 0] }, { t: 1, p: [2, 2], v: [1, -1], a: [0, 0] }];
  expect(await setState(page, s)).toBeNull();
  await applet(page).getByRole("button", { name: "Fit", exact: true }).click();
  const canvas = (await applet(page).locator("canvas.scene").boundingBox())!;
  // The pad (24 px) and the margin: at least 8 % / 1.16 of the inner box's shorter side.
  const room = 24 + (0.08 / 1.16) * (Math.min(canvas.width, canvas.height) - 48) - 1;
  for (const name of ["q0", "q1", "q2", "q3", "q4", "q5"]) {
    const c = await handleCenter(page, name);
    const inside = Math.min(c.x - canvas.x, c.y - canvas.y, canvas.x + canvas.width - c.x, canvas.y + canvas.height - c.y);
    expect(inside, name).toBeGreaterThanOrEqual(room);
  }
});
