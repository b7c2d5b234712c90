import { expect, test, type Page } from "@playwright/test";
import { QuinticSpline, type Knot } from "../../src/core/index";
import { knotJumps } from "../../src/core/jumps";
import { getState, handleCenter, mouseDrag, setState, settle, watchErrors, worldToPage, openSections } from "./helpers";

/** C² check with the core: at every interior knot c, c′, c″ agree from both sides (relative 1e-9). */
function expectC2(knots: Knot[]): void {
  const spline = new QuinticSpline(knots);
  const scale = Math.max(1, ...knots.flatMap((k) => [...k.p, ...k.v, ...k.a].map(Math.abs)));
  for (const j of knotJumps(spline)) {
    for (let order = 0; order < 3; order++) expect(j.magnitude[order]).toBeLessThan(1e-9 * scale * 10 ** order);
  }
}

async function toPiecewise(page: Page): Promise<void> {
  await page.getByRole("checkbox", { name: "Piecewise" }).check();
  await expect(page.getByRole("button", { name: "Add segment" })).toBeVisible();
}

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
});

test("switching to piecewise and back loses nothing", async ({ page }) => {
  const watch = watchErrors(page);
  const segment = await getState(page);
  await toPiecewise(page);
  const chain1 = await getState(page);
  expect(chain1.mode).toBe("piecewise");
  expect(chain1.knots).toEqual(segment.knots);
  await page.getByRole("button", { name: "Add segment" }).click();
  await page.getByRole("button", { name: "Add segment" }).click();
  const chain = await getState(page);
  expect(chain.knots.length).toBe(4);
  expectC2(chain.knots);

  await page.getByRole("checkbox", { name: "Piecewise" }).uncheck();
  const back = await getState(page);
  expect(back.mode).toBe("segment");
  expect(back.knots).toEqual(chain.knots.slice(0, 2));
  // The segment's handles are q0..q5 again.
  await expect(page.getByRole("button", { name: /^q5: acceleration at p1/ })).toBeVisible();

  await page.getByRole("checkbox", { name: "Piecewise" }).check();
  const again = await getState(page);
  expect(again.knots).toEqual(chain.knots);
  watch.expectClean();
});

test("add and remove segments, never below one", async ({ page }) => {
  await toPiecewise(page);
  const add = page.getByRole("button", { name: "Add segment" });
  const remove = page.getByRole("button", { name: "Remove segment" });
  await add.click();
  await add.click();
  await add.click();
  expect((await getState(page)).knots.map((k) => k.t)).toEqual([0, 1, 2, 3, 4]);
  for (let i = 0; i < 3; i++) await remove.click();
  expect((await getState(page)).knots.length).toBe(2);
  await expect(remove).toBeDisabled();
  await expect(page.getByRole("button", { name: /^knot 1 acceleration/ })).toBeVisible();
});

test("knot handles have their names and drag like q0..q5", async ({ page }) => {
  await toPiecewise(page);
  await page.getByRole("button", { name: "Add segment" }).click();
  await page.getByRole("button", { name: "Fit" }).click();
  await settle(page);
  const before = await getState(page);
  // Dragging knot 1's position carries its vector handles.
  const p1 = await handleCenter(page, /^knot 1 position,/);
  await mouseDrag(page, p1, { x: p1.x + 20, y: p1.y - 30 });
  const mid = await getState(page);
  expect(mid.knots[1].v).toEqual(before.knots[1].v);
  expect(mid.knots[1].a).toEqual(before.knots[1].a);
  expect(mid.knots[1].p[1]).toBeGreaterThan(before.knots[1].p[1]);
  const at = await worldToPage(page, mid.knots[1].p);
  expect(Math.abs(at.x - (p1.x + 20))).toBeLessThan(1.5);
  expectC2(mid.knots);

  // Dragging knot 2's velocity handle changes only v2.
  const v2 = await handleCenter(page, /^knot 2 velocity,/);
  await mouseDrag(page, v2, { x: v2.x - 25, y: v2.y + 10 });
  const after = await getState(page);
  expect(after.knots[2].p).toEqual(mid.knots[2].p);
  expect(after.knots[2].a).toEqual(mid.knots[2].a);
  expect(after.knots[2].v[0]).toBeLessThan(mid.knots[2].v[0]);
  expect(after.knots.slice(0, 2)).toEqual(mid.knots.slice(0, 2));
  expectC2(after.knots);

  // Keyboard: arrows move the focused knot handle; Delete removes its knot.
  const a1 = page.getByRole("button", { name: /^knot 1 acceleration,/ });
  await a1.focus();
  await page.keyboard.press("ArrowLeft");
  const moved = await getState(page);
  expect(moved.knots[1].a[0]).toBeLessThan(after.knots[1].a[0]);
  await page.keyboard.press("Delete");
  const removed = await getState(page);
  expect(removed.knots.length).toBe(2);
  expect(removed.knots[1]).toEqual(moved.knots[2]);
});

