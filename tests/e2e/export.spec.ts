import { readFileSync } from "node:fs";
import { expect, test, type Download, type Locator, type Page } from "@playwright/test";
import { lightPalette } from "../../src/view/palette";
import { applet, getState, settle, watchErrors } from "./helpers";

// The toolbar's Export: the figure (stage, legend, basis plot) as PNG at a chosen scale and as
// SVG, the curve and handles as TikZ. Each download is read back: the PNG decoded by the browser
// (its size, its stage against the canvas's pixels), the SVG parsed, the TikZ's structure.
// With $SHOTS set, the dialog and the exported files are written there.

async function openExport(page: Page): Promise<Locator> {
  await page.goto("/");
  await settle(page);
  await applet(page).getByRole("button", { name: "Export", exact: true }).click();
  const dialog = applet(page).getByRole("dialog", { name: "Export figure" });
  await expect(dialog).toBeVisible();
  return dialog;
}

async function download(page: Page, button: Locator): Promise<Download> {
  const [file] = await Promise.all([page.waitForEvent("download"), button.click()]);
  return file;
}

/** Width and height from a PNG's IHDR chunk. */
function pngSize(bytes: Buffer): { width: number; height: number } {
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  expect(bytes.subarray(12, 16).toString("latin1")).toBe("IHDR");
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

/** The stage canvas's size in CSS px. */
const stageSize = (page: Page) => applet(page).locator("canvas.scene").evaluate((c) => ({ width: c.clientWidth, height: c.clientHeight }));

test("Export PNG: the whole figure at the chosen scale, decoded by the browser; its stage is the canvas as shown", async ({ page }) => {
  const watch = watchErrors(page);
  const dialog = await openExport(page);
  const { width, height } = await stageSize(page);
  const scale = dialog.getByRole("combobox", { name: "PNG scale" });
  await expect(scale).toHaveValue("2");
  if (process.env.SHOTS) await page.screenshot({ path: `${process.env.SHOTS}/export-dialog.png` });

  // 2×, with the legend and the basis plot: as wide as the stage, taller by the legend and the 200 px plot.
  const full = readFileSync(await (await download(page, dialog.getByRole("button", { name: "Export PNG" }))).path());
  const two = pngSize(full);
  expect(two.width).toBe(2 * width);
  expect(two.height).toBeGreaterThan(2 * (height + 200 + 20));
  await expect(dialog.getByRole("status")).toContainText("Offered quintic-hermite.png");
  if (process.env.SHOTS) (await import("node:fs")).writeFileSync(`${process.env.SHOTS}/export-figure-2x.png`, full);

  // 1×, the stage alone: exactly the canvas's size, and its pixels those of the canvas at rest.
  await dialog.getByRole("checkbox", { name: "Legend" }).uncheck();
  await dialog.getByRole("checkbox", { name: "Basis plot" }).uncheck();
  await scale.selectOption("1");
  await expect(scale.locator("option:checked")).toHaveText(`1× (${width} × ${height} px)`);
  const file = await download(page, dialog.getByRole("button", { name: "Export PNG" }));
  expect(file.suggestedFilename()).toBe("quintic-hermite.png");
  const stage = readFileSync(await file.path());
  expect(pngSize(stage)).toEqual({ width, height });
  const differing = await applet(page).evaluate(async (el, base64) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const image = await createImageBitmap(new Blob([bytes], { type: "image/png" }));
    const canvas = el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
    const [w, h] = [canvas.width, canvas.height];
    const scratch = new OffscreenCanvas(w, h).getContext("2d")!;
    scratch.drawImage(image, 0, 0);
    const a = scratch.getImageData(0, 0, w, h).data;
    const b = canvas.getContext("2d")!.getImageData(0, 0, w, h).data;
    let n = 0;
    for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 48) n++;
    return n / (w * h);
  }, stage.toString("base64"));
  expect(differing).toBeLessThan(0.01);

  // 3× follows the choice.
  await scale.selectOption("3");
  const three = pngSize(readFileSync(await (await download(page, dialog.getByRole("button", { name: "Export PNG" }))).path()));
  expect(three).toEqual({ width: 3 * width, height: 3 * height });
  watch.expectClean();
});

