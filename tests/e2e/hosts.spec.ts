/**
 * The applet where instructors put it: a 720 px course column, a phone, a slide scaled by a CSS
 * transform, a CSS-zoomed container, nested transforms in a scrolled box, an RTL page, and the
 * lesson page. Heights, page scroll (wheel and touch), reachable toolbar controls, a handle
 * following the pointer on screen, `view` and the page's colour scheme.
 * Screenshots of each host go to $SHOTS (a folder) when it is set.
 */
import { expect, test, type Browser, type Locator, type Page } from "@playwright/test";
import { getState, settle, watchErrors } from "./helpers";
import { serveHtml } from "./fixtures/pages";

const MODULE = '<script type="module" src="/quintic-hermite-applet.js"></script>';
const FILLER = '<p style="height:1600px">More of the lesson below.</p>';
const SNIPPET = '<quintic-hermite-applet basis="0 5" locked="q0 q3"></quintic-hermite-applet>';

/** A course page: `body` inside a 720 px column, with `style` in its head. */
function coursePage(body: string, opts: { style?: string; dir?: string } = {}): string {
  return `<!doctype html><html lang="en" dir="${opts.dir ?? "ltr"}"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>Host</title>${MODULE}<style>body{margin:0;font:16px serif} .col{max-width:720px;margin:0 auto;padding:0 8px} ${opts.style ?? ""}</style></head><body><div class="col"><p>A paragraph before.</p>${body}${FILLER}</div></body></html>`;
}

async function open(page: Page, baseURL: string | undefined, html: string, path = "/host-page.html"): Promise<Locator> {
  await page.goto(await serveHtml(page, baseURL!, path, html));
  const el = page.locator("quintic-hermite-applet").first();
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  return el;
}

async function shot(page: Page, name: string): Promise<void> {
  if (process.env.SHOTS) await page.screenshot({ path: `${process.env.SHOTS}/${name}.png` });
}

