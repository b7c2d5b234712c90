/**
 * A monkey test: a seeded storm of ~2000 random pointer, touch, wheel and key events (on and off
 * handles, in both modes, with the piecewise tools and the data inputs) must leave no page error,
 * no console error and a valid, finite state after every step; then undo all the way returns to
 * the start, and redo all the way returns to the end of the storm.
 *
 * Reproduce a failure with the seed it prints: MONKEY_SEED=<seed> npx playwright test tests/e2e/monkey.spec.ts
 */
import { expect, test, type CDPSession, type Page } from "@playwright/test";
import { HISTORY_LIMIT } from "../../src/model/history";
import { parseState } from "../../src/model/parse-state";
import type { AppState } from "../../src/model/state";
import { applet, getState, settle, watchErrors } from "./helpers";

const SEED = process.env.MONKEY_SEED ? Number(process.env.MONKEY_SEED) >>> 0 : 0x5eed_2024;
/** Synthetic events dispatched inside the page (fast) plus real Playwright actions. */
const SYNTHETIC_BATCHES = 80;
const PER_BATCH = 20;
const REAL_PER_BATCH = 1;

/** mulberry32: a small, fast, seedable PRNG (same sequence for the same seed). */
function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function nonFinite(value: unknown, path = "state"): string[] {
  if (typeof value === "number") return Number.isFinite(value) ? [] : [`${path} = ${value}`];
  if (typeof value !== "object" || value === null) return [];
  return Object.entries(value).flatMap(([k, v]) => nonFinite(v, `${path}.${k}`));
}

/** What every check sees: the state, and any handle name or readout showing NaN/Infinity. */
interface Snapshot {
  state: AppState;
  badNames: string[];
  /** The stage (canvas + handle layer) must never scroll: its canvas would leave the box. */
  stageScroll: [number, number];
  /** The page must not be pinch-zoomed by input meant for the canvas. */
  pageScale: number;
}

async function snapshot(page: Page): Promise<Snapshot> {
  return applet(page).evaluate((el) => {
    const state = (el as unknown as { getState(): AppState }).getState();
    const badNames = [...el.shadowRoot!.querySelectorAll("button.handle")]
      .map((b) => b.getAttribute("aria-label") ?? "")
      .filter((n) => /NaN|Infinity|undefined/.test(n));
    const stage = el.shadowRoot!.querySelector(".stage")!;
    return { state, badNames, stageScroll: [stage.scrollLeft, stage.scrollTop] as [number, number], pageScale: visualViewport?.scale ?? 1 };
  });
}

function expectSound(snap: Snapshot, where: string): void {
  expect(nonFinite(snap.state), `${where}: non-finite numbers in the state`).toEqual([]);
  const r = parseState(JSON.parse(JSON.stringify(snap.state)));
  expect(r.ok ? "" : r.error, `${where}: getState() must be a valid state`).toBe("");
  expect(snap.badNames, `${where}: handle names`).toEqual([]);
  expect(snap.stageScroll, `${where}: the stage scrolled (its canvas slid out of the box)`).toEqual([0, 0]);
  expect(snap.pageScale, `${where}: the page got zoomed`).toBe(1);
}

/**
 * One batch of synthetic events, run inside the page: pointer down/move/up/cancel (mouse, pen,
 * touch ids; on handles and anywhere on or off the canvas), wheel (with and without Ctrl), keys
 * on the focused handle and on the host (arrows with Shift/Alt, Escape, Delete, Backspace,
 * Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y), focus changes, and values typed into the data inputs.
 * After every event the state is checked for non-finite numbers; a frame is drawn every few.
 */
