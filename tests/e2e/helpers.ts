import { expect, type Locator, type Page } from "@playwright/test";
import type { AppState } from "../../src/model/state";

/** The first applet on the page (or the one matching `selector`). */
export function applet(page: Page, selector = "quintic-hermite-applet"): Locator {
  return page.locator(selector).first();
}

/** Reads the applet's state through its public API. */
export async function getState(page: Page, selector = "quintic-hermite-applet"): Promise<AppState> {
  return page.locator(selector).first().evaluate((el) => (el as unknown as { getState(): AppState }).getState());
}

/** Calls setState; resolves to the error message when it throws, else null. */
export async function setState(page: Page, state: unknown, selector = "quintic-hermite-applet"): Promise<string | null> {
  return page.locator(selector).first().evaluate((el, s) => {
    try {
      (el as unknown as { setState(s: unknown): void }).setState(s);
      return null;
    } catch (e) {
      return String((e as Error).message);
    }
  }, state);
}

/** Waits until the applet has drawn its pending frame. */
export async function settle(page: Page, selector = "quintic-hermite-applet"): Promise<void> {
  await page.locator(selector).first().evaluate(
    (el) => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))),
  );
}

/** The page coordinates of a handle: the centre of its focusable element over the canvas. */
export async function handleCenter(page: Page, name: string | RegExp, scope?: Locator): Promise<{ x: number; y: number }> {
  await settle(page);
  const root = scope ?? page;
  const button = root.getByRole("button", { name: typeof name === "string" ? new RegExp(`^${name}[:,]`) : name });
  const box = await button.boundingBox();
  expect(box, `handle ${String(name)} has a box`).not.toBeNull();
  return { x: box!.x + box!.width / 2, y: box!.y + box!.height / 2 };
}

/**
 * World → page coordinates, computed independently of the applet's code from the canvas box
 * and state.view: the view rectangle fitted into the canvas, centred, equal scale, y up.
 */
export async function worldToPage(page: Page, p: readonly [number, number], selector = "quintic-hermite-applet"): Promise<{ x: number; y: number }> {
  const state = await getState(page, selector);
  const box = await page.locator(selector).first().locator("canvas.scene").boundingBox();
  expect(box).not.toBeNull();
  const { xmin, xmax, ymin, ymax } = state.view;
  const scale = Math.min(box!.width / (xmax - xmin), box!.height / (ymax - ymin));
  const cx = (xmin + xmax) / 2;
  const cy = (ymin + ymax) / 2;
  return { x: box!.x + box!.width / 2 + (p[0] - cx) * scale, y: box!.y + box!.height / 2 - (p[1] - cy) * scale };
}

/** Drags with the mouse from `from` to `to` in `steps` moves. */
export async function mouseDrag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, steps = 8): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps });
  await page.mouse.up();
}

/** Drags with one finger (Chrome DevTools touch events) from `from` to `to`. */
export async function touchDrag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, steps = 8): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
  for (let i = 1; i <= steps; i++) {
    const x = from.x + ((to.x - from.x) * i) / steps;
    const y = from.y + ((to.y - from.y) * i) / steps;
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x, y, id: 1 }] });
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await cdp.detach();
}

/** Collects page errors and console errors; call `expectClean()` at the end of a test. */
export function watchErrors(page: Page): { errors: string[]; expectClean(): void } {
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(`pageerror: ${e.message}`));
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(`console: ${m.text()}`);
  });
  return { errors, expectClean: () => expect(errors).toEqual([]) };
}

/**
 * Opens every collapsible section of the side column (Data, Power form, Exercises, …) of each
 * applet on the page, as a reader would by clicking their names; the applet remembers it for
 * the tab's session, so a reload keeps them open.
 */
export async function openSections(page: Page): Promise<void> {
  await page.locator("quintic-hermite-applet").evaluateAll((els) => {
    for (const el of els) for (const d of el.shadowRoot!.querySelectorAll("details.fold")) (d as HTMLDetailsElement).open = true;
  });
  await settle(page);
}

/** Opens every side section of every applet on the page and brings them up to date (flush()). */
export async function openAllSections(page: Page): Promise<void> {
  await page.locator("quintic-hermite-applet").evaluateAll((els) => {
    for (const el of els) {
      for (const d of el.shadowRoot!.querySelectorAll("details.fold")) (d as HTMLDetailsElement).open = true;
      (el as unknown as { flush(): void }).flush();
    }
  });
  await settle(page);
}
