import { expect, test, type Locator, type Page } from "@playwright/test";
import { HermiteSpline, QuinticSpline, shortestAcceleration, type Knot, type Vec2 } from "../../src/core/index";
import { applet, getState, handleCenter, setState, settle, watchErrors } from "./helpers";

// Issue 28, as a student learning from the applet: the basis functions' derivatives and the end
// conditions that define them, the derivatives at the cursor, exercise 5's landscape and the
// cubic / quintic / septic comparison.

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
});

/** Opens the side column's section `name` (as a reader clicking its title would). */
async function openSection(page: Page, name: string): Promise<void> {
  await applet(page).evaluate((el, n) => {
    const d = el.shadowRoot!.querySelector<HTMLDetailsElement>(`details.fold[data-name="${n}"]`)!;
    d.open = true;
  }, name);
  await settle(page);
}

/** The cursor's derivatives view: open by default where the side column stands beside the canvas (it opens in an idle moment). */
async function derivativesOpen(page: Page): Promise<void> {
  await expect(applet(page).locator("details.cursor-derivatives")).toHaveAttribute("open", "");
}

async function flush(page: Page): Promise<void> {
  await applet(page).evaluate((el) => (el as unknown as { flush(): number }).flush());
}

/** "(x, y), |c′| = m" (typeset minus) as numbers. */
function parseDerivative(text: string): { v: Vec2; m: number } {
  const m = /\(([^,()]+), ([^)]+)\), (?:\|[^|]+\| = )?(\S+)/.exec(text.replace(/−/g, "-"));
  expect(m, `"${text}" is a derivative readout`).not.toBeNull();
  return { v: [Number(m![1]), Number(m![2])], m: Number(m![3]) };
}

/** Shown to 4 significant digits. */
function expectShown(shown: number, exact: number, what = ""): void {
  expect(Math.abs(shown - exact), `${what}: shown ${shown}, exact ${exact}`).toBeLessThanOrEqual(5e-4 * Math.abs(exact) + 1e-9);
}

test("switches the basis plot between H, H′ and H″ with the mouse and the keyboard, and reads H2″(0) = 1 in the plot and the table", async ({ page }) => {
  const errors = watchErrors(page);
  const el = applet(page);
  const plot = el.getByRole("img", { name: /basis functions/i });
  await expect(el.getByRole("radio", { name: "H", exact: true })).toBeChecked();
  await el.getByRole("radio", { name: "H″" }).click();
  expect((await getState(page)).basis.derivative).toBe(2);
  await expect(plot).toHaveAttribute("aria-label", /^Second derivatives H″ of the basis functions/);
  // the keyboard: arrows move within the radio group, as in any
  await el.getByRole("radio", { name: "H″" }).focus();
  await page.keyboard.press("ArrowLeft");
  await expect(el.getByRole("radio", { name: "H′" })).toBeChecked();
  expect((await getState(page)).basis.derivative).toBe(1);
  await expect(plot).toHaveAttribute("aria-label", /^First derivatives H′/);
  await page.keyboard.press("ArrowRight");
  // the cursor at τ = 0: the plot lists each H_i″(0)
  await el.getByRole("slider", { name: "t" }).fill("0");
  await flush(page);
  await expect(plot).toHaveAttribute("aria-label", /τ = 0\.000, H0″ = 0\.000, H1″ = 0\.000, H2″ = 1\.000, H3″ = 0\.000, H4″ = 0\.000, H5″ = 0\.000/);

  // the table of end conditions (open by default in full controls): the one 1 in H2's column is row H″(0)
  const table = el.getByRole("table", { name: /End conditions/ });
  await expect(table).toBeVisible();
  const cell = table.getByRole("cell", { name: "H2″(0) = 1" });
  await expect(cell).toHaveText("1");
  const h2 = await table.getByRole("row").evaluateAll((rows) => rows.map((r) => [...r.children].map((c) => c.textContent)));
  expect(h2[0]).toEqual(["", "H0", "H1", "H2", "H3", "H4", "H5"]);
  expect(h2.slice(1).map((r) => r.slice(1).join(""))).toEqual(["100000", "010000", "001000", "000100", "000010", "000001"]);
  // pointing at it lights its row and column, and reads it out
  await cell.hover();
  const lit = async () => table.evaluate((t) => [...t.querySelectorAll(".hl")].map((c) => c.getAttribute("aria-label") ?? c.textContent));
  const shown = await lit();
  expect(shown).toContain("H2″(0) = 1");
  expect(shown).toContain("H2"); // the column's header
  expect(shown.some((s) => s?.startsWith("H″(0)"))).toBe(true); // the row's header
  expect(shown).toContain("H0″(0) = 0"); // same row
  expect(shown).toContain("H2(1) = 0"); // same column
  expect(shown).not.toContain("H0(0) = 1");
  await expect(el.getByText("H2″(0) = 1: the one 1 in H2's column, so H2 is the weight of a0.")).toBeVisible();
  // by keyboard: Tab into the table lands on that cell; arrows move the lit row and column
  await page.mouse.move(0, 0);
  await cell.focus();
  await page.keyboard.press("ArrowRight");
  await expect(table.getByRole("cell", { name: "H3″(0) = 0" })).toBeFocused();
  await expect(el.getByText(/^H3″\(0\) = 0: H3 \(the weight of a1\) leaves a0 alone\.$/)).toBeVisible();
  await page.keyboard.press("ArrowDown");
  await expect(table.getByRole("cell", { name: "H3″(1) = 1" })).toBeFocused();
  errors.expectClean();
});

