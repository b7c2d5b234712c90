import { readFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import type { AppState } from "../../src/model/state";
import { applet, getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";
import { serveHtml } from "./fixtures/pages";

// The Embed dialog's iframe snippet in an LMS page: pasted as it is into a course column with the
// README's resize script (read from README.md, so the two can't drift apart), it fits at once and
// the script keeps it fitted; the iframe URL's controls and basis. With $SHOTS set, the host page
// is written there.

/** The README's resize script: the html block that handles the height message. */
function readmeScript(): string {
  const readme = readFileSync(new URL("../../README.md", import.meta.url), "utf8");
  const blocks = [...readme.matchAll(/```html\n([\s\S]*?)```/g)].map((m) => m[1]);
  const script = blocks.find((b) => b.includes("quintic-hermite-applet:height") && b.includes("<script>"));
  expect(script, "README.md has the resize script").toBeDefined();
  return script!;
}

/** A course page: a 720 px column holding `snippet`, then the README's script; height messages recorded in window.heights. */
function lmsPage(snippet: string, script: string, column = 720): string {
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course page</title></head>
<body style="margin:0;font:16px serif"><main style="width:${column}px;margin:0 auto">
<h1>Day 09</h1><p>The applet below is an iframe.</p>
${snippet}
<p>Text after the frame.</p></main>
<script>window.heights = []; addEventListener("message", (e) => { if (e.data?.type === "quintic-hermite-applet:height") window.heights.push(e.data.height); });</script>
${script}
</body></html>`;
}

async function copySnippet(page: Page, options: { column?: string; controls?: string } = {}): Promise<{ snippet: string; state: AppState }> {
  await page.goto("/");
  await settle(page);
  const q4 = await handleCenter(page, "q4");
  await mouseDrag(page, q4, { x: q4.x - 30, y: q4.y + 20 });
  const state = await getState(page);
  await page.getByRole("button", { name: "Embed" }).click();
  const dialog = page.getByRole("dialog", { name: "Embed this applet" });
  if (options.column !== undefined) {
    await dialog.getByRole("textbox", { name: "Column width (px)" }).fill(options.column);
    await dialog.getByRole("textbox", { name: "Column width (px)" }).press("Enter");
  }
  if (options.controls) await dialog.getByRole("combobox", { name: "Controls in the frame" }).selectOption(options.controls);
  return { snippet: await dialog.getByRole("textbox", { name: "Iframe snippet" }).inputValue(), state };
}

const heightOf = (snippet: string): number => Number(/ height="(\d+)"/.exec(snippet)![1]);

for (const [controls, column] of [["full", 720], ["minimal", 720], ["full", 400]] as const) {
  test(`the iframe snippet (controls ${controls}, a ${column} px column) pasted into such a course column fits the applet before any script, and the README's script keeps it fitted`, async ({ page, baseURL }) => {
    const { snippet, state } = await copySnippet(page, { controls, column: column === 720 ? undefined : String(column) });
    expect(snippet).toMatch(/^<iframe id="qh-frame" src="[^"]+\?embed(&amp;controls=minimal)?#[^"]+" title="Quintic Hermite applet" width="100%" height="\d+" loading="lazy"><\/iframe>$/);
    expect(snippet.includes("controls=minimal")).toBe(controls === "minimal");
    const height = heightOf(snippet);
    // The old fixed 640 px was too short in a 720 px column; the measured height is the applet's there.
    if (controls === "full" && column === 720) expect(height).toBeGreaterThan(640);
    const watch = watchErrors(page);
    await page.goto(await serveHtml(page, baseURL!, `/lms-${controls}-${column}.html`, lmsPage(snippet, readmeScript(), column)));
    const frame = page.frameLocator("#qh-frame");
    await expect(frame.locator("quintic-hermite-applet")).toBeVisible();
    await expect.poll(() => page.evaluate(() => (window as unknown as { heights: number[] }).heights.length)).toBeGreaterThan(0);
    // What the page in the frame says it needs is what the snippet gave it (to a pixel).
    const first = await page.evaluate(() => (window as unknown as { heights: number[] }).heights[0]);
    expect(Math.abs(first - height), `snippet ${height}, the frame's page ${first}`).toBeLessThanOrEqual(1);
    const inner = page.frames().find((f) => f.url().includes("?embed"))!;
    const framed = await inner.evaluate(() => {
      const el = document.querySelector("quintic-hermite-applet") as unknown as HTMLElement & { getState(): AppState };
      return { state: el.getState(), controls: el.getAttribute("controls"), scroll: document.documentElement.scrollHeight - innerHeight };
    });
    expect(framed.state.knots).toEqual(state.knots);
    expect(framed.controls).toBe(controls === "full" ? null : "minimal");
    // The README's script sized the frame: its viewport is the content's height, nothing scrolls inside.
    await expect.poll(() => inner.evaluate(() => Math.abs(innerHeight - Math.ceil(document.documentElement.getBoundingClientRect().height)))).toBeLessThanOrEqual(1);
    await expect.poll(() => page.locator("#qh-frame").evaluate((f) => (f as HTMLElement).style.height)).toMatch(/^\d+px$/);
    if (process.env.SHOTS) {
      await page.setViewportSize({ width: column + 40, height: 1100 });
      await page.screenshot({ path: `${process.env.SHOTS}/lms-iframe-${controls}-${column}.png`, fullPage: true });
    }
    // Another column width: the script follows the applet's new height.
    const count = await page.evaluate(() => (window as unknown as { heights: number[] }).heights.length);
    await page.locator("main").evaluate((m, w) => ((m as HTMLElement).style.width = `${w}px`), column === 720 ? 400 : 720);
    await expect.poll(() => page.evaluate(() => (window as unknown as { heights: number[] }).heights.length)).toBeGreaterThan(count);
    await expect.poll(() => inner.evaluate(() => Math.abs(innerHeight - Math.ceil(document.documentElement.getBoundingClientRect().height)))).toBeLessThanOrEqual(1);
    watch.expectClean();
  });
}

