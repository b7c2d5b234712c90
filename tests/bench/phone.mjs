/**
 * The mid-range phone profile of issue 30: DevTools' "Fast 3G" network (150 ms latency,
 * 1.6 Mbit/s down and 750 kbit/s up, each × 0.9 as DevTools applies them), the cache disabled,
 * 4× CPU slowdown, at a 390×844 phone viewport (device pixel ratio 2, touch). Applied through
 * CDP to a fresh context's page before it navigates.
 */

/** Fast 3G as CDP Network.emulateNetworkConditions takes it (latency ms, throughput bytes/s). */
export const FAST_3G = { offline: false, latency: 150, downloadThroughput: (1.6e6 * 0.9) / 8, uploadThroughput: (750e3 * 0.9) / 8 };

/** The CPU slowdown factor (CDP Emulation.setCPUThrottlingRate). */
export const CPU_SLOWDOWN = 4;

/** The phone's screen: CSS viewport and device pixel ratio. */
export const PHONE_VIEWPORT = { width: 390, height: 844, deviceScaleFactor: 2 };

/** One line naming the profile, for table titles and docs. */
export const PHONE_LABEL = `Fast 3G (${FAST_3G.latency} ms, ${Math.round(FAST_3G.downloadThroughput / 1000)} kB/s down), ${CPU_SLOWDOWN}× CPU slowdown, ${PHONE_VIEWPORT.width}×${PHONE_VIEWPORT.height} @${PHONE_VIEWPORT.deviceScaleFactor}x`;

/**
 * A fresh context (empty cache) and page at the phone viewport, with the network and CPU
 * throttled; resolves to {context, page, cdp} (cdp: the page's CDP session, for tracing).
 */
export async function newPhonePage(browser) {
  const { width, height, deviceScaleFactor } = PHONE_VIEWPORT;
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor, hasTouch: true });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send("Network.enable");
  await cdp.send("Network.setCacheDisabled", { cacheDisabled: true });
  await cdp.send("Network.emulateNetworkConditions", FAST_3G);
  await cdp.send("Emulation.setCPUThrottlingRate", { rate: CPU_SLOWDOWN });
  return { context, page, cdp };
}
