/**
 * WCAG 2.2 AA, the layout and the pixels: reflow at 320 CSS px without two-dimensional scrolling
 * (1.4.10), 200 % zoom (1.4.4), text spacing (1.4.12), focus never hidden (2.4.11), and the
 * non-text contrast of handles, curve and focus ring measured on the pixels, in light, dark and
 * forced colours (1.4.11).
 */
import { expect, test, type Browser, type Page } from "@playwright/test";
import { applet, getState, handleCenter, openAllSections, settle, worldToPage } from "./helpers";

type Look = { colorScheme: "light" | "dark"; forcedColors: "none" | "active" };

async function open(browser: Browser, url: string, viewport: { width: number; height: number }, extra: Look & { deviceScaleFactor?: number } = { colorScheme: "light", forcedColors: "none" }): Promise<{ page: Page; close(): Promise<void> }> {
  const context = await browser.newContext({ viewport, ...extra });
  const page = await context.newPage();
  await page.goto(url);
  await expect(applet(page)).toBeVisible();
  await settle(page);
  return { page, close: () => context.close() };
}

/**
 * What overflows sideways: the page scrolling horizontally; any visible element of the page or an
 * applet reaching past the viewport's left or right edge (the handle buttons over the canvas and
 * visually hidden text aside); any box that scrolls horizontally; any button or label whose text
 * is wider than the box (cut or spilling).
 */
async function sideways(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    const de = document.documentElement;
    if (de.scrollWidth > de.clientWidth) out.push(`page scrolls sideways: ${de.scrollWidth} > ${de.clientWidth}`);
    const width = de.clientWidth;
    const roots: (Document | ShadowRoot)[] = [document, ...[...document.querySelectorAll("quintic-hermite-applet")].map((e) => e.shadowRoot!)];
    const name = (el: Element): string => `<${el.tagName.toLowerCase()} class="${el.className}"> ${(el.getAttribute("aria-label") ?? el.textContent ?? "").trim().slice(0, 30)}`;
    for (const root of roots) {
      for (const el of root.querySelectorAll<HTMLElement>("*")) {
        if (el.closest(".handles, .sr-only, dialog:not([open]), [hidden], details:not([open]) > :not(summary)")) continue;
        const r = el.getBoundingClientRect();
        if (r.width === 0 || r.height === 0) continue;
        const cs = getComputedStyle(el);
        if (cs.visibility === "hidden" || cs.position === "fixed") continue;
        if (r.right > width + 0.5 || r.left < -0.5) out.push(`${name(el)} spans ${r.left.toFixed(0)}..${r.right.toFixed(0)} of ${width}`);
        if ((cs.overflowX === "auto" || cs.overflowX === "scroll") && el.scrollWidth > el.clientWidth + 1) out.push(`${name(el)} scrolls sideways`);
        if (el.matches("button, label, summary, select, th, h2, h3") && el.scrollWidth > el.clientWidth + 1) out.push(`${name(el)}: text ${el.scrollWidth} px in ${el.clientWidth} px`);
      }
    }
    return out;
  });
}

test("1.4.10 reflow: at 320 CSS px nothing scrolls sideways, on the standalone page (every section, More open) and the lesson", async ({ browser }) => {
  test.setTimeout(180_000);
  const { page, close } = await open(browser, "/", { width: 320, height: 640 });
  await openAllSections(page);
  expect(await sideways(page)).toEqual([]);
  await applet(page).getByRole("button", { name: "More" }).click();
  expect(await sideways(page)).toEqual([]);
  await applet(page).getByRole("button", { name: "More" }).click();
  await applet(page).getByRole("button", { name: "Fit" }).focus();
  await page.keyboard.press("?");
  expect(await sideways(page)).toEqual([]);
  await close();
  const lesson = await open(browser, "/lesson.html", { width: 320, height: 640 });
  await openAllSections(lesson.page);
  expect(await sideways(lesson.page)).toEqual([]);
  await lesson.close();
});

