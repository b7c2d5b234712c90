// Gecko: Debian's Firefox ESR through puppeteer-core over WebDriver BiDi (no browser download).
import puppeteer from "puppeteer-core";
import { callSource, mouseDragWith, parseKey } from "../driver.mjs";

export async function launch({ viewport }) {
  const executablePath = process.env.FIREFOX_PATH || "/usr/lib/firefox-esr/firefox-esr";
  const browser = await puppeteer.launch({ browser: "firefox", executablePath, headless: true, defaultViewport: viewport, protocolTimeout: 120_000 });
  // A page of our own: the tab Firefox starts with never gets the focus when headless
  // (document.hasFocus() stays false and focus events never fire); a new one has it, as a
  // student's window does.
  const first = await browser.pages();
  let page = await browser.newPage();
  for (const p of first) await p.close();
  await page.setViewport(viewport);
  const tabs = [page];
  return {
    name: `Gecko (${await browser.version()})`,
    async open(url) {
      await page.goto(url, { waitUntil: "load", timeout: 60_000 });
    },
    async reload() {
      await page.reload({ waitUntil: "load", timeout: 60_000 });
    },
    evaluate: (fn, ...args) => page.evaluate(callSource(fn, args)),
    mouseDrag: (from, to, steps) => mouseDragWith(page.mouse, from, to, steps),
    click: (p) => page.mouse.click(p.x, p.y),
    async press(combo) {
      const { modifiers, key } = parseKey(combo);
      for (const m of modifiers) await page.keyboard.down(m);
      await page.keyboard.press(key);
      for (const m of modifiers.reverse()) await page.keyboard.up(m);
    },
    screenshot: (path) => page.screenshot({ path }),
    async newTab(url) {
      page = await browser.newPage();
      await page.setViewport(viewport);
      tabs.push(page);
      await page.goto(url, { waitUntil: "load", timeout: 60_000 });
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
