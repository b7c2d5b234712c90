import { expect, test, type Page } from "@playwright/test";
import { knotsFromHandles } from "../../src/core/index";
import { getState, handleCenter, mouseDrag, openSections, setState, settle, watchErrors } from "./helpers";
import { expectDrawn, pastePage, recordRequests, STRICT_CSP } from "./fixtures/pages";

// An instructor's course page (demo.html): two differently configured applets, loaded from the
// single module quintic-hermite-applet.js.
const SEG = "#segment-applet";
const CHAIN = "#chain-applet";

async function openDemo(page: Page): Promise<void> {
  await page.goto("/demo.html");
  await expect(page.locator(SEG)).toBeVisible();
  await expect(page.locator(CHAIN)).toBeVisible();
  await settle(page, SEG);
  await settle(page, CHAIN);
}

const setAttr = (page: Page, sel: string, name: string, value: string | null) =>
  page.locator(sel).evaluate((el, [n, v]) => (v === null ? el.removeAttribute(n!) : el.setAttribute(n!, v)), [name, value] as const);

test("the demo page loads the element from the single module and both applets draw", async ({ page }) => {
  const watch = watchErrors(page);
  const requests = recordRequests(page);
  await openDemo(page);
  expect(requests.some((u) => u.endsWith("/quintic-hermite-applet.js"))).toBe(true);
  await expectDrawn(page.locator(SEG));
  await expectDrawn(page.locator(CHAIN));
  const seg = await getState(page, SEG);
  const chain = await getState(page, CHAIN);
  expect(seg.mode).toBe("segment");
  expect(seg.basis.quintic).toEqual([true, false, false, false, false, true]);
  expect(chain.mode).toBe("piecewise");
  expect(chain.knots).toHaveLength(3);
  watch.expectClean();
});

test("dragging in one applet leaves the other alone", async ({ page }) => {
  await openDemo(page);
  const seg0 = await getState(page, SEG);
  const chain0 = await getState(page, CHAIN);
  const q1 = await handleCenter(page, "q1", page.locator(SEG));
  await mouseDrag(page, q1, { x: q1.x + 40, y: q1.y + 30 });
  const seg1 = await getState(page, SEG);
  expect(seg1.knots[0].v).not.toEqual(seg0.knots[0].v);
  expect(await getState(page, CHAIN)).toEqual(chain0);

  await page.locator(CHAIN).scrollIntoViewIfNeeded();
  const v1 = await handleCenter(page, "knot 1 velocity", page.locator(CHAIN));
  await mouseDrag(page, v1, { x: v1.x - 30, y: v1.y - 30 });
  expect((await getState(page, CHAIN)).knots[1].v).not.toEqual(chain0.knots[1].v);
  expect(await getState(page, SEG)).toEqual(seg1);
});

test("attributes change the applet live", async ({ page }) => {
  const watch = watchErrors(page);
  await openDemo(page);
  await setAttr(page, SEG, "handles", "0,0 2,1 1,3 5,1 6,3 4,-2");
  let s = await getState(page, SEG);
  const expected = knotsFromHandles([[0, 0], [2, 1], [1, 3], [5, 1], [6, 3], [4, -2]]);
  expect(s.knots.map((k) => [k.p, k.v, k.a])).toEqual(expected.map((k) => [k.p, k.v, k.a]));

  await setAttr(page, SEG, "basis", "1 2");
  expect((await getState(page, SEG)).basis.quintic).toEqual([false, true, true, false, false, false]);
  await setAttr(page, SEG, "basis", "none");
  expect((await getState(page, SEG)).basis.quintic).toEqual([false, false, false, false, false, false]);
  expect((await getState(page, SEG)).basis.visible, 'basis="none" hides the plot').toBe(false);
  await setAttr(page, SEG, "basis", "0 5");
  expect((await getState(page, SEG)).basis.visible).toBe(true);
  await setAttr(page, SEG, "basis", "none");
  await setAttr(page, SEG, "cubic", "");
  expect((await getState(page, SEG)).basis.cubic).toBe(true);
  expect((await getState(page, SEG)).basis.visible, "the cubic basis has a plot to be shown in").toBe(true);
  await setAttr(page, SEG, "cubic", null);
  expect((await getState(page, SEG)).basis.cubic).toBe(false);

  await setAttr(page, SEG, "view", "-1 9 -4 6");
  expect((await getState(page, SEG)).view).toEqual({ xmin: -1, xmax: 9, ymin: -4, ymax: 6 });

  await setAttr(page, SEG, "mode", "piecewise");
  s = await getState(page, SEG);
  expect(s.mode).toBe("piecewise");
  await setAttr(page, SEG, "mode", "segment");
  expect((await getState(page, SEG)).mode).toBe("segment");

  const knots = [
    { t: 0, p: [0, 0], v: [1, 1], a: [0, 0] },
    { t: 1, p: [2, 0], v: [1, -1], a: [0, 0] },
    { t: 3, p: [4, 1], v: [1, 0], a: [0, 1] },
    { t: 4, p: [5, 0], v: [0, -1], a: [0, 0] },
  ];
  await setAttr(page, SEG, "mode", null);
  await setAttr(page, SEG, "knots", JSON.stringify(knots));
  s = await getState(page, SEG);
  expect(s.mode).toBe("piecewise");
  expect(s.knots).toEqual(knots);
  await setAttr(page, SEG, "knots", null);
  s = await getState(page, SEG);
  expect(s.mode).toBe("segment");
  expect(s.knots[1].p).toEqual([5, 1]); // back to the `handles` attribute's curve

  // controls: the toolbar goes away with "none" and comes back.
  const toolbar = page.locator(SEG).getByRole("toolbar");
  await expect(toolbar).toBeVisible();
  await setAttr(page, SEG, "controls", "none");
  await expect(toolbar).toBeHidden();
  await setAttr(page, SEG, "controls", "full");
  await expect(toolbar).toBeVisible();

  // theme: the canvas background turns dark and back.
  const corner = () =>
    page.locator(SEG).evaluate((el) => {
      (el as unknown as { flush(): number }).flush();
      const c = el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
      const d = c.getContext("2d")!.getImageData(1, 1, 1, 1).data;
      return (d[0] + d[1] + d[2]) / 3;
    });
  await setAttr(page, SEG, "theme", "dark");
  await expect.poll(corner).toBeLessThan(80);
  await setAttr(page, SEG, "theme", "light");
  await expect.poll(corner).toBeGreaterThan(180);
  watch.expectClean();
});

