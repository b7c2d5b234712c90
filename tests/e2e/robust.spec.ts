/**
 * "Robust against anything a link, a page or a hand can send" — in the browser:
 * garbage into setState, extreme but valid data, nothing lost across reloads and bad links,
 * stray postMessages, and no network traffic of the applet's own.
 */
import { expect, test, type Page } from "@playwright/test";
import { parseState } from "../../src/model/parse-state";
import type { AppState } from "../../src/model/state";
import { applet, getState, handleCenter, mouseDrag, setState, settle, watchErrors, openSections } from "./helpers";

const ORIGIN = `http://127.0.0.1:${process.env.E2E_PORT || 4179}`;

/** Every number reachable from `value` is finite; returns the paths of those that are not. */
function nonFinite(value: unknown, path = "state"): string[] {
  if (typeof value === "number") return Number.isFinite(value) ? [] : [`${path} = ${value}`];
  if (typeof value !== "object" || value === null) return [];
  return Object.entries(value).flatMap(([k, v]) => nonFinite(v, `${path}.${k}`));
}

/** The state is valid by the applet's own parser and finite all through. */
function expectValid(state: AppState, context: string): void {
  expect(nonFinite(state), `${context}: non-finite numbers`).toEqual([]);
  const r = parseState(JSON.parse(JSON.stringify(state)));
  expect(r.ok ? "" : r.error, `${context}: getState() must parse`).toBe("");
}

/** All handle positions (p, p + v, p + a of every knot). */
function handlePoints(state: AppState): [number, number][] {
  return state.knots.flatMap((k) => [
    [k.p[0], k.p[1]],
    [k.p[0] + k.v[0], k.p[1] + k.v[1]],
    [k.p[0] + k.a[0], k.p[1] + k.a[1]],
  ] as [number, number][]);
}

/** The handle buttons' accessible names (shadow DOM). */
async function handleNames(page: Page): Promise<string[]> {
  return applet(page).evaluate((el) =>
    [...(el.shadowRoot?.querySelectorAll("button.handle") ?? [])].map((b) => b.getAttribute("aria-label") ?? ""),
  );
}

/** How many canvas pixels differ from the background (the top-left pixel is background). */
async function drawnPixels(page: Page): Promise<{ total: number; drawn: number }> {
  return applet(page).evaluate((el) => {
    const canvas = el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
    const ctx = canvas.getContext("2d")!;
    const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    const [r0, g0, b0] = [data[0], data[1], data[2]];
    let drawn = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 24) drawn++;
    }
    return { total: data.length / 4, drawn };
  });
}

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  await openSections(page);
});

// ——— setState with garbage ———

/** Bad values; `build` names one made inside the page (too big or deep to send over the wire). */
const GARBAGE: { name: string; value?: unknown; build?: "huge" | "deep" | "sparse" | "cyclic" | "getter" | "symbol" }[] = (() => {
  const k = (t: number, p: unknown = [0, 0], v: unknown = [1, 0], a: unknown = [0, 0]) => ({ t, p, v, a });
  const seg = (knots: unknown[], extra: Record<string, unknown> = {}) => ({ version: 1, mode: "segment", knots, ...extra });
  const chain = (knots: unknown[], extra: Record<string, unknown> = {}) => ({ version: 1, mode: "piecewise", knots, ...extra });
  return [
    { name: "null", value: null },
    { name: "undefined", value: undefined },
    { name: "a string", value: "hello" },
    { name: "a JSON string of a valid state", value: JSON.stringify(seg([k(0), k(1, [1, 0])])) },
    { name: "a number", value: 42 },
    { name: "an array", value: [k(0), k(1)] },
    { name: "empty object", value: {} },
    { name: "version 2", value: { ...seg([k(0), k(1, [1, 0])]), version: 2 } },
    { name: "version '1'", value: { ...seg([k(0), k(1, [1, 0])]), version: "1" } },
    { name: "NaN inside a knot", value: seg([k(0, [NaN, 0]), k(1, [1, 0])]) },
    { name: "Infinity in a vector", value: seg([k(0), k(1, [1, 0], [Infinity, 0])]) },
    { name: "-Infinity time", value: chain([k(-Infinity), k(1)]) },
    { name: "1e308 coordinates", value: seg([k(0, [1e308, 1e308]), k(1, [1, 0])]) },
    { name: "unsorted t", value: chain([k(0), k(2, [1, 0]), k(1, [2, 0])]) },
    { name: "duplicate t", value: chain([k(0), k(1, [1, 0]), k(1, [2, 0])]) },
    { name: "one knot", value: chain([k(0)]) },
    { name: "segment with t = 5", value: seg([k(0), k(5, [1, 0])]) },
    { name: "string coordinates", value: seg([k(0, ["0", "0"]), k(1, [1, 0])]) },
    { name: "bad mode", value: { ...seg([k(0), k(1, [1, 0])]), mode: "spline" } },
    { name: "view flat", value: seg([k(0), k(1, [1, 0])], { view: { xmin: 0, xmax: 0, ymin: 0, ymax: 1 } }) },
    { name: "basis.quintic of 5", value: seg([k(0), k(1, [1, 0])], { basis: { quintic: [true, true, true, true, true] } }) },
    { name: "1e5 knots", build: "huge" },
    { name: "2^31-long sparse knots", build: "sparse" },
    { name: "1e4-deep nested p", build: "deep" },
    { name: "a cyclic object", build: "cyclic" },
    { name: "a throwing getter", build: "getter" },
    { name: "a Symbol", build: "symbol" },
  ];
})();