test("reads c′ and c″ at the cursor, with their arrows on the canvas", async ({ page }) => {
  const el = applet(page);
  await openSection(page, "Cursor");
  await derivativesOpen(page);
  const canvas = el.locator("canvas.scene");
  const before = await canvas.screenshot();
  await el.getByRole("checkbox", { name: "c′ and c″ arrows" }).check();
  expect((await getState(page)).arrows).toBe(true);
  await flush(page);
  expect((await canvas.screenshot()).equals(before), "the arrows are drawn").toBe(false);
  for (const t of ["0.25", "0.7"]) {
    await el.getByRole("slider", { name: "t" }).fill(t);
    await flush(page);
    const s = await getState(page);
    const curve = new QuinticSpline(s.knots);
    for (const order of [1, 2] as const) {
      const text = await el.locator(`.readout.derivative[data-order="${order}"]`).innerText();
      expect(text.startsWith(order === 1 ? "c′(t) = (" : "c″(t) = (")).toBe(true);
      const shown = parseDerivative(text);
      const want = curve.derivative(s.t, order);
      expectShown(shown.v[0], want[0], text);
      expectShown(shown.v[1], want[1], text);
      expectShown(shown.m, Math.hypot(...want), text);
    }
  }
  await el.getByRole("checkbox", { name: "c′ and c″ arrows" }).uncheck();
  expect((await getState(page)).arrows).toBe(false);
});

test("on a knot of a chain: the left and right c″ are the same, the c‴ are not (and with the septic on, its c‴ agree)", async ({ page }) => {
  const knots: Knot[] = [
    { t: 0, p: [0, 0], v: [1, 2], a: [0, 0] },
    { t: 1, p: [2, 1], v: [1, -1], a: [-2, 1] },
    { t: 2, p: [4, 0], v: [1, 1], a: [0, 0] },
  ];
  expect(await setState(page, { version: 1, mode: "piecewise", knots, t: 0.5 })).toBeNull();
  await openSection(page, "Cursor");
  await derivativesOpen(page);
  const el = applet(page);
  const sides = el.getByRole("table", { name: /^At knot/ });
  await expect(sides).toBeHidden();
  // the slider steps land on the knot
  await el.getByRole("slider", { name: "t" }).fill("1");
  await flush(page);
  await expect(sides).toBeVisible();
  await expect(sides).toHaveAccessibleName(/^At knot 1 \(t = 1\)/);
  const row = async (name: string) => (await sides.getByRole("row", { name: new RegExp(`^${name} `) }).getByRole("cell").allInnerTexts()).map(parseDerivative);
  const [l2, r2] = await row("c″");
  expect(l2).toEqual(r2);
  expectShown(l2.v[0], -2);
  expectShown(l2.v[1], 1);
  const [l3, r3] = await row("c‴");
  expect(Math.hypot(l3.v[0] - r3.v[0], l3.v[1] - r3.v[1])).toBeGreaterThan(1);
  // the quintic's own third derivatives from each side, computed here from the core
  const q = new QuinticSpline(knots);
  const right = q.derivative(1, 3);
  expectShown(r3.v[0], right[0]);
  expectShown(r3.v[1], right[1]);
  await el.getByRole("checkbox", { name: "Septic basis" }).check();
  await flush(page);
  const [ls, rs] = await row("septic c‴");
  expect(ls).toEqual(rs);
  expect(ls.m).toBe(0); // jerk 0 at the knot, by default
  // leaving the knot hides the table
  await el.getByRole("slider", { name: "t" }).fill("1.3");
  await flush(page);
  await expect(sides).toBeHidden();
});