const BAD: [name: string, value: string][] = [
  ["handles", "1,2 3,4"],
  ["knots", "[{"],
  ["mode", "diagonal"],
  ["basis", "0 7"],
  ["cubic", "maybe"],
  ["readonly", "sometimes"],
  ["locked", "q9"],
  ["controls", "lots"],
  ["view", "1 0 0 1"],
  ["theme", "purple"],
  ["state", "{}"],
];

test("each bad attribute shows an alert naming it, and the applet keeps working", async ({ page }) => {
  const watch = watchErrors(page);
  await openDemo(page);
  const alert = page.locator(SEG).getByRole("alert");
  await expect(alert).toBeHidden();
  await setAttr(page, SEG, "handles", "0,0 1,1 2,0 3,0 4,1 5,0");
  for (const [name, value] of BAD) {
    const good = await getState(page, SEG);
    await setAttr(page, SEG, name, value);
    await expect(alert, `alert for ${name}="${value}"`).toBeVisible();
    await expect(alert).toContainText(name);
    await expect(alert).toContainText("ignored, nothing changed");
    // the applet stays as it was, not reset to the default
    expect(await getState(page, SEG), `state after ${name}="${value}"`).toEqual(good);
    await setAttr(page, SEG, name, null);
    await expect(alert, `alert cleared after removing ${name}`).toBeHidden();
  }
  // With a bad attribute still present, the applet draws and drags.
  await setAttr(page, SEG, "handles", "nonsense");
  await expect(alert).toContainText("handles");
  await settle(page, SEG);
  await expectDrawn(page.locator(SEG));
  const before = await getState(page, SEG);
  const q4 = await handleCenter(page, "q4", page.locator(SEG));
  await mouseDrag(page, q4, { x: q4.x - 30, y: q4.y + 30 });
  expect((await getState(page, SEG)).knots[1].v).not.toEqual(before.knots[1].v);
  watch.expectClean();
});

test("bad attributes written in the page's HTML show the alert from the start", async ({ page, baseURL }) => {
  const watch = watchErrors(page);
  await pastePage(page, baseURL!, '<script type="module" src="quintic-hermite-applet.js"></script>\n<quintic-hermite-applet handles="0,0 1" theme="sepia"></quintic-hermite-applet>');
  const alert = page.locator("quintic-hermite-applet").getByRole("alert");
  await expect(alert).toContainText("handles");
  await expect(alert).toContainText("theme");
  await settle(page);
  await expectDrawn(page.locator("quintic-hermite-applet"));
  expect((await getState(page)).mode).toBe("segment");
  watch.expectClean();
});

test("getState / setState round-trip on an embedded applet; a bad state is refused", async ({ page }) => {
  await openDemo(page);
  const s = await getState(page, CHAIN);
  const edited = structuredClone(s);
  edited.knots[2].p = [7, -1.25];
  edited.basis.cubic = true;
  expect(await setState(page, edited, CHAIN)).toBeNull();
  expect(await getState(page, CHAIN)).toEqual(edited);
  const message = await setState(page, { ...edited, knots: [] }, CHAIN);
  expect(message).toMatch(/knots/);
  expect(await getState(page, CHAIN)).toEqual(edited);
});

