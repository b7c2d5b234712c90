/**
 * The package as an instructor or developer gets it: `npm pack` of the built project (what
 * `npm publish` would upload) installed into a fresh folder. Node imports
 * `quintic-hermite-applet/core` and computes an arc length (checked against its closed form);
 * importing the element in Node (server-side rendering) throws nothing; a TypeScript consumer
 * type-checks against the shipped typings (nodenext); and a page loads the element from
 * node_modules, as a classic script and as a module. Needs `npm run build` first (npm test does).
 */
import { expect, test } from "@playwright/test";
import { execFileSync } from "node:child_process";
import { mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";
import { expectDrawn, serveDir } from "./fixtures/pages";
import { typecheck } from "./fixtures/app-build";

const REPO = resolve(import.meta.dirname, "../..");
const NPM = process.platform === "win32" ? "npm.cmd" : "npm";

test.describe.configure({ mode: "serial", timeout: 120_000 });

let dir = "";
let consumer = "";
let packed: string[] = [];

test.beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), "qh-package-"));
  // --ignore-scripts: the tests run on the build npm test just made (prepack would rebuild).
  const out = execFileSync(NPM, ["pack", "--ignore-scripts", "--json", "--pack-destination", dir], { cwd: REPO, encoding: "utf8" });
  const [info] = JSON.parse(out) as { filename: string; files: { path: string }[] }[];
  packed = info.files.map((f) => f.path).sort();
  consumer = join(dir, "consumer");
  mkdirSync(consumer);
  writeFileSync(join(consumer, "package.json"), JSON.stringify({ name: "consumer", private: true, type: "module" }));
  execFileSync(NPM, ["install", join(dir, info.filename), "--offline", "--no-audit", "--no-fund", "--ignore-scripts"], { cwd: consumer, stdio: "pipe" });
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

test("npm pack ships the element, the core, the typings, the manifest and the docs, and nothing else", () => {
  const core = readdirSync(join(REPO, "src/core"))
    .filter((f) => f.endsWith(".ts"))
    .map((f) => `dist/core/${f.replace(/\.ts$/, ".d.ts")}`);
  const expected = [
    "CHANGELOG.md",
    "LICENSE",
    "README.md",
    "custom-elements.json",
    "package.json",
    "dist/quintic-hermite-applet.js",
    "dist/quintic-hermite-applet.d.ts",
    "dist/react.d.ts",
    "dist/vue.d.ts",
    "dist/core/index.js",
    ...core,
  ].sort();
  expect(packed).toEqual(expected);
});

test("Node imports quintic-hermite-applet/core from the installed package and computes an arc length; importing the element registers nothing and throws nothing", () => {
  // y = x² on [0, 1] as a quintic Hermite segment (it reproduces polynomials of degree ≤ 5):
  // p0 = (0,0), v0 = (1,0), a0 = (0,2); p1 = (1,1), v1 = (1,2), a1 = (0,2); q = p0, p0+v0, p0+a0, p1, p1+v1, p1+a1.
  const script = `
    import { QuinticSpline, knotsFromHandles, ARC_LENGTH_TOLERANCE } from "quintic-hermite-applet/core";
    const c = new QuinticSpline(knotsFromHandles([[0, 0], [1, 0], [0, 2], [1, 1], [2, 3], [1, 3]]));
    const element = await import("quintic-hermite-applet");
    console.log(JSON.stringify({ length: c.arcLength(), mid: c.point(0.5), tolerance: ARC_LENGTH_TOLERANCE, exports: Object.keys(element), customElements: typeof customElements }));
  `;
  const out = JSON.parse(execFileSync(process.execPath, ["--input-type=module", "-e", script], { cwd: consumer, encoding: "utf8" }));
  const exact = (2 * Math.sqrt(5) + Math.asinh(2)) / 4; // ∫₀¹ √(1 + 4x²) dx
  expect(Math.abs(out.length - exact) / exact).toBeLessThanOrEqual(out.tolerance);
  expect(out.mid).toEqual([0.5, 0.25]);
  expect(out.exports).toEqual([]);
  expect(out.customElements).toBe("undefined");
});

test("a TypeScript consumer type-checks against the package's typings (nodenext), which catch wrong arguments", () => {
  writeFileSync(
    join(consumer, "tsconfig.json"),
    JSON.stringify({ compilerOptions: { target: "ES2022", module: "nodenext", moduleResolution: "nodenext", lib: ["ES2022", "DOM"], types: [], strict: true, noEmit: true, skipLibCheck: false }, include: ["check.ts"] }),
  );
  writeFileSync(
    join(consumer, "check.ts"),
    `import { QuinticSpline, knotsFromHandles, type Knot } from "quintic-hermite-applet/core";
import type { QuinticHermiteApplet, QuinticHermiteState } from "quintic-hermite-applet";
const knots: Knot[] = knotsFromHandles([[0, 0], [1, 0], [0, 2], [1, 1], [2, 3], [1, 3]]);
export const length: number = new QuinticSpline(knots).arcLength();
// @ts-expect-error -- the core's types are real: a string is no knot list
new QuinticSpline("knots");
export function read(el: QuinticHermiteApplet): QuinticHermiteState["mode"] {
  el.basis = [0, 5];
  return el.getState().mode;
}
export const tag: QuinticHermiteApplet | null = document.querySelector("quintic-hermite-applet");
`,
  );
  typecheck(consumer);
});

for (const type of ["classic", "module"]) {
  test(`a page loads the element from node_modules as a ${type} script: drawn and draggable`, async ({ page, baseURL }) => {
    const errors = watchErrors(page);
    const tag = type === "classic" ? "defer" : 'type="module"';
    writeFileSync(
      join(consumer, `${type}.html`),
      `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>From node_modules</title><script src="node_modules/quintic-hermite-applet/dist/quintic-hermite-applet.js" ${tag}></script></head><body><quintic-hermite-applet basis="0 5"></quintic-hermite-applet></body></html>\n`,
    );
    await page.goto(`${await serveDir(page, baseURL!, "/consumer/", consumer)}${type}.html`);
    const el = page.locator("quintic-hermite-applet");
    await expect(el.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
    await settle(page);
    await expectDrawn(el);
    const before = await getState(page);
    const q1 = await handleCenter(page, "q1", el);
    await mouseDrag(page, q1, { x: q1.x + 30, y: q1.y + 30 });
    expect((await getState(page)).knots[0].v).not.toEqual(before.knots[0].v);
    errors.expectClean();
  });
}
