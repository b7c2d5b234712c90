import "./element/register";
import type { QuinticHermiteApplet } from "./element/applet-element";
import { reportFrameHeight } from "./embed/frame-height";
import { wireShareBar } from "./embed/share-bar";
import { readSavedWork, saveWork } from "./embed/saved-work";
import { decodeHash, encodeHash } from "./model/hash";
import type { AppState } from "./model/state";

// The standalone page: the element plus URL-hash sync, so a reload or a shared link gives
// the same applet. A link that can't be read shows a visible error and the default curve.
// Local storage keeps the last work as a fallback when the hash is gone; a bad link never
// overwrites it (only the user's own edits are saved).
// `?embed` hides the page chrome (for iframes); framed, the page reports its height.
const applet = document.getElementById("applet") as QuinticHermiteApplet;
const errorBox = document.getElementById("page-error") as HTMLElement;
const byId = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;

function showError(message: string): void {
  errorBox.textContent = message;
  errorBox.hidden = false;
}

function loadFromHash(): void {
  const hash = location.hash.replace(/^#/, "");
  if (!hash) {
    restoreSavedWork();
    return;
  }
  const parsed = decodeHash(hash);
  if (!parsed.ok) {
    showError(`This link could not be read (${parsed.error}). Showing the default curve instead.`);
    return;
  }
  errorBox.hidden = true;
  applet.setState(parsed.value);
}

/** No hash: bring back the last work from local storage, if it is still valid. */
function restoreSavedWork(): void {
  const saved = readSavedWork();
  if (!saved) return;
  const parsed = decodeHash(saved);
  if (!parsed.ok) return;
  applet.setState(parsed.value);
  writeHash(parsed.value);
}

let lastWritten = "";
let pending: AppState | null = null;

/** Runs `f` when the page is idle (within a second), or after the current task where browsers can't tell. */
const whenIdle: (f: () => void) => void = "requestIdleCallback" in globalThis ? (f) => requestIdleCallback(f, { timeout: 1000 }) : (f) => setTimeout(f, 0);

/**
 * Writes the state when the page is next idle: a long chain's URL and saved copy take a browser
 * 10–20 ms to write, which would otherwise take frames from the end of a drag. Several changes
 * before then write once; leaving or hiding the page writes at once.
 */
function writeHashSoon(state: AppState): void {
  if (pending === null) whenIdle(writePending);
  pending = state;
}

function writePending(): void {
  const state = pending;
  pending = null;
  if (state) writeHash(state);
}

function writeHash(state: AppState): void {
  const hash = encodeHash(state);
  if (hash === lastWritten) return;
  lastWritten = hash;
  history.replaceState(null, "", `#${hash}`);
  saveWork(hash);
}

if (new URLSearchParams(location.search).has("embed")) document.body.classList.add("embed");
loadFromHash();
applet.addEventListener("change", (ev) => writeHashSoon((ev as CustomEvent<AppState>).detail));
window.addEventListener("pagehide", writePending);
// A phone may discard a tab in the background without a pagehide: write when it is hidden.
document.addEventListener("visibilitychange", () => {
  if (document.visibilityState === "hidden") writePending();
});
window.addEventListener("hashchange", () => {
  if (location.hash.replace(/^#/, "") === lastWritten) return;
  pending = null; // a link followed now wins over an edit not yet written
  loadFromHash();
});
wireShareBar(
  { copyLink: byId("copy-link"), embed: byId("open-embed"), link: byId("share-link"), status: byId("share-status") },
  () => applet.getState(),
  writeHash,
);
reportFrameHeight();