test("removing the state attribute gives the applet its other attributes describe", async ({ page }) => {
  await openDemo(page);
  const before = await getState(page, SEG);
  const written = structuredClone(before);
  written.knots[0].p = [2, -1];
  written.obstacles = [{ xmin: 1, xmax: 2, ymin: 0, ymax: 1 }];
  written.basis.quintic = [true, true, true, true, true, true];
  await setAttr(page, SEG, "state", JSON.stringify(written));
  const shown = await getState(page, SEG);
  expect(shown.knots[0].p).toEqual([2, -1]);
  expect(shown.obstacles).toHaveLength(1);
  await setAttr(page, SEG, "state", null);
  const after = await getState(page, SEG);
  // handles="0,0 1,5 3,-3 4,0 5,5 1,3" and basis="0 5" again; the state's obstacle is gone
  expect(after.knots).toEqual(knotsFromHandles([[0, 0], [1, 5], [3, -3], [4, 0], [5, 5], [1, 3]]));
  expect(after.basis.quintic).toEqual([true, false, false, false, false, true]);
  expect(after.obstacles).toEqual([]);
  expect(after.mode).toBe("segment");
});

test("readonly: no drag, no keyboard move, no typed numbers", async ({ page }) => {
  await openDemo(page);
  const applet = page.locator(SEG);
  await setAttr(page, SEG, "readonly", "");
  await settle(page, SEG);
  const before = await getState(page, SEG);
  const q1 = await handleCenter(page, "q1", applet);
  await mouseDrag(page, q1, { x: q1.x + 50, y: q1.y + 50 });
  expect((await getState(page, SEG)).knots).toEqual(before.knots);

  await applet.getByRole("button", { name: /^q4:/ }).focus();
  await page.keyboard.press("ArrowRight");
  expect((await getState(page, SEG)).knots).toEqual(before.knots);
  await openSections(page);

  const field = applet.getByRole("textbox", { name: "v0 x" });
  await expect(field).not.toBeEditable();
  await field.focus();
  await page.keyboard.type("9");
  await page.keyboard.press("Enter");
  expect((await getState(page, SEG)).knots).toEqual(before.knots);

  await setAttr(page, SEG, "readonly", null);
  await settle(page, SEG);
  const q1b = await handleCenter(page, "q1", applet); // the readonly drag may have panned the view
  await mouseDrag(page, q1b, { x: q1b.x + 50, y: q1b.y + 50 });
  expect((await getState(page, SEG)).knots[0].v).not.toEqual(before.knots[0].v);
});

test("locked handles hold against drags and keys; the others still move", async ({ page }) => {
  await openDemo(page);
  const applet = page.locator(SEG);
  const before = await getState(page, SEG);
  const q0 = await handleCenter(page, "q0", applet);
  await mouseDrag(page, q0, { x: q0.x + 40, y: q0.y - 40 });
  const q3 = await handleCenter(page, "q3", applet);
  await mouseDrag(page, q3, { x: q3.x - 40, y: q3.y + 40 });
  let s = await getState(page, SEG);
  expect(s.knots[0].p).toEqual(before.knots[0].p);
  expect(s.knots[1].p).toEqual(before.knots[1].p);

  await applet.getByRole("button", { name: /^q0:/ }).focus();
  await page.keyboard.press("ArrowUp");
  expect((await getState(page, SEG)).knots[0].p).toEqual(before.knots[0].p);

  const q2 = await handleCenter(page, "q2", applet);
  await mouseDrag(page, q2, { x: q2.x + 30, y: q2.y - 30 });
  s = await getState(page, SEG);
  expect(s.knots[0].a).not.toEqual(before.knots[0].a);
  expect(s.knots[0].p).toEqual(before.knots[0].p);
});

test("no request leaves the page's origin", async ({ page, baseURL }) => {
  const requests = recordRequests(page);
  await openDemo(page);
  const q1 = await handleCenter(page, "q1", page.locator(SEG));
  await mouseDrag(page, q1, { x: q1.x + 20, y: q1.y + 20 });
  await page.goto("/");
  await settle(page);
  const origin = new URL(baseURL!).origin;
  expect(requests.length).toBeGreaterThan(3);
  // data: URLs (index.html's empty icon) never touch the network.
  expect(requests.filter((u) => !u.startsWith(`${origin}/`) && !u.startsWith("data:"))).toEqual([]);
});

for (const path of ["/demo.html", "/index.html"]) {
  test(`${path} works under a strict Content-Security-Policy`, async ({ page, baseURL }) => {
    const watch = watchErrors(page);
    await page.addInitScript(() => {
      const w = window as unknown as { cspViolations: string[] };
      w.cspViolations = [];
      document.addEventListener("securitypolicyviolation", (e) => w.cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    const url = new URL(path, baseURL).href;
    await page.route(url, async (route) => {
      const response = await route.fetch();
      await route.fulfill({ response, headers: { ...response.headers(), "content-security-policy": STRICT_CSP } });
    });
    const response = await page.goto(url);
    expect(response?.headers()["content-security-policy"]).toBe(STRICT_CSP);
    const applets = page.locator("quintic-hermite-applet");
    await expect(applets.first()).toBeVisible();
    for (let i = 0; i < (await applets.count()); i++) await expectDrawn(applets.nth(i));
    // The element's constructable stylesheet applied: the toolbar is laid out as a flex row.
    await expect(applets.first().getByRole("toolbar")).toHaveCSS("display", "flex");
    const q1 = await handleCenter(page, "q1", applets.first());
    await mouseDrag(page, q1, { x: q1.x + 20, y: q1.y + 20 });
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
    watch.expectClean();
  });
}
