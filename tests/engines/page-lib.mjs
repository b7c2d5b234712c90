// Helpers that run inside the page (every check's page function receives them as its first
// argument). Self-contained: this function is sent to the browser as source text.
export function pageLib() {
  const TAG = "quintic-hermite-applet";
  const el = () => document.querySelector(TAG);
  const root = () => el().shadowRoot;
  const rect = (node) => {
    const r = node.getBoundingClientRect();
    return { x: r.left, y: r.top, width: r.width, height: r.height };
  };
  const shown = (node) => {
    if (!node) return false;
    const r = node.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && getComputedStyle(node).visibility !== "hidden";
  };
  /** The viewport centre of a node, scrolled into view first when it is not. */
  const point = (node) => {
    const r0 = node.getBoundingClientRect();
    if (r0.top < 0 || r0.bottom > innerHeight || r0.left < 0 || r0.right > innerWidth) node.scrollIntoView({ block: "center", inline: "center" });
    const r = node.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  };
  /** The handle button whose accessible name begins with `name` ("q1", "knot 2 velocity"). */
  const handle = (name) => [...root().querySelectorAll("button")].find((b) => /^[:,]/.test((b.getAttribute("aria-label") ?? "").slice(name.length)) && b.getAttribute("aria-label").startsWith(name));
  /** The checkbox whose label text is `label`. */
  const checkbox = (label) => [...root().querySelectorAll("label")].find((l) => l.textContent.trim() === label)?.querySelector("input[type=checkbox]");
  const button = (text) => [...root().querySelectorAll("button")].find((b) => b.textContent.trim() === text);
  const canvas = () => root().querySelector("canvas.scene");
  const pixels = () => {
    const c = canvas();
    return c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  };
  /** Share of the scene canvas's pixels that differ clearly from its top-left (background) pixel. */
  const ink = () => {
    const d = pixels();
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 60) n++;
    return n / (d.length / 4);
  };
  /** A checksum of the scene canvas's pixels (to tell whether a change redrew it). */
  const digest = () => {
    const d = pixels();
    let h = 0;
    for (let i = 0; i < d.length; i++) h = (Math.imul(h, 31) + d[i]) | 0;
    return h;
  };
  /** The darkest r+g+b in the 5 × 5 canvas pixels round a viewport point. */
  const darkest = (p) => {
    const c = canvas();
    const r = c.getBoundingClientRect();
    const s = c.width / r.width;
    const d = c.getContext("2d").getImageData(Math.round((p.x - r.left) * s) - 2, Math.round((p.y - r.top) * s) - 2, 5, 5).data;
    let m = 765;
    for (let i = 0; i < d.length; i += 4) m = Math.min(m, d[i] + d[i + 1] + d[i + 2]);
    return m;
  };
  /**
   * World → viewport, computed from the canvas box and state.view alone (not the applet's code):
   * the view rectangle fitted into the canvas, centred, equal scale, y up.
   */
  const toPage = (p, view = el().getState().view) => {
    const r = canvas().getBoundingClientRect();
    const scale = Math.min(r.width / (view.xmax - view.xmin), r.height / (view.ymax - view.ymin));
    return { x: r.left + r.width / 2 + (p[0] - (view.xmin + view.xmax) / 2) * scale, y: r.top + r.height / 2 - (p[1] - (view.ymin + view.ymax) / 2) * scale, scale };
  };
  /** The element's state after drawing any pending frame (so the handle buttons are current too). */
  const state = () => {
    el().flush();
    return el().getState();
  };
  /** Counts the element's input and change events from now on, in window.__qhEvents. */
  const countEvents = () => {
    const counts = (window.__qhEvents = { input: 0, change: 0 });
    for (const type of ["input", "change"]) el().addEventListener(type, (e) => e instanceof CustomEvent && counts[type]++);
  };
  return { TAG, el, root, rect, shown, point, handle, checkbox, button, canvas, ink, digest, darkest, toPage, state, countEvents };
}