/** The map's bottom band: the darkest (most position-coloured) shade, its pixels' centre, in page px. */
async function darkestSpot(map: Locator): Promise<{ x: number; y: number }> {
  const box = (await map.boundingBox())!;
  const spot = await map.evaluate((c: HTMLCanvasElement) => {
    const ctx = c.getContext("2d")!;
    const { data, width, height } = ctx.getImageData(0, 0, c.width, c.height);
    // the bottom band is the shade farthest from the background (the top-left pixel)
    const bg = [data[0], data[1], data[2]];
    let far = 0;
    const dist = (o: number): number => Math.abs(data[o] - bg[0]) + Math.abs(data[o + 1] - bg[1]) + Math.abs(data[o + 2] - bg[2]);
    // the position colour's hue (blue over green and red), not a marker's (green a0, magenta bottom)
    const blue = (o: number): boolean => data[o + 2] > data[o] + 40 && data[o + 2] > data[o + 1] + 20;
    for (let o = 0; o < data.length; o += 4) if (blue(o)) far = Math.max(far, dist(o));
    let sx = 0, sy = 0, n = 0;
    for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) {
      const o = 4 * (y * width + x);
      if (blue(o) && dist(o) >= far - 6) (sx += x), (sy += y), n++;
    }
    return { x: sx / n / (c.width / c.clientWidth), y: sy / n / (c.height / c.clientHeight), n };
  });
  expect(spot.n, "the bottom band has pixels").toBeGreaterThan(10);
  return { x: box.x + spot.x, y: box.y + spot.y };
}

// the notes' exercise 5: c(0) = [1, 0], c′(0) = [1, 1], c(1) = [2, 2], c′(1) = [1, −1], c″(1) = 0; a0 to find
const k0: Knot = { t: 0, p: [1, 0], v: [1, 1], a: [0, 0] }, k1: Knot = { t: 1, p: [2, 2], v: [1, -1], a: [0, 0] };

/** Loads exercise 5's data, opens Exercises and scrolls the map into view; resolves once its fine map (its bottom) is shown. */
async function openLandscape(page: Page): Promise<{ el: Locator; map: Locator; readout: Locator }> {
  expect(await setState(page, { version: 1, mode: "segment", knots: [k0, k1] })).toBeNull();
  await openSection(page, "Exercises");
  const el = applet(page);
  const map = el.getByRole("application", { name: /^Arc length over a0/ });
  await map.scrollIntoViewIfNeeded();
  const readout = el.locator(".map-readout");
  await expect(readout).toHaveText(/^Bottom of the bowl: a0 = \(/, { timeout: 30_000 });
  return { el, map, readout };
}

test("finds exercise 5's shortest a0 on the landscape: the bottom of the bowl, by eye and by keyboard", async ({ page }) => {
  const errors = watchErrors(page);
  const { map, readout } = await openLandscape(page);
  const opt = shortestAcceleration(k0, k1, "a0");
  const best = new QuinticSpline([{ ...k0, a: opt }, k1]).arcLength();
  const m = /a0 = \(([^,]+), ([^)]+)\), length ([\d.]+)\. Yours: a0 = \(0, 0\), length ([\d.]+), ([\d.]+) % longer/.exec((await readout.innerText()).replace(/−/g, "-"));
  expect(m, await readout.innerText()).not.toBeNull();
  expectShown(Number(m![1]), opt[0]);
  expectShown(Number(m![2]), opt[1]);
  expect(Math.abs(Number(m![3]) - best)).toBeLessThan(1e-5);
  const start = new QuinticSpline([k0, k1]).arcLength();
  expect(Math.abs(Number(m![4]) - start)).toBeLessThan(1e-5);

  // by eye: press the darkest spot of the map; the curve becomes (nearly) the shortest
  const spot = await darkestSpot(map);
  await page.mouse.click(spot.x, spot.y);
  const a = (await getState(page)).knots[0].a;
  const length = new QuinticSpline([{ ...k0, a }, k1]).arcLength();
  expect(length / best - 1, `pressed a0 = (${a}) gives ${length}, the bottom ${best}`).toBeLessThan(2e-3);
  expect(Math.hypot(a[0] - opt[0], a[1] - opt[1])).toBeLessThan(20); // in the bowl's bottom band, around the optimum
  // by keyboard: Home goes to the bottom; an arrow step climbs out of it
  await map.focus();
  await page.keyboard.press("Home");
  const at = (await getState(page)).knots[0].a;
  // the map's own bottom (refined from its grid): the core's optimum to 1e-4 of its size (tests/unit/model/length-map.test.ts)
  expect(Math.hypot(at[0] - opt[0], at[1] - opt[1])).toBeLessThan(1e-4 * Math.hypot(...opt));
  await expect(readout).toHaveText(/Yours: a0 = \([^)]+\), length [\d.]+, within 0\.1 % of the shortest\.$/);
  await page.keyboard.press("ArrowRight");
  await expect(readout).toHaveText(/% longer\.$/);
  await expect(map).toHaveAccessibleName(/^Arc length over a0 .*\. Yours: a0 = \([^)]+\), length [\d.]+, [\d.]+ % longer\. Bottom of the bowl: /);
  // one undo step per key
  await page.keyboard.press("Control+z");
  expect((await getState(page)).knots[0].a).toEqual(at);
  errors.expectClean();
});