async function syntheticBatch(page: Page, seed: number, count: number): Promise<{ log: string[]; bad: string | null }> {
  return applet(page).evaluate(
    async (el, { seed, count }) => {
      let a = seed >>> 0;
      const rand = () => {
        a = (a + 0x6d2b79f5) >>> 0;
        let t = a;
        t = Math.imul(t ^ (t >>> 15), t | 1);
        t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
      };
      const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)];
      const root = el.shadowRoot!;
      const canvas = root.querySelector("canvas.scene") as HTMLCanvasElement;
      const api = el as unknown as { getState(): unknown; flush(): number };
      const log: string[] = [];
      const finite = (v: unknown): boolean =>
        typeof v === "number" ? Number.isFinite(v) : typeof v !== "object" || v === null || Object.values(v).every(finite);
      const point = (): { x: number; y: number } => {
        const r = canvas.getBoundingClientRect();
        const handles = [...root.querySelectorAll("button.handle")];
        if (handles.length > 0 && rand() < 0.5) {
          const b = pick(handles).getBoundingClientRect();
          return { x: b.x + b.width / 2 + (rand() - 0.5) * 10, y: b.y + b.height / 2 + (rand() - 0.5) * 10 };
        }
        // Anywhere on the canvas, sometimes well off it (captured pointers keep reporting).
        const spread = rand() < 0.15 ? 3 : 1;
        return { x: r.x + r.width * (0.5 + (rand() - 0.5) * spread), y: r.y + r.height * (0.5 + (rand() - 0.5) * spread) };
      };
      const pointer = (type: string, id: number, kind: string, p: { x: number; y: number }, buttons: number) =>
        canvas.dispatchEvent(
          new PointerEvent(type, { pointerId: id, pointerType: kind, clientX: p.x, clientY: p.y, button: type === "pointermove" ? -1 : 0, buttons, isPrimary: id === 1, bubbles: true, cancelable: true, composed: true }),
        );
      const key = (target: EventTarget, k: string, mods: { shiftKey?: boolean; altKey?: boolean; ctrlKey?: boolean } = {}) =>
        target.dispatchEvent(new KeyboardEvent("keydown", { key: k, ...mods, bubbles: true, cancelable: true, composed: true }));
      const focusedHandle = (): HTMLElement | null => {
        const f = root.activeElement as HTMLElement | null;
        return f && f.matches("button.handle") ? f : null;
      };

      for (let i = 0; i < count; i++) {
        const r = rand();
        let what: string;
        if (r < 0.3) {
          // A pointer gesture piece: down, a few moves, maybe up (or a stray move/up alone).
          const id = pick([1, 1, 1, 2, 7]);
          const kind = id === 1 ? pick(["mouse", "mouse", "pen"]) : "touch";
          const p = point();
          const phase = rand();
          if (phase < 0.45) {
            pointer("pointerdown", id, kind, p, 1);
            const moves = Math.floor(rand() * 6);
            for (let m = 0; m < moves; m++) pointer("pointermove", id, kind, { x: p.x + (rand() - 0.5) * 200, y: p.y + (rand() - 0.5) * 200 }, 1);
            if (rand() < 0.8) pointer(rand() < 0.9 ? "pointerup" : "pointercancel", id, kind, point(), 0);
            what = `${kind}#${id} gesture (${moves} moves)`;
          } else if (phase < 0.75) {
            pointer("pointermove", id, kind, p, rand() < 0.5 ? 1 : 0);
            what = `${kind}#${id} move`;
          } else if (phase < 0.9) {
            pointer("pointerup", id, kind, p, 0);
            what = `${kind}#${id} up`;
          } else {
            pointer("pointercancel", id, kind, p, 0);
            what = `${kind}#${id} cancel`;
          }
        } else if (r < 0.4) {
          const p = point();
          const ctrlKey = rand() < 0.3;
          const deltaY = pick([-1200, -240, -100, -3, 0, 3, 100, 240, 1200, 1e6, -1e6]);
          canvas.dispatchEvent(new WheelEvent("wheel", { deltaY, deltaMode: pick([0, 0, 1, 2]), clientX: p.x, clientY: p.y, ctrlKey, bubbles: true, cancelable: true, composed: true }));
          what = `wheel ${deltaY}${ctrlKey ? " +ctrl" : ""}`;
        } else if (r < 0.72) {
          // Keys on the focused handle (focus one first, sometimes).
          const handles = [...root.querySelectorAll("button.handle")] as HTMLElement[];
          if ((!focusedHandle() || rand() < 0.2) && handles.length > 0) pick(handles).focus();
          const target = focusedHandle() ?? el;
          const k = pick(["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "ArrowLeft", "ArrowUp", "Delete", "Backspace", "Escape", "Home", "x", "Enter"]);
          const mods = { shiftKey: rand() < 0.3, altKey: rand() < 0.2 };
          key(target, k, mods);
          what = `key ${mods.shiftKey ? "Shift+" : ""}${mods.altKey ? "Alt+" : ""}${k}`;
        } else if (r < 0.82) {
          const k = pick(["z", "z", "Z", "y"]);
          const shiftKey = k === "Z" || rand() < 0.3;
          key(focusedHandle() ?? el, k, { ctrlKey: true, shiftKey });
          what = `Ctrl+${shiftKey ? "Shift+" : ""}${k}`;
        } else if (r < 0.92) {
          // Type into a data input: valid numbers, garbage, extremes; input and sometimes change.
          const inputs = [...root.querySelectorAll("table.data input")] as HTMLInputElement[];
          if (inputs.length === 0) continue;
          const input = pick(inputs);
          input.focus();
          const text = pick(["1", "-2.5", "0", "-0", ".5", "1e3", "1e9", "1e10", "1e308", "NaN", "Infinity", "abc", "", " ", "\u22123", "3e\u22122", "0x10", "1,5", String(rand() * 20 - 10)]);
          input.value = text;
          input.dispatchEvent(new Event("input", { bubbles: true, composed: true }));
          if (rand() < 0.3) key(input, pick(["Escape", "Enter", "z"]), { ctrlKey: rand() < 0.5 });
          // As a browser does when the edit ends (Enter or leaving the field): change, then blur.
          input.dispatchEvent(new Event("change", { bubbles: true }));
          if (rand() < 0.5) input.blur();
          what = `type ${JSON.stringify(text)} into ${input.getAttribute("aria-label")}`;
        } else {
          // Escape on the host (ends a drag), or blur everything.
          if (rand() < 0.5) key(el, "Escape");
          else (root.activeElement as HTMLElement | null)?.blur();
          what = "escape/blur";
        }
        log.push(what);
        const s = api.getState();
        if (!finite(s)) return { log, bad: `non-finite state after ${what}: ${JSON.stringify(s).slice(0, 300)}` };
        if (i % 5 === 4) {
          api.flush();
          await new Promise((res) => requestAnimationFrame(() => res(null)));
        }
      }
      return { log, bad: null };
    },
    { seed, count },
  );
}