/** The on-screen centre of handle `name` (its button over the canvas, through every transform). */
async function handleOnScreen(el: Locator, name: string): Promise<{ x: number; y: number }> {
  const box = (await el.getByRole("button", { name: new RegExp(`^${name}[:,]`) }).boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** A point on the canvas at least 60 px (on screen) from every handle. */
async function emptyCanvasPoint(el: Locator): Promise<{ x: number; y: number }> {
  const c = (await el.locator("canvas.scene").boundingBox())!;
  const handles = await el.getByRole("button", { name: /^q\d[:,]/ }).evaluateAll((bs) => bs.map((b) => b.getBoundingClientRect()).map((r) => [r.x + r.width / 2, r.y + r.height / 2]));
  for (let fy = 0.15; fy < 0.9; fy += 0.1) {
    for (let fx = 0.1; fx < 0.95; fx += 0.1) {
      const p = { x: c.x + c.width * fx, y: c.y + c.height * fy };
      if (handles.every(([hx, hy]) => Math.hypot(hx - p.x, hy - p.y) > 60)) return p;
    }
  }
  throw new Error("no empty point on the canvas");
}

/** Drags q1 by mouse from its centre by (dx, dy) on screen; expects it to end within 1 px of the pointer. */
async function expectDragFollows(page: Page, el: Locator, dx: number, dy: number): Promise<void> {
  const from = await handleOnScreen(el, "q1");
  const to = { x: from.x + dx, y: from.y + dy };
  const before = await getState(page);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const after = await getState(page);
  expect(after.knots[0].v, "the drag moved v0").not.toEqual(before.knots[0].v);
  const at = await handleOnScreen(el, "q1");
  expect(Math.abs(at.x - to.x), `x: handle at ${at.x}, pointer at ${to.x}`).toBeLessThanOrEqual(1);
  expect(Math.abs(at.y - to.y), `y: handle at ${at.y}, pointer at ${to.y}`).toBeLessThanOrEqual(1);
}

test("in a 720 px column the applet is about one screen tall, for every controls value", async ({ page, baseURL }) => {
  const errors = watchErrors(page);
  // Minimal with the cubic basis (its legend row) and in piecewise mode (its tools' toolbar row)
  // too: the lesson's #cubic-applet and #piecewise-applet (lesson-layout.spec checks every one).
  const chain = `knots='[{"t":0,"p":[0,0],"v":[1,2],"a":[0,-2]},{"t":1,"p":[2,1],"v":[2,0],"a":[-1,0]},{"t":2,"p":[4,0],"v":[1,-2],"a":[0,2]}]'`;
  const minimal = `<quintic-hermite-applet id="min" controls="minimal"></quintic-hermite-applet><quintic-hermite-applet id="min-cubic" cubic basis="0 1 4 5" controls="minimal"></quintic-hermite-applet><quintic-hermite-applet id="min-chain" ${chain} controls="minimal"></quintic-hermite-applet>`;
  const el = await open(page, baseURL, coursePage(`${SNIPPET}${minimal}<quintic-hermite-applet id="none" controls="none"></quintic-hermite-applet>`));
  await page.evaluate(() => document.querySelectorAll("quintic-hermite-applet").forEach((a) => (a as unknown as { flush(): number }).flush()));
  const h = async (l: Locator) => (await l.boundingBox())!.height;
  // 1050: the README's promise for full controls (1000 before issues 27 and 28 added the
  // Description and sound section and the explaining views' summaries, 46 px)
  expect(await h(el)).toBeLessThanOrEqual(1050);
  for (const id of ["min", "min-cubic", "min-chain"]) expect(await h(page.locator(`#${id}`)), id).toBeLessThanOrEqual(800);
  expect(await h(page.locator("#none"))).toBeLessThanOrEqual(800);
  // The side column's sections: plots open, the rest closed with names a student can see.
  for (const name of ["Data", "Power form", "Exercises"]) await expect(el.locator("summary", { hasText: name })).toBeVisible();
  await expect(el.getByRole("heading", { name: "Exercises" })).toBeVisible();
  await expect(el.getByRole("slider", { name: "t" })).toBeVisible();
  await shot(page, "column-720");
  errors.expectClean();
});

test("a section's open state is remembered for the applet across a reload", async ({ page, baseURL }) => {
  const html = coursePage('<quintic-hermite-applet id="kept"></quintic-hermite-applet>');
  const el = await open(page, baseURL, html);
  await el.locator("summary", { hasText: "Data" }).click();
  await expect(el.getByRole("textbox", { name: "p0 x" })).toBeVisible();
  await page.reload();
  await expect(page.locator("#kept").getByRole("textbox", { name: "p0 x" })).toBeVisible();
});

test("the wheel over the canvas scrolls the page and hints; Ctrl + wheel zooms; +, − and arrows on the stage zoom and pan", async ({ page, baseURL }) => {
  const el = await open(page, baseURL, coursePage(SNIPPET));
  const view = (await getState(page)).view;
  const p = await emptyCanvasPoint(el);
  await page.mouse.move(p.x, p.y);
  await page.mouse.wheel(0, 300);
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(100);
  await expect(el.getByText(/(Ctrl|⌘) \+ scroll to zoom/)).toBeVisible();
  expect((await getState(page)).view).toEqual(view);
  // Focused, a plain wheel still scrolls the page.
  await el.locator("canvas.scene").click({ position: { x: 5, y: 5 } });
  const y0 = await page.evaluate(() => window.scrollY);
  const q = await emptyCanvasPoint(el);
  await page.mouse.move(q.x, q.y);
  await page.mouse.wheel(0, 200);
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(y0);
  expect((await getState(page)).view).toEqual(view);
  await page.keyboard.down("Control");
  await page.mouse.wheel(0, -200);
  await page.keyboard.up("Control");
  const zoomed = (await getState(page)).view;
  expect(zoomed.xmax - zoomed.xmin).toBeLessThan(view.xmax - view.xmin);
  await el.locator(".stage").focus();
  await page.keyboard.press("-");
  const out = (await getState(page)).view;
  expect(out.xmax - out.xmin).toBeGreaterThan(zoomed.xmax - zoomed.xmin);
  await page.keyboard.press("ArrowRight");
  expect((await getState(page)).view.xmin).toBeGreaterThan(out.xmin);
});

test("no hidden tools: from 320 px up every toolbar control is in view or behind More (mouse, keyboard)", async ({ page, baseURL }) => {
  for (const width of [320, 390, 720, 1000]) {
    await page.setViewportSize({ width, height: 800 });
    const el = await open(page, baseURL, coursePage(SNIPPET), `/tools-${width}.html`);
    const bar = el.getByRole("toolbar", { name: "Applet controls" });
    expect(await bar.evaluate((b) => b.scrollWidth <= b.clientWidth + 1), `no sideways scroll at ${width}`).toBe(true);
    const play = el.getByRole("button", { name: "Play" });
    const more = el.getByRole("button", { name: "More" });
    if (!(await play.isVisible())) {
      await expect(more).toHaveAttribute("aria-haspopup", "true");
      await more.click();
      await expect(more).toHaveAttribute("aria-expanded", "true");
      await page.keyboard.press("Escape");
      await expect(more).toHaveAttribute("aria-expanded", "false");
      await expect(more).toBeFocused();
      await page.keyboard.press("Enter");
      await expect(play).toBeFocused();
    }
    const box = (await el.boundingBox())!;
    for (const control of [play, el.getByRole("checkbox", { name: "Loop", exact: true }), el.getByRole("spinbutton", { name: "Duration (s)" }), el.getByRole("checkbox", { name: "Curvature comb" }), el.getByRole("button", { name: "Draw obstacle" }), el.getByRole("button", { name: "Export", exact: true }), el.getByRole("button", { name: "Fit", exact: true }), el.getByRole("checkbox", { name: "Piecewise" })]) {
      await expect(control).toBeVisible();
      const b = (await control.boundingBox())!;
      expect(b.x >= box.x - 1 && b.x + b.width <= box.x + box.width + 1, `in view at ${width}`).toBe(true);
    }
    if (width === 390) await shot(page, "toolbar-more-390");
  }
});

test("a chain's toolbar on a phone takes at most two rows; More opens the rest (mouse, keyboard, touch), and from 320 px up every control is reachable", async ({ browser, baseURL }) => {
  // six widths, each a fresh page: about 55 s alone on 2 shared cores, so more than the default minute
  test.setTimeout(180_000);
  for (const width of [320, 360, 390, 430, 560, 720]) {
    const context = await browser.newContext({ hasTouch: true, viewport: { width, height: 844 } });
    const page = await context.newPage();
    const el = await open(page, baseURL, coursePage(SNIPPET), `/chain-tools-${width}.html`);
    const more = el.getByRole("button", { name: "More" });
    const piecewise = el.getByRole("checkbox", { name: "Piecewise" });
    if (!(await piecewise.isVisible())) await more.tap();
    await piecewise.check();
    if ((await more.getAttribute("aria-expanded")) === "true") await more.click();
    await expect(el.getByRole("button", { name: "Add segment" })).toBeVisible();
    const rows = await el.getByRole("toolbar").evaluate((bar) => new Set([...bar.querySelectorAll("button, label, select")].filter((c) => (c as HTMLElement).offsetParent !== null && !c.closest(".motion-tools")).map((c) => Math.round(c.getBoundingClientRect().top / 8))).size);
    if (width <= 560) expect(rows, `rows at ${width}`).toBeLessThanOrEqual(2);
    if (width === 390) await shot(page, "chain-toolbar-390");
    const controls = [piecewise, el.getByRole("checkbox", { name: "Basis functions" }), el.getByRole("checkbox", { name: "Motion plots" }), el.getByRole("combobox", { name: "Knot spacing" }), el.getByRole("button", { name: "Add segment" }), el.getByRole("button", { name: "Remove segment" }), el.getByRole("button", { name: "Fit", exact: true }), el.getByRole("button", { name: "Undo" }), el.getByRole("button", { name: "Play" }), el.getByRole("spinbutton", { name: "Duration (s)" }), el.getByRole("button", { name: "Export", exact: true })];
    const box = (await el.boundingBox())!;
    for (const control of controls) {
      if (!(await control.isVisible())) {
        await more.click();
        await expect(more).toHaveAttribute("aria-expanded", "true");
      }
      await expect(control).toBeVisible();
      const b = (await control.boundingBox())!;
      expect(b.x >= box.x - 1 && b.x + b.width <= box.x + box.width + 1, `in view at ${width}`).toBe(true);
      // The focus moving on inside the open menu keeps it open.
      await control.focus();
    }
    if (width <= 560) {
      await expect(more).toHaveAttribute("aria-expanded", "true");
      if (width === 390) await shot(page, "chain-toolbar-390-open");
      await page.keyboard.press("Escape");
      await expect(more).toHaveAttribute("aria-expanded", "false");
      await expect(more).toBeFocused();
      await expect(piecewise).toBeHidden();
      await page.keyboard.press("Enter");
      await expect(el.getByRole("button", { name: "Play" })).toBeFocused();
      await expect(piecewise).toBeVisible();
      await page.keyboard.press("Escape");
      await more.tap();
      await expect(piecewise).toBeVisible();
    }
    await context.close();
  }
});

test("on a phone: one finger on empty canvas scrolls the page, one on a handle moves it, a tap on More opens it", async ({ browser, baseURL }) => {
  const context = await browser.newContext({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const el = await open(page, baseURL, coursePage(SNIPPET));
  await el.scrollIntoViewIfNeeded();
  await settle(page);
  const view = (await getState(page)).view;
  const cdp = await context.newCDPSession(page);
  const swipe = async (from: { x: number; y: number }, dy: number) => {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
    for (let i = 1; i <= 8; i++) await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: from.x, y: from.y + (dy * i) / 8, id: 1 }] });
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  };
  const y0 = await page.evaluate(() => window.scrollY);
  await swipe(await emptyCanvasPoint(el), -150);
  await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(y0 + 50);
  expect((await getState(page)).view).toEqual(view);
  // The swipe may have scrolled q1 off the top: bring it back to mid-screen.
  await el.getByRole("button", { name: /^q1[:,]/ }).evaluate((b) => b.scrollIntoView({ block: "center" }));
  // …once the first swipe's fling has died down.
  let last = NaN;
  await expect.poll(async () => last === (last = await page.evaluate(() => window.scrollY)), { intervals: [300] }).toBe(true);
  const y1 = await page.evaluate(() => window.scrollY);
  const before = await getState(page);
  await swipe(await handleOnScreen(el, "q1"), -40);
  await settle(page);
  expect((await getState(page)).knots[0].v).not.toEqual(before.knots[0].v);
  expect(await page.evaluate(() => window.scrollY)).toBe(y1);
  await el.getByRole("button", { name: "More" }).tap();
  await expect(el.getByRole("button", { name: "Export", exact: true })).toBeVisible();
  await shot(page, "phone-390");
  await context.close();
});

