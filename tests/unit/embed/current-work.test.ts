import { describe, expect, test } from "vitest";
import { CurrentWork, DEFERRED_MESSAGE, FORKED_MESSAGE, NEWER_MESSAGE, SAVE_FAILED_MESSAGE, trimmedMessage, type CurrentWorkOptions } from "../../../src/embed/current-work";
import { MAX_WORKS, WorkStore } from "../../../src/embed/work-store";
import type { Notice, NoteAction } from "../../../src/dom/work-note";
import { frameDocumentId } from "../../../src/embed/storage-access";
import { defaultState } from "../../../src/model/defaults";
import { encodeHash } from "../../../src/model/hash";
import { MemoryStore } from "./memory-store";

/** A stand-in for the page's notice that records what it shows (and counts real changes). */
function fakeNotice(): Notice & { message: string | null; actions: NoteAction[]; changes: number } {
  const n = {
    message: null as string | null,
    actions: [] as NoteAction[],
    changes: 0,
    show(message: string, actions: NoteAction[] = []) {
      if (message !== n.message) n.changes++;
      n.message = message;
      n.actions = actions;
    },
    hide() {
      if (n.message !== null) n.changes++;
      n.message = null;
      n.actions = [];
    },
  };
  return n;
}

const moved = (x: number) => {
  const s = defaultState();
  return { ...s, knots: [{ ...s.knots[0], p: [x, 0] as [number, number] }, s.knots[1]] };
};

function options(by: string, extra: Partial<CurrentWorkOptions> = {}): CurrentWorkOptions {
  let n = 0;
  return { by, policy: "fork", newId: () => `${by}-fork${++n}`, ...extra };
}

const save = (cw: CurrentWork, x: number) => cw.save(moved(x), encodeHash(moved(x)));

