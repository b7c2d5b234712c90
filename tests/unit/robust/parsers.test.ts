/**
 * "Robust against anything a link, a page or a hand can send": every way in has one parser per
 * format (URL hash → decodeHash, element attributes → parse*Attr, setState → parseState, typed
 * numbers → parseNumberInput). Fed random and mutated input, each one either returns ok with a
 * valid, finite value or an error message that names what was wrong — never an exception, and
 * never slowly (no super-linear regular expressions on page-controlled text).
 *
 * tests/unit/model/parse-state.test.ts already covers parseState on arbitrary values, poisoned
 * states, shuffled knots, versions, deep nesting, huge arrays and truncated hash JSON; this file
 * covers the other formats and a few parseState inputs that one does not (fickle getters, JSON
 * overflow to Infinity, tiny knot spacing).
 */
import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test } from "vitest";
import {
  parseBasisAttr,
  parseBooleanAttr,
  parseControlsAttr,
  parseCubicAttr,
  parseHandlesAttr,
  parseKnotsAttr,
  parseLockedAttr,
  parseModeAttr,
  parseReadonlyAttr,
  parseThemeAttr,
  parseViewAttr,
  MAX_SHORT_ATTRIBUTE,
} from "../../../src/model/attributes";
import { defaultState } from "../../../src/model/defaults";
import { decodeHash, encodeHash } from "../../../src/model/hash";
import { MAX_COORD, MAX_KNOTS } from "../../../src/model/limits";
import { MAX_NUMBER_TEXT, parseNumberInput } from "../../../src/model/number-input";
import { parseState, parseView } from "../../../src/model/parse-state";
import type { Result } from "../../../src/model/result";
import { expectValidState, stateArb } from "../model/helpers";

// ——— shared checks ———

/** Every number reachable from `value` (arrays, plain objects, Sets, Maps) is finite and not −0. */
function expectFiniteDeep(value: unknown, path = "value", seen = new Set<unknown>()): void {
  if (typeof value === "number") {
    expect(Number.isFinite(value), `${path} = ${value} is not finite`).toBe(true);
    expect(Object.is(value, -0), `${path} is -0`).toBe(false);
    return;
  }
  if (typeof value !== "object" || value === null || seen.has(value)) return;
  seen.add(value);
  if (value instanceof Set || value instanceof Map) {
    [...value.entries()].forEach(([k, v], i) => {
      expectFiniteDeep(k, `${path}.key${i}`, seen);
      expectFiniteDeep(v, `${path}.entry${i}`, seen);
    });
    return;
  }
  for (const [k, v] of Object.entries(value)) expectFiniteDeep(v, `${path}.${k}`, seen);
}

/**
 * Calls `parse` and checks the Result's shape: no exception escapes; an error is a non-empty
 * string that begins with `name` (a RegExp or a literal prefix); a value is finite all through.
 * Returns the result for further checks.
 */
function checked<T>(parse: () => Result<T>, name: RegExp | string, input: unknown): Result<T> {
  let r: Result<T>;
  try {
    r = parse();
  } catch (e) {
    throw new Error(`parser threw on ${preview(input)}: ${String(e)}`);
  }
  expect(typeof r.ok).toBe("boolean");
  if (r.ok) {
    expectFiniteDeep(r.value);
  } else {
    expect(typeof r.error).toBe("string");
    expect(r.error.length).toBeGreaterThan(0);
    if (typeof name === "string") expect(r.error.startsWith(name), `error ${JSON.stringify(r.error)} should name ${name}`).toBe(true);
    else expect(r.error).toMatch(name);
    // A message shows the user a short excerpt, not the whole input.
    expect(r.error.length).toBeLessThan(400);
  }
  return r;
}

function preview(v: unknown): string {
  let s: string;
  try {
    s = typeof v === "string" ? JSON.stringify(v) : String(v);
  } catch {
    s = "(unprintable)";
  }
  return s.length > 120 ? `${s.slice(0, 120)}…` : s;
}


// ——— generators ———