const HOSTS: { name: string; html: string }[] = [
  {
    name: "slide scaled by a CSS transform",
    html: `<div style="width:960px;height:700px;transform:scale(0.62);transform-origin:0 0">${SNIPPET}</div>`,
  },
  { name: "CSS zoom", html: `<div style="zoom:1.5;width:600px">${SNIPPET}</div>` },
  {
    name: "nested transforms in a scrolled box",
    html: `<div style="transform:scale(1.2);transform-origin:0 0;width:560px"><div id="box" style="height:520px;overflow:auto"><div style="height:120px"></div><div style="transform:translate(10px,0) scale(0.75);transform-origin:0 0;width:640px">${SNIPPET}</div><div style="height:600px"></div></div></div>`,
  },
];

for (const host of HOSTS) {
  test(`in a ${host.name}, a dragged handle follows the pointer within a pixel`, async ({ page, baseURL }) => {
    const el = await open(page, baseURL, coursePage(host.html));
    await page.evaluate(() => document.getElementById("box")?.scrollBy(0, 60));
    await settle(page);
    await expectDragFollows(page, el, 37, -23);
    // Crisp: the backing store has at least the on-screen pixels.
    const crisp = await el.locator("canvas.scene").evaluate((c: HTMLCanvasElement) => c.width >= Math.floor(c.getBoundingClientRect().width * devicePixelRatio) - 1);
    expect(crisp).toBe(true);
    await shot(page, `host-${host.name.replace(/\W+/g, "-")}`);
  });
}