/** One real Playwright action: mouse drag, wheel, touch drag, keyboard, or a toolbar control. */
async function realAction(page: Page, cdp: CDPSession, rand: () => number): Promise<string> {
  const pick = <T,>(xs: readonly T[]): T => xs[Math.floor(rand() * xs.length)];
  const full = (await applet(page).locator("canvas.scene").boundingBox())!;
  // Only the part of the canvas inside the viewport: a touch outside it lands on the page itself
  // (where pinching zooms the page, as it should), not on the canvas.
  const vh = page.viewportSize()?.height ?? 800;
  const top = Math.max(full.y, 0);
  const box = { x: full.x, y: top, width: full.width, height: Math.max(1, Math.min(full.y + full.height, vh) - top) };
  const inCanvas = () => ({ x: box.x + box.width * (0.05 + 0.9 * rand()), y: box.y + box.height * (0.05 + 0.9 * rand()) });
  const handleCentre = async (): Promise<{ x: number; y: number } | null> => {
    const centres = await applet(page).evaluate((el) =>
      [...el.shadowRoot!.querySelectorAll("button.handle")].map((b) => {
        const r = b.getBoundingClientRect();
        return { x: r.x + r.width / 2, y: r.y + r.height / 2 };
      }),
    );
    const inside = centres.filter((c) => c.x > box.x && c.x < box.x + box.width && c.y > box.y && c.y < box.y + box.height);
    return inside.length > 0 ? pick(inside) : null;
  };
  const mode = (await getState(page)).mode;
  const knots = (await getState(page)).knots.length;
  const r = rand();
  if (r < 0.22) {
    const from = (await handleCentre()) ?? inCanvas();
    const to = inCanvas();
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 4 });
    if (rand() < 0.15) await page.keyboard.press("Escape");
    await page.mouse.up();
    return "mouse drag";
  }
  if (r < 0.32) {
    const from = (await handleCentre()) ?? inCanvas();
    const to = inCanvas();
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: from.x, y: from.y, id: 1 }] });
    if (rand() < 0.3) {
      // A second finger: a pinch.
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: from.x, y: from.y, id: 1 }, { x: to.x, y: to.y, id: 2 }] });
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: from.x - 20, y: from.y - 20, id: 1 }, { x: to.x + 20, y: to.y + 20, id: 2 }] });
    } else {
      for (let i = 1; i <= 3; i++) {
        await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: from.x + ((to.x - from.x) * i) / 3, y: from.y + ((to.y - from.y) * i) / 3, id: 1 }] });
      }
    }
    await cdp.send("Input.dispatchTouchEvent", { type: rand() < 0.9 ? "touchEnd" : "touchCancel", touchPoints: [] });
    return "touch";
  }
  if (r < 0.4) {
    const p = inCanvas();
    await page.mouse.move(p.x, p.y);
    await page.mouse.wheel(0, pick([-300, -100, 100, 300]));
    return "wheel";
  }
  if (r < 0.58) {
    const handles = page.getByRole("button", { name: mode === "segment" ? /^q\d:/ : /^knot \d+ / });
    const n = await handles.count();
    if (n > 0) await handles.nth(Math.floor(rand() * n)).focus();
    const keys = ["ArrowLeft", "Shift+ArrowUp", "Alt+ArrowRight", "ArrowDown", "Tab", "Shift+Tab", "Escape", "Delete", "Control+z", "Control+Shift+z"];
    const k = pick(keys);
    await page.keyboard.press(k);
    return `key ${k}`;
  }
  if (r < 0.68) {
    const inputs = applet(page).locator("table.data input");
    const n = await inputs.count();
    if (n === 0) return "no inputs";
    const input = inputs.nth(Math.floor(rand() * n));
    await input.focus();
    await page.keyboard.press("Control+a");
    const text = pick(["2", "-1.5", "1e9", "1e99", "abc", "", "0.25", "-0"]);
    if (text) await page.keyboard.type(text);
    await page.keyboard.press(pick(["Enter", "Tab", "Escape"]));
    return `typed ${JSON.stringify(text)}`;
  }
  if (r < 0.76) {
    await page.getByRole("checkbox", { name: "Piecewise" }).click();
    return "toggle Piecewise";
  }
  if (r < 0.86 && mode === "piecewise") {
    const add = knots <= 2 || (knots < 12 && rand() < 0.6);
    await page.getByRole("button", { name: add ? "Add segment" : "Remove segment" }).click();
    return add ? "Add segment" : "Remove segment";
  }
  if (r < 0.9 && mode === "piecewise" && knots < 12) {
    const p = inCanvas();
    await page.mouse.dblclick(p.x, p.y);
    return "double-click";
  }
  const control = pick([
    () => page.getByRole("checkbox", { name: "Basis functions" }).click(),
    () => page.getByRole("checkbox", { name: "Cubic basis" }).click(),
    () => page.getByRole("checkbox", { name: "Motion plots" }).click(),
    () => page.getByRole("button", { name: "Fit", exact: true }).click(),
    () => page.getByRole("button", { name: "Undo", exact: true }).click({ trial: false, force: true }),
    () => page.getByRole("button", { name: "Redo", exact: true }).click({ force: true }),
  ]);
  await control();
  return "control";
}