test("1.4.4 resize text: at 200 % zoom (1280 × 800 seen at 640 × 400 CSS px, device pixels doubled) nothing is cut or out of reach", async ({ browser }) => {
  test.setTimeout(120_000);
  const { page, close } = await open(browser, "/", { width: 640, height: 400 }, { colorScheme: "light", forcedColors: "none", deviceScaleFactor: 2 });
  await openAllSections(page);
  expect(await sideways(page)).toEqual([]);
  const a = applet(page);
  // every tool reachable: the toolbar's own, and those under More
  await a.getByRole("button", { name: "More" }).click();
  for (const name of ["Play", "Draw obstacle", "Export", "Undo", "Redo", "Fit"]) await expect(a.getByRole("button", { name, exact: true })).toBeVisible();
  for (const name of ["Loop", "Curvature comb", "Basis functions", "Piecewise"]) await expect(a.getByRole("checkbox", { name, exact: true })).toBeVisible();
  expect(await sideways(page)).toEqual([]);
  await close();
});

/** The text-spacing override of WCAG 1.4.12 (the bookmarklet's values), in the page and inside every applet. */
async function spaceText(page: Page): Promise<void> {
  await page.evaluate(() => {
    const css = "* { line-height: 1.5 !important; letter-spacing: 0.12em !important; word-spacing: 0.16em !important; } p { margin-bottom: 2em !important; }";
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(css);
    document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
    for (const el of document.querySelectorAll("quintic-hermite-applet")) el.shadowRoot!.adoptedStyleSheets = [...el.shadowRoot!.adoptedStyleSheets, sheet];
  });
  await settle(page);
}

test("1.4.12 text spacing: with line height 1.5, letters 0.12 em, words 0.16 em, paragraphs 2 em apart, no text is cut (desktop and phone)", async ({ browser }) => {
  test.setTimeout(120_000);
  for (const viewport of [{ width: 1280, height: 800 }, { width: 390, height: 844 }]) {
    const { page, close } = await open(browser, "/", viewport);
    await openAllSections(page);
    await spaceText(page);
    expect(await sideways(page), `${viewport.width} px`).toEqual([]);
    await close();
  }
});

/** What covers the focused element: null when its centre shows it (a handle: the canvas, nothing on top), else what is there. */
async function focusCovered(page: Page): Promise<{ name: string; covered: string | null; inView: boolean } | null> {
  return page.evaluate(() => {
    let el: Element | null = document.activeElement;
    const roots: (Document | ShadowRoot)[] = [document];
    while (el?.shadowRoot?.activeElement) {
      roots.push(el.shadowRoot);
      el = el.shadowRoot.activeElement;
    }
    if (!(el instanceof HTMLElement) || el === document.body) return null;
    const r = el.getBoundingClientRect();
    const x = r.left + r.width / 2, y = r.top + r.height / 2;
    const inView = r.bottom > 0 && r.top < innerHeight && r.right > 0 && r.left < innerWidth;
    const top = roots[roots.length - 1].elementFromPoint(x, y);
    const handle = el.matches("button.handle");
    const ok = handle ? top?.matches("canvas.scene") : !!top && (el.contains(top) || top.contains(el) || top === el.closest("label"));
    return { name: (el.getAttribute("aria-label") ?? el.textContent ?? el.tagName).trim().slice(0, 40), covered: ok ? null : `${top?.tagName.toLowerCase()}.${top?.className}`, inView };
  });
}

