import "./element/register";
import type { QuinticHermiteApplet } from "./element/applet-element";
import { h } from "./dom/elements";
import { WorkNote } from "./dom/work-note";
import { CurrentWork } from "./embed/current-work";
import { DocumentClaim } from "./embed/document-claim";
import { applyEmbedParams } from "./embed/embed-params";
import { FrameOriginal } from "./embed/frame-original";
import { reportFrameHeight } from "./embed/frame-height";
import { openDocument, type Opening } from "./embed/open-document";
import { RecentWorkDialog, workLabel } from "./embed/recent-work";
import { migrateLegacyWork } from "./embed/saved-work";
import { wireShareBar } from "./embed/share-bar";
import { frameDocumentId, localStore, readTabDoc, sessionStore, writeTabDoc } from "./embed/storage-access";
import { newDocumentId, WorkStore } from "./embed/work-store";
import { workMeta } from "./embed/work-summary";
import { decodeHash, encodeHash } from "./model/hash";
import type { AppState } from "./model/state";
import { decodeCopy, PAGE_LOAD } from "./store/saved-copy";

// The standalone page: the element plus URL-hash sync, so a reload or a shared link gives
// the same applet, and saved work kept the way a document app keeps it: each piece of work
// (a tab's document; see open-document.ts) has its own saved copy in local storage, written
// only by edits made in it, and "Recent work" lists the last 20 to restore. A link that can't
// be read shows a visible error, the default curve and an offer of the last work.
// `?embed` hides the page chrome (for iframes) and keeps the frame's work apart (one copy per
// embed, never the standalone page's), with "Reset to the original" (the link's own state);
// framed, the page reports its height. `controls` and `basis` in the query set the applet's
// attributes of those names (embed-params.ts). Every copy carries a revision: a tab never writes
// over a copy another tab saved since it last saw it (the standalone page forks a new document, a
// frame holds the edit and offers both); a `storage` event says so as soon as it happens.
const applet = document.getElementById("applet") as QuinticHermiteApplet;
const errorBox = document.getElementById("page-error") as HTMLElement;
const byId = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;
const embedded = new URLSearchParams(location.search).has("embed");
const local = localStore();
const session = sessionStore();
const describe = (hash: string): ReturnType<typeof workMeta> | null => {
  const parsed = decodeHash(hash);
  return parsed.ok ? workMeta(parsed.value) : null;
};
const works = new WorkStore(local, embedded ? "quintic-hermite-applet:embed:" : "quintic-hermite-applet:", describe);
const frameDoc = embedded ? frameDocumentId(location.href, document.referrer) : "";
// A duplicated tab starts on its original's document; the claim gives it one of its own.
const claim = new DocumentClaim(() => current.switchTo(newDocumentId(), encodeHash(applet.getState())), PAGE_LOAD, local);
const current = new CurrentWork(works, frameDoc, new WorkNote(byId("page-notice"), "page-button"), {
  by: PAGE_LOAD,
  policy: embedded ? "defer" : "fork",
  newId: () => newDocumentId(),
  onSwitch: (id) => {
    if (embedded) return;
    writeTabDoc(session, id);
    claim.claim(id);
  },
  showNewer: () => restore(current.docId),
});
/** A frame's link as first loaded: what "Reset to the original" returns to. */
const original = embedded ? new FrameOriginal(byId("frame-note"), location.hash.replace(/^#/, ""), applet, (s) => writeHash(s)) : null;
/** Reloaded, or reached by back/forward: the tab returns to its own document. */
const returning = ["reload", "back_forward"].includes((performance.getEntriesByType?.("navigation")[0] as PerformanceNavigationTiming | undefined)?.type ?? "");

const urlHash = (): string => location.hash.replace(/^#/, "");

/** The error box: the message and, on the standalone page, an offer of the newest other saved work. */
function showError(message: string): void {
  const latest = embedded ? null : works.latest(current.docId);
  const offer = latest ? h("button", { type: "button", class: "page-button", text: `Restore last work (${workLabel(latest)})` }) : null;
  offer?.addEventListener("click", () => restore(latest!.id));
  errorBox.replaceChildren(h("span", { text: message }), ...(offer ? [" ", offer] : []));
  errorBox.hidden = false;
}

/** Shows `state` as the start of the history (Undo can't go past it) in document `id`. */
function show(state: AppState, id: string): void {
  errorBox.hidden = true;
  applet.setState(state, { history: "reset" });
  current.switchTo(id, encodeHash(applet.getState()));
  original?.follow(applet.getState());
}

function apply(o: Opening): void {
  if (o.kind === "bad-link") {
    current.switchTo(o.docId, encodeHash(applet.getState()));
    showError(`This link could not be read (${o.error}). Showing the default curve instead.`);
    return;
  }
  if (o.kind === "empty") {
    current.switchTo(o.docId, encodeHash(applet.getState()));
    return;
  }
  show(o.state, o.docId);
  if (o.kind === "saved") writeUrl(encodeHash(applet.getState()));
  else lastWritten = urlHash();
}

/** The page opens: the link in the URL, else this tab's (or the newest) saved work. */
function openPage(): void {
  if (!embedded) {
    migrateLegacyWork(local, works, newDocumentId(), Date.now());
    apply(openDocument(urlHash(), readTabDoc(session), works, () => newDocumentId(), returning));
    return;
  }
  // A frame: its own saved copy if it has one, else its link.
  const saved = works.read(frameDoc);
  const parsed = saved === null ? null : decodeHash(saved);
  if (parsed?.ok) {
    show(parsed.value, frameDoc);
    writeUrl(encodeHash(applet.getState()));
  } else if (urlHash() !== "") loadLink();
}

/** A link followed on the open page (or a frame's link): a new document; a bad one changes nothing. */
function loadLink(): void {
  const hash = urlHash();
  if (!embedded && hash === "") {
    apply(openDocument("", readTabDoc(session), works, () => newDocumentId()));
    return;
  }
  const parsed = decodeHash(hash);
  if (!parsed.ok) {
    showError(`This link could not be read (${parsed.error}). ${embedded && !opened ? "Showing the default curve instead." : "The curve shown is unchanged."}`);
    return;
  }
  original?.setLink(hash);
  show(parsed.value, embedded ? frameDoc : newDocumentId());
  lastWritten = hash;
}

/** Restore (Recent work, or the bad link's offer): that work becomes this tab's document. */
function restore(id: string): void {
  writePending();
  const saved = works.read(id);
  const parsed = saved === null ? null : decodeHash(saved);
  if (!parsed?.ok) {
    showError("That saved work could not be read.");
    return;
  }
  show(parsed.value, id);
  writeUrl(encodeHash(applet.getState()));
}

let lastWritten = "";
/** The page has opened (a later bad link leaves the curve as it is). */
let opened = false;
/** The state to write next, read when it is written: an input event's copy of the state is made when first read. */
let pending: (() => AppState) | null = null;
let idleQueued = false;
let quietTimer: ReturnType<typeof setTimeout> | undefined;

/** Runs `f` when the page is idle (within a second), or after the current task where browsers can't tell. */
const whenIdle: (f: () => void) => void = "requestIdleCallback" in globalThis ? (f) => requestIdleCallback(f, { timeout: 1000 }) : (f) => setTimeout(f, 0);

/**
 * Writes the state when the page is next idle: a long chain's URL and saved copy take a browser
 * 10–20 ms to write, which would otherwise take frames from the end of a drag. Several changes
 * before then write once; leaving or hiding the page writes at once.
 */
function writeHashSoon(state: () => AppState): void {
  pending = state;
  if (idleQueued) return;
  idleQueued = true;
  whenIdle(() => {
    idleQueued = false;
    writePending();
  });
}

/**
 * An `input` (a typed value, a slider, a drag under way): written once the inputs pause for
 * 300 ms, so a drag or Play never writes mid-motion; leaving the page writes it at once.
 */
function writeHashQuiet(state: () => AppState): void {
  pending = state;
  clearTimeout(quietTimer);
  quietTimer = setTimeout(() => {
    if (pending) writeHashSoon(pending);
  }, 300);
}

function writePending(): void {
  const state = pending;
  pending = null;
  if (state) writeHash(state());
}

/**
 * The URL follows the work on the standalone page (Copy link, a reload). A frame's URL stays the
 * link it was given: its work is in its saved copy, found again by that URL after a reload of the
 * frame alone, which can then still offer Reset to the original.
 */
function writeUrl(hash: string): void {
  if (embedded || hash === lastWritten) return;
  lastWritten = hash;
  history.replaceState(null, "", `#${hash}`);
}

/** The URL and the current document's saved copy (written only when the state changed). */
function writeHash(state: AppState): void {
  const hash = encodeHash(state);
  writeUrl(hash);
  current.save(state, hash);
  original?.follow(state);
}

if (embedded) document.body.classList.add("embed");
openPage();
opened = true;
applyEmbedParams(applet, location.search, byId("link-error"));
applet.addEventListener("change", (ev) => writeHashSoon(() => (ev as CustomEvent<AppState>).detail));
// a drag's moves: the state is read (and so copied, see element/state-event.ts) only once they pause
applet.addEventListener("input", (ev) => {
  if (ev instanceof CustomEvent) writeHashQuiet(() => ev.detail as AppState);
});
// Pending work is written at once (synchronously) whenever the page may go: a reload right
// after an edit keeps it. A phone may discard a tab in the background without a pagehide.
window.addEventListener("pagehide", writePending);
window.addEventListener("beforeunload", writePending);
document.addEventListener("visibilitychange", () => {
  if (document.visibilityState === "hidden") writePending();
});
// Another tab saved the copy this one shows: say so at once (a stale tab never writes over it).
window.addEventListener("storage", (ev) => {
  if (ev.storageArea === local && ev.key === works.copyKey(current.docId)) current.otherTabWrote(decodeCopy(ev.newValue));
});
window.addEventListener("hashchange", () => {
  if (urlHash() === lastWritten) return;
  // A link followed now wins over an edit not yet written: that edit goes to its own document's
  // saved copy, not to the URL.
  const state = pending?.();
  if (state) current.save(state, encodeHash(state));
  pending = null;
  loadLink();
});
wireShareBar(
  { copyLink: byId("copy-link"), embed: byId("open-embed"), link: byId("share-link"), status: byId("share-status") },
  () => applet.getState(),
  writeHash,
);
if (!embedded) {
  const recent = new RecentWorkDialog(() => works.list(), () => current.docId, restore);
  byId("recent-work").addEventListener("click", () => {
    writePending();
    recent.open();
  });
}
reportFrameHeight();

// "Skip to the applet" (the first Tab stop): the focus goes onto the applet's canvas, where its
// single-key shortcuts work ("?" lists them).
byId("skip-to-applet").addEventListener("click", (ev) => {
  ev.preventDefault();
  applet.shadowRoot?.querySelector<HTMLElement>(".stage")?.focus();
});
