/**
 * Makes a plot canvas scrub-able: while the primary button or a finger is down (with pointer
 * capture), each move reports the pointer event; release or cancel reports the end.
 */
export function scrubbable(canvas: HTMLCanvasElement, onMove: (ev: PointerEvent) => void, onEnd: () => void): void {
  let active = -1;
  canvas.addEventListener("pointerdown", (ev) => {
    if (ev.button !== 0) return;
    active = ev.pointerId;
    canvas.setPointerCapture(ev.pointerId);
    onMove(ev);
  });
  canvas.addEventListener("pointermove", (ev) => {
    if (ev.pointerId === active) onMove(ev);
  });
  const end = (ev: PointerEvent) => {
    if (ev.pointerId !== active) return;
    active = -1;
    onEnd();
  };
  canvas.addEventListener("pointerup", end);
  canvas.addEventListener("pointercancel", end);
}
