import { expect, test } from "@playwright/test";
import { encodeHash } from "../../src/model/hash";
import type { AppState } from "../../src/model/state";
import { serveHtml } from "./fixtures/pages";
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
  const counts = await applet(page).evaluate(async (el) => {
    // the next input event, or false after 20 s: frames come when the machine gives them
    const nextInput = (): Promise<boolean> =>
      new Promise((resolve) => {
        const timer = setTimeout(() => resolve(false), 20_000);
        el.addEventListener("input", () => { clearTimeout(timer); resolve(true); }, { once: true });
      });
    const playing = await nextInput();
    el.remove();
    let n = 0;
    const count = (): void => void n++;
    el.addEventListener("input", count);
    await new Promise((r) => setTimeout(r, 600)); // "nothing happens" needs a window; a slow machine only makes it quieter
    const removed = n;
    el.removeEventListener("input", count);
    const back = nextInput();
    document.querySelector("main")!.append(el);
    return { playing, removed, back: await back };
  });
  expect(counts.playing).toBe(true);
  expect(counts.removed).toBe(0);
  expect(counts.back).toBe(true);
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

test("playback goes on through flush() and a click on the canvas", async ({ page }) => {
  await page.getByRole("checkbox", { name: "Loop", exact: true }).check();
  await page.getByRole("button", { name: "Play" }).click();
  const box = await applet(page).locator("canvas.scene").boundingBox();
  await page.mouse.click(box!.x + 20, box!.y + box!.height - 20);
  const t0 = await applet(page).evaluate((el) => {
    const a = el as unknown as { flush(): number; getState(): { t: number } };
    a.flush();
    return a.getState().t;
  });
  await expect.poll(async () => (await getState(page)).t).not.toBe(t0);
  await expect(page.getByRole("button", { name: "Pause" })).toBeVisible();
});

test("Escape during a drag goes back to the drag's start, keeping a pan made before it", async ({ page }) => {
  const box = await applet(page).locator("canvas.scene").boundingBox();
  const empty = { x: box!.x + 30, y: box!.y + box!.height - 30 };
  await page.mouse.move(empty.x, empty.y);
  await page.mouse.down();
  await page.mouse.move(empty.x + 40, empty.y - 20, { steps: 4 });
  await page.mouse.up();
  const panned = await getState(page);
  const q1 = await handleCenter(page, "q1");
  await page.mouse.move(q1.x, q1.y);
  await page.mouse.down();
  await page.mouse.move(q1.x + 40, q1.y + 30, { steps: 4 });
  await page.keyboard.press("Escape");
  await page.mouse.up();
  const after = await getState(page);
  expect(after.knots).toEqual(panned.knots);
  expect(after.view).toEqual(panned.view);
});

test("setState during a drag fires no change event and wins", async ({ page }) => {
  const q1 = await handleCenter(page, "q1");
  await page.mouse.move(q1.x, q1.y);
  await page.mouse.down();
  await page.mouse.move(q1.x + 30, q1.y + 30, { steps: 4 });
  const r = await applet(page).evaluate((el) => {
    let changes = 0;
    el.addEventListener("change", () => changes++);
    const a = el as unknown as { getState(): { knots: { p: number[] }[] }; setState(s: unknown): void };
    const s = a.getState();
    s.knots[0].p = [-3, -3];
    a.setState(s);
    return { changes, p: a.getState().knots[0].p };
  });
  await page.mouse.up();
  expect(r.changes).toBe(0);
  expect(r.p).toEqual([-3, -3]);
  expect((await getState(page)).knots[0].p).toEqual([-3, -3]);
});

test("Export JSON claims only what happened: in a frame it says what to do if the download is blocked", async ({ page, baseURL }) => {
  const host = await serveHtml(page, baseURL!, "/lms-host.html", `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>LMS</title></head><body>
<iframe title="applet" src="/index.html?embed" sandbox="allow-scripts allow-same-origin" width="1200" height="760"></iframe></body></html>`);
  await page.goto(host);
  const frame = page.frameLocator("iframe");
  const files = frame.getByRole("region", { name: "Files", exact: true });
  await frame.locator("summary", { hasText: "Exercises" }).click();
  await files.getByRole("button", { name: "Export JSON" }).click();
  await expect(files.getByRole("status")).toContainText("If nothing arrives, this course page blocks downloads");
  await expect(files.getByRole("status")).not.toContainText("Saved");
});

test("typing a knot time that shifts the Data panel's window keeps the focus and every typed character", async ({ page }) => {
  const knots = Array.from({ length: 40 }, (_, i) => ({ t: i, p: [i, Math.sin(i)], v: [1, 0], a: [0, 0] }));
  expect(await setState(page, { version: 1, mode: "piecewise", knots, t: 9.92 })).toBeNull();
  await settle(page);
  const field = applet(page).getByRole("textbox", { name: "knot 9 t", exact: true });
  await field.click();
  await field.press("Control+a");
  await field.pressSequentially("9.935", { delay: 60 });
  await field.press("Enter");
  await settle(page);
  expect((await getState(page)).knots[9].t).toBe(9.935);
  const focusInApplet = await applet(page).evaluate((el) => el.shadowRoot!.activeElement !== null);
  expect(focusInApplet).toBe(true);
});

test("a link with a tiny view far from the origin opens drawable, and zooming in far away never freezes", async ({ page }) => {
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(e.message));
  const far = 5e8;
  const knots: AppState["knots"] = [
    { t: 0, p: [far, far], v: [1, 0], a: [0, 1] },
    { t: 1, p: [far + 1, far], v: [1, 0], a: [0, -1] },
  ];
  // The parser allows such a view; before the clamp, each frame's tick loop ran past 2^53 for seconds.
  const view = { xmin: far, xmax: far + 1e-6, ymin: far, ymax: far + 1e-6 };
  await page.goto(`/#${encodeHash({ ...(await getState(page)), knots, view })}`);
  await settle(page);
  const opened = (await getState(page)).view;
  expect(opened.xmax - opened.xmin, "widened to a drawable span").toBeGreaterThanOrEqual(1e-9 * far);
  expect(opened.xmin).toBeLessThanOrEqual(far + 5e-7);
  expect(opened.xmax).toBeGreaterThanOrEqual(far + 5e-7);
  // A frame is drawn, without an error (the old loop blocked for seconds, then threw: `errors`
  // is checked at the end); how long it takes is not a test's business.
  const drawn = await applet(page).evaluate((el) => {
    const a = el as unknown as { flush(): number; setState(s: unknown): void; getState(): unknown; drawStats(): { frames: number } };
    const before = a.drawStats().frames;
    a.setState(a.getState());
    a.flush();
    return a.drawStats().frames - before;
  });
  expect(drawn).toBeGreaterThan(0);

  // Ctrl + wheel zooms in as far as that distance allows, then says so.
  const box = (await applet(page).locator("canvas").first().boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 30; i++) {
    await page.keyboard.down("Control");
    await page.mouse.wheel(0, -400);
    await page.keyboard.up("Control");
  }
  await settle(page);
  const zoomed = (await getState(page)).view;
  expect(zoomed.xmax - zoomed.xmin).toBeGreaterThanOrEqual(1e-9 * far);
  expect(Object.values(zoomed).every(Number.isFinite)).toBe(true);
  expect(errors).toEqual([]);
});