test("setState with garbage throws an Error naming the field and changes nothing", async ({ page }) => {
  const watch = watchErrors(page);
  // Start from a non-default state so "unchanged" means something.
  expect(await setState(page, { version: 1, mode: "piecewise", knots: [{ t: 0, p: [0, 0], v: [1, 1], a: [0, 0] }, { t: 1, p: [2, 0], v: [1, -1], a: [0, 1] }, { t: 3, p: [4, 1], v: [0, 1], a: [1, 0] }] })).toBeNull();
  await settle(page);
  const before = await getState(page);
  const canUndoBefore = await applet(page).evaluate((el) => !(el.shadowRoot!.querySelector("button.tool[title^='Undo']") as HTMLButtonElement).disabled);
  for (const g of GARBAGE) {
    const outcome = await applet(page).evaluate((el, { value, build }) => {
      let input: unknown = value;
      const k = (t: number) => ({ t, p: [t, 0], v: [1, 0], a: [0, 0] });
      if (build === "huge") input = { version: 1, mode: "piecewise", knots: Array.from({ length: 100_000 }, (_, i) => k(i)) };
      if (build === "sparse") {
        const knots: unknown[] = [];
        knots.length = 2 ** 31;
        input = { version: 1, mode: "piecewise", knots };
      }
      if (build === "deep") {
        let deep: unknown = [0, 0];
        for (let i = 0; i < 10_000; i++) deep = [deep];
        input = { version: 1, mode: "segment", knots: [{ t: 0, p: deep, v: [0, 0], a: [0, 0] }, k(1)] };
      }
      if (build === "cyclic") {
        const o: Record<string, unknown> = { version: 1, mode: "segment" };
        o.knots = [o, o];
        input = o;
      }
      if (build === "getter") input = { version: 1, mode: "segment", get knots() { throw new Error("boom"); } };
      if (build === "symbol") input = Symbol("state");
      try {
        (el as unknown as { setState(s: unknown): void }).setState(input);
        return { threw: false, isError: false, message: "" };
      } catch (e) {
        return { threw: true, isError: e instanceof Error, message: String((e as Error)?.message ?? e) };
      }
    }, { value: g.value, build: g.build });
    expect(outcome.threw, `${g.name}: setState must throw`).toBe(true);
    expect(outcome.isError, `${g.name}: an Error`).toBe(true);
    expect(outcome.message, `${g.name}: message names the field`).toMatch(/^setState: (state|version|mode|knots|chain|basis|view|t|motion|play|comb|figure7|sixPoints|interval|limits|obstacles)\b[^:]*: ./);
    expect(await getState(page), `${g.name}: state unchanged`).toEqual(before);
  }
  await settle(page);
  expect(await getState(page)).toEqual(before);
  // A refused setState is no edit: the undo button is as it was.
  const canUndoAfter = await applet(page).evaluate((el) => !(el.shadowRoot!.querySelector("button.tool[title^='Undo']") as HTMLButtonElement).disabled);
  expect(canUndoAfter).toBe(canUndoBefore);
  await expect(applet(page).locator(".applet > .alert")).toBeHidden();
  watch.expectClean();
});

