import { describe, expect, test } from "vitest";
import { CurrentWork, SAVE_FAILED_MESSAGE } from "../../../src/embed/current-work";
import { WorkStore } from "../../../src/embed/work-store";
import { defaultState } from "../../../src/model/defaults";
import { encodeHash } from "../../../src/model/hash";
import { MemoryStore } from "./memory-store";

/** A stand-in for the page's notice element that counts how often its text is written. */
function fakeNotice(): { el: HTMLElement; writes: () => number } {
  let text = "", writes = 0;
  const el = { hidden: true, get textContent() { return text; }, set textContent(v: string) { text = v; writes++; } };
  return { el: el as unknown as HTMLElement, writes: () => writes };
}

const moved = (x: number) => {
  const s = defaultState();
  return { ...s, knots: [{ ...s.knots[0], p: [x, 0] as [number, number] }, s.knots[1]] };
};

describe("CurrentWork", () => {
  test("saves only edits: what was opened is not written, a changed state is", () => {
    const store = new MemoryStore();
    const works = new WorkStore(store, "p:");
    const switched: string[] = [];
    const cw = new CurrentWork(works, "", fakeNotice().el, (id) => switched.push(id));
    const opened = defaultState();
    cw.switchTo("doc1", encodeHash(opened));
    expect(switched).toEqual(["doc1"]);
    cw.save(opened, encodeHash(opened));
    expect(works.list()).toEqual([]);
    const edited = moved(1);
    cw.save(edited, encodeHash(edited));
    expect(works.read("doc1")).toBe(encodeHash(edited));
    expect(works.list()[0].summary).toBe("segment, 2 knots");
  });

  test("a failing store shows the message once, and hides it when a save works again", () => {
    const store = new MemoryStore();
    let full = true;
    const flaky = { ...store, getItem: (k: string) => store.getItem(k), removeItem: (k: string) => store.removeItem(k),
      setItem: (k: string, v: string) => { if (full) throw new Error("QuotaExceededError"); store.setItem(k, v); } };
    const notice = fakeNotice();
    const cw = new CurrentWork(new WorkStore(flaky, "p:"), "doc1", notice.el);
    for (let x = 1; x <= 3; x++) cw.save(moved(x), encodeHash(moved(x)));
    expect(notice.el.hidden).toBe(false);
    expect(notice.el.textContent).toBe(SAVE_FAILED_MESSAGE);
    expect(notice.writes()).toBe(1);
    full = false;
    cw.save(moved(4), encodeHash(moved(4)));
    expect(notice.el.hidden).toBe(true);
    expect(store.getItem("p:doc:doc1")).toBe(encodeHash(moved(4)));
  });
});
