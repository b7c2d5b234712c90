import { expect, test, type Page } from "@playwright/test";
import { encodeHash } from "../../src/model/hash";
import type { AppState } from "../../src/model/state";
import { applet, getState, handleCenter, mouseDrag, openSections, setState, settle, watchErrors } from "./helpers";
import { fixture, pastePage, serveHtml } from "./fixtures/pages";

// Sharing from the standalone page: the iframe embed (?embed#state + height message), the
// "Embed" dialog's snippets and "Copy link".

async function editedState(page: Page): Promise<AppState> {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  const q4 = await handleCenter(page, "q4");
  await mouseDrag(page, q4, { x: q4.x - 40, y: q4.y + 25 });
  await applet(page).getByRole("checkbox", { name: "H2" }).uncheck();
  await applet(page).getByRole("checkbox", { name: "Cubic basis" }).check();
  return getState(page);
}

function expectSameCurve(actual: AppState, expected: AppState, tol = 1e-9): void {
  expect(actual.mode).toBe(expected.mode);
  expect(actual.basis.quintic).toEqual(expected.basis.quintic);
  expect(actual.basis.cubic).toBe(expected.basis.cubic);
  expect(actual.knots).toHaveLength(expected.knots.length);
  actual.knots.forEach((k, i) => {
    const e = expected.knots[i];
    expect(k.t).toBe(e.t);
    for (const f of ["p", "v", "a"] as const) {
      for (const axis of [0, 1]) expect(Math.abs(k[f][axis] - e[f][axis]), `knot ${i} ${f}[${axis}]`).toBeLessThanOrEqual(tol);
    }
  });
}

test("a host page embeds index.html?embed#state, gets the height message and the state", async ({ page, baseURL }) => {
  const watch = watchErrors(page);
  const state = await editedState(page);
  const src = `/index.html?embed#${encodeHash(state)}`;
  await page.goto(await serveHtml(page, baseURL!, "/host-fixture.html", fixture("host.html", { SRC: src })));
  await expect.poll(() => page.evaluate(() => (window as unknown as { heights: number[] }).heights.length)).toBeGreaterThan(0);
  const frame = page.frameLocator("#frame");
  await expect(frame.locator("quintic-hermite-applet")).toBeVisible();
  await expect(frame.locator(".page-header")).toBeHidden();
  const inner = page.frames().find((f) => f.url().includes("?embed"))!;
  const framed = await inner.evaluate(() => (document.querySelector("quintic-hermite-applet") as unknown as { getState(): AppState }).getState());
  expect(framed.knots).toEqual(state.knots);
  expect(framed.basis).toEqual(state.basis);

  // The frame is sized to its content: no inner scrolling, the whole applet visible.
  const contentHeight = () => inner.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
  const frameHeight = () => inner.evaluate(() => window.innerHeight); // the frame's viewport
  await expect.poll(async () => Math.abs((await frameHeight()) - (await contentHeight()))).toBeLessThanOrEqual(1);
  const first = await frameHeight();
  expect(first).toBeGreaterThan(300); // grew from its initial 300 px

  // A narrower frame stacks the applet's panels: a new, taller height is reported.
  const count = await page.evaluate(() => (window as unknown as { heights: number[] }).heights.length);
  await page.locator("#frame").evaluate((f) => (f.style.width = "420px"));
  await expect.poll(() => page.evaluate(() => (window as unknown as { heights: number[] }).heights.length)).toBeGreaterThan(count);
  await expect.poll(frameHeight).toBeGreaterThan(first);
  await expect.poll(async () => Math.abs((await frameHeight()) - (await contentHeight()))).toBeLessThanOrEqual(1);
  const messages = await page.evaluate(() => (window as unknown as { heights: number[] }).heights);
  expect(messages.every((h) => Number.isInteger(h) && h > 0)).toBe(true);
  watch.expectClean();
});

test("the Embed dialog opens and closes (Close button, Escape)", async ({ page }) => {
  await page.goto("/");
  const dialog = page.getByRole("dialog", { name: "Embed this applet" });
  await page.getByRole("button", { name: "Embed" }).click();
  await expect(dialog).toBeVisible();
  await expect(dialog.getByRole("textbox", { name: "Iframe snippet" })).toHaveJSProperty("readOnly", true);
  await expect(dialog.getByRole("textbox", { name: "Element snippet" })).toHaveJSProperty("readOnly", true);
  await page.keyboard.press("Escape");
  await expect(dialog).toBeHidden();
  await page.getByRole("button", { name: "Embed" }).click();
  await expect(dialog).toBeVisible();
  await dialog.getByRole("button", { name: "Close" }).click();
  await expect(dialog).toBeHidden();
});

test("the element snippet, pasted into a fresh page, reproduces the segment", async ({ page, context, baseURL }) => {
  await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(baseURL!).origin });
  const state = await editedState(page);
  await page.getByRole("button", { name: "Embed" }).click();
  const dialog = page.getByRole("dialog", { name: "Embed this applet" });
  const snippet = await dialog.getByRole("textbox", { name: "Element snippet" }).inputValue();
  expect(snippet).toContain('<script type="module" src="quintic-hermite-applet.js"></script>');
  expect(snippet).toMatch(/<quintic-hermite-applet handles="[^"]+" basis="0 1 3 4 5" cubic><\/quintic-hermite-applet>/);
  await dialog.getByRole("button", { name: "Copy element snippet" }).click();
  await expect(dialog.getByRole("status")).toHaveText("Element snippet copied to the clipboard.");
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(snippet);

  const watch = watchErrors(page);
  await pastePage(page, baseURL!, snippet);
  await settle(page);
  expectSameCurve(await getState(page), state);
  watch.expectClean();
});