test("2.4.11 focus not obscured: Tab through every control (More open where it is a menu, the shortcuts and Export dialogs too), each focused one in view and on top", async ({ browser }) => {
  test.setTimeout(300_000);
  for (const viewport of [{ width: 390, height: 844 }, { width: 1280, height: 800 }]) {
    const { page, close } = await open(browser, "/", viewport);
    await openAllSections(page);
    await page.evaluate(() => window.scrollTo(0, 0));
    const problems: string[] = [];
    let openedMore = false;
    let steps = 0;
    for (let i = 0; i < 400; i++) {
      await page.keyboard.press("Tab");
      const f = await focusCovered(page);
      if (f === null) continue;
      steps++;
      if (!f.inView || f.covered) problems.push(`${f.name}: ${f.inView ? `covered by ${f.covered}` : "out of view"}`);
      if (f.name === "More" && !openedMore) {
        openedMore = true;
        await page.keyboard.press("Enter");
        const inMenu = await focusCovered(page);
        if (inMenu && (!inMenu.inView || inMenu.covered)) problems.push(`${inMenu.name} in the More menu: covered by ${inMenu.covered}`);
      }
      if (f.name === "Import JSON") break; // the last control of the last section (Exercises → Files)
    }
    expect(steps, `${viewport.width} px: controls reached`).toBeGreaterThan(60);
    expect(problems, `${viewport.width} px`).toEqual([]);
    await applet(page).getByRole("button", { name: "Fit" }).focus();
    await page.keyboard.press("?");
    await expect(applet(page).getByRole("dialog", { name: "Keyboard shortcuts" })).toBeVisible();
    // inside the modal dialog (past its last control the focus goes to the browser's own UI: null here)
    let inDialog = 0;
    for (let i = 0; i < 4; i++) {
      const f = await focusCovered(page);
      if (f !== null) {
        inDialog++;
        expect(f.inView && !f.covered, `dialog: ${JSON.stringify(f)}`).toBe(true);
      }
      await page.keyboard.press("Tab");
    }
    expect(inDialog).toBeGreaterThanOrEqual(2);
    await page.keyboard.press("Escape");
    // the toolbar's Export dialog (under More where the toolbar is narrow): each of its controls in view and on top
    const more = applet(page).getByRole("button", { name: "More" });
    if (await more.isVisible()) await more.click();
    await applet(page).getByRole("button", { name: "Export", exact: true }).click();
    await expect(applet(page).getByRole("dialog", { name: "Export figure" })).toBeVisible();
    let inExport = 0;
    for (let i = 0; i < 8; i++) {
      const f = await focusCovered(page);
      if (f !== null) {
        inExport++;
        expect(f.inView && !f.covered, `Export dialog: ${JSON.stringify(f)}`).toBe(true);
      }
      await page.keyboard.press("Tab");
    }
    expect(inExport).toBeGreaterThanOrEqual(4);
    await close();
  }
});