// ——— extreme but valid data ———

const k = (t: number, p: [number, number], v: [number, number], a: [number, number]) => ({ t, p, v, a });
const EXTREME: { name: string; state: Record<string, unknown> }[] = [
  { name: "all six handles coincide", state: { version: 1, mode: "segment", knots: [k(0, [1, 1], [0, 0], [0, 0]), k(1, [1, 1], [0, 0], [0, 0])] } },
  { name: "zero vectors", state: { version: 1, mode: "segment", knots: [k(0, [0, 0], [0, 0], [0, 0]), k(1, [3, 2], [0, 0], [0, 0])] } },
  { name: "vectors 1e6 times longer than the curve", state: { version: 1, mode: "segment", knots: [k(0, [0, 0], [1e6, 0], [0, -1e6]), k(1, [1, 0], [0, 1e6], [1e6, 1e6])] } },
  { name: "knots 1e-6 apart in time", state: { version: 1, mode: "piecewise", knots: [k(0, [0, 0], [1, 0], [0, 0]), k(1e-6, [1, 1], [1, 0], [0, 0]), k(2e-6, [2, 0], [1, 0], [0, 0])] } },
  { name: "a cusp (v1 = 0, the curve folds back)", state: { version: 1, mode: "segment", knots: [k(0, [0, 0], [6, 0], [0, 0]), k(1, [1, 0], [0, 0], [30, 0])] } },
  { name: "at the coordinate limit", state: { version: 1, mode: "segment", knots: [k(0, [-1e9, -1e9], [1e9, 1e9], [-1e9, 1e9]), k(1, [1e9, 1e9], [-1e9, -1e9], [1e9, -1e9])] } },
  { name: "tiny curve (1e-7 across)", state: { version: 1, mode: "segment", knots: [k(0, [0, 0], [1e-7, 0], [0, 0]), k(1, [1e-7, 1e-7], [0, 1e-7], [0, 0])] } },
  { name: "far from the origin", state: { version: 1, mode: "segment", knots: [k(0, [5e8, 5e8], [1, 0], [0, 1]), k(1, [5e8 + 1, 5e8], [1, 0], [0, -1])] } },
  { name: "a 200-knot chain", state: { version: 1, mode: "piecewise", knots: Array.from({ length: 200 }, (_, i) => k(i, [i, Math.sin(i)], [1, Math.cos(i)], [0, -Math.sin(i)])) } },
  { name: "uneven times (1e-6 next to 1e6)", state: { version: 1, mode: "piecewise", knots: [k(0, [0, 0], [1, 0], [0, 0]), k(1e-6, [1, 0], [1, 1], [0, 0]), k(1e6, [2, 0], [1, 0], [0, 1])] } },
];

