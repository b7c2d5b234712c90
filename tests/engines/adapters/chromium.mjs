// Chromium through Playwright: Debian's /usr/bin/chromium or $CHROMIUM_PATH (no download).
import { existsSync } from "node:fs";
import { chromium } from "@playwright/test";
import { callSource, mouseDragWith } from "../driver.mjs";

export async function launch({ viewport }) {
  const executablePath = process.env.CHROMIUM_PATH || (existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined);
  const browser = await chromium.launch({
    executablePath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  const context = await browser.newContext({ viewport });
  const tabs = [await context.newPage()];
  let page = tabs[0];
  return {
    name: `Chromium ${browser.version()}`,
    async open(url) {
      await page.goto(url, { waitUntil: "load" });
    },
    async reload() {
      await page.reload({ waitUntil: "load" });
    },
    evaluate: (fn, ...args) => page.evaluate(callSource(fn, args)),
    mouseDrag: (from, to, steps) => mouseDragWith(page.mouse, from, to, steps),
    click: (p) => page.mouse.click(p.x, p.y),
    press: (key) => page.keyboard.press(key),
    screenshot: (path) => page.screenshot({ path }),
    async newTab(url) {
      page = await context.newPage();
      tabs.push(page);
      await page.goto(url, { waitUntil: "load" });
      return tabs.length - 1;
    },
    async useTab(i) {
      page = tabs[i];
      await page.bringToFront();
    },
    async closeOtherTabs() {
      for (const tab of tabs.splice(1)) await tab.close();
      page = tabs[0];
      await page.bringToFront();
    },
    close: () => browser.close(),
  };
}