/** WCAG relative luminance contrast of two [r, g, b] (0–255). */
function contrast(a: number[], b: number[]): number {
  const lum = (c: number[]) => {
    const [r, g, bl] = c.map((v) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

/** Pixels of a screenshot of the page at CSS points (the canvas as painted, the focus ring over it). */
async function pixels(page: Page, points: { x: number; y: number }[]): Promise<{ at: number[][]; background: number[] }> {
  const png = (await page.screenshot()).toString("base64");
  const box = (await applet(page).locator("canvas.scene").boundingBox())!;
  return page.evaluate(async ({ png, points, box }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${png}`;
    await img.decode();
    const c = document.createElement("canvas");
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext("2d")!;
    g.drawImage(img, 0, 0);
    const px = (x: number, y: number) => [...g.getImageData(Math.round(x), Math.round(y), 1, 1).data.slice(0, 3)];
    // the canvas's background: its most common colour
    const counts = new Map<string, number>();
    const d = g.getImageData(box.x, box.y, box.width, box.height).data;
    for (let i = 0; i < d.length; i += 4 * 7) {
      const k = `${d[i]},${d[i + 1]},${d[i + 2]}`;
      counts.set(k, (counts.get(k) ?? 0) + 1);
    }
    const background = [...counts].sort((p, q) => q[1] - p[1])[0][0].split(",").map(Number);
    // at each point, the pixel of its 5 × 5 neighbourhood that stands out most (a 2 px line is anti-aliased at its edges)
    const at = points.map((p) => {
      let best = px(p.x, p.y), far = -1;
      for (let dx = -2; dx <= 2; dx++) for (let dy = -2; dy <= 2; dy++) {
        const v = px(p.x + dx, p.y + dy);
        const dist = Math.abs(v[0] - background[0]) + Math.abs(v[1] - background[1]) + Math.abs(v[2] - background[2]);
        if (dist > far) [best, far] = [v, dist];
      }
      return best;
    });
    return { at, background };
  }, { png, points, box });
}

for (const [name, look] of [
  ["light", { colorScheme: "light", forcedColors: "none" }],
  ["dark", { colorScheme: "dark", forcedColors: "none" }],
  ["forced colours, light", { colorScheme: "light", forcedColors: "active" }],
  ["forced colours, dark", { colorScheme: "dark", forcedColors: "active" }],
] as [string, Look][]) {
  test(`1.4.11 non-text contrast on the canvas's pixels: handles, curve and focus ring ≥ 3:1, ${name}`, async ({ browser }) => {
    const { page, close } = await open(browser, "/", { width: 1280, height: 800 }, look);
    // the handles' centres (position circle, velocity square, acceleration triangle) and the curve at t = 0.75 (the basis written out)
    const handles = [await handleCenter(page, "q0"), await handleCenter(page, "q1"), await handleCenter(page, "q2")];
    const { knots: k } = await getState(page);
    const t = 0.75;
    const H = [1 - 10 * t ** 3 + 15 * t ** 4 - 6 * t ** 5, t - 6 * t ** 3 + 8 * t ** 4 - 3 * t ** 5, (t ** 2 - 3 * t ** 3 + 3 * t ** 4 - t ** 5) / 2, (t ** 3 - 2 * t ** 4 + t ** 5) / 2, -4 * t ** 3 + 7 * t ** 4 - 3 * t ** 5, 10 * t ** 3 - 15 * t ** 4 + 6 * t ** 5];
    const w = [k[0].p, k[0].v, k[0].a, k[1].a, k[1].v, k[1].p];
    const curve = await worldToPage(page, [0, 1].map((j) => w.reduce((sum, v, i) => sum + H[i] * v[j], 0)) as [number, number]);
    // keyboard focus on q1: its ring is 3 px wide, 3 to 6 px inside the 44 px button
    await applet(page).getByRole("button", { name: /^q0:/ }).focus();
    await page.keyboard.press("Tab");
    await settle(page);
    const ring = await applet(page).getByRole("button", { name: /^q1:/ }).boundingBox();
    const { at, background } = await pixels(page, [...handles, curve, { x: ring!.x + ring!.width / 2, y: ring!.y + 4.5 }]);
    const names = ["position q0", "velocity q1", "acceleration q2", "curve", "focus ring"];
    at.forEach((c, i) => expect(contrast(c, background), `${names[i]}: rgb(${c}) on rgb(${background})`).toBeGreaterThanOrEqual(3));
    if (look.forcedColors === "active") {
      // the canvas uses the system's colours: its background is Canvas
      const canvas = await page.evaluate(() => {
        const s = document.createElement("span");
        s.style.cssText = "forced-color-adjust:none;color:Canvas";
        document.body.append(s);
        const c = getComputedStyle(s).color.match(/\d+/g)!.slice(0, 3).map(Number);
        s.remove();
        return c;
      });
      expect(background).toEqual(canvas);
    }
    await close();
  });
}

test("1.3.4 orientation: a phone held either way shows the whole applet, nothing sideways", async ({ browser }) => {
  for (const viewport of [{ width: 390, height: 844 }, { width: 844, height: 390 }]) {
    const { page, close } = await open(browser, "/", viewport);
    await openAllSections(page);
    expect(await sideways(page), `${viewport.width}×${viewport.height}`).toEqual([]);
    await expect(applet(page).getByRole("img", { name: "Quintic Hermite curve with its handles" })).toBeVisible();
    await close();
  }
});