test("double-clicking the curve splits its segment without changing its shape", async ({ page }) => {
  await toPiecewise(page);
  const before = await getState(page);
  const spline = new QuinticSpline(before.knots);
  const at = await worldToPage(page, spline.point(0.3));
  await page.mouse.dblclick(at.x, at.y);
  const after = await getState(page);
  expect(after.knots.length).toBe(3);
  const t = after.knots[1].t;
  expect(t).toBeGreaterThan(0.25);
  expect(t).toBeLessThan(0.35);
  const split = new QuinticSpline(after.knots);
  for (let i = 0; i <= 40; i++) {
    const ti = i / 40;
    const [x0, y0] = spline.point(ti);
    const [x1, y1] = split.point(ti);
    expect(Math.hypot(x1 - x0, y1 - y0)).toBeLessThan(1e-9);
  }
  expectC2(after.knots);
});

test("double-clicking empty canvas appends a knot there", async ({ page }) => {
  await toPiecewise(page);
  const target: [number, number] = [6, -2];
  const at = await worldToPage(page, target);
  await page.mouse.dblclick(at.x, at.y);
  const after = await getState(page);
  expect(after.knots.length).toBe(3);
  expect(Math.abs(after.knots[2].p[0] - target[0])).toBeLessThan(0.05);
  expect(Math.abs(after.knots[2].p[1] - target[1])).toBeLessThan(0.05);
  expect(after.knots[2].t).toBeGreaterThan(after.knots[1].t);
});

test("chord-length spacing and typed times keep the chain C²", async ({ page }) => {
  await toPiecewise(page);
  await page.getByRole("button", { name: "Add segment" }).click();
  await page.getByRole("combobox", { name: "Knot spacing" }).selectOption("chord");
  const chord = await getState(page);
  const dt = chord.knots.slice(1).map((k, i) => k.t - chord.knots[i].t);
  const dl = chord.knots.slice(1).map((k, i) => Math.hypot(k.p[0] - chord.knots[i].p[0], k.p[1] - chord.knots[i].p[1]));
  expect(Math.abs(dt[0] / dt[1] - dl[0] / dl[1])).toBeLessThan(1e-9);
  expectC2(chord.knots);

  const t1 = page.getByRole("textbox", { name: "knot 1 t" });
  await t1.fill("0.5");
  await t1.press("Enter");
  const typed = await getState(page);
  expect(typed.knots[1].t).toBe(0.5);
  expectC2(typed.knots);
  await t1.fill("-3");
  await t1.press("Enter");
  await expect(t1).toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).knots[1].t).toBe(0.5);
});

test("motion plots and jump readout show C² and no more", async ({ page }) => {
  await toPiecewise(page);
  await page.getByRole("button", { name: "Add segment" }).click();
  const s = await getState(page);
  // Make the second segment different so c‴ jumps at knot 1.
  s.knots[2] = { ...s.knots[2], a: [5, 1] };
  expect(await setState(page, s)).toBeNull();
  await page.getByRole("checkbox", { name: "Motion plots" }).check();
  const table = page.locator("quintic-hermite-applet table.jumps");
  await expect(table).toBeVisible();
  const cells = await table.locator("tr").nth(1).locator("td").allTextContents();
  expect(cells).toHaveLength(4);
  for (const c of cells.slice(0, 3)) expect(c === "0" || c.endsWith("≈ 0")).toBe(true);
  expect(Number(cells[3])).toBeGreaterThan(0.01);
});

