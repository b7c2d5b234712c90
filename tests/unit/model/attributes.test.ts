import { describe, expect, test } from "vitest";
import {
  parseBasisAttr,
  parseBooleanAttr,
  parseControlsAttr,
  parseCubicAttr,
  parseSepticAttr,
  parseHandlesAttr,
  parseKnotsAttr,
  parseLockedAttr,
  parseModeAttr,
  parseReadonlyAttr,
  parseRememberAttr,
  parseStateAttr,
  parseThemeAttr,
  parseViewAttr,
} from "../../../src/model/attributes";
import type { Result } from "../../../src/model/result";

function fails(r: Result<unknown>, message: string): void {
  expect(r).toEqual({ ok: false, error: expect.stringContaining(message) });
}

describe("handles attribute", () => {
  test("six x,y pairs", () => {
    expect(parseHandlesAttr("0,0 1,0.5 0.5,2 4,1 5,0 3.5,-1")).toEqual({
      ok: true,
      value: [[0, 0], [1, 0.5], [0.5, 2], [4, 1], [5, 0], [3.5, -1]],
    });
    expect(parseHandlesAttr("  0, 0\n1 ,2  3,4 5,6 7,8 9,\u221210 ").ok).toBe(true);
  });
  test.each([
    ["", 'handles: expected six "x,y" pairs (q0..q5), got 0'],
    ["0,0 1,1 2,2 3,3 4,4", "got 5"],
    ["0,0 1,1 2,2 3,3 4,4 5,5 6,6", "got 7"],
    ["0,0 1,1 2;2 3,3 4,4 5,5", 'handles: q2 should be "x,y", got "2;2"'],
    ["0,0 1,1 2,2,2 3,3 4,4 5,5", 'q2 should be "x,y"'],
    ["0,0 1,1 2,2 3,abc 4,4 5,5", 'handles: q3 y: "abc" is not a number'],
    ["0,0 1,1 2,2 3,3 4,4 5,", "handles: q5 y: enter a number"],
    ["0,0 1,1 2,2 3,3 4,4 5,1e99", "handles: q5 y: 1e99 is too large"],
  ])("%j → %s", (value, message) => fails(parseHandlesAttr(value), message));
});

describe("knots attribute", () => {
  const good = '[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]},{"t":0.5,"p":[1,1],"v":[0,1],"a":[0,0]},{"t":2,"p":[2,0],"v":[1,0],"a":[0,1]}]';
  test("a JSON chain", () => {
    const r = parseKnotsAttr(good);
    expect(r.ok && r.value.map((k) => k.t)).toEqual([0, 0.5, 2]);
  });
  test.each([
    ["[", "knots: not valid JSON"],
    ["{}", "knots: expected an array of knots"],
    ['[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]}]', "knots: needs at least 2 knots, got 1"],
    ['[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]},{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]}]', "knots[1].t: must be greater than knots[0].t (0), got 0"],
    ['[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]},{"t":1,"p":[0],"v":[1,0],"a":[0,0]}]', "knots[1].p: expected [x, y]"],
    ['[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]},{"p":[0,0],"v":[1,0],"a":[0,0]}]', "knots[1].t: expected a finite number, got nothing"],
  ])("%s → %s", (value, message) => fails(parseKnotsAttr(value), message));
});

describe("enumerated attributes", () => {
  test("mode", () => {
    expect(parseModeAttr("segment")).toEqual({ ok: true, value: "segment" });
    expect(parseModeAttr(" piecewise ")).toEqual({ ok: true, value: "piecewise" });
    fails(parseModeAttr("Segment"), 'mode: expected "segment", "piecewise", got "Segment"');
  });
  test("controls", () => {
    for (const v of ["full", "minimal", "none"]) expect(parseControlsAttr(v)).toEqual({ ok: true, value: v });
    fails(parseControlsAttr(""), 'controls: expected "full", "minimal", "none", got ""');
  });
  test("theme", () => {
    for (const v of ["light", "dark", "auto"]) expect(parseThemeAttr(v)).toEqual({ ok: true, value: v });
    fails(parseThemeAttr("blue"), 'theme: expected "light", "dark", "auto", got "blue"');
  });
  test("remember", () => {
    expect(parseRememberAttr(" off ")).toEqual({ ok: true, value: "off" });
    expect(parseRememberAttr("on")).toEqual({ ok: true, value: "on" });
    fails(parseRememberAttr("no"), 'remember: expected "on", "off", got "no"');
  });
});

