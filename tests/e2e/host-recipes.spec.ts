/**
 * The README's recipes, in the hosts instructors use, each built as the README says: the
 * classic snippet in a page opened from disk (file://), a pandoc page, an MkDocs site under
 * directory URLs, and the fallback content where the script can't load. Pandoc and MkDocs are
 * Debian's (.ci/run installs them). Screenshots of each host go to $SHOTS when it is set.
 */
import { expect, test, type Locator, type Page } from "@playwright/test";
import { execFileSync } from "node:child_process";
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";
import { expectDrawn, serveDir } from "./fixtures/pages";
import { readmeBlock } from "./fixtures/readme";

const SCRIPT_FILE = new URL("../../dist/quintic-hermite-applet.js", import.meta.url);
const SNIPPET = readmeBlock("html", "## For instructors");
const PANDOC_MARKDOWN = readmeBlock("markdown", "**Pandoc:**");
const MKDOCS_YAML = readmeBlock("yaml", "**MkDocs:**");
/** The Markdown recipe's tags without its script line (MkDocs loads the script itself). */
const TAGS = PANDOC_MARKDOWN.split("\n").filter((l) => l.startsWith("<quintic-hermite-applet")).join("\n\n");

let dir = "";
test.beforeEach(() => {
  dir = mkdtempSync(join(tmpdir(), "qh-host-"));
});
test.afterEach(() => rmSync(dir, { recursive: true, force: true }));

async function shot(page: Page, name: string): Promise<void> {
  if (process.env.SHOTS) await page.screenshot({ path: `${process.env.SHOTS}/${name}.png`, fullPage: true });
}

/** The applet is drawn and a mouse drag of q1 changes v0. */
async function expectDrawnAndDraggable(page: Page, el: Locator): Promise<void> {
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await settle(page);
  await expectDrawn(el);
  const before = await getState(page);
  const q1 = await handleCenter(page, "q1", el);
  await mouseDrag(page, q1, { x: q1.x + 40, y: q1.y + 25 });
  expect((await getState(page)).knots[0].v).not.toEqual(before.knots[0].v);
}

test("the README's snippet, classic, in a page opened from disk: drawn and draggable", async ({ page }) => {
  const errors = watchErrors(page);
  expect(SNIPPET).toMatch(/^<script src="quintic-hermite-applet.js" defer><\/script>$/m);
  copyFileSync(SCRIPT_FILE, join(dir, "quintic-hermite-applet.js"));
  writeFileSync(join(dir, "day09.html"), `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>Day 09</title></head><body>\n<h1>Day 09</h1>\n${SNIPPET}\n</body></html>\n`);
  await page.goto(pathToFileURL(join(dir, "day09.html")).href);
  expect(await page.evaluate(() => location.protocol)).toBe("file:");
  const el = page.locator("quintic-hermite-applet");
  await expectDrawnAndDraggable(page, el);
  expect((await getState(page)).basis.quintic).toEqual([true, false, false, false, false, true]);
  await shot(page, "host-file");
  errors.expectClean();
});

test("where the script can't load, the tag shows its fallback content; where it loads, the applet replaces it", async ({ page }) => {
  const fallback = '<quintic-hermite-applet basis="0 5"><p id="fallback">Figure 6: the six handles q0..q5.</p></quintic-hermite-applet>';
  writeFileSync(join(dir, "missing.html"), `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>No script</title><script src="not-there.js" defer></script></head><body>${fallback}</body></html>\n`);
  await page.goto(pathToFileURL(join(dir, "missing.html")).href);
  await expect(page.locator("#fallback")).toBeVisible();
  await shot(page, "host-fallback");

  copyFileSync(SCRIPT_FILE, join(dir, "quintic-hermite-applet.js"));
  writeFileSync(join(dir, "loaded.html"), `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>Script</title><script src="quintic-hermite-applet.js" defer></script></head><body>${fallback}</body></html>\n`);
  await page.goto(pathToFileURL(join(dir, "loaded.html")).href);
  const el = page.locator("quintic-hermite-applet");
  await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
  await expectDrawn(el);
  await expect(page.locator("#fallback")).toBeHidden();
});

test("pandoc: the README's Markdown, pandoc -s, the page opened from disk: drawn and draggable", async ({ page }) => {
  const errors = watchErrors(page);
  writeFileSync(join(dir, "day09.md"), `---\ntitle: "Day 09: quintic Hermite interpolation"\n---\n\nDrag the handles q0..q5.\n\n${PANDOC_MARKDOWN}\n\nThe curve follows.\n`);
  copyFileSync(SCRIPT_FILE, join(dir, "quintic-hermite-applet.js"));
  execFileSync("pandoc", ["-s", "day09.md", "-o", "day09.html"], { cwd: dir });
  const html = readFileSync(join(dir, "day09.html"), "utf8");
  expect(html).toContain('<quintic-hermite-applet basis="0 5" locked="q0 q3"></quintic-hermite-applet>');
  await page.goto(pathToFileURL(join(dir, "day09.html")).href);
  const el = page.locator("quintic-hermite-applet");
  await expectDrawnAndDraggable(page, el);
  // pandoc's page sets a max-width and padding: the applet fills the text column.
  const widths = await el.evaluate((e) => [e.getBoundingClientRect().width, e.parentElement!.getBoundingClientRect().width]);
  expect(widths[0]).toBeCloseTo(widths[1], 0);
  await shot(page, "host-pandoc");
  errors.expectClean();
});

test("MkDocs: the README's extra_javascript and one-line tags, served under directory URLs: drawn and draggable on a nested page", async ({ page, baseURL }) => {
  const errors = watchErrors(page);
  mkdirSync(join(dir, "docs/notes"), { recursive: true });
  // The theme's highlight.js comes from a CDN, out of reach here: off (nothing of the recipe's).
  writeFileSync(join(dir, "mkdocs.yml"), `site_name: Geometric modelling\ntheme:\n  name: mkdocs\n  highlightjs: false\n${MKDOCS_YAML}\n`);
  writeFileSync(join(dir, "docs/index.md"), "# Geometric modelling\n\nThe course notes.\n");
  writeFileSync(join(dir, "docs/notes/day09.md"), `# Day 09\n\nDrag the handles q0..q5.\n\n${TAGS}\n\nThe curve follows.\n`);
  copyFileSync(SCRIPT_FILE, join(dir, "docs/quintic-hermite-applet.js"));
  execFileSync("mkdocs", ["build", "--quiet"], { cwd: dir });
  const html = readFileSync(join(dir, "site/notes/day09/index.html"), "utf8");
  expect(html).toMatch(/<script src="\.\.\/\.\.\/quintic-hermite-applet\.js"/);
  const root = await serveDir(page, baseURL!, "/course/", join(dir, "site"));
  await page.goto(`${root}notes/day09/`);
  const el = page.locator("quintic-hermite-applet");
  await expectDrawnAndDraggable(page, el);
  await shot(page, "host-mkdocs");
  errors.expectClean();
});

test("dist/lesson.html opened from disk: its applets are defined and drawn (the element's script is a classic one)", async ({ page }) => {
  await page.goto(new URL("../../dist/lesson.html", import.meta.url).href);
  await page.waitForFunction(() => customElements.get("quintic-hermite-applet") !== undefined);
  const applets = page.locator("quintic-hermite-applet");
  expect(await applets.count()).toBe(9);
  await applets.first().evaluate((e) => (e as unknown as { flush(): number }).flush());
  await expectDrawn(applets.first());
});