test("the t slider runs over the whole chain and the basis panel follows the segment", async ({ page }) => {
  await toPiecewise(page);
  await page.getByRole("button", { name: "Add segment" }).click();
  await page.getByRole("button", { name: "Add segment" }).click();
  const slider = page.getByRole("slider", { name: "t" });
  await expect(slider).toHaveAttribute("max", "3");
  await slider.fill("2.5");
  expect((await getState(page)).t).toBe(2.5);
  // The Power form section's heading (its summary) names the segment.
  await expect(page.locator("quintic-hermite-applet").getByRole("heading", { name: /^Power form/ })).toContainText("segment 2");
});

test("a dense chain shows a knot's vector handles when its position is pointed at, and they drag", async ({ page }) => {
  const watch = watchErrors(page);
  // 80 knots along a gentle wave, all on the canvas: more than the 50 whose vectors are all drawn.
  const knots = Array.from({ length: 80 }, (_, i) => ({ t: i, p: [i * 0.25, Math.sin(i * 0.2)], v: [0.25, 0.2 * Math.cos(i * 0.2)], a: [0, -0.04 * Math.sin(i * 0.2)] }));
  expect(await setState(page, { version: 1, mode: "piecewise", knots, view: { xmin: -1, xmax: 21, ymin: -6, ymax: 6 } })).toBeNull();
  await settle(page);
  const k = 40;
  const start = await getState(page);
  // The velocity handle sits at p + v, scaled up so it lies clear of the neighbouring knots.
  expect(await setState(page, { ...start, knots: start.knots.map((kn, i) => (i === k ? { ...kn, v: [0, 3] } : kn)) })).toBeNull();
  await settle(page);
  const tip = await worldToPage(page, [start.knots[k].p[0], start.knots[k].p[1] + 3]);
  // Straight to the tip: nothing there is drawn or picked up, so a drag moves no handle.
  await page.mouse.move(tip.x, tip.y);
  await mouseDrag(page, tip, { x: tip.x + 30, y: tip.y });
  await settle(page);
  expect((await getState(page)).knots[k].v).toEqual([0, 3]);
  // Point at knot 40's position first: its vectors appear, and its velocity handle drags.
  // (The empty-canvas drag above may have panned: positions are read again.)
  const p2 = await worldToPage(page, start.knots[k].p);
  const tip2 = await worldToPage(page, [start.knots[k].p[0], start.knots[k].p[1] + 3]);
  await page.mouse.move(p2.x, p2.y);
  await page.mouse.move(tip2.x, tip2.y, { steps: 4 });
  await mouseDrag(page, tip2, { x: tip2.x + 30, y: tip2.y });
  await settle(page);
  const after = (await getState(page)).knots[k];
  expect(after.v[0]).toBeGreaterThan(0.5);
  expect(after.p).toEqual(start.knots[k].p);
  watch.expectClean();
});