/** The map readout's bottom: its a0, its length, and whether it is the coarse one of a drag. */
function bottomOf(text: string): { a: Vec2; length: number; coarse: boolean } {
  const m = /^(≈ Bottom \(coarse, while you drag\)|Bottom of the bowl): a0 = \(([^,]+), ([^)]+)\), length ([\d.]+)\./.exec(text.replace(/−/g, "-"));
  expect(m, `"${text}" names a bottom`).not.toBeNull();
  return { a: [Number(m![2]), Number(m![3])], length: Number(m![4]), coarse: m![1].startsWith("≈") };
}

test("the landscape follows a drag of p1: coarse bowls while the pointer moves or holds still, the exact bottom once it is released", async ({ page }) => {
  const errors = watchErrors(page);
  const { el, map, readout } = await openLandscape(page);
  const before = bottomOf(await readout.innerText());
  const pixels = async (): Promise<string> => map.evaluate((c: HTMLCanvasElement) => c.toDataURL());
  const still = await pixels();

  const from = await handleCenter(page, "q3", el);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 90, from.y - 40, { steps: 12 });
  await expect(readout).toHaveText(/^≈ Bottom \(coarse, while you drag\)/, { timeout: 5_000 });
  const best = (k: Knot[]): number => new QuinticSpline([{ ...k[0], a: shortestAcceleration(k[0], k[1], "a0") }, k[1]]).arcLength();
  const midway = (await getState(page)).knots;
  // one last jump, then held still: the coarse map of where the pointer rests still arrives (a
  // page that gives no idle period starved it once), though no live update comes to draw it
  await page.mouse.move(from.x + 180, from.y - 80);
  await settle(page);
  const moved = (await getState(page)).knots;
  expect(moved[1].p).not.toEqual(midway[1].p);
  expect(Math.abs(best(moved) / best(midway) - 1), "the jump moves the bowl's bottom").toBeGreaterThan(2e-2);
  const offBest = async (): Promise<number> => {
    const b = bottomOf(await readout.innerText());
    return b.coarse ? Math.abs(b.length / best(moved) - 1) : Infinity;
  };
  // a coarse bottom is the 9 × 9 grid's lowest point (up to 2.2e-3 longer than the shortest, seen)
  await expect.poll(offBest, { timeout: 5_000 }).toBeLessThan(5e-3);
  expect(Math.abs(before.length / best(moved) - 1), "the bowl's bottom moved with p1").toBeGreaterThan(2e-2);
  expect(await pixels(), "the map was redrawn mid-drag").not.toEqual(still);

  await page.mouse.up();
  await expect(readout).toHaveText(/^Bottom of the bowl: /, { timeout: 20_000 });
  const final = (await getState(page)).knots;
  const after = bottomOf(await readout.innerText());
  const opt = shortestAcceleration(final[0], final[1], "a0");
  expectShown(after.a[0], opt[0], "bottom a0 x");
  expectShown(after.a[1], opt[1], "bottom a0 y");
  expect(Math.abs(after.length - best(final))).toBeLessThan(1e-5);
  errors.expectClean();
});