test("the column width is the one the snippet's height is measured for; a bad width is refused with a message and the snippet stays", async ({ page }) => {
  const { snippet: at720 } = await copySnippet(page);
  const dialog = page.getByRole("dialog", { name: "Embed this applet" });
  const width = dialog.getByRole("textbox", { name: "Column width (px)" });
  const box = dialog.getByRole("textbox", { name: "Iframe snippet" });
  await width.fill("400");
  await width.press("Enter");
  await expect.poll(() => box.inputValue().then(heightOf)).not.toBe(heightOf(at720));
  const at400 = await box.inputValue();
  for (const bad of ["abc", "100", ""]) {
    await width.fill(bad);
    await width.press("Enter");
    await expect(width).toHaveAttribute("aria-invalid", "true");
    await expect(dialog.locator("#embed-column-error")).toContainText("Column width");
    expect(await box.inputValue()).toBe(at400);
  }
  await width.fill("720");
  await width.press("Enter");
  await expect(width).not.toHaveAttribute("aria-invalid", "true");
  expect(await box.inputValue()).toBe(at720);
});

test("the iframe URL's controls and basis set the applet's; bad ones are named above it and the defaults kept", async ({ page }) => {
  await page.goto("/index.html?embed&controls=minimal&basis=0,5");
  await settle(page);
  expect(await applet(page).getAttribute("controls")).toBe("minimal");
  expect((await getState(page)).basis.quintic).toEqual([true, false, false, false, false, true]);
  await expect(applet(page).getByRole("checkbox", { name: "Motion plots" })).toBeVisible();
  await expect(page.locator("#link-error")).toBeHidden();

  await page.goto("/index.html?embed&controls=tiny&basis=7");
  await settle(page);
  const alert = page.locator("#link-error");
  await expect(alert).toBeVisible();
  await expect(alert).toHaveAttribute("role", "alert");
  await expect(alert).toContainText('Link parameter controls: expected "full", "minimal", "none", got "tiny"; ignored, the default kept.');
  await expect(alert).toContainText('Link parameter basis: expected "all", "none" or indices 0–5 like "0 1 5", got "7"; ignored, the default kept.');
  expect(await applet(page).getAttribute("controls")).toBeNull();
  expect((await getState(page)).basis.quintic).toEqual([true, true, true, true, true, true]);
  // the applet works as ever
  await applet(page).getByRole("checkbox", { name: "H3" }).uncheck();
  expect((await getState(page)).basis.quintic[3]).toBe(false);
});
