/**
 * The element's properties, as React 19, Vue 3, Svelte, Angular and Lit use them: each attribute
 * is a property of the same name (`name in element`, so frameworks assign it), reading and
 * writing the attribute; no internal member can be overwritten from outside; a property set
 * before the element is defined is taken up when it is; a bad value is shown and changes nothing.
 */
import { expect, test, type Locator, type Page } from "@playwright/test";
import { QuinticSpline } from "../../src/core/index";
import { getState, handleCenter, mouseDrag, openSections, settle, watchErrors, worldToPage } from "./helpers";
import { expectDrawn, pastePage } from "./fixtures/pages";

const SCRIPT = '<script src="quintic-hermite-applet.js" defer></script>';
const HANDLES: [number, number][] = [[0, 0], [1, 0.5], [0.5, 2], [4, 1], [5, 0], [3.5, -1]];
const HANDLES_TEXT = "0,0 1,0.5 0.5,2 4,1 5,0 3.5,-1";
const KNOTS = [
  { t: 0, p: [0, 0], v: [1, 2], a: [0, -2] },
  { t: 1, p: [2, 1], v: [2, 0], a: [-1, 0] },
  { t: 2, p: [4, 0], v: [1, -2], a: [0, 2] },
];
const NAMES = ["handles", "knots", "mode", "basis", "cubic", "septic", "readonly", "locked", "controls", "view", "theme", "state", "remember"];

async function open(page: Page, body = '<quintic-hermite-applet id="a"></quintic-hermite-applet>'): Promise<Locator> {
  await pastePage(page, test.info().project.use.baseURL!, `${SCRIPT}\n${body}`, `/properties-${test.info().testId}.html`);
  const el = page.locator("quintic-hermite-applet").first();
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  return el;
}

/** Sets property `name` of the first applet to `value` (evaluated in the page) and draws. */
async function setProp(el: Locator, name: string, value: unknown): Promise<void> {
  await el.evaluate((e, [n, v]) => {
    (e as unknown as Record<string, unknown>)[n as string] = v;
    (e as unknown as { flush(): number }).flush();
  }, [name, value] as const);
}

/** The public API beside the attributes' properties: the only other names on the element's prototypes. */
const API = ["attributeChangedCallback", "connectedCallback", "constructor", "disconnectedCallback", "drawStats", "fit", "flush", "getState", "redo", "setState", "undo"];

/** Every name the element adds to HTMLElement: its own and those on its prototypes up to HTMLElement.prototype, sorted. */
function addedNames(el: Locator): Promise<string[]> {
  return el.evaluate((e) => {
    const names = new Set(Object.getOwnPropertyNames(e));
    for (let p = Object.getPrototypeOf(e); p && p !== HTMLElement.prototype; p = Object.getPrototypeOf(p)) {
      for (const n of [...Object.getOwnPropertyNames(p), ...Object.getOwnPropertySymbols(p).map(String)]) names.add(n);
    }
    return [...names].sort();
  });
}

test("every attribute is a property of the same name; the element has no own property and no public internal", async ({ page }) => {
  const el = await open(page);
  expect(await addedNames(el), "the attributes' properties and the public API, nothing else").toEqual([...new Set([...NAMES, ...API])].sort());
  const shape = await el.evaluate((e, names) => {
    const proto = Object.getPrototypeOf(e);
    const accessors = names.filter((n) => {
      let p = proto;
      while (p && !Object.getOwnPropertyDescriptor(p, n)) p = Object.getPrototypeOf(p);
      const d = p && Object.getOwnPropertyDescriptor(p, n);
      return n in e && typeof d?.get === "function" && typeof d?.set === "function";
    });
    return {
      accessors,
      observed: (customElements.get("quintic-hermite-applet") as unknown as { observedAttributes: string[] }).observedAttributes,
      own: Object.getOwnPropertyNames(e),
      methods: Object.getOwnPropertyNames(proto).sort(),
    };
  }, NAMES);
  expect(shape.accessors).toEqual(NAMES);
  expect(shape.observed).toEqual(NAMES);
  expect(shape.own, "no instance field but #private ones").toEqual([]);
  expect(shape.methods).toEqual(API);
  // After a drag (gestures, history, panels all at work) still nothing of its own.
  const q1 = await handleCenter(page, "q1", el);
  await mouseDrag(page, q1, { x: q1.x + 30, y: q1.y - 20 });
  expect(await el.evaluate((e) => Object.getOwnPropertyNames(e))).toEqual([]);
});

