/**
 * Launches Chromium the way playwright.config.ts does: $CHROMIUM_PATH or Debian's
 * /usr/bin/chromium when present (else Playwright's own), headless, 1280×800.
 */
import { existsSync } from "node:fs";
import { chromium } from "playwright-core";

const ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"];

/** The launched browser and its version string. */
export async function launch() {
  const executablePath = process.env.CHROMIUM_PATH || (existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined);
  const browser = await chromium.launch({ executablePath, args: ARGS, headless: true });
  return { browser, version: browser.version() };
}

/** A fresh context (empty cache) and page at 1280×800. */
export async function newPage(browser) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  return { context, page };
}
