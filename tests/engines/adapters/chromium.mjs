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
  const page = await browser.newPage({ viewport });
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
    close: () => browser.close(),
  };
}
