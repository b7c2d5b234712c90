/**
 * The audio trace, rendered: the page's AudioContext is an OfflineAudioContext in disguise, so
 * the sound "Hear curve" schedules is rendered to samples and its pitch measured (zero crossings)
 * against the curve's y; Escape, removing or hiding the applet stop it; nothing sounds or moves
 * by itself, and under reduced motion the cursor stays while the sound plays.
 */
import { expect, test, type Page } from "@playwright/test";
import { applet, getState, settle, watchErrors } from "./helpers";

const RATE = 22050;
const SECONDS = 12;

/** Every AudioContext the page makes is an OfflineAudioContext of SECONDS s that records itself and its close(). */
async function fakeAudio(page: Page): Promise<void> {
  await page.addInitScript(({ rate, seconds }) => {
    const w = window as unknown as { __audio: { made: OfflineAudioContext[]; closed: number } };
    w.__audio = { made: [], closed: 0 };
    class Recorded extends OfflineAudioContext {
      constructor() {
        super(2, rate * seconds, rate);
        w.__audio.made.push(this);
      }
      override resume(): Promise<void> {
        return Promise.resolve();
      }
      close(): Promise<void> {
        w.__audio.closed++;
        return Promise.resolve();
      }
    }
    (window as unknown as { AudioContext: unknown }).AudioContext = Recorded;
  }, { rate: RATE, seconds: SECONDS });
}

const audio = (page: Page) => page.evaluate(() => (window as unknown as { __audio: { made: unknown[]; closed: number } }).__audio).then((a) => ({ made: a.made.length, closed: a.closed }));

/**
 * Renders the first context and measures, in windows of `win` s centred at `times`, the pitch
 * (upward zero crossings of L + R, interpolated) and the RMS level.
 */
async function render(page: Page, times: number[], win = 0.06): Promise<{ time: number; hz: number; rms: number }[]> {
  return page.evaluate(async ({ times, win }) => {
    const ctx = (window as unknown as { __audio: { made: OfflineAudioContext[] } }).__audio.made[0];
    const buf = await ctx.startRendering();
    const l = buf.getChannelData(0), r = buf.getChannelData(1), rate = buf.sampleRate;
    return times.map((time) => {
      const a = Math.floor((time - win / 2) * rate), b = Math.floor((time + win / 2) * rate);
      const ups: number[] = [];
      let sq = 0;
      for (let i = a; i < b; i++) {
        const s0 = l[i] + r[i], s1 = l[i + 1] + r[i + 1];
        sq += s0 * s0;
        if (s0 < 0 && s1 >= 0) ups.push(i + s0 / (s0 - s1));
      }
      const hz = ups.length > 2 ? ((ups.length - 1) * rate) / (ups[ups.length - 1] - ups[0]) : 0;
      return { time, hz, rms: Math.sqrt(sq / (b - a)) };
    });
  }, { times, win });
}

/** The view the canvas shows (the state's view fitted into the canvas, centred, equal scale): as the applet's helpers compute it, independently. */
async function visibleView(page: Page): Promise<{ xmin: number; xmax: number; ymin: number; ymax: number }> {
  const { view } = await getState(page);
  const box = (await applet(page).locator("canvas.scene").boundingBox())!;
  const scale = Math.min(box.width / (view.xmax - view.xmin), box.height / (view.ymax - view.ymin));
  const cx = (view.xmin + view.xmax) / 2, cy = (view.ymin + view.ymax) / 2;
  return { xmin: cx - box.width / 2 / scale, xmax: cx + box.width / 2 / scale, ymin: cy - box.height / 2 / scale, ymax: cy + box.height / 2 / scale };
}

/** y(t) of the loop preset, p0 = (0, 0), v0 = (8, 8), p1 = (1, 0), v1 = (8, −8), a = 0: y = 8·H1 − 8·H4. */
const loopY = (t: number): number => 8 * (t - 6 * t ** 3 + 8 * t ** 4 - 3 * t ** 5) - 8 * (-4 * t ** 3 + 7 * t ** 4 - 3 * t ** 5);

async function openLoop(page: Page, sweep: string): Promise<void> {
  await page.goto("/");
  await settle(page);
  await applet(page).locator("summary", { hasText: "Exercises" }).click();
  await applet(page).getByRole("combobox", { name: "Preset" }).selectOption("loop");
  await applet(page).locator("summary", { hasText: "Description and sound" }).click();
  await applet(page).getByRole("combobox", { name: "Sweep time" }).selectOption(sweep);
  await settle(page);
}