for (const [segments, dx] of [[200, 0.5], [40, 2]] as const) {
  test(`a ${segments}-segment chain's drag frames, drawn over a still layer, equal a full render of the same state`, async ({ page }) => {
    const watch = watchErrors(page);
    // The cubic overlay and the cursor's vectors are on: curve pieces, ticks, arrows, handles and
    // cursor all crowd round the dragged knot, where the frame is redrawn in part. 200 segments:
    // only positions are drawn (a dense chain); 40: every handle and its arrow.
    const knots = Array.from({ length: segments + 1 }, (_, i) => ({ t: i, p: [i * dx, 3 * Math.sin(i * 0.3)], v: [dx, 0.9 * Math.cos(i * 0.3)], a: [0, -0.27 * Math.sin(i * 0.3)] }));
    const basis = { visible: true, quintic: [true, true, true, true, true, true], cubic: true };
    const k = segments / 2;
    expect(await setState(page, { version: 1, mode: "piecewise", knots, basis, motion: true, t: k + 0.5 })).toBeNull();
    await page.getByRole("button", { name: "Fit" }).click();
    await settle(page);
    const el = page.locator("quintic-hermite-applet");
    // The canvas's pixels, kept in the page under `name` (compared there: 2 M numbers).
    const keepPixels = (name: string) =>
      el.evaluate((host, key) => {
        const canvas = host.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
        (window as unknown as Record<string, ImageData>)[key] = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height);
      }, name);
    const stats = () => el.evaluate((host) => (host as unknown as { drawStats(): { layered: number; stillBuilds: number } }).drawStats());
    const from = await handleCenter(page, `knot ${k} position`);
    const before = await stats();
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    const to = { x: from.x + 40, y: from.y + 25 };
    await page.mouse.move(to.x, to.y, { steps: 10 });
    await settle(page);
    const during = await stats();
    expect(during.layered - before.layered, "drag frames drawn over the still layer").toBeGreaterThan(3);
    expect(during.stillBuilds - before.stillBuilds, "one still layer for the whole drag").toBe(1);
    await keepPixels("layered");
    await page.mouse.up();
    await el.evaluate((host) => (host as unknown as { flush(): number }).flush());
    await settle(page);
    await keepPixels("full");
    expect((await getState(page)).knots[k].p).not.toEqual(knots[k].p);
    // Same state, drawn in full: only the dragged handle itself differs (its halo is lighter once
    // released). Elsewhere anti-aliasing may differ at the edges of redrawn shapes, by less than
    // 100 of 255 in a few hundred pixels; a shape missing or left behind differs by more.
    const box = (await el.locator("canvas.scene").boundingBox())!;
    const { differing, worst } = await page.evaluate(([hx, hy]) => {
      const { layered: a, full: b } = window as unknown as Record<string, ImageData>;
      let differing = 0, worst = 0;
      for (let i = 0; i < b.data.length; i += 4) {
        const x = (i / 4) % b.width, y = Math.floor(i / 4 / b.width);
        if (Math.hypot(x - hx, y - hy) < 24) continue;
        let d = 0;
        for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(a.data[i + c] - b.data[i + c]));
        if (d > 0) differing++;
        worst = Math.max(worst, d);
      }
      return { differing, worst };
    }, [to.x - box.x, to.y - box.y]);
    expect(worst, "largest difference of a pixel, of 255").toBeLessThan(100);
    expect(differing, "pixels that differ at all").toBeLessThan(1000);
    watch.expectClean();
  });
}

/** Shows a 200-segment chain (a sine-like wave), fitted to the view; returns its knots. */
async function showLongChain(page: Page, extra: Record<string, unknown> = {}): Promise<Knot[]> {
  const knots = Array.from({ length: 201 }, (_, i): Knot => ({ t: i, p: [i * 0.5, 3 * Math.sin(i * 0.3)], v: [0.5, 0.9 * Math.cos(i * 0.3)], a: [0, -0.27 * Math.sin(i * 0.3)] }));
  expect(await setState(page, { version: 1, mode: "piecewise", knots, ...extra })).toBeNull();
  await page.getByRole("button", { name: "Fit" }).click();
  await settle(page);
  return knots;
}

test("the motion plot, patched over its still layer while a long chain is dragged, is a full render again at rest", async ({ page }) => {
  const watch = watchErrors(page);
  // 200 segments: the plot's panels are drawn as dense bands; a drag grows their scales.
  await showLongChain(page, { motion: true, t: 100.5 });
  const el = page.locator("quintic-hermite-applet");
  const stats = () => el.evaluate((host) => (host as unknown as { drawStats(): { motionBuilds: number; motionRepaints: number } }).drawStats());
  const pixels = () =>
    el.evaluate((host) => {
      const c = host.shadowRoot!.querySelector("canvas.plot.motion") as HTMLCanvasElement;
      return Array.from(c.getContext("2d")!.getImageData(0, 0, c.width, c.height).data);
    });
  const from = await handleCenter(page, "knot 100 position");
  const before = await stats();
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 60, from.y - 120, { steps: 12 });
  await settle(page);
  const during = await stats();
  expect(during.motionBuilds - before.motionBuilds, "the drag patched the layer built at rest, never rebuilt it").toBe(0);
  expect(during.motionRepaints - before.motionRepaints, "panels repainted as their scales grew").toBeGreaterThan(0);
  await page.mouse.up();
  await settle(page);
  const atRest = await pixels();
  const rest = await stats();
  // A freshly built layer for the same state: another palette rebuilds it, and back again (each
  // build awaited: at rest a long chain's panels may catch up a task after the frame).
  const builds = async (): Promise<number> => (await stats()).motionBuilds - rest.motionBuilds;
  await page.emulateMedia({ colorScheme: "dark" });
  await expect.poll(builds).toBe(1);
  await page.emulateMedia({ colorScheme: "light" });
  await expect.poll(builds).toBe(2);
  await settle(page);
  const fresh = await pixels();
  expect(atRest.length).toBe(fresh.length);
  let differing = 0;
  for (let i = 0; i < fresh.length; i++) if (atRest[i] !== fresh[i]) differing++;
  expect(differing, "channel values that differ from a fresh render").toBe(0);
  watch.expectClean();
});