test("after every feature has run (t marker scrub, a typed fraction, Undo, the Export dialog, printing) the element still has nothing public but its API", async ({ page }) => {
  const errors = watchErrors(page);
  const el = await open(page, `<quintic-hermite-applet id="a" handles="${HANDLES_TEXT}"></quintic-hermite-applet>`);
  const expected = [...new Set([...NAMES, ...API])].sort();
  // Scrub the t marker along the curve (issue 26's cursor drag).
  const s = await getState(page);
  const spline = new QuinticSpline(s.knots);
  await mouseDrag(page, await worldToPage(page, spline.point(s.t)), await worldToPage(page, spline.point(s.t + 0.2)));
  await settle(page);
  expect((await getState(page)).t).toBeCloseTo(s.t + 0.2, 2);
  // A typed fraction applied with Enter (exact input), then Undo.
  await openSections(page);
  const field = el.getByRole("textbox", { name: "p0 x", exact: true });
  await field.fill("1/3");
  await field.press("Enter");
  expect((await getState(page)).knots[0].p[0]).toBe(1 / 3);
  await el.getByRole("button", { name: "Undo", exact: true }).click();
  expect((await getState(page)).knots[0].p[0]).toBe(0);
  // The Export dialog, built at its first opening.
  await el.getByRole("button", { name: "Export", exact: true }).click();
  await expect(el.getByRole("dialog", { name: "Export figure" })).toBeVisible();
  await page.keyboard.press("Escape");
  // Printing: the print layout's redraw.
  await page.emulateMedia({ media: "print" });
  await el.evaluate((e) => (e as unknown as { flush(): number }).flush());
  await page.emulateMedia({ media: "screen" });
  expect(await addedNames(el)).toEqual(expected);
  expect(await el.evaluate((e) => Object.getOwnPropertyNames(e))).toEqual([]);
  errors.expectClean();
});

test("a framework assigning every name as a property (React 19, Vue 3) overwrites nothing: drawn, draggable, no error", async ({ page }) => {
  const errors = watchErrors(page);
  const el = await open(page);
  // What a template with every attribute written as text makes React or Vue do.
  for (const [name, value] of Object.entries({ handles: HANDLES_TEXT, mode: "segment", basis: "0 5", cubic: true, readonly: false, locked: "q0 q3", controls: "full", theme: "light" })) {
    await setProp(el, name, value);
  }
  await expectDrawn(el);
  const before = await getState(page);
  expect(before.knots[0].v).toEqual([1, 0.5]);
  expect(before.basis.cubic).toBe(true);
  const q1 = await handleCenter(page, "q1", el);
  await mouseDrag(page, q1, { x: q1.x + 30, y: q1.y - 20 });
  expect((await getState(page)).knots[0].v).not.toEqual(before.knots[0].v);
  await el.evaluate((e) => (e as unknown as { flush(): number }).flush());
  errors.expectClean();
});

test("properties read and write their attributes: text, lists and pairs as words, objects as JSON; null removes", async ({ page }) => {
  const el = await open(page);
  const attr = (name: string) => el.evaluate((e, n) => e.getAttribute(n), name);
  const prop = (name: string) => el.evaluate((e, n) => (e as unknown as Record<string, unknown>)[n], name);

  await setProp(el, "handles", HANDLES);
  expect(await attr("handles")).toBe(HANDLES_TEXT);
  expect(await prop("handles")).toBe(HANDLES_TEXT);
  expect((await getState(page)).knots.map((k) => k.p)).toEqual([[0, 0], [4, 1]]);

  await setProp(el, "basis", [0, 5]);
  expect(await attr("basis")).toBe("0 5");
  expect((await getState(page)).basis.quintic).toEqual([true, false, false, false, false, true]);

  await setProp(el, "locked", ["q0", "q3"]);
  expect(await attr("locked")).toBe("q0 q3");

  await setProp(el, "view", [-1, 6, -2, 3]);
  expect(await attr("view")).toBe("-1 6 -2 3");
  const view = (await getState(page)).view;
  expect(view.xmax - view.xmin).toBeGreaterThanOrEqual(7 - 1e-9); // the asked-for rectangle fits inside

  await setProp(el, "cubic", true);
  expect(await attr("cubic")).toBe("");
  expect(await prop("cubic")).toBe(true);
  expect((await getState(page)).basis.cubic).toBe(true);
  await setProp(el, "cubic", false);
  expect(await attr("cubic")).toBeNull();
  expect((await getState(page)).basis.cubic).toBe(false);
  await setProp(el, "readonly", "false"); // a string is the attribute's text: "false" is false
  expect(await prop("readonly")).toBe(false);

  await setProp(el, "knots", KNOTS);
  expect(JSON.parse((await attr("knots"))!)).toEqual(KNOTS);
  const chain = await getState(page);
  expect(chain.mode).toBe("piecewise");
  expect(chain.knots.map((k) => k.p)).toEqual(KNOTS.map((k) => k.p));

  const wanted = { ...chain, t: 1.5, comb: true };
  await setProp(el, "state", wanted);
  expect(JSON.parse((await attr("state"))!)).toEqual(wanted);
  expect((await getState(page)).t).toBe(1.5);
  expect((await getState(page)).comb).toBe(true);

  await setProp(el, "controls", "none");
  expect(await attr("controls")).toBe("none");
  await expect(el.getByRole("toolbar", { name: "Applet controls" })).toBeHidden();
  await setProp(el, "controls", null);
  expect(await attr("controls")).toBeNull();
  await expect(el.getByRole("toolbar", { name: "Applet controls" })).toBeVisible();

  await setProp(el, "theme", "dark");
  expect(await attr("theme")).toBe("dark");
  await setProp(el, "view", undefined);
  expect(await attr("view")).toBeNull();
  expect(await prop("view")).toBeNull();
});

