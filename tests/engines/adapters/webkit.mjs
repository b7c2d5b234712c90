// WebKit (Safari's engine): Debian's WebKitGTK MiniBrowser through WebKitWebDriver, run under
// Xvfb (MiniBrowser needs a display), driven with selenium-webdriver as a plain W3C client.
import { spawn } from "node:child_process";
import { writeFile } from "node:fs/promises";
import { createServer } from "node:net";
import { Builder, Button, Key, Origin } from "selenium-webdriver";
import { callSource, parseKey, dragPath } from "../driver.mjs";

const MINIBROWSER = process.env.MINIBROWSER_PATH || "/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser";

/** A free TCP port on 127.0.0.1, from the OS. */
function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once("error", fail);
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

async function waitForDriver(url, child, timeoutMs) {
  const end = Date.now() + timeoutMs;
  while (Date.now() < end) {
    if (child.exitCode !== null) throw new Error(`WebKitWebDriver exited with ${child.exitCode}`);
    try {
      const r = await fetch(`${url}/status`);
      if (r.ok && (await r.json()).value?.ready) return;
    } catch {
      /* not listening yet */
    }
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`WebKitWebDriver did not answer on ${url} within ${timeoutMs} ms`);
}

const KEYS = { ArrowLeft: Key.ARROW_LEFT, ArrowRight: Key.ARROW_RIGHT, ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN, Shift: Key.SHIFT, Control: Key.CONTROL, Alt: Key.ALT, Escape: Key.ESCAPE, Tab: Key.TAB, Enter: Key.ENTER, " ": Key.SPACE, Space: Key.SPACE, Delete: Key.DELETE };
const key = (name) => KEYS[name] ?? (name.length === 1 ? name : (() => { throw new Error(`no WebDriver key for ${name}`); })());

export async function launch({ viewport }) {
  const port = await freePort();
  // Its own process group, so close() ends xvfb-run, Xvfb, the driver and MiniBrowser together.
  // WEBKIT_DISABLE_DMABUF_RENDERER: with no GPU under Xvfb, WebKitGTK's DMA-BUF renderer runs
  // requestAnimationFrame about twice a second (measured); the older path keeps 60 per second.
  const env = { ...process.env, WEBKIT_DISABLE_DMABUF_RENDERER: "1" };
  const child = spawn("xvfb-run", ["-a", "-s", "-screen 0 1600x1200x24", "WebKitWebDriver", `--port=${port}`, "--host=127.0.0.1"], { detached: true, env, stdio: ["ignore", "ignore", "pipe"] });
  let stderr = "";
  child.stderr.on("data", (d) => (stderr = (stderr + d).slice(-2000)));
  const stop = () => {
    try {
      process.kill(-child.pid, "SIGTERM");
    } catch {
      /* already gone */
    }
  };
  const url = `http://127.0.0.1:${port}`;
  let driver;
  try {
    await waitForDriver(url, child, 60_000);
    driver = await new Builder()
      .disableEnvironmentOverrides()
      .usingServer(url)
      .withCapabilities({ browserName: "MiniBrowser", "webkitgtk:browserOptions": { binary: MINIBROWSER, args: ["--automation"] } })
      .build();
    await driver.manage().setTimeouts({ script: 60_000, pageLoad: 60_000 });
    // Size the window so that the page's viewport is `viewport` (the window adds its own frame).
    await driver.manage().window().setRect({ x: 0, y: 0, width: viewport.width, height: viewport.height });
    const inner = await driver.executeScript("return [innerWidth, innerHeight]");
    await driver.manage().window().setRect({ width: 2 * viewport.width - inner[0], height: 2 * viewport.height - inner[1] });
  } catch (e) {
    if (driver) await driver.quit().catch(() => {});
    stop();
    throw new Error(`${e.message}\n${stderr}`);
  }
  const caps = await driver.getCapabilities();
  const tabs = [await driver.getWindowHandle()];
  return {
    name: `WebKit (${caps.get("browserName")} ${caps.get("browserVersion")})`,
    open: (u) => driver.get(u),
    reload: () => driver.navigate().refresh(),
    // W3C Execute Script awaits a returned promise.
    evaluate: (fn, ...args) => driver.executeScript(`return ${callSource(fn, args)}`),
    async mouseDrag(from, to, steps) {
      const a = driver.actions({ async: true }).move({ x: from.x, y: from.y, origin: Origin.VIEWPORT, duration: 0 }).press(Button.LEFT);
      for (const p of dragPath(from, to, steps)) a.move({ ...p, origin: Origin.VIEWPORT, duration: 16 });
      await a.release(Button.LEFT).perform();
    },
    click: (p) => driver.actions({ async: true }).move({ x: p.x, y: p.y, origin: Origin.VIEWPORT, duration: 0 }).click().perform(),
    async press(combo) {
      const { modifiers, key: k } = parseKey(combo);
      const a = driver.actions({ async: true });
      for (const m of modifiers) a.keyDown(key(m));
      a.keyDown(key(k)).keyUp(key(k));
      for (const m of [...modifiers].reverse()) a.keyUp(key(m));
      await a.perform();
    },
    async screenshot(path) {
      await writeFile(path, Buffer.from(await driver.takeScreenshot(), "base64"));
    },
    async newTab(url) {
      await driver.switchTo().newWindow("tab");
      tabs.push(await driver.getWindowHandle());
      await driver.get(url);
      return tabs.length - 1;
    },
    useTab: (i) => driver.switchTo().window(tabs[i]),
    async closeOtherTabs() {
      for (const handle of tabs.splice(1)) {
        await driver.switchTo().window(handle);
        await driver.close();
      }
      await driver.switchTo().window(tabs[0]);
    },
    async close() {
      try {
        await driver.quit();
      } finally {
        stop();
      }
    },
  };
}
