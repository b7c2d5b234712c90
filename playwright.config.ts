import { defineConfig, devices } from "@playwright/test";
import { existsSync } from "node:fs";

// Use the system Chromium ($CHROMIUM_PATH or Debian's /usr/bin/chromium) when present,
// else Playwright's own browser (`npx playwright install chromium`).
const systemChromium = process.env.CHROMIUM_PATH || (existsSync("/usr/bin/chromium") ? "/usr/bin/chromium" : undefined);
const PORT = Number(process.env.E2E_PORT || 4179);

export default defineConfig({
  testDir: "tests/e2e",
  fullyParallel: true,
  workers: 2,
  retries: 0,
  forbidOnly: !!process.env.CI,
  reporter: process.env.CI ? [["list"]] : [["list"]],
  // A hang guard, never a speed limit: CI runs on 2 shared cores, and a spec that takes 15 s on a
  // quiet machine took over 60 s at load 50 (three runs from a clean clone, issue 24).
  timeout: 120_000,
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    viewport: { width: 1280, height: 800 },
    launchOptions: {
      executablePath: systemChromium,
      args: [
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
      ],
    },
  },
  projects: [{ name: "chromium", use: { ...devices["Desktop Chrome"], viewport: { width: 1280, height: 800 } } }],
  webServer: {
    // The built app (npm test builds first), served on loopback only. --bypass-lock: a developer
    // may have `npm run dev` or `npm run preview` running for this project at the same time.
    command: `npx vite preview --host 127.0.0.1 --port ${PORT} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