test("on a page that never gives an idle period, the landscape is still computed (its idle callbacks all come by their timeout)", async ({ page }) => {
  const errors = watchErrors(page);
  // every idle callback as the browser calls it when the page stays busy: at its timeout, with no idle time left
  await page.addInitScript(() => {
    window.requestIdleCallback = (cb, opts) => window.setTimeout(() => cb({ didTimeout: true, timeRemaining: () => 0 }), opts?.timeout ?? 50);
    window.cancelIdleCallback = (id) => window.clearTimeout(id);
  });
  await page.reload();
  await expect(applet(page)).toBeVisible();
  const { readout } = await openLandscape(page);
  const opt = shortestAcceleration(k0, k1, "a0");
  const shown = bottomOf(await readout.innerText());
  expectShown(shown.a[0], opt[0], "bottom a0 x");
  expectShown(shown.a[1], opt[1], "bottom a0 y");
  errors.expectClean();
});

test("compares the cubic, the quintic and the septic: overlay, basis functions, jerk in the Data panel, motion plots", async ({ page }) => {
  const errors = watchErrors(page);
  const el = applet(page);
  const canvas = el.locator("canvas.scene");
  const quinticOnly = await canvas.screenshot();
  await el.getByRole("checkbox", { name: "Cubic basis" }).check();
  await el.getByRole("checkbox", { name: "Septic basis" }).check();
  let s = await getState(page);
  expect([s.basis.cubic, s.basis.septic]).toEqual([true, true]);
  await expect(el.getByRole("listitem").filter({ hasText: "septic Hermite, C³" })).toBeVisible();
  await expect(el.getByRole("listitem").filter({ hasText: "cubic Hermite" })).toBeVisible();
  const plot = el.getByRole("img", { name: /basis functions/i });
  await expect(plot).toHaveAttribute("aria-label", /H0³ = .*H3³ = .*H0⁷ = .*H7⁷ = /);
  await flush(page);
  const both = await canvas.screenshot();
  expect(both.equals(quinticOnly)).toBe(false);

  // the septic's jerk: zero by default, typed in the Data panel; only the septic moves
  await openSection(page, "Data");
  const jx = el.getByRole("textbox", { name: "j1 x" });
  await expect(jx).toHaveValue("0");
  const quintic = (await getState(page)).knots.map((k) => [k.p, k.v, k.a]);
  await jx.fill("400");
  await jx.press("Enter");
  s = await getState(page);
  expect(s.knots[1].j).toEqual([400, 0]);
  expect(s.knots.map((k) => [k.p, k.v, k.a])).toEqual(quintic);
  await flush(page);
  expect((await canvas.screenshot()).equals(both), "the septic curve moved").toBe(false);
  // the septic now ends with that jerk; the quintic doesn't care
  const septic = new HermiteSpline(s.knots, 3);
  expectShown(septic.derivative(1, 3)[0], 400);
  await jx.fill("abc");
  await jx.press("Enter"); // typed numbers apply on Enter (or leaving the field), never while typing
  await expect(jx).toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).knots[1].j).toEqual([400, 0]);

  // a chain's motion plots: the key line says which curve is which
  await el.getByRole("checkbox", { name: "Piecewise" }).check();
  await el.getByRole("checkbox", { name: "Motion plots" }).check();
  await openSection(page, "Motion");
  await expect(el.getByText(/dashed: the cubic \(C¹: its c″ jumps at the knots\); dash-dotted: the septic \(C³: its c‴ is continuous\)/)).toBeVisible();
  // a bad state field is refused by name, the applet unchanged
  expect(await setState(page, { ...(await getState(page)), basis: { ...s.basis, derivative: 4 } })).toMatch(/basis\.derivative: expected 0 \(H\), 1 \(H′\) or 2 \(H″\), got 4/);
  errors.expectClean();
});

