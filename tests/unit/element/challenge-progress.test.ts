import { describe, expect, test } from "vitest";
import { ChallengeProgress, readMarks, type ChallengeMarks } from "../../../src/element/challenge-progress";

describe("ChallengeProgress", () => {
  test("saved marks are read strictly: only { id: { own: boolean } } survives", () => {
    expect(readMarks({ loop: { own: true }, cusp: { own: false }, bad: { own: "yes" }, worse: null, x: 3 })).toEqual({ loop: { own: true }, cusp: { own: false } });
    for (const raw of [null, undefined, "loop", 7, []]) expect(readMarks(raw)).toEqual({});
  });

  test("restored marks wait for the section, which then shows them and takes over what is saved", () => {
    let saves = 0;
    const p = new ChallengeProgress(() => saves++);
    p.restore({ target: { own: true } });
    expect(p.started("target")).toBe(true);
    expect(p.marks()).toEqual({ target: { own: true } });
    const applied: ChallengeMarks[] = [];
    let live: ChallengeMarks = { loop: { own: false } };
    p.attach({ read: () => live, apply: (m) => applied.push(m), rebase: () => (live = { loop: { own: false } }) });
    expect(applied).toEqual([{ target: { own: true } }]);
    expect(p.marks()).toEqual({ loop: { own: false } });
    p.restore({ cusp: { own: true } });
    expect(applied).toHaveLength(2);
    p.changed();
    expect(saves).toBe(1);
  });

  test("a rebase before the section exists keeps the started challenges, none counting", () => {
    const p = new ChallengeProgress(() => {});
    p.restore({ target: { own: true }, loop: { own: false } });
    p.rebase();
    expect(p.marks()).toEqual({ target: { own: false }, loop: { own: false } });
  });
});