test("Hear curve: the rendered tone's pitch follows y over the view (220–880 Hz), rising where y rises", async ({ page }) => {
  const watch = watchErrors(page);
  await fakeAudio(page);
  await openLoop(page, "2");
  const view = await visibleView(page);
  const hear = applet(page).getByRole("button", { name: "Hear curve" });
  await hear.click();
  await expect.poll(() => audio(page)).toMatchObject({ made: 1 });
  // the sweep starts 0.05 s into the context's clock and runs t over [0, 1] in 2 s
  const ts = Array.from({ length: 17 }, (_, i) => 0.1 + 0.05 * i);
  const measured = await render(page, ts.map((t) => 0.05 + 2 * t));
  const expected = ts.map((t) => 220 * Math.pow(4, (loopY(t) - view.ymin) / (view.ymax - view.ymin)));
  measured.forEach((m, i) => expect(Math.abs(m.hz - expected[i]) / expected[i], `t = ${ts[i]}: ${m.hz} Hz, expected ${expected[i]}`).toBeLessThan(0.03));
  // y rises to its top at t = 1/2 and falls after: so does the pitch
  const top = ts.indexOf(0.5);
  for (let i = 1; i <= top; i++) expect(measured[i].hz).toBeGreaterThan(measured[i - 1].hz);
  for (let i = top + 1; i < ts.length; i++) expect(measured[i].hz).toBeLessThan(measured[i - 1].hz);
  watch.expectClean();
});

test("Hear basis functions: one sweep per H_i with silence between; H0's pitch falls, H5's rises", async ({ page }) => {
  await fakeAudio(page);
  await openLoop(page, "4");
  await applet(page).getByRole("button", { name: "Hear basis functions" }).click();
  await expect.poll(() => audio(page)).toMatchObject({ made: 1 });
  // six sweeps of 1 s (the sweep time over four), 0.3 s apart, from 0.05 s
  const start = (i: number): number => 0.05 + 1.3 * i;
  const mids = [0, 1, 2, 3, 4, 5].map((i) => start(i) + 0.5);
  const gaps = [0, 1, 2, 3, 4].map((i) => start(i) + 1.15);
  const m = await render(page, [...mids, ...gaps, start(0) + 0.1, start(0) + 0.9, start(5) + 0.1, start(5) + 0.9]);
  const [sweeps, silences, h0, h5] = [m.slice(0, 6), m.slice(6, 11), m.slice(11, 13), m.slice(13, 15)];
  for (const s of sweeps) expect(s.rms).toBeGreaterThan(0.05);
  for (const s of silences) expect(s.rms).toBeLessThan(0.01);
  expect(h0[0].hz).toBeGreaterThan(h0[1].hz * 1.5);
  expect(h5[1].hz).toBeGreaterThan(h5[0].hz * 1.5);
});

test("the sound stops on Escape, when the applet is hidden and when it is removed; the cursor sweeps with it", async ({ page }) => {
  await fakeAudio(page);
  await openLoop(page, "16");
  const hear = applet(page).getByRole("button", { name: "Hear curve" });
  await hear.click();
  await expect(hear).toHaveAttribute("aria-pressed", "true");
  await expect.poll(async () => (await getState(page)).t).toBeGreaterThan(0); // the cursor moves along
  await page.keyboard.press("Escape");
  await expect(hear).toHaveAttribute("aria-pressed", "false");
  expect(await audio(page)).toEqual({ made: 1, closed: 1 });
  const t = (await getState(page)).t;
  await settle(page);
  expect((await getState(page)).t).toBe(t);
  // hidden
  await page.keyboard.press("h");
  await expect(hear).toHaveAttribute("aria-pressed", "true");
  await applet(page).evaluate((el) => ((el as HTMLElement).hidden = true));
  await expect.poll(() => audio(page)).toEqual({ made: 2, closed: 2 });
  await applet(page).evaluate((el) => ((el as HTMLElement).hidden = false));
  // removed
  await hear.click();
  await expect.poll(() => audio(page)).toEqual({ made: 3, closed: 2 });
  await applet(page).evaluate((el) => el.remove());
  await expect.poll(() => audio(page)).toEqual({ made: 3, closed: 3 });
});

test("nothing sounds or moves by itself; under reduced motion the sound plays and the cursor stays", async ({ browser }) => {
  const context = await browser.newContext({ reducedMotion: "reduce" });
  const page = await context.newPage();
  await fakeAudio(page);
  await openLoop(page, "16");
  const t0 = (await getState(page)).t;
  await settle(page);
  expect(await audio(page)).toEqual({ made: 0, closed: 0 });
  await expect(applet(page).getByRole("button", { name: "Play" })).toBeDisabled();
  const hear = applet(page).getByRole("button", { name: "Hear curve" });
  await hear.click();
  await expect(hear).toHaveAttribute("aria-pressed", "true");
  for (let i = 0; i < 5; i++) await settle(page);
  expect((await getState(page)).t).toBe(t0);
  await page.keyboard.press("Escape");
  await expect(hear).toHaveAttribute("aria-pressed", "false");
  await context.close();
});