test("exercise 1's exact power form: load the six points, read the matrix and this segment's coefficients as fractions", async ({ page }) => {
  await openSection(page, "Exercises");
  await openSection(page, "Power form");
  const el = applet(page);
  await el.getByRole("button", { name: "Load into handles" }).click();
  await flush(page);
  const values = el.getByRole("table", { name: /^This segment/ });
  const cell = async (row: string, col: number) => values.getByRole("row", { name: new RegExp(`^${row}\\b`) }).getByRole("cell").nth(col).innerText();
  expect(await cell("v0", 0)).toBe("143/6 ≈ 23.8333");
  expect(await cell("v0", 1)).toBe("−269/6 ≈ −44.8333");
  expect(await cell("a1", 1)).toBe("−9025/12 ≈ −752.083");
  expect(await cell("b3", 0)).toBe("1375/3 ≈ 458.333");
  expect(await cell("b5", 1)).toBe("−11875/24 ≈ −494.792");
  await expect(el.getByText(/^Exact: each number read as the simplest fraction it stands for, as typed \(e\.g\. 23\.8333 as 143\/6\)\.$/)).toBeVisible();
  const matrix = el.getByRole("table", { name: /^b = M · \(p0, v0, a0, a1, v1, p1\)/ });
  expect(await matrix.getByRole("row", { name: /^b3\b/ }).getByRole("cell").allInnerTexts()).toEqual(["−10", "−6", "−3/2", "1/2", "−4", "10"]);
  // a dragged value: decimals only, saying which
  const s = await getState(page);
  expect(await setState(page, { ...s, knots: [{ ...s.knots[0], v: [Math.PI, s.knots[0].v[1]] }, s.knots[1]] })).toBeNull();
  await flush(page);
  await expect(el.getByText(/^Decimals only: v0 x = 3\.14159265358979\d* is no simple fraction/)).toBeVisible();
  expect(await cell("v0", 0)).toBe("≈ 3.14159");
});

test("controls=\"minimal\": the explaining views are there, closed; opened, they fit the column", async ({ page }) => {
  await page.goto("/lesson.html#basis");
  const fig5 = page.locator("#basis-accelerations");
  await fig5.scrollIntoViewIfNeeded();
  await settle(page, "#basis-accelerations");
  const details = fig5.locator("details.conditions-fold");
  await expect(details).not.toHaveAttribute("open", "");
  await fig5.getByRole("radio", { name: "H″" }).check();
  await details.locator("summary").click();
  await expect(fig5.getByRole("cell", { name: "H2″(0) = 1" })).toBeVisible();
  for (const width of [760, 390]) {
    await page.setViewportSize({ width, height: 900 });
    await settle(page, "#basis-accelerations");
    const fit = await fig5.evaluate((el) => {
      const t = el.shadowRoot!.querySelector("table.conditions")!;
      const side = el.shadowRoot!.querySelector(".side")!;
      return { table: t.getBoundingClientRect().right, side: side.getBoundingClientRect().right, overflow: side.scrollWidth - side.clientWidth };
    });
    expect(fit.table, `${width}px: the table inside the column`).toBeLessThanOrEqual(fit.side + 0.5);
    expect(fit.overflow).toBeLessThanOrEqual(0);
  }
});

test("the explaining views open by default beside the canvas, and stay closed where the side column runs below it (a phone)", async ({ page }) => {
  const views = ["details.conditions-fold", "details.cursor-derivatives", "details.power-exact", "details.landscape"];
  await openSection(page, "Exercises");
  await openSection(page, "Power form");
  const el = applet(page);
  for (const v of views) await expect(el.locator(v), `${v} at 1280 px`).toHaveAttribute("open", "");
  await page.setViewportSize({ width: 390, height: 844 });
  await page.reload();
  await settle(page);
  await openSection(page, "Exercises");
  await openSection(page, "Power form");
  await flush(page);
  // past every idle moment the decision waits for
  await page.evaluate(() => new Promise((r) => requestIdleCallback(() => requestIdleCallback(r))));
  for (const v of views) await expect(el.locator(v), `${v} at 390 px`).not.toHaveAttribute("open", "");
  // opened by the reader, each fits the phone's column
  for (const v of views) await el.locator(`${v} > summary`).click();
  await flush(page);
  const over = await el.evaluate((e, vs) => vs.map((v) => { const d = e.shadowRoot!.querySelector(v)!; return d.scrollWidth - d.clientWidth; }), views);
  expect(over).toEqual([0, 0, 0, 0]);
});
