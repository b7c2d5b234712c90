/**
 * A panel in a closed section waits until it opens: the Data grid builds no rows and the
 * Exercises no sections while nobody can see them. It never shows a stale value for that: opening
 * the section brings it up to date, and `el.flush()` updates it even while it stays closed (test
 * authors read it after flush(), as the README says), also right after a change with no frame
 * in between.
 */
import { expect, test, type Locator } from "@playwright/test";
import { getState, settle } from "./helpers";

/** The value of the Data grid's input named `name`, read in the shadow tree (null: not built). */
function dataValue(el: Locator, name: string): Promise<string | null> {
  return el.evaluate((host, name) => (host.shadowRoot!.querySelector(`details.fold[data-name="Data"] input[aria-label="${name}"]`) as HTMLInputElement | null)?.value ?? null, name);
}

/** How many inputs a section holds, and whether it is open. */
function section(el: Locator, name: string): Promise<{ open: boolean; inputs: number }> {
  return el.evaluate((host, name) => {
    const d = host.shadowRoot!.querySelector(`details.fold[data-name="${name}"]`) as HTMLDetailsElement;
    return { open: d.open, inputs: d.querySelectorAll("input").length };
  }, name);
}

test("closed sections build nothing until opened, catch up when opened, and flush() updates them while closed", async ({ page }) => {
  await page.goto("/");
  const el = page.locator("quintic-hermite-applet");
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  // Drawn and interactive, yet nothing built behind the closed Data and Exercises sections.
  expect(await section(el, "Data")).toEqual({ open: false, inputs: 0 });
  expect(await section(el, "Exercises")).toEqual({ open: false, inputs: 0 });

  // flush() right after a change, with no frame in between (an earlier flush() had emptied the queue).
  for (const x of [7.25, -3.5]) {
    await el.evaluate((host, x) => {
      const a = host as unknown as { getState(): { knots: { p: number[] }[] }; setState(s: unknown): void; flush(): number };
      a.flush();
      const s = a.getState();
      s.knots[1].p = [x, s.knots[1].p[1]];
      a.setState(s);
      a.flush();
    }, x);
    expect(await section(el, "Data")).toMatchObject({ open: false });
    expect(Number(await dataValue(el, "p1 x"))).toBe(x);
  }

  // A change while closed, no flush: opening the section shows the new value.
  await el.evaluate((host) => {
    const a = host as unknown as { getState(): { knots: { p: number[] }[] }; setState(s: unknown): void };
    const s = a.getState();
    s.knots[1].p = [4.5, s.knots[1].p[1]];
    a.setState(s);
  });
  await settle(page);
  await el.locator("details.fold[data-name='Data'] > summary").click();
  await expect(el.getByRole("textbox", { name: "p1 x", exact: true })).toHaveValue("4.5");
  expect((await getState(page)).knots[1].p[0]).toBe(4.5);

  // The Exercises are built when their section first opens.
  await el.locator("details.fold[data-name='Exercises'] > summary").click();
  await expect.poll(async () => (await section(el, "Exercises")).inputs).toBeGreaterThan(0);
});
