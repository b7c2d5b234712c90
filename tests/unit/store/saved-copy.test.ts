import { describe, expect, test } from "vitest";
import { decodeCopy, encodeCopy, headOf, nextRevision, overwrites, PAGE_LOAD, sameHead } from "../../../src/store/saved-copy";
import { digest } from "../../../src/store/digest";

describe("saved copies", () => {
  test("encode and decode round-trip, extra fields included", () => {
    const copy = { rev: 7, by: "load-1", at: 1234, body: "%7B%7D", fp: "abc", marks: { loop: { own: true } } };
    expect(decodeCopy(encodeCopy(copy))).toEqual(copy);
  });

  test("a copy from before revisions (plain hash text) is revision 0 by nobody", () => {
    expect(decodeCopy("%7B%22version%22%3A1%7D")).toEqual({ rev: 0, by: "", at: 0, body: "%7B%22version%22%3A1%7D" });
    expect(decodeCopy('{"version":1}')).toMatchObject({ rev: 0, body: '{"version":1}' });
    expect(decodeCopy(null)).toBeNull();
  });

  test("a damaged tagged copy reads as nothing", () => {
    for (const raw of ['{"qh":2', '{"qh":2,"rev":-1,"by":"","body":""}', '{"qh":2,"rev":1.5,"by":"","body":""}', '{"qh":2,"rev":1,"by":3,"body":""}', '{"qh":3,"rev":1,"by":"","body":""}']) {
      expect(decodeCopy(raw), raw).toBeNull();
    }
  });

  test("the stale rule: a stored copy that is not the write this tab last saw is not overwritten", () => {
    const a = { rev: 3, by: "tab-a" };
    expect(overwrites(null, null)).toBe(false);
    expect(overwrites(null, a)).toBe(false); // removed meanwhile: may be written again
    expect(overwrites(a, { rev: 3, by: "tab-a" })).toBe(false);
    expect(overwrites(a, null)).toBe(true); // stored after this tab looked
    expect(overwrites(a, { rev: 2, by: "tab-a" })).toBe(true);
    expect(overwrites(a, { rev: 3, by: "tab-b" })).toBe(true); // same number, another writer (a race)
    expect(sameHead(null, null)).toBe(true);
    expect(headOf({ rev: 1, by: "x", at: 5, body: "b" })).toEqual({ rev: 1, by: "x" });
  });

  test("the next revision is above the stored one and the floor", () => {
    expect(nextRevision(null)).toBe(1);
    expect(nextRevision({ rev: 4, by: "" })).toBe(5);
    expect(nextRevision({ rev: 4, by: "" }, 9)).toBe(10);
  });

  test("a page load id, and a stable 16-digit digest", () => {
    expect(PAGE_LOAD).toMatch(/^[0-9a-z]+\.[0-9a-z]+$/);
    expect(digest("")).toMatch(/^[0-9a-f]{16}$/);
    expect(digest("abc")).toBe(digest("abc"));
    expect(digest("abc")).not.toBe(digest("abd"));
  });
});