describe("basis attribute", () => {
  test.each([
    ["all", [true, true, true, true, true, true]],
    ["none", [false, false, false, false, false, false]],
    ["0 1 5", [true, true, false, false, false, true]],
    ["2,3", [false, false, true, true, false, false]],
    [" H0, h4 4 ", [true, false, false, false, true, false]],
  ])("%j", (value, expected) => expect(parseBasisAttr(value)).toEqual({ ok: true, value: expected }));
  test.each([[""], ["6"], ["0 1 x"], ["-1"], ["01"], ["All"]])("%j is rejected", (value) =>
    fails(parseBasisAttr(value), 'basis: expected "all", "none" or indices 0–5'),
  );
});

describe("boolean attributes", () => {
  test.each([["", true], ["true", true], ["false", false], ["cubic", true]])("cubic=%j", (v, b) =>
    expect(parseCubicAttr(v)).toEqual({ ok: true, value: b }),
  );
  test("readonly and errors", () => {
    expect(parseReadonlyAttr("")).toEqual({ ok: true, value: true });
    expect(parseReadonlyAttr("false")).toEqual({ ok: true, value: false });
    fails(parseReadonlyAttr("no"), 'readonly: expected no value, "true" or "false", got "no"');
    fails(parseCubicAttr("1"), 'cubic: expected no value, "true" or "false", got "1"');
    expect(parseSepticAttr("")).toEqual({ ok: true, value: true });
    expect(parseSepticAttr("septic")).toEqual({ ok: true, value: true });
    fails(parseSepticAttr("yes"), 'septic: expected no value, "true" or "false", got "yes"');
    fails(parseBooleanAttr("x", "TRUE"), "x: expected");
  });
});

describe("locked attribute", () => {
  test("labels to handle keys", () => {
    const r = parseLockedAttr("q0 q4, p2\tv3 a10");
    expect(r.ok && [...r.value].sort()).toEqual(["a10", "p0", "p2", "v1", "v3"]);
    expect(parseLockedAttr("")).toEqual({ ok: true, value: new Set() });
    expect(parseLockedAttr("q3 p1").ok && parseLockedAttr("q3 p1")).toEqual({ ok: true, value: new Set(["p1"]) });
  });
  test.each(["q6", "knot1", "p", "x0", "p-1"])("%j is rejected", (v) =>
    fails(parseLockedAttr(`q0 ${v}`), `locked: expected handle labels q0..q5 or pN, vN, aN (e.g. "q0 v1"), got "${v}"`),
  );
});

describe("view attribute", () => {
  test("four numbers", () => {
    expect(parseViewAttr("-1 5 -2 3")).toEqual({ ok: true, value: { xmin: -1, xmax: 5, ymin: -2, ymax: 3 } });
    expect(parseViewAttr(" -1, 5, \u22122, 3 ")).toEqual({ ok: true, value: { xmin: -1, xmax: 5, ymin: -2, ymax: 3 } });
  });
  test.each([
    ["0 1 0", 'view: expected four numbers "xmin xmax ymin ymax"'],
    ["0 1 0 1 2", "view: expected four numbers"],
    ["0 a 0 1", 'view: xmax: "a" is not a number'],
    ["0 1 0 Infinity", 'view: ymax: "Infinity" is not a number'],
    ["1 0 0 1", "view: xmax (0) must be greater than xmin (1)"],
    ["0 1 1 1", "view: ymax (1) must be greater than ymin (1)"],
  ])("%j → %s", (v, message) => fails(parseViewAttr(v), message));
});

describe("state attribute", () => {
  test.each([
    ["{}", "state: version: missing (expected 1)"],
    ['{"version":2}', "state: version: unsupported version 2"],
    ["{", "state"],
  ])("%j → a message naming the state attribute: %s", (v, message) => {
    fails(parseStateAttr(v), message);
    const r = parseStateAttr(v);
    expect(!r.ok && r.error.startsWith("state")).toBe(true);
  });
});
