import { describe, expect, test } from "vitest";
import { MAX_WORKS, newDocumentId, WorkStore } from "../../../src/embed/work-store";
import { blockedStore, MemoryStore } from "./memory-store";

const meta = (summary: string) => ({ summary, thumb: "M0 0L1 1" });

describe("WorkStore", () => {
  test("each document keeps its own copy; saving one leaves the others", () => {
    const works = new WorkStore(new MemoryStore(), "p:");
    expect(works.save("a", "hash-a", meta("chain, 7 knots"), 1000)).toEqual({ ok: true });
    expect(works.save("b", "hash-b", meta("segment, 2 knots"), 2000)).toEqual({ ok: true });
    expect(works.save("b", "hash-b2", meta("segment, 2 knots"), 3000)).toEqual({ ok: true });
    expect(works.read("a")).toBe("hash-a");
    expect(works.read("b")).toBe("hash-b2");
    expect(works.list().map((e) => [e.id, e.updated, e.summary])).toEqual([["b", 3000, "segment, 2 knots"], ["a", 1000, "chain, 7 knots"]]);
    expect(works.latest()?.id).toBe("b");
    expect(works.latest("b")?.id).toBe("a");
  });

  test("keeps the newest MAX_WORKS documents and removes the copies of older ones", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    for (let i = 0; i < MAX_WORKS + 3; i++) works.save(`d${i}`, `h${i}`, meta("s"), i);
    const ids = works.list().map((e) => e.id);
    expect(ids).toHaveLength(MAX_WORKS);
    expect(ids[0]).toBe(`d${MAX_WORKS + 2}`);
    expect(ids).not.toContain("d0");
    expect(works.read("d0")).toBeNull();
    expect(works.read("d3")).toBe("h3");
    expect([...store.data.keys()].filter((k) => k.startsWith("p:doc:"))).toHaveLength(MAX_WORKS);
  });

  test("prefixes keep namespaces apart", () => {
    const store = new MemoryStore();
    const page = new WorkStore(store, "p:");
    const frames = new WorkStore(store, "p:embed:");
    page.save("a", "page work", meta("s"), 1);
    expect(frames.list()).toEqual([]);
    expect(frames.read("a")).toBeNull();
  });

  test("a full store reports the failure and keeps what was saved", () => {
    const store = new MemoryStore(200);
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
