// What each check gets: `t`, a thin layer over the engine's driver that knows the server, runs
// page functions with the page helpers (page-lib.mjs), polls, and collects every page's
// recorded errors (fixtures/errors.js) before it navigates away.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { pageLib } from "./page-lib.mjs";

export const SHOTS = process.env.ENGINES_SHOTS || "/tmp/engines-shots";

export class Session {
  constructor(driver, engine, base) {
    this.driver = driver;
    this.engine = engine;
    this.base = base;
    this.errors = [];
    this.onPage = false;
    this.tabs = 1;
    this.tab = 0;
  }

  /** Runs fn(lib, ...args) in the page; lib is pageLib()'s helpers. */
  page(fn, ...args) {
    return this.driver.evaluate(`(...args) => (${String(fn)})((${String(pageLib)})(), ...args)`, ...args);
  }

  /** Polls fn(lib, ...args) until it returns a truthy value (which it resolves to). */
  async waitFor(message, fn, ...args) {
    const end = Date.now() + 30_000;
    let last;
    for (;;) {
      try {
        last = await this.page(fn, ...args);
        if (last) return last;
      } catch (e) {
        last = e.message;
      }
      if (Date.now() > end) throw new Error(`timed out waiting for ${message} (last: ${JSON.stringify(last)})`);
      await new Promise((r) => setTimeout(r, 100));
    }
  }

  /** Moves the page's recorded errors into this.errors; fails if the recorder is missing. */
  async collectErrors() {
    if (!this.onPage) return;
    const errs = await this.driver.evaluate(() => (Array.isArray(window.__errors) ? window.__errors.splice(0) : null));
    if (errs === null) throw new Error("the error recorder (/__errors.js) did not run on this page");
    this.errors.push(...errs);
  }

  /** Opens a path on the test server with fresh storage; resolves once the applet (if any) is upgraded. */
  async open(path, { applet = true } = {}) {
    await this.collectErrors();
    await this.driver.open(`${this.base}/__engines/blank.html`);
    await this.driver.evaluate(() => {
      localStorage.clear();
      sessionStorage.clear();
    });
    await this.driver.open(`${this.base}${path}`);
    this.onPage = true;
    if (applet) await this.upgraded();
  }

  /** Opens `path` in another tab of the same browser (its storage shared, not cleared) and makes it current. */
  async newTab(path, { applet = true } = {}) {
    await this.collectErrors();
    this.tab = await this.driver.newTab(`${this.base}${path}`);
    this.tabs++;
    if (applet) await this.upgraded({ focus: false });
    return this.tab;
  }

  /** Makes tab `i` current (0: the first). */
  async useTab(i) {
    await this.collectErrors();
    await this.driver.useTab(i);
    this.tab = i;
  }

  /** Back to the first tab alone (each tab's recorded errors collected first). */
  async closeOtherTabs() {
    for (let i = this.tabs - 1; i >= 1; i--) await this.useTab(i);
    await this.collectErrors();
    await this.driver.closeOtherTabs();
    this.tabs = 1;
    this.tab = 0;
  }

  async reload({ focus = true } = {}) {
    await this.collectErrors();
    // a mark on the old page: a driver that returns before the new one is there (Firefox over
    // BiDi, on a busy machine) must not let the checks read the old page, or one mid-parse
    await this.driver.evaluate(() => void (window.__qhOldPage = true));
    await this.driver.reload();
    await this.waitFor("the reloaded page", () => !window.__qhOldPage && document.readyState !== "loading");
    await this.upgraded({ focus });
  }

  upgraded({ focus = true } = {}) {
    return this.waitFor("the applet to upgrade and draw", (qh) => {
      const el = qh.el();
      if (!el || !customElements.get(qh.TAG) || !(el instanceof customElements.get(qh.TAG)) || !el.shadowRoot) return false;
      el.flush();
      return qh.canvas().width > 0;
    }).then(async () => {
      // Focus events and :focus need a focused window, as a student's is.
      if (focus && !(await this.driver.evaluate(() => document.hasFocus()))) throw new Error("the page does not have the focus (document.hasFocus() is false)");
    });
  }

  /** Rounds a point to whole pixels (what every engine's pointer gets). */
  static round(p) {
    return { x: Math.round(p.x), y: Math.round(p.y) };
  }

  mouseDrag(from, to, steps = 8) {
    return this.driver.mouseDrag(Session.round(from), Session.round(to), steps);
  }

  click(p) {
    return this.driver.click(Session.round(p));
  }

  press(key) {
    return this.driver.press(key);
  }

  async screenshot(label) {
    mkdirSync(SHOTS, { recursive: true });
    const path = join(SHOTS, `${this.engine}-${label}.png`);
    await this.driver.screenshot(path);
    return path;
  }

  /** Fails if any page of this check recorded an error. */
  async noErrors() {
    await this.collectErrors();
    const errs = this.errors.splice(0);
    if (errs.length) throw new Error(`script errors:\n    ${errs.join("\n    ")}`);
  }
}