test("extreme but valid data draws, stays finite, and Fit frames every handle", async ({ page }) => {
  test.setTimeout(120_000);
  const watch = watchErrors(page);
  for (const { name, state } of EXTREME) {
    expect(await setState(page, state), `${name}: accepted`).toBeNull();
    await settle(page);
    const s = await getState(page);
    expectValid(s, name);
    const names = await handleNames(page);
    expect(names.length, `${name}: one button per handle`).toBe(3 * s.knots.length);
    for (const n of names) expect(n, `${name}: handle name`).not.toMatch(/NaN|Infinity|undefined/);
    expect((await drawnPixels(page)).drawn, `${name}: the canvas drew something`).toBeGreaterThan(50);

    await page.getByRole("button", { name: "Fit", exact: true }).click();
    await settle(page);
    const fitted = await getState(page);
    expectValid(fitted, `${name} after Fit`);
    const v = fitted.view;
    expect(v.xmax - v.xmin, `${name}: view width`).toBeGreaterThan(0);
    expect(v.ymax - v.ymin, `${name}: view height`).toBeGreaterThan(0);
    expect(Number.isFinite(v.xmax - v.xmin) && Number.isFinite(v.ymax - v.ymin), `${name}: finite spans`).toBe(true);
    for (const [x, y] of handlePoints(fitted)) {
      const inside = x >= v.xmin && x <= v.xmax && y >= v.ymin && y <= v.ymax;
      expect(inside, `${name}: handle (${x}, ${y}) inside the fitted view ${JSON.stringify(v)}`).toBe(true);
    }
    // Fit moved only the view.
    expect(fitted.knots, `${name}: Fit keeps the knots`).toEqual(s.knots);
    expect((await drawnPixels(page)).drawn, `${name}: drawn after Fit`).toBeGreaterThan(50);
    for (const n of await handleNames(page)) expect(n, `${name}: handle name after Fit`).not.toMatch(/NaN|Infinity|undefined/);
    // The readouts (side panels) show no NaN either.
    const text = await applet(page).evaluate((el) => el.shadowRoot!.textContent ?? "");
    expect(text, `${name}: panel text`).not.toMatch(/NaN/);
  }
  watch.expectClean();
});

test("a chain at the knot limit (1000 knots) draws, lists a window of knots, and takes a keyboard edit", async ({ page }) => {
  test.setTimeout(60_000);
  const watch = watchErrors(page);
  const knots = Array.from({ length: 1000 }, (_, i) => k(i, [i, Math.sin(i)], [1, Math.cos(i)], [0, -Math.sin(i)]));
  const frames = await applet(page).evaluate((el, knots) => {
    const a = el as unknown as { setState(s: unknown): void; flush(): number; fit(): void };
    a.setState({ version: 1, mode: "piecewise", knots });
    const first = a.flush();
    a.fit();
    return { first, next: a.flush() };
  }, knots);
  expect(frames.next).toBeGreaterThan(frames.first);
  // The data panel lists a window of knots, not all 1000 (8000 inputs would make typing crawl).
  const inputs = await applet(page).locator(".panel.data input").count();
  expect(inputs).toBeGreaterThan(0);
  expect(inputs).toBeLessThanOrEqual(12 * 7);
  await expect(applet(page).locator(".panel.data")).toContainText("of 1000");
  const before = await getState(page);
  await applet(page).getByRole("button", { name: /^knot 500 velocity,/ }).focus();
  await page.keyboard.press("ArrowUp");
  const after = await getState(page);
  expect(after.knots[500].v[1]).toBeGreaterThan(before.knots[500].v[1]);
  expectValid(after, "1000 knots");
  watch.expectClean();
});

// ——— nothing lost ———

/** Drags q0 by (dx, dy) px and waits for the change to land. */
async function dragQ0(page: Page, dx: number, dy: number): Promise<AppState> {
  const from = await handleCenter(page, "q0");
  await mouseDrag(page, from, { x: from.x + dx, y: from.y + dy });
  await settle(page);
  return getState(page);
}

