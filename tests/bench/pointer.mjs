/** The scripted pointer of the drag benchmarks: the same moves for the applet, the floor and JSXGraph. */

/**
 * Moves the mouse for `ms` milliseconds round a 60 px circle (one turn a second) that starts at
 * `start`, as fast as the page takes the moves; returns how many were sent.
 */
export async function moveInCircle(page, start, ms) {
  const t0 = Date.now();
  let sent = 0;
  for (let dt = 0; dt < ms; dt = Date.now() - t0) {
    const a = (2 * Math.PI * dt) / 1000;
    await page.mouse.move(start.x + 60 * Math.sin(a), start.y - 60 + 60 * Math.cos(a));
    sent++;
  }
  return sent;
}

/**
 * Points at `at` and rests there 300 ms, as a mouse user does before pressing (a long chain
 * builds its still layer in that pause; on touch, without hover, the press builds it), then presses.
 */
export async function restAndPress(page, at) {
  await page.mouse.move(at.x, at.y);
  await page.waitForTimeout(300);
  await page.mouse.down();
}
