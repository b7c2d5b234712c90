/**
 * What start-up leaves for later (issue 30), and that nothing is lost to it: what a closed part
 * shows is built when it first opens (the end-condition table, the exact power form, the Keyboard
 * shortcuts dialog) or by `el.flush()`; beside the stage the side column's contents wait for an
 * idle moment (styles.css, `.side.later`) without moving anything, and a focus, a pointer or
 * `flush()` brings them at once. Below the stage (a phone) they never wait: there they give the
 * applet its height.
 */
import { expect, test, type Locator } from "@playwright/test";
import { applet, settle } from "./helpers";

/** What the shadow tree holds of the deferred parts now. */
function built(el: Locator): Promise<{ conditions: number; exact: number; dialog: number }> {
  return el.evaluate((host) => {
    const r = host.shadowRoot!;
    return {
      conditions: r.querySelectorAll("details.conditions-fold table").length,
      exact: r.querySelectorAll("details.power-exact").length,
      dialog: r.querySelectorAll("dialog.shortcuts").length,
    };
  });
}

/** Puts the side column back in its waiting state (as before the applet's first idle moment); returns the applet's height before and after, and whether the H0 checkbox is then rendered. */
function waitAgain(el: Locator): Promise<{ before: number; after: number; h0Shown: boolean }> {
  return el.evaluate((host) => {
    const r = host.shadowRoot!;
    const before = host.getBoundingClientRect().height;
    r.querySelector(".side")!.classList.add("later");
    const after = host.getBoundingClientRect().height;
    const h0 = [...r.querySelectorAll("label.check")].find((l) => l.textContent === "H0")!;
    return { before, after, h0Shown: h0.checkVisibility() };
  });
}

test.describe("on a phone", () => {
  test.use({ viewport: { width: 390, height: 844 } });

  test("a closed part is built when it first opens: the end conditions, the exact power form, the shortcuts list", async ({ page }) => {
    await page.goto("/");
    const el = applet(page);
    await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
    await settle(page);
    // Below the stage the explaining views start closed: nothing behind them yet.
    expect(await built(el)).toEqual({ conditions: 0, exact: 0, dialog: 0 });

    await el.locator("details.conditions-fold > summary").click();
    const table = el.getByRole("table", { name: /End conditions/ });
    await expect(table).toBeVisible();
    await expect(table.getByRole("cell", { name: "H2″(0) = 1" })).toBeVisible();

    await el.locator("details.fold[data-name='Power form'] > summary").click();
    await expect(el.locator("details.power-exact > summary")).toHaveText("The linear system, exactly");

    await el.getByRole("button", { name: "Fit" }).focus();
    await page.keyboard.press("?");
    await expect(el.getByRole("dialog", { name: "Keyboard shortcuts" })).toBeVisible();
    expect(await built(el)).toEqual({ conditions: 1, exact: 1, dialog: 1 });
  });

  test("flush() builds what waits behind a closed section, which stays closed", async ({ page }) => {
    await page.goto("/");
    const el = applet(page);
    await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
    await el.evaluate((host) => (host as unknown as { flush(): number }).flush());
    expect(await built(el)).toMatchObject({ conditions: 1, exact: 1 });
    const open = await el.evaluate((host) => [...host.shadowRoot!.querySelectorAll<HTMLDetailsElement>("details.conditions-fold, details.fold[data-name='Power form']")].map((d) => d.open));
    expect(open).toEqual([false, false]);
  });

  test("below the stage the side column never waits: its contents give the applet its height", async ({ page }) => {
    await page.goto("/");
    const el = applet(page);
    await el.evaluate((host) => (host as unknown as { flush(): number }).flush());
    const r = await waitAgain(el);
    expect(r.after).toBe(r.before);
    expect(r.h0Shown).toBe(true);
  });
});

test("beside the stage the side column waits without moving anything; a focus and flush() bring it, its plot drawn", async ({ page }) => {
  await page.goto("/");
  const el = applet(page);
  await el.evaluate((host) => (host as unknown as { flush(): number }).flush());
  // Waiting, its contents are neither rendered nor focusable, and the applet keeps its height.
  const r = await waitAgain(el);
  expect(r.after).toBe(r.before);
  expect(r.h0Shown).toBe(false);
  // The focus entering the applet brings them (so Tab reaches them).
  await el.getByRole("button", { name: "Fit" }).focus();
  await expect(el.getByRole("checkbox", { name: "H0" })).toBeVisible();
  expect(await el.evaluate((host) => host.shadowRoot!.querySelector(".side")!.className)).toBe("side");

  // A new applet flushed in the task that adds it: the column shown and the basis plot drawn at once.
  const plot = await page.evaluate(() => {
    const a = document.createElement("quintic-hermite-applet");
    a.setAttribute("remember", "off");
    document.querySelector("main")!.append(a);
    (a as unknown as { flush(): number }).flush();
    const canvas = a.shadowRoot!.querySelector("canvas.plot") as HTMLCanvasElement;
    const data = canvas.getContext("2d")!.getImageData(0, 0, canvas.width, canvas.height).data;
    let inked = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) inked++;
    return { side: a.shadowRoot!.querySelector(".side")!.className, width: canvas.width, inked };
  });
  expect(plot.side).toBe("side");
  expect(plot.width).toBeGreaterThan(100);
  expect(plot.inked).toBeGreaterThan(1000);
});