test("on an RTL page the axes don't mirror: dragging q1 right increases v0's x", async ({ page, baseURL }) => {
  const el = await open(page, baseURL, coursePage(SNIPPET, { dir: "rtl" }));
  const before = await getState(page);
  await expectDragFollows(page, el, 40, 0);
  expect((await getState(page)).knots[0].v[0]).toBeGreaterThan(before.knots[0].v[0]);
  // The t slider is an axis too: its left end is t = 0.
  // (a reader scrolls the slider into view first: the applet is taller than what's left of the screen)
  await el.getByRole("slider", { name: "t" }).scrollIntoViewIfNeeded();
  const slider = (await el.getByRole("slider", { name: "t" }).boundingBox())!;
  await page.mouse.click(slider.x + slider.width * 0.1, slider.y + slider.height / 2);
  expect((await getState(page)).t).toBeLessThan(0.3);
  await shot(page, "rtl");
});

test("moved in the DOM by a framework, the applet keeps its state and its gestures", async ({ page, baseURL }) => {
  const el = await open(page, baseURL, coursePage(`<div id="a">${SNIPPET}</div><div id="b"></div>`));
  await expectDragFollows(page, el, 30, 20);
  const moved = await getState(page);
  await page.evaluate(() => document.getElementById("b")!.append(document.querySelector("quintic-hermite-applet")!));
  await settle(page);
  expect(await getState(page)).toEqual(moved);
  await expectDragFollows(page, el, -25, 15);
});

test("a view given in the HTML is the view shown", async ({ page, baseURL }) => {
  await open(page, baseURL, coursePage('<quintic-hermite-applet view="-1 6 -2 3"></quintic-hermite-applet>'));
  expect((await getState(page)).view).toEqual({ xmin: -1, xmax: 6, ymin: -2, ymax: 3 });
});