test.describe("nothing lost", () => {
  test("the work survives a reload", async ({ page }) => {
    const watch = watchErrors(page);
    const before = await getState(page);
    const edited = await dragQ0(page, 50, -30);
    expect(edited.knots).not.toEqual(before.knots);
    await page.reload();
    await settle(page);
    expect((await getState(page)).knots).toEqual(edited.knots);
    watch.expectClean();
  });

  test("without the hash, the last work comes back (saved in the browser)", async ({ page }) => {
    const watch = watchErrors(page);
    const edited = await dragQ0(page, 40, 40);
    await page.getByRole("checkbox", { name: "Piecewise" }).check();
    await page.getByRole("button", { name: "Add segment" }).click();
    await settle(page);
    const work = await getState(page);
    expect(work.mode).toBe("piecewise");
    expect(work.knots.length).toBe(3);
    expect(work.knots[0]).toEqual(edited.knots[0]);
    await page.goto("about:blank");
    await page.goto("/");
    await settle(page);
    const back = await getState(page);
    expect(back.mode, "mode restored without a hash").toBe(work.mode);
    expect(back.knots, "knots restored without a hash").toEqual(work.knots);
    watch.expectClean();
  });

  test("a bad link shows the alert and does not overwrite the saved work", async ({ page }) => {
    const watch = watchErrors(page);
    const work = await dragQ0(page, -40, 30);
    await page.goto("about:blank");
    await page.goto("/#garbage");
    await settle(page);
    const alert = page.locator("#page-error");
    await expect(alert).toBeVisible();
    await expect(alert).toContainText(/could not be read/i);
    await page.goto("about:blank");
    await page.goto("/");
    await settle(page);
    await expect(page.locator("#page-error")).toBeHidden();
    expect((await getState(page)).knots, "the saved work is still there after a bad link").toEqual(work.knots);
    watch.expectClean();
  });

  test("a link with a valid but different state wins over the saved work, and a bad hash after it changes nothing", async ({ page }) => {
    const watch = watchErrors(page);
    await dragQ0(page, 30, 30);
    const shared = { version: 1, mode: "segment", knots: [k(0, [0, 0], [1, 1], [0, 0]), k(1, [2, 0], [1, -1], [0, 0])] };
    await page.goto("about:blank");
    await page.goto(`/#${encodeURIComponent(JSON.stringify(shared))}`);
    await settle(page);
    expect((await getState(page)).knots).toEqual(shared.knots);
    // A hash change to garbage on the open page: alert, state kept.
    await page.evaluate(() => { location.hash = "#%E0%A4%A"; });
    await expect(page.locator("#page-error")).toBeVisible();
    expect((await getState(page)).knots).toEqual(shared.knots);
    watch.expectClean();
  });
});

// ——— postMessage ———

test("stray postMessages (any origin, any shape) are ignored", async ({ page }) => {
  const watch = watchErrors(page);
  expect(await setState(page, { version: 1, mode: "segment", knots: [k(0, [0, 0], [1, 2], [0, 1]), k(1, [3, 0], [1, -2], [1, 0])] })).toBeNull();
  await settle(page);
  const before = await getState(page);
  const url = page.url();
  const messages: unknown[] = [
    null, undefined, "", "garbage", 42, NaN, [], {}, { type: "quintic-hermite-applet:height", height: 1e308 },
    { type: "quintic-hermite-applet:height", height: NaN }, { type: "quintic-hermite-applet:setState", state: null },
    { type: "quintic-hermite-applet:setState", state: { version: 1, mode: "segment", knots: [] } },
    { type: "setState", state: before }, { type: "state", detail: { ...before, knots: [] } },
    { state: { ...before, knots: [k(0, [9, 9], [0, 0], [0, 0]), k(1, [9, 9], [0, 0], [0, 0])] } },
    { type: "__proto__", __proto__: { polluted: true } }, { hash: "#garbage" }, { type: "navigate", url: "javascript:alert(1)" },
  ];
  // From the page itself (same origin) …
  await page.evaluate((ms) => { for (const m of ms) window.postMessage(m, "*"); }, messages);
  // … and from a sandboxed frame (opaque origin "null").
  await page.evaluate(() => {
    const f = document.createElement("iframe");
    f.setAttribute("sandbox", "allow-scripts");
    f.srcdoc = `<script>
      const s = { version: 1, mode: "segment", knots: [{ t: 0, p: [5, 5], v: [0, 0], a: [0, 0] }, { t: 1, p: [6, 6], v: [0, 0], a: [0, 0] }] };
      for (const m of [s, { type: "quintic-hermite-applet:setState", state: s }, { type: "setState", state: s }, JSON.stringify(s), "x".repeat(1e6)]) parent.postMessage(m, "*");
    <\/script>`;
    document.body.append(f);
  });
  await page.waitForTimeout(300);
  await settle(page);
  expect(await getState(page)).toEqual(before);
  expect(page.url()).toBe(url);
  expect(await page.evaluate(() => ({}) as Record<string, unknown>).then((o) => o.polluted)).toBeUndefined();
  await expect(page.locator("#page-error")).toBeHidden();
  watch.expectClean();
});