describe("CurrentWork", () => {
  test("saves only edits: what was opened is not written, a changed state is", () => {
    const works = new WorkStore(new MemoryStore(), "p:");
    const switched: string[] = [];
    const cw = new CurrentWork(works, "", fakeNotice(), options("t", { onSwitch: (id) => switched.push(id) }));
    const opened = defaultState();
    cw.switchTo("doc1", encodeHash(opened));
    expect(switched).toEqual(["doc1"]);
    cw.save(opened, encodeHash(opened));
    expect(works.list()).toEqual([]);
    save(cw, 1);
    expect(works.read("doc1")).toBe(encodeHash(moved(1)));
    expect(works.list()[0].summary).toBe("segment, 2 knots");
  });

  test("a failing store shows the message once, and hides it when a save works again", () => {
    const store = new MemoryStore();
    let full = true;
    const realSet = store.setItem.bind(store);
    store.setItem = (k: string, v: string) => {
      if (full) throw new Error("QuotaExceededError");
      realSet(k, v);
    };
    const notice = fakeNotice();
    const cw = new CurrentWork(new WorkStore(store, "p:"), "doc1", notice, options("t"));
    for (let x = 1; x <= 3; x++) save(cw, x);
    expect(notice.message).toBe(SAVE_FAILED_MESSAGE);
    expect(notice.changes).toBe(1);
    full = false;
    save(cw, 4);
    expect(notice.message).toBeNull();
    expect(new WorkStore(store, "p:").read("doc1")).toBe(encodeHash(moved(4)));
  });

  test("two tabs on one document: the stale tab forks its edit into a new document and says so; the newer work stays", () => {
    const store = new MemoryStore();
    const opened = encodeHash(defaultState());
    const n1 = fakeNotice(), n2 = fakeNotice();
    const switched2: string[] = [];
    const tab1 = new CurrentWork(new WorkStore(store, "p:"), "", n1, options("tab1"));
    const tab2 = new CurrentWork(new WorkStore(store, "p:"), "", n2, options("tab2", { onSwitch: (id) => switched2.push(id) }));
    tab1.switchTo("doc", opened);
    tab2.switchTo("doc", opened);
    for (let x = 1; x <= 10; x++) save(tab1, x);
    save(tab2, 99);
    const works = new WorkStore(store, "p:");
    expect(works.read("doc"), "tab 1's ten edits survive").toBe(encodeHash(moved(10)));
    expect(tab2.docId).toBe("tab2-fork1");
    expect(switched2).toEqual(["doc", "tab2-fork1"]);
    expect(works.read("tab2-fork1")).toBe(encodeHash(moved(99)));
    expect(works.list().map((e) => e.id)).toEqual(["tab2-fork1", "doc"]);
    expect(n2.message).toBe(FORKED_MESSAGE);
    expect(n1.message).toBeNull();
    // The fork is tab 2's own from now on: its next edits go there, without another fork.
    save(tab2, 100);
    expect(works.read("tab2-fork1")).toBe(encodeHash(moved(100)));
    expect(works.list()).toHaveLength(2);
  });

  test("a frame (defer): the stale edit is held, the newer copy kept; Keep mine writes it; a storage event offers the newer work", () => {
    const store = new MemoryStore();
    const opened = encodeHash(defaultState());
    const n2 = fakeNotice();
    let shown = 0;
    const tab1 = new CurrentWork(new WorkStore(store, "e:"), "frame", fakeNotice(), options("tab1", { policy: "defer" }));
    const tab2 = new CurrentWork(new WorkStore(store, "e:"), "frame", n2, options("tab2", { policy: "defer", showNewer: () => shown++ }));
    tab1.switchTo("frame", opened);
    tab2.switchTo("frame", opened);
    save(tab1, 1);
    const works = new WorkStore(store, "e:");
    tab2.otherTabWrote(works.readCopy("frame"));
    expect(n2.message).toBe(NEWER_MESSAGE);
    n2.actions.find((a) => a.text === "Show the newer work")!.run();
    expect(shown).toBe(1);
    save(tab2, 2);
    expect(works.read("frame"), "the newer work stays").toBe(encodeHash(moved(1)));
    expect(tab2.docId).toBe("frame");
    expect(n2.message).toBe(DEFERRED_MESSAGE);
    expect(n2.actions.map((a) => a.text)).toEqual(["Show the newer work", "Keep mine"]);
    n2.actions.find((a) => a.text === "Keep mine")!.run();
    expect(works.read("frame"), "the reader chose this tab's").toBe(encodeHash(moved(2)));
    expect(n2.message).toBeNull();
    // Its own write is no news to itself.
    tab2.otherTabWrote(works.readCopy("frame"));
    expect(n2.message).toBeNull();
  });

  test("opening the newer copy (switchTo) makes it the one seen: the next save writes over it", () => {
    const store = new MemoryStore();
    const tab1 = new CurrentWork(new WorkStore(store, "p:"), "", fakeNotice(), options("tab1"));
    const tab2 = new CurrentWork(new WorkStore(store, "p:"), "", fakeNotice(), options("tab2"));
    tab1.switchTo("doc", "x");
    tab2.switchTo("doc", "x");
    save(tab1, 1);
    tab2.switchTo("doc", encodeHash(moved(1)));
    save(tab2, 2);
    expect(tab2.docId).toBe("doc");
    expect(new WorkStore(store, "p:").read("doc")).toBe(encodeHash(moved(2)));
  });

  test("room for the copy but not the index: the tab's next saves stay in its document (no fork against its own copy)", () => {
    const store = new MemoryStore();
    const realSet = store.setItem.bind(store);
    store.setItem = (k: string, v: string) => {
      if (k === "p:docs") throw new Error("QuotaExceededError");
      realSet(k, v);
    };
    const notice = fakeNotice();
    const cw = new CurrentWork(new WorkStore(store, "p:"), "doc1", notice, options("t"));
    for (let x = 1; x <= 3; x++) save(cw, x);
    expect(cw.docId).toBe("doc1");
    expect([...store.data.keys()]).toEqual(["p:doc:doc1"]);
    expect(notice.message).toBe(SAVE_FAILED_MESSAGE);
  });

  test("a save that trims Recent work says what went", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    for (let i = 0; i < MAX_WORKS; i++) works.save(`d${i}`, `h${i}`, { summary: "chain, 3 knots", thumb: "" }, Date.UTC(2026, 2, 12, 18, 42));
    const notice = fakeNotice();
    const cw = new CurrentWork(works, "new", notice, options("t"));
    save(cw, 1);
    expect(notice.message).toMatch(/^Recent work keeps the newest 20: the oldest, chain, 3 knots, .*, was removed from this browser\.$/);
    expect(trimmedMessage(Array.from({ length: 981 }, (_, i) => ({ id: `${i}`, updated: 0, seq: 0, summary: "s", thumb: "" })))).toBe(
      "Recent work keeps the newest 20: 981 older pieces of work were removed from this browser.",
    );
  });
});

test("frame document ids are what earlier versions computed (their saved copies stay found)", () => {
  // The digest as written before it moved to src/store/digest.ts.
  const old = (frameUrl: string, referrer: string): string => {
    const text = `${referrer ? new URL(referrer).origin : ""}\n${frameUrl}`;
    let a = 0x811c9dc5, b = 0x01000193 ^ 0x5bd1e995;
    for (let i = 0; i < text.length; i++) {
      const c = text.charCodeAt(i);
      a = Math.imul(a ^ c, 0x01000193);
      b = Math.imul(b ^ c, 0x5bd1e995) ^ (b >>> 15);
    }
    return `f${(a >>> 0).toString(16).padStart(8, "0")}${(b >>> 0).toString(16).padStart(8, "0")}`;
  };
  for (const [url, ref] of [["https://x.edu/a/index.html?embed#%7B%7D", "https://lms.example/course/1"], ["http://127.0.0.1:4173/?embed", ""]]) {
    expect(frameDocumentId(url, ref)).toBe(old(url, ref));
  }
});