test("in piecewise mode the element snippet uses knots, and reproduces the chain exactly", async ({ page, baseURL }) => {
  await page.goto("/");
  await settle(page);
  await applet(page).getByRole("checkbox", { name: "Piecewise" }).check();
  await applet(page).getByRole("button", { name: "Add segment" }).click();
  const state = await getState(page);
  expect(state.knots.length).toBe(3);
  await page.getByRole("button", { name: "Embed" }).click();
  const snippet = await page.getByRole("textbox", { name: "Element snippet" }).inputValue();
  expect(snippet).toContain(" knots='[");
  expect(snippet).not.toContain("handles=");
  await pastePage(page, baseURL!, snippet);
  await settle(page);
  expectSameCurve(await getState(page), state, 0);
});

test("the iframe snippet, pasted into a fresh page, shows the same state", async ({ page, baseURL }) => {
  const state = await editedState(page);
  await page.getByRole("button", { name: "Embed" }).click();
  const snippet = await page.getByRole("textbox", { name: "Iframe snippet" }).inputValue();
  expect(snippet).toMatch(/^<iframe id="qh-frame" src="[^"]+\?embed#[^"]+" title="Quintic Hermite applet"/);
  await pastePage(page, baseURL!, snippet);
  await expect(page.frameLocator("iframe").locator("quintic-hermite-applet")).toBeVisible();
  const inner = page.frames().find((f) => f.url().includes("?embed"))!;
  const framed = await inner.evaluate(() => (document.querySelector("quintic-hermite-applet") as unknown as { getState(): AppState }).getState());
  expect(framed.knots).toEqual(state.knots);
  expect(framed.basis).toEqual(state.basis);
});

test("Copy link copies a URL that reopens the state", async ({ page, context, baseURL }) => {
  await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(baseURL!).origin });
  const state = await editedState(page);
  await page.getByRole("button", { name: "Copy link" }).click();
  await expect(page.getByRole("status").filter({ hasText: "Link" })).toHaveText("Link copied to the clipboard.");
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link.startsWith(`${new URL(baseURL!).origin}/`)).toBe(true);
  const fresh = await context.newPage();
  await fresh.goto(link);
  await settle(fresh);
  const reopened = await getState(fresh);
  expect(reopened.knots).toEqual(state.knots);
  expect(reopened.basis).toEqual(state.basis);
});

test("without a clipboard, Copy link selects the link and says so", async ({ page }) => {
  await page.addInitScript(() => Object.defineProperty(navigator, "clipboard", { value: undefined }));
  const state = await editedState(page);
  await page.getByRole("button", { name: "Copy link" }).click();
  await expect(page.getByRole("status").filter({ hasText: "Link" })).toContainText("Link selected: press");
  const field = page.getByRole("textbox", { name: "Link to this applet" });
  await expect(field).toBeVisible();
  await expect(field).toBeFocused();
  const { value, start, end } = await field.evaluate((el: HTMLInputElement) => ({ value: el.value, start: el.selectionStart, end: el.selectionEnd }));
  expect([start, end]).toEqual([0, value.length]);
  expect(value.endsWith(`#${encodeHash(state)}`)).toBe(true);
});

test("a student's figure 7 with an obstacle, [2, 4] and a zoomed view: the element snippet gives it all back", async ({ page, baseURL }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
  const a = applet(page);
  await a.getByRole("combobox", { name: "Preset" }).selectOption("figure-7");
  for (const [name, value] of [["interval t1", "4"], ["interval t0", "2"]]) {
    const f = a.getByRole("textbox", { name, exact: true });
    await f.fill(value);
    await f.press("Enter");
  }
  // Draw an obstacle with the mouse, then zoom in with Ctrl + wheel.
  await a.getByRole("button", { name: "Draw obstacle" }).click();
  const box = (await a.locator("canvas.scene").boundingBox())!;
  await mouseDrag(page, { x: box.x + 40, y: box.y + 40 }, { x: box.x + 110, y: box.y + 90 });
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.keyboard.down("Control");
  await page.mouse.wheel(0, -200);
  await page.keyboard.up("Control");
  await settle(page);
  const state = await getState(page);
  expect(state.figure7).not.toBeNull();
  expect(state.obstacles).toHaveLength(1);
  expect(state.interval).toEqual([2, 4]);

  await page.getByRole("button", { name: "Embed" }).click();
  const dialog = page.getByRole("dialog", { name: "Embed this applet" });
  await expect(dialog).toContainText("The element snippet holds the whole state, this view included.");
  const snippet = await dialog.getByRole("textbox", { name: "Element snippet" }).inputValue();
  const watch = watchErrors(page);
  await pastePage(page, baseURL!, snippet);
  await settle(page);
  expect(await getState(page)).toEqual(state);
  watch.expectClean();
});

test("limits and handle sums past ±1e9 (each value valid): the element snippet still loads, exactly", async ({ page, baseURL }) => {
  await page.goto("/");
  await settle(page);
  const s = await getState(page);
  s.knots[0] = { ...s.knots[0], p: [9e8, -9e8], v: [6e8, -6e8] };
  s.limits = { speed: 2.5, acceleration: 40 };
  s.view = { xmin: -1e9, xmax: 2e9, ymin: -2e9, ymax: 1e9 };
  expect(await setState(page, s)).toBeNull();
  const state = await getState(page);
  await page.getByRole("button", { name: "Embed" }).click();
  const snippet = await page.getByRole("textbox", { name: "Element snippet" }).inputValue();
  expect(snippet).not.toContain("handles=");
  const watch = watchErrors(page);
  await pastePage(page, baseURL!, snippet);
  await settle(page);
  await expect(applet(page).locator(".alert, [role=alert]").filter({ hasText: "Attribute" })).toHaveCount(0);
  expect(await getState(page)).toEqual(state);
  watch.expectClean();
});