test("the default theme follows the page's colour scheme; theme=auto follows the system", async ({ page, baseURL }) => {
  await page.emulateMedia({ colorScheme: "dark" });
  const bg = (sel: string) => page.locator(sel).first().evaluate((el) => getComputedStyle(el.shadowRoot!.querySelector(".applet")!).backgroundColor);
  const lum = async (sel: string) => (await bg(sel)).match(/\d+/g)!.slice(0, 3).map(Number).reduce((a, b) => a + b, 0);
  // A page that says nothing is a light page; so is one whose CSS says light.
  for (const style of ["", ":root{color-scheme:light}"]) {
    await open(page, baseURL, coursePage(`${SNIPPET}<quintic-hermite-applet id="auto" theme="auto"></quintic-hermite-applet>`, { style }), `/scheme-${style.length}.html`);
    await settle(page, "#auto");
    expect(await lum("quintic-hermite-applet"), `light page (${style || "no color-scheme"})`).toBeGreaterThan(600);
    expect(await lum("#auto"), "theme=auto on a dark system").toBeLessThan(200);
    if (!style) await shot(page, "light-page-dark-os");
  }
  // A dark page, and a page that offers both (its meta tag) on a dark system: dark.
  await open(page, baseURL, coursePage(SNIPPET, { style: ":root{color-scheme:dark}" }), "/scheme-dark.html");
  expect(await lum("quintic-hermite-applet")).toBeLessThan(200);
  await open(page, baseURL, coursePage(SNIPPET).replace("<title>", '<meta name="color-scheme" content="light dark"><title>'), "/scheme-both.html");
  expect(await lum("quintic-hermite-applet")).toBeLessThan(200);
});

async function lessonChecks(page: Page, name: string): Promise<void> {
  const errors = watchErrors(page);
  await page.goto("/lesson.html");
  await expect(page.getByRole("heading", { level: 1 })).toBeVisible();
  expect(await page.getByRole("heading", { level: 2 }).count()).toBeGreaterThanOrEqual(7);
  const applets = page.locator("quintic-hermite-applet");
  const n = await applets.count();
  expect(n).toBeGreaterThanOrEqual(6);
  await expect(page.getByRole("button", { name: "Copy snippet" })).toHaveCount(n);
  // Each snippet, pasted, is the same applet: its attributes (JSON ones too) survive the HTML.
  const mismatches = await page.evaluate(() =>
    [...document.querySelectorAll("figure.applet-figure")].flatMap((fig) => {
      const t = document.createElement("template");
      t.innerHTML = fig.querySelector("textarea")!.value;
      const pasted = t.content.querySelector("quintic-hermite-applet");
      const attrs = (el: Element | null) => JSON.stringify([...(el?.attributes ?? [])].filter((a) => a.name !== "id").map((a) => [a.name, a.value]));
      const real = fig.querySelector("quintic-hermite-applet");
      return attrs(pasted) === attrs(real) ? [] : [real!.id];
    }),
  );
  expect(mismatches).toEqual([]);
  // Far below the fold, the last applet has done no work yet; near the viewport it draws.
  const frames = (l: Locator) => l.evaluate((el) => (el as unknown as { drawStats(): { frames: number } }).drawStats().frames);
  expect(await frames(applets.last())).toBe(0);
  await shot(page, `lesson-${name}`);
  // A test author's flush() starts a waiting applet at once and draws it.
  const waiting = applets.nth(n - 2);
  expect(await frames(waiting)).toBe(0);
  expect(await waiting.evaluate((el) => (el as unknown as { flush(): number }).flush())).toBeGreaterThan(0);
  for (let i = 0; i < n; i++) {
    await applets.nth(i).scrollIntoViewIfNeeded();
    await expect.poll(() => frames(applets.nth(i))).toBeGreaterThan(0);
    const minimal = (await applets.nth(i).getAttribute("controls")) === "minimal";
    expect((await applets.nth(i).boundingBox())!.height).toBeLessThanOrEqual(minimal && page.viewportSize()!.width >= 760 ? 800 : 1000);
  }
  await expect(page.locator("#exercises-applet").getByRole("heading", { name: "Exercises" })).toBeVisible();
  errors.expectClean();
}

for (const [w, hgt] of [[1280, 800], [390, 844]]) {
  for (const scheme of ["light", "dark"] as const) {
    test(`the lesson page at ${w}×${hgt}, ${scheme}: sections, applets, snippets, no errors`, async ({ browser }: { browser: Browser }) => {
      const context = await browser.newContext({ viewport: { width: w, height: hgt }, colorScheme: scheme });
      const page = await context.newPage();
      await lessonChecks(page, `${w}-${scheme}`);
      await context.close();
    });
  }
}
