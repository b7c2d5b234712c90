/**
 * The basis plot's H0–H5 toggles stay in view and usable wherever a minimal applet goes: a 320–400
 * px column (the side panel under the stage) and the applet's own 340 px side column beside the
 * stage (the lesson page at 1280 px, and an applet just wide enough for that layout, with the
 * cubic's extra legend line).
 */
import { expect, test, type Locator, type Page } from "@playwright/test";
import { serveHtml } from "./fixtures/pages";
import { getState, settle } from "./helpers";

const MODULE = '<script type="module" src="/quintic-hermite-applet.js"></script>';

async function column(page: Page, baseURL: string, width: number, attrs = 'controls="minimal"'): Promise<Locator> {
  const html = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Column</title>${MODULE}</head><body style="margin:0"><div style="width:${width}px"><quintic-hermite-applet ${attrs}></quintic-hermite-applet></div></body></html>`;
  await page.goto(await serveHtml(page, baseURL, `/column-${width}.html`, html));
  const el = page.locator("quintic-hermite-applet");
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  return el;
}

/** Every H toggle lies inside the applet and inside the side panel's visible box, and a point at its centre hits it. */
async function expectTogglesInView(el: Locator, what: string): Promise<void> {
  const problems = await el.evaluate((host) => {
    const root = host.shadowRoot!;
    const inside = (b: DOMRect, o: DOMRect) => b.left >= o.left - 0.5 && b.right <= o.right + 0.5 && b.top >= o.top - 0.5 && b.bottom <= o.bottom + 0.5;
    const applet = root.querySelector(".applet")!.getBoundingClientRect();
    const side = root.querySelector(".side")!.getBoundingClientRect();
    const main = root.querySelector(".main") as HTMLElement;
    const out: string[] = main.scrollWidth > main.clientWidth + 1 ? [`.main overflows by ${main.scrollWidth - main.clientWidth} px`] : [];
    for (const label of root.querySelectorAll(".toggles label")) {
      const b = label.getBoundingClientRect();
      const hit = root.elementFromPoint(b.left + b.width / 2, b.top + b.height / 2);
      if (!inside(b, applet) || !inside(b, side) || !hit || !label.contains(hit)) out.push(`${label.textContent} at ${Math.round(b.left)},${Math.round(b.top)}–${Math.round(b.right)},${Math.round(b.bottom)}`);
    }
    return out;
  });
  expect(problems, what).toEqual([]);
}

test("in a 320–400 px column every H0–H5 toggle is in view and works", async ({ page, baseURL }) => {
  for (const width of [320, 340, 360, 380, 400]) {
    const el = await column(page, baseURL!, width);
    await el.locator(".side").scrollIntoViewIfNeeded();
    await expectTogglesInView(el, `${width} px column`);
  }
  const h5 = page.locator("quintic-hermite-applet").getByRole("checkbox", { name: "H5" });
  await h5.click();
  expect((await getState(page)).basis.quintic[5]).toBe(false);
});

test("beside the stage (the applet's own 340 px side column) the toggles stay in view, with the cubic's legend line too", async ({ page, baseURL }) => {
  for (const [width, attrs] of [[761, 'controls="minimal" cubic'], [820, 'controls="minimal" basis="1 4"'], [900, ""]] as const) {
    const el = await column(page, baseURL!, width, attrs);
    await expectTogglesInView(el, `${width} px applet ${attrs}`);
    const h4 = el.getByRole("checkbox", { name: "H4" });
    const before = (await getState(page)).basis.quintic[4];
    await h4.click();
    expect((await getState(page)).basis.quintic[4]).toBe(!before);
  }
});
