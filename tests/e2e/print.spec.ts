import { execFileSync } from "node:child_process";
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { expect, test, type Page } from "@playwright/test";
import { settle } from "./helpers";

// Printing: Chromium's print-to-PDF (page.pdf) of the lesson and the standalone page, checked in
// the PDF itself with poppler-utils (pdftoppm, pdftotext, pdfimages; .ci/run installs them): no
// control printed, no applet cut across a page, every canvas drawn for the print layout
// (undistorted, sharp) and light. With $SHOTS set, the rendered pages are written there.

/** The applets' boxes, marked on paper: a magenta border round each host element (in its box, so a page break would cut it too). */
const MARK = "quintic-hermite-applet { border: 3px solid #ff00ff !important; margin: 4px !important; }";

/** One page of a PDF rendered by pdftoppm as RGB pixels. */
interface Raster {
  width: number;
  height: number;
  rgb: Buffer;
}

/** Reads a binary PPM (P6, maxval 255), what pdftoppm writes without -png. */
function readPpm(file: string): Raster {
  const data = readFileSync(file);
  const header = /^P6\s+(\d+)\s+(\d+)\s+255\s/.exec(data.subarray(0, 40).toString("latin1"));
  if (!header) throw new Error(`${file}: not a binary PPM`);
  return { width: Number(header[1]), height: Number(header[2]), rgb: data.subarray(header[0].length) };
}

/** Renders every page of `pdf` at `dpi` (PPM files next to it), in page order. */
function renderPages(pdf: string, dpi: number): Raster[] {
  const prefix = pdf.replace(/\.pdf$/, "-page");
  execFileSync("pdftoppm", ["-r", String(dpi), pdf, prefix]);
  const dir = join(prefix, "..");
  const base = prefix.slice(dir.length + 1);
  return readdirSync(dir)
    .filter((f) => f.startsWith(`${base}-`) && f.endsWith(".ppm"))
    .sort((a, b) => Number(/-(\d+)\.ppm$/.exec(a)![1]) - Number(/-(\d+)\.ppm$/.exec(b)![1]))
    .map((f) => readPpm(join(dir, f)));
}

const magenta = (r: Raster, x: number, y: number): boolean => {
  const i = 3 * (y * r.width + x);
  return r.rgb[i] > 200 && r.rgb[i + 1] < 90 && r.rgb[i + 2] > 200;
};

/**
 * The marked boxes on one page: each horizontal magenta edge (a run of rows with magenta over
 * at least a third of the width) as [first row, last row]; then, pairing edges top to bottom,
 * the boxes closed on this page (a top edge and a bottom edge with the left side magenta all the
 * way between) and the edges left over (a box cut by the page break leaves one).
 */
function markedBoxes(r: Raster): { boxes: { top: number; bottom: number }[]; stray: number } {
  const edges: [number, number][] = [];
  for (let y = 0; y < r.height; y++) {
    let n = 0;
    for (let x = 0; x < r.width; x++) if (magenta(r, x, y)) n++;
    if (n < r.width / 3) continue;
    const last = edges[edges.length - 1];
    if (last && last[1] === y - 1) last[1] = y;
    else edges.push([y, y]);
  }
  const boxes: { top: number; bottom: number }[] = [];
  let stray = 0;
  for (let k = 0; k + 1 < edges.length; k += 2) {
    const [top, bottom] = [edges[k][1] + 1, edges[k + 1][0] - 1];
    // the left side: some column with magenta in every row between the two edges
    const left = [...Array(Math.ceil(r.width / 4)).keys()].some((x) => {
      for (let y = top; y <= bottom; y++) if (!magenta(r, x, y)) return false;
      return true;
    });
    if (left) boxes.push({ top, bottom });
    else stray += 2;
  }
  return { boxes, stray: stray + (edges.length % 2) };
}

