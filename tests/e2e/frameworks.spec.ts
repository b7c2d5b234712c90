/**
 * The element in a React 19 app and a Vue 3 app, each built with Vite from the committed
 * fixtures (tests/e2e/fixtures/react-app, vue-app) in a temp folder, their TypeScript checked
 * first (the tag's JSX and GlobalComponents types, bad values caught): both frameworks set the
 * applet's attributes as properties (the element has one of each name), so none of its internals
 * may be overwritten; they set strings and values, receive `input` and `change`, and re-render
 * without resetting the reader's edits. Screenshots go to $SHOTS when it is set.
 */
import { expect, test, type Page } from "@playwright/test";
import { rmSync, renameSync } from "node:fs";
import { join } from "node:path";
import { getState, handleCenter, mouseDrag, settle, watchErrors } from "./helpers";
import { expectDrawn, serveDir } from "./fixtures/pages";
import { buildFixtureApp, typecheck } from "./fixtures/app-build";

const APPS = {
  "react-app": ["react", "react-dom", "@types/react", "@types/react-dom"],
  "vue-app": ["vue", "@vue", "@vitejs/plugin-vue"],
};

// Building takes a while on 2 shared cores; the tests assert behaviour, never speed.
test.describe.configure({ timeout: 240_000 });

for (const [name, deps] of Object.entries(APPS)) {
  test.describe(name, () => {
    let dir = "";
    test.beforeAll(() => {
      dir = buildFixtureApp(name, deps);
    });
    test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

    test("sets attributes and properties, draws both applets, hears input and change, keeps edits through re-renders", async ({ page, baseURL }) => {
      const errors = watchErrors(page);
      await page.goto(`${await serveDir(page, baseURL!, `/${name}/`, join(dir, "dist"))}index.html`);
      const segment = page.locator("#segment");
      const chain = page.locator("#chain");
      await expect(segment.getByRole("button", { name: /^q1[:,]/ })).toBeAttached();
      // The chain, below the fold, starts as it nears the view; flush() starts it now.
      await chain.evaluate((e) => (e as unknown as { flush(): number }).flush());
      await expect(chain.getByRole("button", { name: /^knot 1 position/ })).toBeAttached();
      await settle(page, "#segment");
      await expectDrawn(segment);
      await expectDrawn(chain);

      // Attributes written as text: the handles, basis, locked and controls arrived.
      const s = await getState(page, "#segment");
      expect(s.knots.map((k) => [k.p, k.v, k.a])).toEqual([
        [[0, 0], [1, 0.5], [0.5, 2]],
        [[4, 1], [1, -1], [-0.5, -2]],
      ]);
      expect(s.basis.quintic).toEqual([true, false, false, false, false, true]);
      expect(await segment.evaluate((e) => [e.getAttribute("locked"), e.getAttribute("controls")])).toEqual(["q0 q3", "minimal"]);
      // Values set as properties: the chain's knots (an array), its view (a list), its theme.
      const c = await getState(page, "#chain");
      expect(c.mode).toBe("piecewise");
      expect(c.knots.map((k) => k.p)).toEqual([[0, 0], [2, 1], [4, 0]]);
      expect(await chain.evaluate((e) => [e.getAttribute("view"), e.getAttribute("theme")])).toEqual(["-1 5 -2 3", "dark"]);
      if (name === "react-app") {
        await page.getByRole("button", { name: "Count knots" }).click();
        await expect(page.locator("#chain-knots")).toHaveText("3"); // through a ref
      }

      // A drag: input events while it moves (each re-renders the app), one change at its end.
      const q1 = await handleCenter(page, "q1", segment);
      await mouseDrag(page, q1, { x: q1.x + 40, y: q1.y - 30 });
      await expect(page.locator("#changes")).toHaveText("1");
      expect(Number(await page.locator("#inputs").textContent())).toBeGreaterThan(0);
      const dragged = await getState(page, "#segment");
      expect(dragged.knots[0].v).not.toEqual([1, 0.5]);
      await expect(page.locator("#v0")).toHaveText(JSON.stringify(dragged.knots[0].v));

      // A prop the app changes reaches the element; the re-render keeps the drag.
      await page.getByRole("button", { name: "Toggle cubic" }).click();
      await expect.poll(async () => (await getState(page, "#segment")).basis.cubic).toBe(true);
      expect(await segment.evaluate((e) => (e as unknown as { cubic: boolean }).cubic)).toBe(true);
      expect((await getState(page, "#segment")).knots).toEqual(dragged.knots);
      await page.getByRole("button", { name: "Toggle cubic" }).click();
      await expect.poll(async () => (await getState(page, "#segment")).basis.cubic).toBe(false);
      expect(await segment.evaluate((e) => e.hasAttribute("cubic"))).toBe(false);

      // Nothing of the applet's own on the instance (React keeps its fiber and props there).
      expect(await segment.evaluate((e) => Object.getOwnPropertyNames(e).filter((n) => !n.startsWith("__react")))).toEqual([]);
      await shot(page, name);
      errors.expectClean();
    });

    test("its TypeScript needs the package's typings for the tag: without them the check fails", () => {
      const env = name === "react-app" ? "src/vite-env.d.ts" : "src/env.d.ts";
      renameSync(join(dir, env), join(dir, `${env}.off`));
      try {
        expect(() => typecheck(dir)).toThrow(name === "react-app" ? /Property 'quintic-hermite-applet' does not exist on type 'JSX.IntrinsicElements'/ : /Unused '@ts-expect-error' directive|quintic-hermite-applet/);
      } finally {
        renameSync(join(dir, `${env}.off`), join(dir, env));
      }
      typecheck(dir);
    });
  });
}

async function shot(page: Page, name: string): Promise<void> {
  if (process.env.SHOTS) await page.screenshot({ path: `${process.env.SHOTS}/host-${name}.png`, fullPage: true });
}
