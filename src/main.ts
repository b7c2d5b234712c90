import "./element/register";
import type { QuinticHermiteApplet } from "./element/applet-element";
import { reportFrameHeight } from "./embed/frame-height";
import { wireShareBar } from "./embed/share-bar";
import { decodeHash, encodeHash } from "./model/hash";
import type { AppState } from "./model/state";

// The standalone page: the element plus URL-hash sync, so a reload or a shared link gives
// the same applet. A link that can't be read shows a visible error and the default curve.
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
  if (!hash) return;
  const parsed = decodeHash(hash);
  if (!parsed.ok) {
    showError(`This link could not be read (${parsed.error}). Showing the default curve instead.`);
    return;
  }
  errorBox.hidden = true;
  applet.setState(parsed.value);
}

let lastWritten = "";
function writeHash(state: AppState): void {
  const hash = encodeHash(state);
  if (hash === lastWritten) return;
  lastWritten = hash;
  history.replaceState(null, "", `#${hash}`);
}

if (new URLSearchParams(location.search).has("embed")) document.body.classList.add("embed");
loadFromHash();
applet.addEventListener("change", (ev) => writeHash((ev as CustomEvent<AppState>).detail));
window.addEventListener("hashchange", () => {
  if (location.hash.replace(/^#/, "") !== lastWritten) loadFromHash();
});
wireShareBar(
  { copyLink: byId("copy-link"), embed: byId("open-embed"), link: byId("share-link"), status: byId("share-status") },
  () => applet.getState(),
  writeHash,
);
reportFrameHeight();