/** Sizes of each applet's canvases as drawn for print, read in a listener that runs after the applets' own. */
async function recordPrintCanvases(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { printed: unknown[] };
    w.printed = [];
    matchMedia("print").addEventListener("change", (ev) => {
      if (!ev.matches) return;
      for (const el of document.querySelectorAll("quintic-hermite-applet")) {
        for (const c of el.shadowRoot!.querySelectorAll("canvas")) {
          const box = c.getBoundingClientRect();
          if (box.width === 0 || getComputedStyle(c).display === "none") continue;
          w.printed.push({ applet: el.id, cls: c.className, boxW: box.width, boxH: box.height, w: c.width, h: c.height });
        }
      }
    });
  });
}

interface PrintedCanvas {
  applet: string;
  cls: string;
  boxW: number;
  boxH: number;
  w: number;
  h: number;
}

/** Prints `path` to an A4 PDF (Chromium's print-to-PDF) and returns its file and the canvases as drawn for it. */
async function printPage(page: Page, path: string, pdf: string): Promise<PrintedCanvas[]> {
  await page.goto(path);
  await page.addStyleTag({ content: MARK });
  await settle(page);
  await recordPrintCanvases(page);
  await page.pdf({ path: pdf, format: "A4" });
  return page.evaluate(() => (window as unknown as { printed: PrintedCanvas[] }).printed);
}

/** Every canvas redrawn for the print layout: the backing store has the box's shape (undistorted), ≥ 2 device px per CSS px and no more than the box holds. */
function expectDrawnForPrint(canvases: PrintedCanvas[]): void {
  for (const c of canvases) {
    const what = `${c.applet} ${c.cls} ${c.boxW}×${c.boxH} drawn ${c.w}×${c.h}`;
    expect(c.w / c.boxW, what).toBeGreaterThanOrEqual(2 - 2 / c.boxW);
    expect(c.w, what).toBeLessThanOrEqual(2 * c.boxW + 0.001);
    expect(c.h, what).toBeLessThanOrEqual(2 * c.boxH + 0.001);
    expect(Math.abs(c.w / c.h - c.boxW / c.boxH) / (c.boxW / c.boxH), what).toBeLessThan(0.01);
  }
}

/** The PDF's raster images (pdfimages -list): a canvas printed as an image must be undistorted and at least 150 ppi. */
function expectImagesSharp(pdf: string): void {
  const rows = execFileSync("pdfimages", ["-list", pdf]).toString().trim().split("\n").slice(2);
  for (const row of rows) {
    const cols = row.trim().split(/\s+/);
    const [xppi, yppi] = [Number(cols[12]), Number(cols[13])];
    if (cols[2] === "smask") continue;
    expect(Math.abs(xppi - yppi) / yppi, row).toBeLessThan(0.02);
    expect(xppi, row).toBeGreaterThanOrEqual(150);
  }
}

/** Labels of the applets' and the pages' controls: none may be printed (pdftotext puts each on a line of its own). */
const CONTROL_LABELS = ["Cubic basis", "Motion plots", "Piecewise", "Undo", "Redo", "Fit", "More", "Play", "Loop", "Export", "Export PNG", "Copy snippet", "Copy link", "Recent work", "Embed"];

/** The PDF's text, with no line that is a control's label. */
function expectNoControlText(pdf: string): string {
  const text = execFileSync("pdftotext", [pdf, "-"]).toString();
  const lines = new Set(text.split("\n").map((l) => l.trim()));
  for (const label of CONTROL_LABELS) expect(lines.has(label), `"${label}" printed`).toBe(false);
  return text;
}

async function shotPages(pdf: string, name: string): Promise<void> {
  if (process.env.SHOTS) execFileSync("pdftoppm", ["-r", "60", "-png", pdf, join(process.env.SHOTS, name)]);
}