test("Export SVG: the figure at the stage's size, well-formed, with the curve, the grid's numbers, the legend and the basis plot", async ({ page }) => {
  const dialog = await openExport(page);
  const { width, height } = await stageSize(page);
  const file = await download(page, dialog.getByRole("button", { name: "Export SVG" }));
  expect(file.suggestedFilename()).toBe("quintic-hermite.svg");
  const svg = readFileSync(await file.path(), "utf8");
  if (process.env.SHOTS) (await import("node:fs")).writeFileSync(`${process.env.SHOTS}/export-figure.svg`, svg);
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    const root = doc.documentElement;
    return {
      error: doc.querySelector("parsererror")?.textContent ?? null,
      name: root.localName,
      width: Number(root.getAttribute("width")),
      height: Number(root.getAttribute("height")),
      groups: [...root.children].filter((c) => c.localName === "g").map((g) => g.getAttribute("transform")),
      texts: [...root.querySelectorAll("text")].map((t) => t.textContent ?? ""),
    };
  }, svg);
  expect(parsed.error).toBeNull();
  expect(parsed.name).toBe("svg");
  expect(parsed.width).toBe(width);
  expect(parsed.height).toBeGreaterThan(height + 200);
  // stage, legend, basis plot: three groups, stacked
  expect(parsed.groups).toEqual(["translate(0 0)", `translate(0 ${height})`, expect.stringMatching(/^translate\(0 \d+(\.\d+)?\)$/)]);
  // the curve: stroked in the curve's colour, 3 px, as on the canvas
  expect(svg).toMatch(new RegExp(`<path d="M[^"]+" fill="none" stroke="${lightPalette.curve}" stroke-width="3"`));
  expect(parsed.texts).toEqual(expect.arrayContaining(["q0", "q5", "quintic curve", "position p0, p1 (q0, q3)", "H0", "H5", "τ = 0.500"]));
  // axis numbers as on the canvas: a row of x numbers sharing one y, a column of y numbers sharing one x
  const numbers = [...svg.matchAll(/<text x="([-\d.]+)" y="([-\d.]+)"[^>]* fill="#[0-9a-f]{6}">(-?\d+(?:\.\d+)?)<\/text>/g)].map((m) => ({ x: m[1], y: m[2] }));
  const most = (key: "x" | "y") => Math.max(0, ...numbers.map((a) => numbers.filter((b) => b[key] === a[key]).length));
  expect(most("y"), "x-axis numbers").toBeGreaterThanOrEqual(3);
  expect(most("x"), "y-axis numbers").toBeGreaterThanOrEqual(3);
});

test("Export TikZ: a tikzpicture of the view with the curve as Bézier pieces and the handles q0…q5", async ({ page }) => {
  const dialog = await openExport(page);
  const file = await download(page, dialog.getByRole("button", { name: "Export TikZ" }));
  expect(file.suggestedFilename()).toBe("quintic-hermite.tex");
  const tex = readFileSync(await file.path(), "utf8");
  if (process.env.SHOTS) (await import("node:fs")).writeFileSync(`${process.env.SHOTS}/export-figure.tex`, tex);
  const lines = tex.trimEnd().split("\n");
  expect(lines.filter((l) => l === "\\begin{tikzpicture}")).toHaveLength(1);
  expect(lines[lines.length - 1]).toBe("\\end{tikzpicture}");
  // 12 cm wide, as tall as the stage's shape
  const { width, height } = await stageSize(page);
  const clip = /^\\clip \(0,0\) rectangle \(12,([\d.]+)\);$/m.exec(tex);
  expect(clip).not.toBeNull();
  expect(Number(clip![1])).toBeCloseTo((12 * height) / width, 3);
  expect(tex.match(/ \.\. controls /g)!.length).toBeGreaterThanOrEqual(2);
  for (let i = 0; i < 6; i++) expect(tex).toContain(`{$q_{${i}}$}`);
  // the curve starts at q0: the path's first point is the label q0's
  const start = /\\draw\[qhcurve[^\]]*\] (\([^)]*\))/.exec(tex)![1];
  expect(tex).toContain(`at ${start} {$q_{0}$}`);
  expect((await getState(page)).knots[0].p).toEqual([0, 0]);
});

test("the dialog: Escape closes it and the focus returns to Export; with the basis plot hidden its box is off", async ({ page }) => {
  const dialog = await openExport(page);
  await page.keyboard.press("Escape");
  await expect(dialog).toBeHidden();
  await expect(applet(page).getByRole("button", { name: "Export", exact: true })).toBeFocused();
  await applet(page).getByRole("checkbox", { name: "Basis functions" }).uncheck();
  await applet(page).getByRole("button", { name: "Export", exact: true }).click();
  await expect(dialog.getByRole("checkbox", { name: "Basis plot" })).toBeDisabled();
  const { width, height } = await stageSize(page);
  await dialog.getByRole("checkbox", { name: "Legend" }).uncheck();
  await dialog.getByRole("combobox", { name: "PNG scale" }).selectOption("1");
  const png = pngSize(readFileSync(await (await download(page, dialog.getByRole("button", { name: "Export PNG" }))).path()));
  expect(png).toEqual({ width, height });
  await dialog.getByRole("button", { name: "Close" }).click();
  await expect(dialog).toBeHidden();
});
