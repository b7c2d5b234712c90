import { expect, test } from "@playwright/test";
import { applet, getState, handleCenter, setState, settle, openSections } from "./helpers";

// The applet never freezes, never keeps going after it is gone, and never loses an edit to a
// lost pointer or a stray key (issue "Never lose a student's work, never freeze").

test.beforeEach(async ({ page }) => {
  await page.goto("/");
  await settle(page);
  await openSections(page);
});

test("a removed playing applet stops: no more input events, and it plays again when put back", async ({ page }) => {
  await page.getByRole("checkbox", { name: "Loop", exact: true }).check();
  await page.getByRole("button", { name: "Play" }).click();
  await page.waitForTimeout(300);
  const counts = await applet(page).evaluate(async (el) => {
    let n = 0;
    el.addEventListener("input", () => n++);
    await new Promise((r) => setTimeout(r, 300));
    const playing = n;
    el.remove();
    n = 0;
    await new Promise((r) => setTimeout(r, 600));
    const removed = n;
    document.querySelector("main")!.append(el);
    await new Promise((r) => setTimeout(r, 300));
    return { playing, removed, back: n };
  });
  expect(counts.playing).toBeGreaterThan(0);
  expect(counts.removed).toBe(0);
  expect(counts.back).toBeGreaterThan(0);
});

test("a drag whose pointer capture is lost ends there: moving the mouse afterwards changes nothing", async ({ page }) => {
  const q1 = await handleCenter(page, "q1");
  await page.mouse.move(q1.x, q1.y);
  await page.mouse.down();
  await page.mouse.move(q1.x + 30, q1.y + 10, { steps: 4 });
  await applet(page).evaluate((el) => {
    const canvas = el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
    for (const id of [1, 0, 2]) if (canvas.hasPointerCapture(id)) canvas.releasePointerCapture(id);
  });
  const header = await page.locator("header h1").boundingBox();
  await page.mouse.move(header!.x + 5, header!.y + 5);
  await page.mouse.up();
  const after = await getState(page);
  await page.mouse.move(q1.x - 60, q1.y + 60, { steps: 6 });
  await settle(page);
  expect((await getState(page)).knots).toEqual(after.knots);
  // The drag counts as one edit: Undo takes it back.
  await page.getByRole("button", { name: "Undo" }).click();
  expect((await getState(page)).knots[0].v).not.toEqual(after.knots[0].v);
});

test("a bad duration is refused and marked, and the duration stays", async ({ page }) => {
  const field = page.getByRole("spinbutton", { name: "Duration (s)" });
  for (const typed of ["1,5", "-1.5", "500"]) {
    await field.click();
    await field.press("Control+a");
    await field.pressSequentially(typed);
    await field.press("Enter");
    await expect(field).toHaveAttribute("aria-invalid", "true");
    await expect(applet(page).locator("#duration-error")).toBeVisible();
    const message = await applet(page).evaluate((el) => el.shadowRoot!.querySelector("#duration-error")!.textContent);
    expect(message).toMatch(/^Duration: /);
    expect((await getState(page)).play.duration).toBe(4);
  }
  await field.fill("2");
  await field.press("Enter");
  await expect(field).not.toHaveAttribute("aria-invalid", "true");
  expect((await getState(page)).play.duration).toBe(2);
});

test("arrow keys on the closed Preset list change nothing; Enter chooses", async ({ page }) => {
  const before = await getState(page);
  const preset = page.getByRole("combobox", { name: "Preset" });
  await preset.focus();
  await preset.press("ArrowDown");
  await preset.press("ArrowDown");
  await settle(page);
  expect((await getState(page)).knots).toEqual(before.knots);
  await preset.press("Enter");
  await settle(page);
  expect((await getState(page)).knots).not.toEqual(before.knots);
});

test("a 1000-knot chain's side panel is a few Tab presses from the canvas", async ({ page }) => {
  const knots = Array.from({ length: 1000 }, (_, i) => ({ t: i, p: [i, Math.sin(i)], v: [1, 0], a: [0, 0] }));
  expect(await setState(page, { version: 1, mode: "piecewise", knots })).toBeNull();
  await settle(page);
  await applet(page).evaluate((el) => (el.shadowRoot!.querySelector(".stage") as HTMLElement).focus());
  await page.keyboard.press("Tab");
  const skip = page.getByRole("button", { name: /^Skip the 3000 handles$/ });
  await expect(skip).toBeFocused();
  await page.keyboard.press("Enter");
  await page.keyboard.press("Tab");
  const inSide = await applet(page).evaluate((el) => !!el.shadowRoot!.activeElement?.closest(".side"));
  expect(inSide).toBe(true);
});

test("the heap after 1000 setStates of a 1000-knot chain stays under 60 MB", async ({ page, context }) => {
  test.setTimeout(240_000);
  const cdp = await context.newCDPSession(page);
  await applet(page).evaluate((el) => {
    const a = el as unknown as { setState(s: unknown): void };
    for (let n = 0; n < 1000; n++) {
      const knots = Array.from({ length: 1000 }, (_, i) => ({ t: i, p: [i + n, Math.sin(i)], v: [1, 0], a: [0, 0] }));
      a.setState({ version: 1, mode: "piecewise", knots });
    }
  });
  await settle(page);
  await cdp.send("HeapProfiler.collectGarbage");
  const { usedSize } = await cdp.send("Runtime.getHeapUsage");
  expect(usedSize / 2 ** 20).toBeLessThan(60);
  // The history still undoes what it kept.
  await applet(page).evaluate((el) => (el as unknown as { undo(): void }).undo());
  expect((await getState(page)).knots[0].p[0]).toBe(998);
});