test("lesson.html printed to PDF: every applet whole on one page, drawn for paper, no control printed", async ({ page }, info) => {
  test.setTimeout(120_000);
  const pdf = info.outputPath("lesson.pdf");
  const canvases = await printPage(page, "/lesson.html", pdf);
  const applets = await page.locator("quintic-hermite-applet").count();
  expect(applets).toBe(9);

  // Every applet drew for print, those far below the fold too (they start when printing starts).
  expect(new Set(canvases.filter((c) => c.cls === "scene").map((c) => c.applet)).size).toBe(applets);
  expectDrawnForPrint(canvases);
  expectImagesSharp(pdf);

  // Each magenta box closes on its page: none is cut by a page break, and all nine are there.
  const pages = renderPages(pdf, 48);
  const found = pages.map(markedBoxes);
  expect(found.map((f) => f.stray), "edges of a box cut by a page break").toEqual(pages.map(() => 0));
  expect(found.reduce((n, f) => n + f.boxes.length, 0)).toBe(applets);

  const text = expectNoControlText(pdf);
  // The canvases are in the PDF as drawn for print: their handle labels are text there (vector).
  expect(text.match(/\bq0\b/g)?.length ?? 0).toBeGreaterThanOrEqual(5);
  await shotPages(pdf, "print-lesson");
});

test("the standalone page prints the applet alone: no page buttons, no toolbar, one page", async ({ page }, info) => {
  const pdf = info.outputPath("index.pdf");
  const canvases = await printPage(page, "/", pdf);
  expect(canvases.some((c) => c.cls === "scene")).toBe(true);
  expectDrawnForPrint(canvases);
  expectImagesSharp(pdf);
  const pages = renderPages(pdf, 48);
  expect(pages).toHaveLength(1);
  expect(markedBoxes(pages[0]).boxes).toHaveLength(1);
  expectNoControlText(pdf);
  await shotPages(pdf, "print-index");
});

test("under print media no control of an applet or of the page is rendered, and a dark applet turns light", async ({ page }) => {
  for (const path of ["/lesson.html", "/", "/demo.html"]) {
    await page.goto(path);
    await settle(page);
    // the standalone page with its Description and sound section open: its words print, its controls don't
    if (path === "/") await page.locator("quintic-hermite-applet").evaluate((el) => ((el.shadowRoot!.querySelector('details.fold[data-name="Description and sound"]') as HTMLDetailsElement).open = true));
    // The page hears of emulated print media at its next rendering update (a real print tells it
    // at once): wait for the print query's change event, which the applets' listeners (added
    // when they started) receive first, and draw in, synchronously.
    await page.evaluate(() => void ((window as unknown as { printSeen: Promise<unknown> }).printSeen = new Promise((r) => matchMedia("print").addEventListener("change", r, { once: true }))));
    await page.emulateMedia({ media: "print" });
    await page.evaluate(() => (window as unknown as { printSeen: Promise<unknown> }).printSeen);
    const shown = await page.evaluate(() => {
      const roots: (Document | ShadowRoot)[] = [document, ...[...document.querySelectorAll("quintic-hermite-applet")].map((el) => el.shadowRoot!)];
      const controls = roots.flatMap((r) => [...r.querySelectorAll("button, input, select, textarea, label.check, [role=slider], [role=toolbar]")]);
      return { count: controls.length, visible: controls.filter((c) => (c as HTMLElement).checkVisibility()).map((c) => c.outerHTML.slice(0, 80)) };
    });
    expect(shown.count, path).toBeGreaterThan(10);
    expect(shown.visible, path).toEqual([]);
    // The canvas background (its top-left pixel) is the light palette's white, the dark demo applet's too.
    const corners = await page.locator("quintic-hermite-applet").evaluateAll((els) =>
      els.map((el) => {
        const c = el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement;
        return [...c.getContext("2d")!.getImageData(2, 2, 1, 1).data.slice(0, 3)];
      }),
    );
    for (const rgb of corners) expect(Math.min(...rgb), path).toBeGreaterThan(200);
    await page.emulateMedia({ media: "screen" });
  }
  // Back on screen the dark applet is dark again.
  const dark = await page.locator("#chain-applet").evaluate((el) => [...(el.shadowRoot!.querySelector("canvas.scene") as HTMLCanvasElement).getContext("2d")!.getImageData(2, 2, 1, 1).data.slice(0, 3)]);
  expect(Math.max(...dark)).toBeLessThan(60);
});