test("resting the pointer on a long chain's handle builds the still layer before the press, and the drag uses it", async ({ page }) => {
  const watch = watchErrors(page);
  const knots = await showLongChain(page, { motion: true });
  const el = page.locator("quintic-hermite-applet");
  const stats = () => el.evaluate((host) => (host as unknown as { drawStats(): { layered: number; stillBuilds: number } }).drawStats());
  const from = await handleCenter(page, "knot 60 position");
  const before = await stats();
  await page.mouse.move(from.x, from.y);
  await expect.poll(async () => (await stats()).stillBuilds - before.stillBuilds, { message: "built while the pointer rests" }).toBe(1);
  // Nothing is drawn over it until the press.
  expect((await stats()).layered).toBe(before.layered);
  await page.mouse.down();
  await page.mouse.move(from.x + 30, from.y + 20, { steps: 6 });
  await settle(page);
  const during = await stats();
  expect(during.stillBuilds - before.stillBuilds, "the drag built no other").toBe(1);
  expect(during.layered - before.layered, "drag frames drawn over it").toBeGreaterThan(3);
  await page.mouse.up();
  await settle(page);
  expect((await getState(page)).knots[60].p).not.toEqual(knots[60].p);
  watch.expectClean();
});

test("a long chain's still layer is built once per knot dragged: kept for the same knot, and ready for the next one pointed at", async ({ page }) => {
  const watch = watchErrors(page);
  const knots = await showLongChain(page);
  const el = page.locator("quintic-hermite-applet");
  const builds = async () => (await el.evaluate((host) => (host as unknown as { drawStats(): { stillBuilds: number } }).drawStats())).stillBuilds;
  // Points at a knot's position, rests there, drags it; returns the layers built meanwhile, and
  // those built while resting (before the press).
  let lastKnot = -1;
  const dragKnot = async (k: number, dx: number): Promise<[number, number]> => {
    const at = await handleCenter(page, `knot ${k} position`);
    const b0 = await builds();
    await page.mouse.move(at.x, at.y);
    // Resting: a layer is built unless the kept one fits; either way wait out the build.
    await page.waitForTimeout(300);
    if (k !== lastKnot) await expect.poll(builds).toBeGreaterThan(b0);
    lastKnot = k;
    const b1 = await builds();
    await page.mouse.down();
    await page.mouse.move(at.x + dx, at.y + 15, { steps: 6 });
    await page.mouse.up();
    await settle(page);
    await page.waitForTimeout(500); // the picture settles in full
    return [(await builds()) - b0, b1 - b0];
  };
  const [first] = await dragKnot(60, 25);
  expect(first, "one layer for the first drag").toBe(1);
  // After a drag the dragged handle keeps the focus; the next knot's layer, built while the
  // pointer rests on it, must be the one its drag uses (the focus moves to it at the press).
  const [second, secondAtRest] = await dragKnot(120, -25);
  expect([second, secondAtRest], "the second knot's layer was built while resting, and only then").toEqual([1, 1]);
  const [again] = await dragKnot(120, 20);
  expect(again, "the same knot again: its layer is kept").toBe(0);
  expect((await getState(page)).knots[120].p).not.toEqual(knots[120].p);
  watch.expectClean();
});
