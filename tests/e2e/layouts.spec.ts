/**
 * The applet where the page sizes it by its content: a table cell, a flex row, a grid cell and
 * an inline-block. It takes a usable width (320 px, or the container's where less) instead of
 * collapsing to 0–30 px, works there (drawn, draggable), and the page can still size it with CSS.
 * Screenshots go to $SHOTS when it is set.
 */
import { expect, test, type Page } from "@playwright/test";
import { getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";
import { expectDrawn, serveHtml } from "./fixtures/pages";

const TAG = (id: string, extra = "") => `<quintic-hermite-applet id="${id}" ${extra}></quintic-hermite-applet>`;
const TEXT = "<p>Text beside the applet, long enough to wrap a few times in the column and to take any room it is given.</p>";

/** The hosts: each applet in its container, in a 720 px column. */
const BODY = `
<table><tr><td>Figure 6</td><td>${TAG("in-table")}</td></tr></table>
<div style="display:flex;gap:8px">${TEXT}${TAG("in-flex")}</div>
<div style="display:grid;grid-template-columns:auto auto;gap:8px"><p>Grid</p>${TAG("in-grid", 'theme="dark"')}</div>
<span style="display:inline-block">${TAG("in-inline-block", 'controls="minimal"')}</span>
<div style="display:flex;width:250px">${TAG("narrow-flex", 'controls="none"')}</div>
<div style="display:grid;grid-template-columns:auto;width:250px">${TAG("narrow-grid", 'controls="none"')}</div>
<div style="display:flex">${TAG("sized-width", 'style="width:500px" controls="none"')}</div>
<div style="display:flex">${TAG("sized-flex", 'style="flex:1" controls="none"')}</div>
<div>${TAG("in-block", 'controls="none"')}</div>`;

// overflow-anchor: none — after a drag the applet shows its kept-work note (31 px, at its foot); with
// scroll anchoring the browser then scrolls the page by that much (its anchor is below the table),
// which moves the handle on screen after the gesture, not during it.
async function open(page: Page, baseURL: string | undefined, width: number): Promise<void> {
  await page.setViewportSize({ width, height: 800 });
  const html = `<!doctype html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>Layouts</title><script src="/quintic-hermite-applet.js" defer></script><style>html{overflow-anchor:none}body{margin:0;font:16px serif}.col{max-width:720px;margin:0 auto;padding:0 8px}</style></head><body><div class="col">${BODY}</div></body></html>`;
  await page.goto(await serveHtml(page, baseURL!, `/layouts-${width}.html`, html));
  await page.waitForFunction(() => customElements.get("quintic-hermite-applet") !== undefined);
  // Those out of view start when they near it; flush() starts them now.
  await page.evaluate(() => document.querySelectorAll("quintic-hermite-applet").forEach((a) => (a as unknown as { flush(): number }).flush()));
  await settle(page);
}

const width = (page: Page, id: string) => page.locator(`#${id}`).evaluate((e) => e.getBoundingClientRect().width);

for (const viewport of [1280, 390]) {
  test(`at ${viewport} px: 320 px wide in a table cell, a flex row, a grid cell and an inline-block; the container's width where less; CSS still sizes it`, async ({ page, baseURL }) => {
    const errors = watchErrors(page);
    await open(page, baseURL, viewport);
    const column = await page.locator(".col").evaluate((c) => c.clientWidth - 16);
    for (const id of ["in-table", "in-flex", "in-inline-block"]) expect(await width(page, id), id).toBeCloseTo(320, 0);
    // An auto grid column shares the free room out: at least 320.
    expect(await width(page, "in-grid")).toBeGreaterThanOrEqual(320);
    for (const id of ["narrow-flex", "narrow-grid"]) expect(await width(page, id), id).toBeCloseTo(250, 0);
    expect(await width(page, "sized-width")).toBeCloseTo(Math.min(500, column), 0);
    expect(await width(page, "sized-flex")).toBeCloseTo(column, 0);
    expect(await width(page, "in-block")).toBeCloseTo(column, 0);
    for (const id of ["in-table", "in-flex", "in-grid", "in-inline-block", "narrow-flex"]) {
      const el = page.locator(`#${id}`);
      await expectDrawn(el);
      // Nothing inside sticks out sideways: the applet's own box holds its toolbar and canvas.
      expect(await el.evaluate((e) => e.shadowRoot!.querySelector(".applet")!.scrollWidth <= e.getBoundingClientRect().width + 1), id).toBe(true);
    }
    if (process.env.SHOTS) await page.screenshot({ path: `${process.env.SHOTS}/layouts-${viewport}.png`, fullPage: true });
    errors.expectClean();
  });
}

test("in a table cell and a flex row a dragged handle follows the pointer", async ({ page, baseURL }) => {
  await open(page, baseURL, 1280);
  for (const id of ["in-table", "in-flex"]) {
    const el = page.locator(`#${id}`);
    await el.scrollIntoViewIfNeeded();
    const before = await getState(page, `#${id}`);
    const q1 = await handleCenter(page, "q1", el);
    const to = { x: q1.x + 20, y: q1.y + 15 };
    await mouseDrag(page, q1, to);
    expect((await getState(page, `#${id}`)).knots[0].v, id).not.toEqual(before.knots[0].v);
    const at = await handleCenter(page, "q1", el);
    expect(Math.hypot(at.x - to.x, at.y - to.y), id).toBeLessThanOrEqual(1);
  }
});
