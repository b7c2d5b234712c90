import { expect, test, type Page } from "@playwright/test";
import { applet, getState, handleCenter, mouseDrag, openSections, setState, settle, touchDrag, watchErrors } from "./helpers";

// A student drags a handle and reads the numbers: a pixel's worth of digits, never float noise;
// a typed value stays exactly as typed.

/** Significant digits as JavaScript prints the number (1.25e-7 → 3). */
function sigDigits(x: number): number {
  return Math.max(1, Math.abs(x).toExponential().split("e")[0].replace(".", "").replace(/0+$/, "").length);
}

/** CSS px per world unit and page → world, from the canvas box and state.view (not the applet's code). */
async function mapping(page: Page): Promise<{ scale: number; toWorld(q: { x: number; y: number }): [number, number] }> {
  const { view } = await getState(page);
  const box = (await applet(page).locator("canvas.scene").boundingBox())!;
  const scale = Math.min(box.width / (view.xmax - view.xmin), box.height / (view.ymax - view.ymin));
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  return { scale, toWorld: (q) => [(view.xmin + view.xmax) / 2 + (q.x - cx) / scale, (view.ymin + view.ymax) / 2 - (q.y - cy) / scale] };
}

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
});

for (const how of ["mouse", "touch"] as const) {
  for (const zoom of ["default view", "zoomed in 2000×"] as const) {
    test(`a ${how} drag of q1 (${zoom}) stores v0 to one pixel, at most 6 significant digits`, async ({ page }) => {
      const watch = watchErrors(page);
      if (zoom !== "default view") {
        const s = await getState(page);
        const [px, py] = [s.knots[0].p[0] + s.knots[0].v[0], s.knots[0].p[1] + s.knots[0].v[1]];
        expect(await setState(page, { ...s, view: { xmin: px - 0.004, xmax: px + 0.004, ymin: py - 0.003, ymax: py + 0.003 } })).toBeNull();
        await settle(page);
      }
      const from = await handleCenter(page, "q1");
      const to = { x: from.x + 37.3, y: from.y - 23.7 };
      if (how === "mouse") await mouseDrag(page, from, to);
      else await touchDrag(page, from, to);
      await settle(page);
      const s = await getState(page);
      const { scale, toWorld } = await mapping(page);
      const [wx, wy] = toWorld(to);
      const tip = [s.knots[0].p[0] + s.knots[0].v[0], s.knots[0].p[1] + s.knots[0].v[1]];
      expect(Math.hypot(tip[0] - wx, tip[1] - wy) * scale, "within a pixel or so of the finger").toBeLessThan(1.5);
      for (const c of s.knots[0].v) expect(sigDigits(c), `v0 coordinate ${c}`).toBeLessThanOrEqual(6);
      expect(s.knots[0].v).not.toEqual([1, 5]);
      // The Data panel shows those very numbers.
      const v0x = applet(page).getByRole("textbox", { name: "v0 x", exact: true });
      expect(Number((await v0x.inputValue()).replace("−", "-"))).toBe(s.knots[0].v[0]);
      watch.expectClean();
    });
  }
}

test("a typed value is kept exactly as typed, a later drag of another handle leaves it be", async ({ page }) => {
  const p0x = applet(page).getByRole("textbox", { name: "p0 x", exact: true });
  await p0x.fill("0.123456789");
  await p0x.press("Enter");
  expect((await getState(page)).knots[0].p[0]).toBe(0.123456789);
  const q4 = await handleCenter(page, "q4");
  await mouseDrag(page, q4, { x: q4.x + 20, y: q4.y + 15 });
  const s = await getState(page);
  expect(s.knots[0].p[0]).toBe(0.123456789);
  expect(s.knots[1].v).not.toEqual([1, 3]);
  for (const c of s.knots[1].v) expect(sigDigits(c)).toBeLessThanOrEqual(6);
});

test("a refused value keeps its text and its message, described, through frames and a rebuild of the rows; Escape clears only its own", async ({ page }) => {
  const a = applet(page);
  await a.getByRole("checkbox", { name: "Piecewise" }).check();
  await settle(page);
  const data = a.getByRole("region", { name: "Data" });
  const px = data.getByRole("textbox", { name: "knot 0 p x", exact: true });
  const vy = data.getByRole("textbox", { name: "knot 1 v y", exact: true });
  /** The field's text, aria-invalid, and the text of the shown element its aria-describedby names. */
  const read = (field: typeof px) =>
    field.evaluate((f: HTMLInputElement) => {
      const id = f.getAttribute("aria-describedby");
      const m = id ? (f.getRootNode() as ShadowRoot).getElementById(id) : null;
      return { value: f.value, invalid: f.getAttribute("aria-invalid"), message: m && m.isConnected && m.checkVisibility() ? m.textContent : null };
    });
  await px.fill("2..5");
  await page.keyboard.press("Tab");
  await vy.fill("1,5");
  await page.keyboard.press("Tab");
  const refused = { px: { value: "2..5", invalid: "true", message: expect.stringContaining("knot 0 p x") }, vy: { value: "1,5", invalid: "true", message: expect.stringContaining("knot 1 v y") } };
  expect({ px: await read(px), vy: await read(vy) }).toEqual(refused);
  // Frames (a drag) and a rebuild of the rows (Add segment) keep both.
  const q = await handleCenter(page, /^knot 1 position/);
  await mouseDrag(page, q, { x: q.x + 20, y: q.y + 10 });
  await settle(page);
  expect({ px: await read(px), vy: await read(vy) }).toEqual(refused);
  await a.getByRole("button", { name: "Add segment" }).click();
  await settle(page);
  expect({ px: await read(px), vy: await read(vy) }).toEqual(refused);
  expect(await data.locator(".field-error").count()).toBe(2);
  // Escape shows the value again and drops that field's message only.
  await px.press("Escape");
  expect(await read(px)).toEqual({ value: "0", invalid: null, message: null });
  expect(await read(vy)).toEqual(refused.vy);
  await vy.fill("1.5");
  expect(await read(vy)).toEqual({ value: "1.5", invalid: null, message: null });
  expect(await data.locator(".field-error").count()).toBe(0);
});

test("a refused value gives way when its value changes elsewhere (setState, Undo): the field shows the new value, unmarked", async ({ page }) => {
  const a = applet(page);
  const data = a.getByRole("region", { name: "Data" });
  const px = data.getByRole("textbox", { name: "p0 x", exact: true });
  const py = data.getByRole("textbox", { name: "p0 y", exact: true });
  await px.fill("abc");
  await page.keyboard.press("Tab");
  await expect(px).toHaveAttribute("aria-invalid", "true");
  // Another field's refusal stays while its own value is unchanged.
  await py.fill("1..2");
  await page.keyboard.press("Tab");
  const s = await getState(page);
  s.knots[0].p = [3, s.knots[0].p[1]];
  expect(await setState(page, s)).toBeNull();
  await settle(page);
  await expect(px).toHaveValue("3");
  await expect(px).not.toHaveAttribute("aria-invalid", "true");
  await expect(py).toHaveAttribute("aria-invalid", "true");
  await expect(py).toHaveValue("1..2");
  await expect(data.locator(".field-error")).toHaveCount(1);
});
