import { describe, expect, test } from "vitest";
import { openDocument } from "../../../src/embed/open-document";
import { migrateLegacyWork, SAVED_WORK_KEY } from "../../../src/embed/saved-work";
import { WorkStore } from "../../../src/embed/work-store";
import { workMeta } from "../../../src/embed/work-summary";
import { defaultState } from "../../../src/model/defaults";
import { encodeHash } from "../../../src/model/hash";
import type { AppState } from "../../../src/model/state";
import { MemoryStore } from "./memory-store";

/** A valid chain of n knots along y = 0. */
function chain(n: number): AppState {
  const s = defaultState();
  const knots = Array.from({ length: n }, (_, i) => ({ t: i, p: [i, 0] as [number, number], v: [1, 1] as [number, number], a: [0, 0] as [number, number] }));
  return { ...s, mode: "piecewise", knots, t: 0 };
}

function ids(): () => string {
  let n = 0;
  return () => `new${++n}`;
}

/** A store with document "mine" (a 7-knot chain) saved, plus its hash. */
function withSaved(): { works: WorkStore; hash: string } {
  const works = new WorkStore(new MemoryStore(), "p:");
  const hash = encodeHash(chain(7));
  works.save("mine", hash, workMeta(chain(7)), 1000);
  return { works, hash };
}

describe("openDocument", () => {
  test("a reload of the tab's own document continues it", () => {
    const { works, hash } = withSaved();
    const o = openDocument(hash, "mine", works, ids());
    expect(o.kind).toBe("link");
    expect(o.docId).toBe("mine");
  });

  test("a reload (or back/forward) of the tab's own document opens its saved copy, even where the URL is older or unreadable", () => {
    const { works, hash } = withSaved();
    const older = encodeHash(chain(2));
    expect(openDocument(older, "mine", works, ids(), true)).toMatchObject({ kind: "saved", docId: "mine", hash });
    expect(openDocument(hash.slice(0, 100), "mine", works, ids(), true)).toMatchObject({ kind: "saved", docId: "mine", hash });
    // Not a reload: the older URL is a link of its own (a new document), as before.
    expect(openDocument(older, "mine", works, ids(), false)).toMatchObject({ kind: "link", docId: "new1" });
    // A reload of a tab whose document has no copy yet opens its URL.
    expect(openDocument(older, "unsaved", works, ids(), true)).toMatchObject({ kind: "link", docId: "new1" });
  });

  test("a shared link, or the same link in another tab, starts a new document", () => {
    const { works, hash } = withSaved();
    const shared = encodeHash(defaultState());
    expect(openDocument(shared, "mine", works, ids())).toMatchObject({ kind: "link", docId: "new1" });
    expect(openDocument(hash, null, works, ids())).toMatchObject({ kind: "link", docId: "new1" });
    expect(openDocument(hash, "other-tab", works, ids())).toMatchObject({ kind: "link", docId: "new1" });
  });

  test("a bad link opens a new document, so its first edit can't overwrite the saved work", () => {
    const { works } = withSaved();
    const truncated = encodeHash(chain(7)).slice(0, 120);
    const o = openDocument(truncated, "mine", works, ids());
    expect(o.kind).toBe("bad-link");
    expect(o.docId).toBe("new1");
    expect(o.kind === "bad-link" && o.error).toMatch(/^hash: /);
  });

  test("no link: the tab's own document, else the newest work as a new document, else nothing", () => {
    const { works, hash } = withSaved();
    works.save("newer", encodeHash(chain(3)), workMeta(chain(3)), 2000);
    const own = openDocument("", "mine", works, ids());
    expect(own).toMatchObject({ kind: "saved", docId: "mine", hash });
    const fresh = openDocument("", null, works, ids());
    expect(fresh).toMatchObject({ kind: "saved", docId: "new1" });
    expect(fresh.kind === "saved" && fresh.state.knots).toHaveLength(3);
    expect(openDocument("", null, new WorkStore(new MemoryStore(), "p:"), ids())).toEqual({ kind: "empty", docId: "new1" });
  });

  test("an unreadable saved copy is skipped", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    works.save("good", encodeHash(chain(2)), workMeta(chain(2)), 1);
    works.save("bad", "%E0%A4%A", { summary: "s", thumb: "" }, 2);
    expect(openDocument("", "bad", works, ids())).toMatchObject({ kind: "saved", docId: "new1", hash: encodeHash(chain(2)) });
  });
});

describe("migrateLegacyWork", () => {
  test("moves the old single saved copy into the list once", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    const hash = encodeHash(chain(7));
    store.setItem(SAVED_WORK_KEY, hash);
    expect(migrateLegacyWork(store, works, "old", 5)).toBe(true);
    expect(works.read("old")).toBe(hash);
    expect(works.list().map((e) => e.summary)).toEqual(["chain, 7 knots"]);
    expect(store.getItem(SAVED_WORK_KEY)).toBeNull();
    expect(migrateLegacyWork(store, works, "again", 6)).toBe(false);
    expect(works.list()).toHaveLength(1);
  });

  test("keeps the old copy when it can't be saved", () => {
    const store = new MemoryStore(50 + encodeHash(chain(7)).length);
    const works = new WorkStore(store, "p:");
    store.setItem(SAVED_WORK_KEY, encodeHash(chain(7)));
    expect(migrateLegacyWork(store, works, "old", 5)).toBe(false);
    expect(store.getItem(SAVED_WORK_KEY)).toBe(encodeHash(chain(7)));
  });
});