test("a bad property value is shown like a bad attribute and changes nothing; a good one clears the message", async ({ page }) => {
  const errors = watchErrors(page);
  const el = await open(page, `<quintic-hermite-applet handles="${HANDLES_TEXT}"></quintic-hermite-applet>`);
  const alert = el.getByRole("alert");
  const before = await getState(page);

  await setProp(el, "mode", "bogus");
  await expect(alert).toContainText('Attribute mode: expected "segment", "piecewise"');
  expect(await getState(page)).toEqual(before);

  await el.evaluate((e) => {
    const circular: Record<string, unknown> = { version: 1 };
    circular.self = circular;
    (e as unknown as { state: unknown }).state = circular;
  });
  await expect(alert).toContainText("Property state: expected JSON text or an object, got an object JSON can't write");
  expect(await el.evaluate((e) => e.hasAttribute("state"))).toBe(false);

  await el.evaluate((e) => ((e as unknown as { handles: unknown }).handles = () => 1));
  await expect(alert).toContainText("Property handles: expected text or a list, got a function");
  expect(await el.evaluate((e) => e.getAttribute("handles"))).toBe(HANDLES_TEXT);

  await setProp(el, "handles", [[Number.NaN, 0], ...HANDLES.slice(1)]);
  await expect(alert).toContainText("Attribute handles: q0 x");
  await settle(page);
  expect(await getState(page)).toEqual(before);

  await setProp(el, "mode", null);
  await setProp(el, "state", null);
  await setProp(el, "handles", HANDLES);
  await expect(alert).toBeHidden();
  expect(await getState(page)).toEqual(before);
  await expectDrawn(el);
  errors.expectClean();
});

test("a property set before the script loaded (a framework rendered first) is taken up when the element is defined", async ({ page }) => {
  const errors = watchErrors(page);
  // No script yet: the element is an HTMLUnknownElement-like HTMLElement, and the properties land on it as plain fields.
  await pastePage(page, test.info().project.use.baseURL!, '<quintic-hermite-applet id="early"></quintic-hermite-applet>', "/properties-early.html");
  await page.evaluate(([handles, knots]) => {
    const el = document.getElementById("early") as unknown as Record<string, unknown>;
    el.handles = handles;
    el.cubic = true;
    el.knots = knots;
    el.mode = "segment"; // knots + mode="segment": the chain's first segment
  }, [HANDLES, KNOTS] as const);
  expect(await page.evaluate(() => Object.getOwnPropertyNames(document.getElementById("early")).sort())).toEqual(["cubic", "handles", "knots", "mode"]);
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        const s = document.createElement("script");
        s.src = "quintic-hermite-applet.js";
        s.onload = () => resolve();
        document.head.append(s);
      }),
  );
  const el = page.locator("#early");
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  const seen = await el.evaluate((e) => {
    (e as unknown as { flush(): number }).flush();
    return { own: Object.getOwnPropertyNames(e), cubic: e.getAttribute("cubic"), mode: e.getAttribute("mode"), knots: e.getAttribute("knots") };
  });
  expect(seen.own).toEqual([]);
  expect(seen.cubic).toBe("");
  expect(seen.mode).toBe("segment");
  expect(JSON.parse(seen.knots!)).toEqual(KNOTS);
  const s = await getState(page, "#early");
  expect(s.basis.cubic).toBe(true);
  expect(s.mode).toBe("segment");
  expect(s.chain?.length).toBe(3);
  await expectDrawn(el);
  errors.expectClean();
});

test("re-setting the value a property already has (a framework re-rendering) keeps the reader's edits; a new value applies", async ({ page }) => {
  const el = await open(page);
  await setProp(el, "handles", HANDLES_TEXT);
  await setProp(el, "locked", ["q0", "q3"]);
  const q1 = await handleCenter(page, "q1", el);
  await mouseDrag(page, q1, { x: q1.x + 40, y: q1.y - 30 });
  const edited = await getState(page);
  expect(edited.knots[0].v).not.toEqual([1, 0.5]);
  await setProp(el, "handles", HANDLES_TEXT);
  await setProp(el, "handles", HANDLES); // the same text, written as pairs
  await setProp(el, "locked", ["q0", "q3"]); // a new array with the same words
  expect(await getState(page)).toEqual(edited);
  await setProp(el, "handles", HANDLES.map(([x, y]) => [x + 1, y]));
  expect((await getState(page)).knots[0].p).toEqual([1, 0]);
});