test("framed (?embed), the page posts its parent nothing but its height", async ({ page }) => {
  const watch = watchErrors(page);
  // Messages are collected until the frame's applet has drawn and posted at least once (no fixed
  // time window: a loaded machine may take seconds to start the frame).
  await page.evaluate(() => {
    const seen: unknown[] = [];
    (window as unknown as { seen: unknown[] }).seen = seen;
    window.addEventListener("message", (ev) => {
      if (ev.source !== window) seen.push(ev.data);
    });
    const f = document.createElement("iframe");
    f.id = "framed";
    f.src = "/?embed";
    f.style.width = "800px";
    f.style.height = "600px";
    document.body.append(f);
  });
  const framed = page.frameLocator("#framed").locator("quintic-hermite-applet");
  await expect(framed).toBeVisible();
  await framed.evaluate((el) => (el as unknown as { flush(): number }).flush());
  const seen = () => page.evaluate(() => (window as unknown as { seen: unknown[] }).seen);
  await expect.poll(async () => (await seen()).length, { timeout: 30_000 }).toBeGreaterThan(0);
  const got = await seen();
  expect(got.length).toBeGreaterThan(0);
  for (const m of got) {
    expect(m).toEqual({ type: "quintic-hermite-applet:height", height: expect.any(Number) });
    const h = (m as { height: number }).height;
    expect(Number.isFinite(h) && h > 0 && h < 1e5).toBe(true);
  }
  watch.expectClean();
});

// ——— no network of its own ———

test("the applet makes no network request of its own (standalone page)", async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const watch = watchErrors(page);
  const requests: string[] = [];
  page.on("request", (r) => requests.push(r.url()));
  await page.goto("/");
  await page.waitForLoadState("networkidle");
  await settle(page);
  const atLoad = requests.length;
  for (const u of requests) expect(u.startsWith(`${ORIGIN}/`) || u.startsWith("data:"), `request at load: ${u}`).toBe(true);

  // A session of interactions: drags, keys, toggles, piecewise tools, share bar, embed dialog.
  const q1 = await handleCenter(page, "q1");
  await mouseDrag(page, q1, { x: q1.x + 30, y: q1.y + 20 });
  await page.getByRole("button", { name: /^q2:/ }).focus();
  await page.keyboard.press("ArrowLeft");
  await page.keyboard.press("Shift+ArrowUp");
  await page.keyboard.press("Control+z");
  await page.getByRole("checkbox", { name: "Cubic basis" }).check();
  await page.getByRole("checkbox", { name: "Piecewise" }).check();
  await page.getByRole("button", { name: "Add segment" }).click();
  await page.getByRole("checkbox", { name: "Motion plots" }).check();
  const canvas = applet(page).locator("canvas.scene");
  const box = (await canvas.boundingBox())!;
  await page.mouse.dblclick(box.x + box.width * 0.9, box.y + box.height * 0.15);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -240);
  await page.getByRole("button", { name: "Fit", exact: true }).click();
  await page.getByRole("button", { name: "Copy link" }).click();
  await page.getByRole("button", { name: "Embed" }).click();
  await page.getByRole("button", { name: "Copy iframe snippet" }).click().catch(() => undefined);
  await page.keyboard.press("Escape");
  await page.reload();
  await page.waitForLoadState("networkidle");
  await settle(page);
  for (const u of requests) expect(u.startsWith(`${ORIGIN}/`) || u.startsWith("data:"), `request: ${u}`).toBe(true);
  // After the first load, only the reload's own documents/assets (same URLs as at load).
  const firstLoad = new Set(requests.slice(0, atLoad).map((u) => u.split("#")[0]));
  const later = requests.slice(atLoad).filter((u) => !firstLoad.has(u.split("#")[0]));
  expect(later, "requests after load that the first load did not make").toEqual([]);
  watch.expectClean();
  await context.close();
});