test("monkey: a seeded storm of random input leaves a valid state; undo returns to the start", async ({ browser }) => {
  // A hang guard, not a speed test: ~1,600 events took 1.8 min at load 30 and over 2.5 min at load 48.
  test.setTimeout(600_000);
  test.info().annotations.push({ type: "seed", description: `MONKEY_SEED=${SEED}` });
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  page.setDefaultTimeout(30_000);
  const watch = watchErrors(page);
  await page.goto("/");
  await expect(applet(page)).toBeVisible();
  await settle(page);
  const cdp = await context.newCDPSession(page);
  const rand = mulberry32(SEED);
  const start = await getState(page);
  const where = (batch: number, last: string) => `seed ${SEED}, batch ${batch}, after ${last}`;

  let events = 0;
  let last = "start";
  for (let batch = 0; batch < SYNTHETIC_BATCHES; batch++) {
    const { log, bad } = await syntheticBatch(page, Math.floor(rand() * 2 ** 32), PER_BATCH);
    events += log.length;
    last = log[log.length - 1] ?? last;
    expect(bad, `${where(batch, last)}\nlast events: ${log.slice(-8).join(" | ")}`).toBeNull();
    for (let j = 0; j < REAL_PER_BATCH; j++) {
      last = await realAction(page, cdp, rand);
      events++;
    }
    expectSound(await snapshot(page), where(batch, last));
    expect(watch.errors, where(batch, last)).toEqual([]);
  }
  expect(events).toBeGreaterThanOrEqual(1500);

  // End any gesture left open by the storm, then check once more.
  await applet(page).evaluate((el) => {
    const canvas = el.shadowRoot!.querySelector("canvas.scene")!;
    for (const id of [1, 2, 7]) canvas.dispatchEvent(new PointerEvent("pointercancel", { pointerId: id, bubbles: true }));
    el.dispatchEvent(new KeyboardEvent("keydown", { key: "Escape", bubbles: true }));
  });
  await page.mouse.up();
  await settle(page);
  const end = await snapshot(page);
  expectSound(end, `seed ${SEED}, end of storm`);

  // Undo until nothing is left to undo.
  const undone = await applet(page).evaluate((el) => {
    const a = el as unknown as { undo(): void; flush(): number; getState(): AppState; history?: { canUndo?: boolean } };
    const button = [...el.shadowRoot!.querySelectorAll("button.tool")].find((b) => b.textContent === "Undo") as HTMLButtonElement;
    // The button's disabled state is the public signal, but it updates only when a frame is
    // drawn; the history's own flag (a private field) is read when present, to avoid a frame per step.
    const more = (): boolean => {
      if (typeof a.history?.canUndo === "boolean") return a.history.canUndo;
      a.flush();
      return !button.disabled;
    };
    let steps = 0;
    while (more() && steps < 10_000) {
      a.undo();
      steps++;
    }
    a.flush();
    if (!button.disabled) steps = -1;
    return { steps, state: a.getState() };
  });
  expect(undone.steps, `seed ${SEED}: the Undo button is disabled once nothing is left to undo`).toBeGreaterThanOrEqual(0);
  expectSound({ state: undone.state, badNames: [], stageScroll: [0, 0], pageScale: 1 }, `seed ${SEED}, after undoing everything`);
  test.info().annotations.push({ type: "undo steps", description: `${undone.steps} (HISTORY_LIMIT ${HISTORY_LIMIT})` });
  const limitNote =
    undone.steps >= HISTORY_LIMIT
      ? ` — the storm made at least ${undone.steps} undoable edits, the history keeps only HISTORY_LIMIT = ${HISTORY_LIMIT}, so the oldest were dropped`
      : "";
  expect({ mode: undone.state.mode, knots: undone.state.knots }, `seed ${SEED}: undo all the way returns to the start${limitNote}`).toEqual({
    mode: start.mode,
    knots: start.knots,
  });

  // And redo all the way returns to the end of the storm.
  const redone = await applet(page).evaluate((el) => {
    const a = el as unknown as { redo(): void; flush(): number; getState(): AppState; history?: { canRedo?: boolean } };
    const button = [...el.shadowRoot!.querySelectorAll("button.tool")].find((b) => b.textContent === "Redo") as HTMLButtonElement;
    // The button's disabled state is the public signal, but it updates only when a frame is
    // drawn; the history's own flag (a private field) is read when present, to avoid a frame per step.
    const more = (): boolean => {
      if (typeof a.history?.canRedo === "boolean") return a.history.canRedo;
      a.flush();
      return !button.disabled;
    };
    let steps = 0;
    while (more() && steps < 10_000) {
      a.redo();
      steps++;
    }
    a.flush();
    if (!button.disabled) steps = -1;
    return { steps, state: a.getState() };
  });
  expect(redone.steps, `seed ${SEED}: as many redos as undos`).toBe(undone.steps);
  expect({ mode: redone.state.mode, knots: redone.state.knots }, `seed ${SEED}: redo all the way returns to the end`).toEqual({
    mode: end.state.mode,
    knots: end.state.knots,
  });
  watch.expectClean();
  await context.close();
});