/** Text mutations: delete, insert, replace a character, truncate, duplicate a slice, swap halves. */
const edit = fc.oneof(
  fc.record({ op: fc.constant("delete" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("insert" as const), at: fc.nat(), ch: fc.string({ minLength: 1, maxLength: 3, unit: "binary" }) }),
  fc.record({ op: fc.constant("replace" as const), at: fc.nat(), ch: fc.constantFrom(",", " ", "-", ".", "e", "E", "x", "[", "]", "{", "}", '"', ":", "%", "#", "0", "9", "\u2212", "\0", "\n", "NaN", "Infinity", "1e308", "-0") }),
  fc.record({ op: fc.constant("truncate" as const), at: fc.nat() }),
  fc.record({ op: fc.constant("dup" as const), at: fc.nat(), len: fc.nat({ max: 20 }) }),
  fc.record({ op: fc.constant("swap" as const), at: fc.nat() }),
);

type Edit = { op: string; at: number; ch?: string; len?: number };

function applyEdits(text: string, edits: readonly Edit[]): string {
  let s = text;
  for (const e of edits) {
    const at = s.length === 0 ? 0 : e.at % (s.length + 1);
    switch (e.op) {
      case "delete": s = s.slice(0, at) + s.slice(at + 1); break;
      case "insert": s = s.slice(0, at) + e.ch + s.slice(at); break;
      case "replace": s = s.slice(0, at) + e.ch + s.slice(at + 1); break;
      case "truncate": s = s.slice(0, at); break;
      case "dup": s = s.slice(0, at) + s.slice(at, at + (e.len ?? 1)) + s.slice(at); break;
      case "swap": s = s.slice(at) + s.slice(0, at); break;
    }
  }
  return s;
}

const edits = fc.array(edit, { minLength: 1, maxLength: 6 });

/** Number-ish tokens a page or a hand might type, valid and not. */
const numberToken = fc.oneof(
  fc.double().map(String), // includes NaN, Infinity, -0, 1e308, 5e-324
  fc.integer().map(String),
  fc.constantFrom("NaN", "Infinity", "-Infinity", "+Infinity", "1e308", "-1e308", "1e309", "1e400", "-0", "+0", "0x10", "0b1", "0o7",
    "1_000", "1,5", "1.2.3", "..5", "5.", ".5", "e5", "1e", "1e+", "\u22123", "3e\u22122", "١٢", "１", "", " ", "-", "+", "1e-400", "9".repeat(400)),
);

/** Strings drawn from the characters the attribute grammars use, to reach deep into them. */
const grammarString = fc
  .array(fc.oneof(numberToken, fc.constantFrom(",", " ", "  ", "\t", "\n", ",,", " , ", "q0", "p1", "v12", "a999999", "q6", "H0", "h5", "6", "all", "none", "true", "false", "segment", "piecewise", "full", "minimal", "dark", "light", "auto")), { maxLength: 30 })
  .map((parts) => parts.join(""));

const anyString = fc.oneof(fc.string({ unit: "binary", maxLength: 200 }), fc.string({ unit: "grapheme", maxLength: 50 }), grammarString);

// ——— parseNumberInput ———

describe("parseNumberInput (the data inputs, and every number in an attribute)", () => {
  const check = (text: string, bound?: number): Result<number> => {
    const r = checked(() => parseNumberInput(text, "v0 x", bound), "v0 x: ", text);
    if (r.ok) expect(Math.abs(r.value)).toBeLessThanOrEqual(bound ?? MAX_COORD);
    return r;
  };

  test("arbitrary and number-like text: a finite number within the bound, or a message naming the field", () => {
    fc.assert(fc.property(anyString, (s) => void check(s)), runs(1000));
    fc.assert(fc.property(numberToken, fc.constantFrom(1, 1e3, MAX_COORD, Number.MAX_VALUE, Infinity), (s, bound) => void check(s, bound)), runs(1000));
  });

  test("an accepted number is the one the text spells (no silent rounding to something else)", () => {
    fc.assert(
      fc.property(fc.double({ min: -MAX_COORD, max: MAX_COORD, noNaN: true }), (x) => {
        const r = check(String(x));
        expect(r.ok).toBe(true);
        if (r.ok) expect(r.value).toBe(x === 0 ? 0 : x);
      }),
      runs(500),
    );
  });

  test.each([
    ["NaN"], ["Infinity"], ["-Infinity"], ["1e308"], ["1e309"], ["-1e400"], ["0x10"], ["1_000"], ["1,5"], [""], ["   "], ["--1"], ["1e"], ["9".repeat(400)],
  ])("rejects %j with a message naming the field", (text) => {
    expect(check(text).ok).toBe(false);
  });

  test("-0 and 1e-400 (underflow) become 0", () => {
    const a = check("-0"), b = check("-1e-400");
    expect(a.ok && Object.is(a.value, 0)).toBe(true);
    expect(b.ok && Object.is(b.value, 0)).toBe(true);
  });

  test("long text is refused by its length before any pattern runs (no regex blow-up)", () => {
    // A page or a paste can send any length; past MAX_NUMBER_TEXT the answer is a "too long"
    // message, so no input can make a pattern backtrack over thousands of characters.
    const n = 20_000;
    for (const text of ["1".repeat(n) + "x", "1".repeat(n) + ".", `1.${"1".repeat(n)}x`, `1e${"1".repeat(n)}x`, " ".repeat(n) + "x1" + " ".repeat(n)]) {
      const r = parseNumberInput(text, "v0 x");
      expect(r.ok).toBe(false);
      expect(!r.ok && r.error, preview(text.slice(0, 12))).toMatch(/^v0 x: .*(too long|is not a number)/);
    }
    expect(parseNumberInput(`${"1".repeat(MAX_NUMBER_TEXT + 1)}`, "v0 x")).toMatchObject({ ok: false });
    expect(parseNumberInput(`0.${"5".repeat(MAX_NUMBER_TEXT - 2)}`, "v0 x")).toMatchObject({ ok: true });
  });
});

// ——— the element's attributes ———

const goodHandles = "0,0 1,5 3,-3 4,0 5,5 1,3";
const goodKnots = JSON.stringify([
  { t: 0, p: [0, 0], v: [2, 3], a: [0, -4] },
  { t: 1, p: [3, 2], v: [2, -1], a: [-2, -3] },
  { t: 2, p: [6, 0], v: [2, 2], a: [4, 0] },
]);

describe("attribute parsers never throw and name the attribute", () => {
  const parsers: [string, (v: string) => Result<unknown>, (value: any) => void][] = [
    ["handles", parseHandlesAttr, (q: [number, number][]) => {
      expect(q).toHaveLength(6);
      for (const p of q) {
        expect(p).toHaveLength(2);
        for (const x of p) expect(Math.abs(x)).toBeLessThanOrEqual(MAX_COORD);
      }
    }],
    ["knots", parseKnotsAttr, (ks: { t: number; p: number[]; v: number[]; a: number[] }[]) => {
      expect(ks.length).toBeGreaterThanOrEqual(2);
      expect(ks.length).toBeLessThanOrEqual(MAX_KNOTS);
      ks.forEach((k, i) => {
        for (const x of [k.t, ...k.p, ...k.v, ...k.a]) expect(Math.abs(x)).toBeLessThanOrEqual(MAX_COORD);
        if (i > 0) expect(k.t).toBeGreaterThan(ks[i - 1].t);
      });
    }],
    ["mode", parseModeAttr, (m: string) => expect(["segment", "piecewise"]).toContain(m)],
    ["basis", parseBasisAttr, (b: boolean[]) => {
      expect(b).toHaveLength(6);
      for (const x of b) expect(typeof x).toBe("boolean");
    }],
    ["cubic", parseCubicAttr, (b: boolean) => expect(typeof b).toBe("boolean")],
    ["readonly", parseReadonlyAttr, (b: boolean) => expect(typeof b).toBe("boolean")],
    ["locked", parseLockedAttr, (set: Set<string>) => {
      expect(set).toBeInstanceOf(Set);
      for (const k of set) expect(k).toMatch(/^[pva](0|[1-9]\d*)$/);
    }],
    ["controls", parseControlsAttr, (c: string) => expect(["full", "minimal", "none"]).toContain(c)],
    ["view", parseViewAttr, (v: { xmin: number; xmax: number; ymin: number; ymax: number }) => {
      expect(v.xmin).toBeLessThan(v.xmax);
      expect(v.ymin).toBeLessThan(v.ymax);
      for (const x of Object.values(v)) expect(Math.abs(x)).toBeLessThanOrEqual(MAX_COORD);
    }],
    ["theme", parseThemeAttr, (t: string) => expect(["light", "dark", "auto"]).toContain(t)],
  ];
  /** The knots attribute names the knot field ("knots[1].t: …"); the others "name: …". */
  const errorName = (name: string): RegExp => new RegExp(`^${name}(\\[\\d+\\](\\.\\w+)?(\\[\\d\\])?)?: .`);
  const valid: Record<string, string> = {
    handles: goodHandles,
    knots: goodKnots,
    mode: "piecewise",
    basis: "H0 1, 5",
    cubic: "",
    readonly: "true",
    locked: "q0 q3 v2",
    controls: "minimal",
    view: "-1 6 -4 6",
    theme: "dark",
  };

  test.each(parsers)("%s: arbitrary text", (name, parse, valueOk) => {
    fc.assert(
      fc.property(anyString, (s) => {
        const r = checked(() => parse(s), errorName(name), s);
        if (r.ok) valueOk(r.value);
      }),
      runs(400),
    );
  });

  test.each(parsers)("%s: a valid value, mutated", (name, parse, valueOk) => {
    const ok = parse(valid[name]);
    expect(ok.ok, `the valid ${name} value parses`).toBe(true);
    if (ok.ok) valueOk(ok.value);
    fc.assert(
      fc.property(edits, (es) => {
        const s = applyEdits(valid[name], es);
        const r = checked(() => parse(s), errorName(name), s);
        if (r.ok) valueOk(r.value);
      }),
      runs(400),
    );
  });

  test.each(parsers)("%s: huge and deeply nested text, quickly", (name, parse) => {
    const big: string[] = [
      "[".repeat(10_000) + "]".repeat(10_000),
      "[".repeat(100_000),
      JSON.stringify(new Array(100_000).fill(0)),
      `${valid[name]} `.repeat(2_000),
      "q0 ".repeat(50_000),
      "1,".repeat(50_000),
      " ".repeat(100_000),
    ];
    for (const s of big) {
      checked(() => parse(s), errorName(name), s);
    }
  });

  test("a boolean attribute with any name: value or named error", () => {
    fc.assert(
      fc.property(fc.constantFrom("cubic", "readonly", "x"), anyString, (name, s) => {
        checked(() => parseBooleanAttr(name, s), `${name}: `, s);
      }),
      runs(300),
    );
  });
});

describe("handles attribute: wrong numbers", () => {
  test.each([
    ["0,0 1,5 3,-3 4,0 5,5 1,NaN", "handles: q5 y"],
    ["0,0 1,5 3,-3 4,0 5,5 Infinity,3", "handles: q5 x"],
    ["0,0 1,5 3,-3 4,0 5,1e308 1,3", "handles: q4 y"],
    ["0,0 1,5 3,-3 4,0 5,5 1,3 ".repeat(3), "handles: expected six"],
  ])("%j → %s", (value, message) => {
    const r = parseHandlesAttr(value);
    expect(!r.ok && r.error).toContain(message);
  });

  test("-0 coordinates become 0", () => {
    const r = parseHandlesAttr("-0,-0 1,5 3,-3 4,0 5,5 1,3");
    expect(r.ok && Object.is(r.value[0][0], 0) && Object.is(r.value[0][1], 0)).toBe(true);
  });

  test("long whitespace or digit runs are refused by their length, naming the attribute", () => {
    const n = 20_000;
    for (const text of [`1${" ".repeat(n)}2`, `1${" ".repeat(n)}`, `${"1".repeat(n)}x,1 1,1 1,1 1,1 1,1 1,1`, `0,0 1,5 3,-3 4,0 5,5 1,${"3".repeat(n)}.x`]) {
      const r = parseHandlesAttr(text);
      expect(!r.ok && r.error).toMatch(/^handles: too long/);
    }
    // Spaces around commas within the limit are still fine.
    expect(parseHandlesAttr(`0 ,  0 1,5 3,-3 4,0 5,5 1,${" ".repeat(MAX_SHORT_ATTRIBUTE - 40)}3`).ok).toBe(true);
  });
});

describe("view attribute: wrong numbers", () => {
  test.each([
    ["0 NaN 0 1", "view: xmax"],
    ["-Infinity 1 0 1", "view: xmin"],
    ["0 1 0 1e308", "view: ymax"],
    ["1 1 0 1", "view: xmax (1) must be greater than xmin (1)"],
    ["0 1 -0 -0", "view: ymax (0) must be greater than ymin (0)"],
    ["0 1 0", "view: expected four numbers"],
  ])("%j → %s", (value, message) => {
    const r = parseViewAttr(value);
    expect(!r.ok && r.error).toContain(message);
  });

  test("a long value is refused by its length", () => {
    const r = parseViewAttr(`${"1".repeat(20_000)}x 1 2 3`);
    expect(!r.ok && r.error).toMatch(/^view: too long/);
  });
});

describe("knots attribute: wrong data", () => {
  const knot = (t: unknown, p: unknown = [0, 0]) => ({ t, p, v: [1, 0], a: [0, 0] });
  const cases: [string, string, string][] = [
    ["unsorted t", JSON.stringify([knot(0), knot(2), knot(1)]), "knots[2].t: must be greater than knots[1].t (2), got 1"],
    ["duplicate t", JSON.stringify([knot(0), knot(1), knot(1)]), "knots[2].t: must be greater than knots[1].t (1), got 1"],
    ["t as a string", JSON.stringify([knot(0), knot("1")]), 'knots[1].t: expected a finite number, got "1"'],
    ["1e308 coordinate", JSON.stringify([knot(0), knot(1, [1e308, 0])]), "knots[1].p[0]: too large"],
    ["1e400 overflows to Infinity", '[{"t":0,"p":[0,0],"v":[1,0],"a":[0,0]},{"t":1,"p":[1e400,0],"v":[1,0],"a":[0,0]}]', "knots[1].p[0]: expected a finite number, got Infinity"],
    ["NaN is not JSON", '[{"t":0,"p":[NaN,0],"v":[1,0],"a":[0,0]},{"t":1,"p":[0,0],"v":[1,0],"a":[0,0]}]', "knots: not valid JSON"],
    ["Infinity is not JSON", '[{"t":0,"p":[Infinity,0],"v":[1,0],"a":[0,0]},{"t":1,"p":[0,0],"v":[1,0],"a":[0,0]}]', "knots: not valid JSON"],
    ["null knot", JSON.stringify([knot(0), null]), "knots[1]: expected a knot"],
    ["a number", "42", "knots: expected an array of knots, got 42"],
    ["1001 knots", JSON.stringify(Array.from({ length: 1001 }, (_, i) => knot(i))), "knots: at most 1000 knots, got 1001"],
    ["1e5 knots", JSON.stringify(new Array(100_000).fill(0)), "knots: at most 1000 knots"],
    ["deeply nested p", `[{"t":0,"p":${"[".repeat(10_000)}0${"]".repeat(10_000)},"v":[1,0],"a":[0,0]},{"t":1,"p":[0,0],"v":[1,0],"a":[0,0]}]`, "knots[0].p: expected [x, y]"],
    ["over a million characters", `[${" ".repeat(1_000_001)}]`, "knots: attribute too long"],
  ];
  test.each(cases)("%s", (_name, value, message) => {
    const r = checked(() => parseKnotsAttr(value), "knots", value);
    expect(!r.ok && r.error).toContain(message);
  });

  test("-0 in knots becomes 0; tiny but increasing time steps are accepted", () => {
    const r = parseKnotsAttr(JSON.stringify([knot(-0, [-0, -0]), knot(1e-6), knot(1e-6 + 1e-12)]));
    expect(r.ok).toBe(true);
    if (r.ok) {
      expectFiniteDeep(r.value);
      expect(r.value.map((k) => k.t)).toEqual([0, 1e-6, 1e-6 + 1e-12]);
    }
  });

  test("random chains as JSON: accepted exactly when t is strictly increasing and all finite ≤ MAX_COORD", () => {
    const num = fc.oneof(fc.double(), fc.constantFrom(0, -0, 1, 1e9, 1e10, -1e308));
    const k = fc.record({ t: num, p: fc.tuple(num, num), v: fc.tuple(num, num), a: fc.tuple(num, num) });
    fc.assert(
      fc.property(fc.array(k, { maxLength: 6 }), (ks) => {
        // JSON.stringify writes NaN and ±Infinity as null.
        const text = JSON.stringify(ks);
        const r = checked(() => parseKnotsAttr(text), "knots", text);
        const round = JSON.parse(text) as { t: unknown; p: unknown[]; v: unknown[]; a: unknown[] }[];
        const fine = (x: unknown) => typeof x === "number" && Number.isFinite(x) && Math.abs(x) <= MAX_COORD;
        const expected =
          round.length >= 2 &&
          round.every((kn) => [kn.t, ...kn.p, ...kn.v, ...kn.a].every(fine)) &&
          round.every((kn, i) => i === 0 || (kn.t as number) > (round[i - 1].t as number));
        expect(r.ok).toBe(expected);
      }),
      runs(500),
    );
  });
});

describe("locked attribute", () => {
  test("huge knot numbers are refused or kept as labels, never parsed to Infinity", () => {
    const r = parseLockedAttr(`p${"9".repeat(400)} v1`);
    expect(r.ok).toBe(false);
    const ok = parseLockedAttr("p999999 a0");
    expect(ok.ok && [...ok.value].sort()).toEqual(["a0", "p999999"]);
  });
});

// ——— the URL hash ———

const HASH_ERROR = /^(hash|state|version|mode|knots|chain|basis|view|t|motion|play|comb|figure7|sixPoints|interval|limits|obstacles)\b[^:]*: ./;

describe("decodeHash (a link)", () => {
  const check = (h: string): Result<unknown> => {
    const r = checked(() => decodeHash(h), HASH_ERROR, h);
    if (r.ok) expectValidState(r.value as never);
    return r;
  };

  test("every prefix of a random valid state's hash: a valid state or a named error", () => {
    fc.assert(
      fc.property(stateArb, fc.double({ min: 0, max: 1, noNaN: true }), (s, frac) => {
        const h = encodeHash(s);
        const r = check(h.slice(0, Math.floor(frac * h.length)));
        if (frac < 0.99) expect(r.ok).toBe(false);
      }),
      runs(300),
    );
  });

  test("random edits of a valid hash, encoded and decoded", () => {
    const h = encodeHash(defaultState());
    const plain = decodeURIComponent(h);
    fc.assert(
      fc.property(edits, fc.boolean(), (es, encoded) => void check(applyEdits(encoded ? h : plain, es))),
      runs(800),
    );
  });

  test("arbitrary text, with and without '#'", () => {
    fc.assert(fc.property(anyString, fc.boolean(), (s, hash) => void check(hash ? `#${s}` : s)), runs(500));
  });

  test("arbitrary JSON values, encoded", () => {
    fc.assert(fc.property(fc.jsonValue(), (v) => void check(encodeURIComponent(JSON.stringify(v)))), runs(300));
  });

  const base = (): Record<string, any> => JSON.parse(JSON.stringify(defaultState()));
  const cases: [string, string, string | RegExp][] = [
    ["empty", "", "hash: empty"],
    ["only '#'", "#", "hash: empty"],
    ["garbage", "#garbage", "hash: not valid JSON"],
    ["a lone %", "%", "hash: bad percent-encoding"],
    ["broken UTF-8", "%E0%A4%A", "hash: bad percent-encoding"],
    ["null", "null", "state: expected an object, got null"],
    ["a string", encodeURIComponent('"hello"'), 'state: expected an object, got "hello"'],
    ["an array", "[]", "state: expected an object"],
    ["version 2", encodeURIComponent(JSON.stringify({ ...base(), version: 2 })), "version: unsupported version 2"],
    ["version 0", encodeURIComponent(JSON.stringify({ ...base(), version: 0 })), "version: unsupported version 0"],
    ["1e400 → Infinity", encodeURIComponent(JSON.stringify(base()).replace('"p":[0,0]', '"p":[1e400,0]')), "knots[0].p[0]: expected a finite number, got Infinity"],
    ["NaN literal", encodeURIComponent(JSON.stringify(base()).replace('"p":[0,0]', '"p":[NaN,0]')), "hash: not valid JSON"],
    ["1e308", encodeURIComponent(JSON.stringify(base()).replace('"p":[0,0]', '"p":[1e308,0]')), "knots[0].p[0]: too large"],
    ["view 1e308", encodeURIComponent(JSON.stringify({ ...base(), view: { xmin: -1e308, xmax: 1e308, ymin: 0, ymax: 1 } })), "view.xmin: too large"],
    ["unsorted t (piecewise)", encodeURIComponent(JSON.stringify({ ...base(), mode: "piecewise", knots: [...base().knots].reverse() })), "knots[1].t: must be greater than knots[0].t"],
    ["1e5 knots", encodeURIComponent(JSON.stringify({ ...base(), mode: "piecewise", knots: new Array(100_000).fill(0) })), "knots: at most 1000 knots"],
    ["1e4-deep nesting", encodeURIComponent(JSON.stringify(base()).replace('"p":[0,0]', `"p":${"[".repeat(10_000)}${"]".repeat(10_000)}`)), "knots[0].p: expected [x, y]"],
    ["too long", "x".repeat(4_000_001), "hash: too long"],
  ];
  test.each(cases)("%s", (_name, h, message) => {
    const r = check(h);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(typeof message === "string" ? new RegExp(`^${message.replace(/[.*+?^${}()|[\]\\]/g, "\\$&")}`) : message);
  });

  test("-0 in a hand-written link becomes 0", () => {
    const r = check(JSON.stringify(base()).replace('"p":[0,0]', '"p":[-0,-0]'));
    expect(r.ok).toBe(true);
  });

  test("a long broken hash gives a clear error, not an exception", () => {
    for (const hash of [`%${"2".repeat(1_000_000)}`, " ".repeat(1_000_000) + "x"]) {
      const r = decodeHash(hash);
      expect(r.ok).toBe(false);
      expect(!r.ok && r.error.length).toBeGreaterThan(0);
      expect(!r.ok && r.error.length).toBeLessThan(400);
    }
  });
});

// ——— setState's parser: what parse-state.test.ts does not already cover ———

describe("parseState (setState) on hostile objects", () => {
  const check = (input: unknown): Result<unknown> => {
    const r = checked(() => parseState(input), HASH_ERROR, input);
    if (r.ok) expectValidState(r.value as never);
    return r;
  };

  test("fickle getters (a new value on every read) cannot smuggle a bad number past the check", () => {
    const poison = [NaN, Infinity, -Infinity, 1e308, -0, 0, 1, "1", null, undefined, [0, 0], [NaN, 0], {}];
    fc.assert(
      fc.property(fc.array(fc.nat({ max: poison.length - 1 }), { minLength: 1, maxLength: 40 }), (seq) => {
        let i = 0;
        const next = () => poison[seq[i++ % seq.length]];
        const fickleVec = () => new Proxy([0, 0], { get: (target, key) => (key === "0" || key === "1" ? next() : Reflect.get(target, key)) });
        const knot = (t: number) => ({ get t() { return i % 3 === 0 ? next() : t; }, get p() { return fickleVec(); }, v: [1, 0], get a() { return i % 2 ? next() : [0, 0]; } });
        const s = { version: 1, mode: "piecewise", knots: [knot(0), knot(1), knot(2)], get view() { return i % 4 ? undefined : { xmin: next(), xmax: 1, ymin: 0, ymax: 1 }; }, get t() { return next(); } };
        check(s);
      }),
      runs(300),
    );
  });

  test("knots 1e-6 apart in time, 1e-300 apart, and a 1e9-long vector are valid and finite", () => {
    const k = (t: number, v: [number, number] = [1, 0]) => ({ t, p: [0, 0], v, a: [0, 0] });
    for (const knots of [[k(0), k(1e-6), k(2e-6)], [k(0), k(1e-300)], [k(0, [1e9, -1e9]), k(1, [-1e9, 1e9])]]) {
      const r = check({ version: 1, mode: "piecewise", knots });
      expect(r.ok).toBe(true);
    }
  });

  test("parseView: arbitrary objects give a view with xmin < xmax, ymin < ymax, or an error naming view", () => {
    const num = fc.oneof(fc.double(), fc.constantFrom(-0, 1e12, 1e13, "1", null));
    fc.assert(
      fc.property(fc.oneof(fc.record({ xmin: num, xmax: num, ymin: num, ymax: num }, { requiredKeys: [] }), fc.anything()), (v) => {
        const r = checked(() => parseView(v), /^view(\.\w+)?: ./, v);
        if (r.ok) {
          expect(r.value.xmin).toBeLessThan(r.value.xmax);
          expect(r.value.ymin).toBeLessThan(r.value.ymax);
        }
      }),
      runs(500),
    );
  });
});