test("the demo page (if built) makes no request beyond its own files", async ({ browser }) => {
  const context = await browser.newContext();
  const page = await context.newPage();
  const probe = await page.request.get("/demo.html");
  // The demo page is optional; without it there is nothing to check (the test still passes).
  if (!probe.ok()) {
    test.info().annotations.push({ type: "note", description: "no /demo.html in this build" });
    await context.close();
    return;
  }
  const watch = watchErrors(page);
  const requests: string[] = [];
  page.on("request", (r) => requests.push(r.url()));
  await page.goto("/demo.html");
  await page.waitForLoadState("networkidle");
  const atLoad = requests.length;
  const first = page.locator("quintic-hermite-applet").first();
  await expect(first).toBeVisible();
  const q4 = await handleCenter(page, "q4", first);
  await mouseDrag(page, q4, { x: q4.x + 20, y: q4.y + 20 });
  await page.keyboard.press("ArrowUp");
  await page.waitForTimeout(200);
  for (const u of requests) expect(u.startsWith(`${ORIGIN}/`) || u.startsWith("data:"), `request: ${u}`).toBe(true);
  // The browser fetches the page's own icon (public/favicon.svg) when it likes, often late.
  expect(requests.slice(atLoad).filter((u) => u !== `${ORIGIN}/favicon.svg`), "no request after load").toEqual([]);
  watch.expectClean();
  await context.close();
});

// ——— a hand in the middle of a gesture ———

test("removing the knot being dragged (Delete, or setState to fewer knots) mid-drag is no error", async ({ page }) => {
  const watch = watchErrors(page);
  const chain = { version: 1, mode: "piecewise", knots: [k(0, [0, 0], [1, 0], [0, 1]), k(1, [2, 1], [1, 0], [0, 1]), k(2, [4, 0], [1, 0], [0, 1])] };
  for (const how of ["Delete", "setState"] as const) {
    expect(await setState(page, chain)).toBeNull();
    await page.getByRole("button", { name: "Fit", exact: true }).click();
    await settle(page);
    const c = await handleCenter(page, /^knot 2 velocity/);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    await page.mouse.move(c.x + 20, c.y + 20, { steps: 3 });
    if (how === "Delete") await page.keyboard.press("Delete");
    else expect(await setState(page, { ...chain, knots: chain.knots.slice(0, 2) })).toBeNull();
    await page.mouse.move(c.x + 40, c.y + 40, { steps: 3 });
    await page.mouse.up();
    await settle(page);
    const s = await getState(page);
    expect(s.knots.length, `${how}: knot 2 is gone`).toBe(2);
    expectValid(s, how);
    expect(watch.errors, `${how} during a drag`).toEqual([]);
  }
  watch.expectClean();
});

test("focusing a handle outside the view (Tab) does not slide the canvas out of its box", async ({ page }) => {
  const watch = watchErrors(page);
  const s = await getState(page);
  // q1 far to the right of (and q5 far below) the current view; the view is kept.
  expect(await setState(page, { ...s, knots: [{ ...s.knots[0], v: [500, 0] }, { ...s.knots[1], a: [0, -500] }] })).toBeNull();
  await settle(page);
  const stageBox = async () =>
    applet(page).evaluate((el) => {
      const stage = el.shadowRoot!.querySelector(".stage")!;
      const canvas = el.shadowRoot!.querySelector("canvas.scene")!.getBoundingClientRect();
      const box = stage.getBoundingClientRect();
      return { scroll: [stage.scrollLeft, stage.scrollTop], dx: canvas.x - box.x, dy: canvas.y - box.y };
    });
  await page.getByRole("button", { name: /^q0:/ }).focus();
  for (const label of ["q1", "q2", "q3", "q4", "q5"]) {
    await page.keyboard.press("Tab");
    const b = await stageBox();
    expect(b, `after Tab to ${label}: the stage has not scrolled, the canvas fills it`).toEqual({ scroll: [0, 0], dx: 0, dy: 0 });
  }
  // Programmatic focus (a page script, a screen reader) must not scroll it either.
  await applet(page).evaluate((el) => (el.shadowRoot!.querySelector("button.handle[data-handle=v0]") as HTMLElement).focus());
  expect(await stageBox()).toEqual({ scroll: [0, 0], dx: 0, dy: 0 });
  watch.expectClean();
});
