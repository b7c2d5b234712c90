/**
 * The element's `input` and `change` events carry the state of their moment as `detail` (what
 * getState() gave then), however late a listener reads it, and one copy per event (the element
 * makes it when first read, see state-event.ts; this checks what listeners can rely on).
 */
import { expect, test } from "@playwright/test";
import { handleCenter, settle } from "./helpers";

test("input and change events carry the state of their moment, read at once or after later edits", async ({ page }) => {
  await page.goto("/");
  const el = page.locator("quintic-hermite-applet");
  await expect(el.getByRole("button", { name: /^q3[:,]/ })).toBeAttached();
  await el.evaluate((host) => {
    const w = window as unknown as { seen: { kind: string; now: string; ev: CustomEvent }[] };
    w.seen = [];
    for (const kind of ["input", "change"]) {
      host.addEventListener(kind, (ev) => w.seen.push({ kind, now: JSON.stringify((host as unknown as { getState(): unknown }).getState()), ev: ev as CustomEvent }));
    }
  });
  const from = await handleCenter(page, "q3");
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + 50, from.y - 30, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const result = await page.evaluate(() => {
    const w = window as unknown as { seen: { kind: string; now: string; ev: CustomEvent }[] };
    // read every detail only now, after the whole drag: each must still be its own moment's state
    return w.seen.map(({ kind, now, ev }) => ({ kind, same: JSON.stringify(ev.detail) === now, stable: ev.detail === ev.detail, p1: (ev.detail as { knots: { p: number[] }[] }).knots[1].p[0] }));
  });
  expect(result.filter((r) => r.kind === "input").length).toBeGreaterThan(2);
  expect(result.at(-1)!.kind).toBe("change");
  expect(result.every((r) => r.same), "every detail is the state when its event was sent").toBe(true);
  expect(result.every((r) => r.stable), "one copy per event").toBe(true);
  // the moves' states differ from one another: no detail shows a later state
  expect(new Set(result.map((r) => r.p1)).size).toBeGreaterThan(2);
});
