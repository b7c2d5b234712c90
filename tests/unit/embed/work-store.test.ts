import { describe, expect, test } from "vitest";
import { MAX_WORKS, newDocumentId, UNLISTED_SUMMARY, WorkStore } from "../../../src/embed/work-store";
import { decodeCopy, encodeCopy } from "../../../src/store/saved-copy";
import { blockedStore, MemoryStore } from "./memory-store";

const meta = (summary: string) => ({ summary, thumb: "M0 0L1 1" });

describe("WorkStore", () => {
  test("each document keeps its own copy; saving one leaves the others", () => {
    const works = new WorkStore(new MemoryStore(), "p:");
    expect(works.save("a", "hash-a", meta("chain, 7 knots"), 1000)).toMatchObject({ ok: true, dropped: [] });
    expect(works.save("b", "hash-b", meta("segment, 2 knots"), 2000).ok).toBe(true);
    expect(works.save("b", "hash-b2", meta("segment, 2 knots"), 3000).ok).toBe(true);
    expect(works.read("a")).toBe("hash-a");
    expect(works.read("b")).toBe("hash-b2");
    expect(works.list().map((e) => [e.id, e.updated, e.summary])).toEqual([["b", 3000, "segment, 2 knots"], ["a", 1000, "chain, 7 knots"]]);
    expect(works.latest()?.id).toBe("b");
    expect(works.latest("b")?.id).toBe("a");
  });

  test("revisions count the store's writes: each save is one more than any before", () => {
    const works = new WorkStore(new MemoryStore(), "p:");
    const revs = ["a", "b", "a", "c", "a"].map((id, i) => {
      const r = works.save(id, `h${i}`, meta("s"), 0);
      return r.ok ? r.head.rev : -1;
    });
    expect(revs).toEqual([1, 2, 3, 4, 5]);
    expect(works.list().map((e) => [e.id, e.seq])).toEqual([["a", 5], ["c", 4], ["b", 2]]);
  });

  test("order and trimming follow the revisions, not the clock: work saved under a clock years ahead goes first", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    const future = Date.UTC(2029, 0, 1);
    for (let i = 0; i < MAX_WORKS; i++) works.save(`future${i}`, `f${i}`, meta("s"), future + i);
    const r = works.save("today", "t", meta("s"), Date.UTC(2026, 0, 1));
    expect(r.ok && r.dropped.map((e) => e.id)).toEqual(["future0"]);
    const ids = works.list().map((e) => e.id);
    expect(ids[0]).toBe("today");
    expect(ids).toHaveLength(MAX_WORKS);
    expect(works.read("future0")).toBeNull();
    expect(works.latest()?.id).toBe("today");
  });

  test("keeps the newest MAX_WORKS documents, removes the copies of older ones and returns them", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    const dropped: string[] = [];
    for (let i = 0; i < MAX_WORKS + 3; i++) {
      const r = works.save(`d${i}`, `h${i}`, meta("s"), i);
      if (r.ok) dropped.push(...r.dropped.map((e) => e.id));
    }
    expect(dropped).toEqual(["d0", "d1", "d2"]);
    const ids = works.list().map((e) => e.id);
    expect(ids).toHaveLength(MAX_WORKS);
    expect(ids[0]).toBe(`d${MAX_WORKS + 2}`);
    expect(works.read("d0")).toBeNull();
    expect(works.read("d3")).toBe("h3");
    expect([...store.data.keys()].filter((k) => k.startsWith("p:doc:"))).toHaveLength(MAX_WORKS);
  });

  test("an index seeded with 1000 entries is trimmed to MAX_WORKS at the next save, and the save says how many went", () => {
    const store = new MemoryStore();
    const seeded = Array.from({ length: 1000 }, (_, i) => ({ id: `old${i}`, updated: i, summary: "s", thumb: "" }));
    store.setItem("p:docs", JSON.stringify(seeded));
    const r = new WorkStore(store, "p:").save("new", "h", meta("s"), 5);
    expect(r.ok && r.dropped).toHaveLength(1000 + 1 - MAX_WORKS);
    // Entries from before revisions (no revision) keep the order the index has them in, below the new one.
    expect(new WorkStore(store, "p:").list().map((e) => e.id).slice(0, 3)).toEqual(["new", "old0", "old1"]);
  });

  test("with a guard, a copy another tab saved since is not overwritten", () => {
    const store = new MemoryStore();
    const tab1 = new WorkStore(store, "p:");
    const tab2 = new WorkStore(store, "p:");
    const first = tab1.save("doc", "v1", meta("s"), 1, { by: "tab1", seen: null });
    expect(first.ok).toBe(true);
    const seen = first.ok ? first.head : null;
    // tab 2 opened the document at v1; tab 1 saves v2.
    const second = tab1.save("doc", "v2", meta("s"), 2, { by: "tab1", seen });
    expect(second.ok).toBe(true);
    const stale = tab2.save("doc", "tab2's edit", meta("s"), 3, { by: "tab2", seen });
    expect(stale).toEqual({ ok: false, stale: true, error: "changed in another tab" });
    expect(tab1.read("doc")).toBe("v2");
    // Having seen v2, tab 2 may write.
    expect(tab2.save("doc", "tab2 again", meta("s"), 4, { by: "tab2", seen: second.ok ? second.head : null }).ok).toBe(true);
    // A copy that is gone (trimmed, cleared) may be written again.
    store.removeItem("p:doc:doc");
    expect(tab1.save("doc", "back", meta("s"), 5, { by: "tab1", seen }).ok).toBe(true);
  });

  test("a copy from before revisions reads as revision 0 by nobody, and one that saw it may write", () => {
    const store = new MemoryStore();
    store.setItem("p:doc:old", "%7B%22version%22%3A1%7D");
    const works = new WorkStore(store, "p:");
    expect(works.readCopy("old")).toEqual({ rev: 0, by: "", at: 0, body: "%7B%22version%22%3A1%7D" });
    expect(works.save("old", "new", meta("s"), 1, { by: "me", seen: { rev: 0, by: "" } }).ok).toBe(true);
    expect(decodeCopy(store.getItem("p:doc:old"))).toMatchObject({ rev: 1, by: "me", body: "new" });
  });

  test("room for the copy but not the index: the copy is kept, and listed as an orphan", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:", (hash) => (hash === "orphan body" ? meta("chain, 3 knots") : null));
    works.save("a", "small", meta("segment, 2 knots"), 1);
    const realSet = store.setItem.bind(store);
    store.setItem = (k, v) => {
      if (k === "p:docs") throw Object.assign(new Error("full"), { name: "QuotaExceededError" });
      realSet(k, v);
    };
    const r = works.save("b", "orphan body", meta("chain, 3 knots"), 2);
    expect(r.ok).toBe(false);
    expect(works.read("b")).toBe("orphan body");
    expect(works.list().map((e) => [e.id, e.summary, e.seq])).toEqual([["b", "chain, 3 knots", 2], ["a", "segment, 2 knots", 1]]);
    // With room again, the next save lists it for good.
    store.setItem = realSet;
    works.save("c", "c", meta("s"), 3);
    expect((JSON.parse(store.getItem("p:docs")!) as { id: string }[]).map((e) => e.id)).toEqual(["c", "b", "a"]);
    // An orphan no describe function can read is still listed.
    store.setItem("p:doc:z", encodeCopy({ rev: 9, by: "", at: 4, body: "?" }));
    expect(works.list()[0]).toMatchObject({ id: "z", summary: UNLISTED_SUMMARY, updated: 4 });
  });

  test("prefixes keep namespaces apart", () => {
    const store = new MemoryStore();
    const page = new WorkStore(store, "p:");
    const frames = new WorkStore(store, "p:embed:");
    page.save("a", "page work", meta("s"), 1);
    frames.save("f", "frame work", meta("s"), 1);
    expect(frames.list().map((e) => e.id)).toEqual(["f"]);
    expect(page.list().map((e) => e.id)).toEqual(["a"]);
    expect(frames.read("a")).toBeNull();
  });

  test("a full store reports the failure and keeps what was saved", () => {
    const store = new MemoryStore(300);
    const works = new WorkStore(store, "p:");
    expect(works.save("a", "small", meta("s"), 1).ok).toBe(true);
    const result = works.save("b", "x".repeat(500), meta("s"), 2);
    expect(result.ok).toBe(false);
    expect(result.ok === false && result.error).toMatch(/QuotaExceededError/);
    expect(works.read("a")).toBe("small");
    expect(works.list().map((e) => e.id)).toEqual(["a"]);
  });

  test("blocked or missing storage reads as empty and saves report why", () => {
    for (const store of [blockedStore, null]) {
      const works = new WorkStore(store, "p:");
      expect(works.list()).toEqual([]);
      expect(works.read("a")).toBeNull();
      expect(works.save("a", "h", meta("s"), 1).ok).toBe(false);
    }
  });

  test("a corrupt index reads as empty, bad entries are skipped", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    store.setItem("p:docs", "{not json");
    expect(works.list()).toEqual([]);
    store.setItem("p:docs", JSON.stringify([{ id: "a", updated: 1, summary: "s", thumb: "" }, { id: 3 }, null, { id: "a", updated: 2, summary: "dup", thumb: "" }]));
    expect(works.list().map((e) => e.summary)).toEqual(["s"]);
  });

  test("document ids are distinct and URL-safe", () => {
    const ids = new Set(Array.from({ length: 200 }, () => newDocumentId()));
    expect(ids.size).toBe(200);
    for (const id of ids) expect(id).toMatch(/^[0-9a-z]+-[0-9a-z]{6}$/);
  });
});
