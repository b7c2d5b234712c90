import fc from "fast-check";
import { runs } from "../runs";
import { describe, expect, test, vi } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { encodeHash } from "../../../src/model/hash";
import { parseState, serializeState } from "../../../src/model/parse-state";
import { PROPERTY_TIMEOUT, deepFreeze, expectValidState, stateArb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

/** A fresh, JSON-shaped valid piecewise state to mutate. */
function base(): Record<string, any> {
  return {
    version: 1,
    mode: "piecewise",
    knots: [
      { t: 0, p: [0, 0], v: [1, 0], a: [0, 1] },
      { t: 1, p: [2, 1], v: [1, 1], a: [0, 0] },
      { t: 1.5, p: [3, 0], v: [0, -1], a: [1, 0] },
    ],
    chain: null,
    basis: { visible: true, quintic: [true, true, true, true, true, true], cubic: false, scaled: false },
    view: { xmin: -1, xmax: 4, ymin: -2, ymax: 2 },
    t: 0.5,
    motion: false,
  };
}

function errorOf(input: unknown): string {
  const r = parseState(input);
  expect(r.ok).toBe(false);
  return r.ok ? "" : r.error;
}

describe("parseState accepts", () => {
  test("the default state and its JSON round trip, unchanged", () => {
    const s = defaultState();
    const r = parseState(JSON.parse(JSON.stringify(s)));
    expect(r).toEqual({ ok: true, value: s });
    expect(parseState(s)).toEqual({ ok: true, value: s });
  });

  test("a valid piecewise state as given (the motion-and-exercises fields, missing, get their defaults)", () => {
    const r = parseState(base());
    const extras = { play: { duration: 4, loop: false }, comb: false, arrows: false, figure7: null, sixPoints: null, interval: [0, 1], limits: { speed: null, acceleration: null }, obstacles: [] };
    // issue 28's fields, missing from this older state, get theirs too (H itself, no septic, no arrows)
    expect(r.ok && r.value).toEqual({ ...base(), basis: { ...base().basis, derivative: 0, septic: false }, ...extras });
  });

  test("a hand-written partial segment state, filling defaults and fitting the view", () => {
    const r = parseState({
      version: 1,
      mode: "segment",
      knots: [
        { p: [0, 0], v: [1, 0], a: [0, 0] },
        { p: [10, 0], v: [1, 0], a: [0, 0] },
      ],
    });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expectValidState(r.value);
    expect(r.value.knots.map((k) => k.t)).toEqual([0, 1]);
    expect(r.value.basis).toEqual(defaultState().basis);
    expect(r.value.t).toBe(0.5);
    expect(r.value.motion).toBe(false);
    expect(r.value.chain).toBeNull();
    expect(r.value.view.xmin).toBeLessThan(0);
    expect(r.value.view.xmax).toBeGreaterThan(11);
  });

  test("partial basis keeps the given fields", () => {
    const r = parseState({ ...base(), basis: { cubic: true } });
    expect(r.ok && r.value.basis).toEqual({ visible: true, quintic: [true, true, true, true, true, true], cubic: true, scaled: false, derivative: 0, septic: false });
  });

  test("basis.scaled (exercise 3's weights in t) round-trips; a non-boolean is refused by name", () => {
    const r = parseState({ ...base(), basis: { scaled: true } });
    expect(r.ok && r.value.basis.scaled).toBe(true);
    expect(r.ok && parseState(serializeState(r.value))).toEqual(r);
    const bad = parseState({ ...base(), basis: { scaled: "yes" } });
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.error).toMatch(/^basis\.scaled: expected true or false/);
  });

  test("issue 28's fields round-trip: basis.derivative (H, H′, H″), basis.septic, arrows, a knot's jerk j", () => {
    const input = base();
    input.basis = { ...input.basis, derivative: 2, septic: true };
    input.arrows = true;
    input.knots[1].j = [3, -0];
    const r = parseState(input);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.value.basis.derivative).toBe(2);
    expect(r.value.basis.septic).toBe(true);
    expect(r.value.arrows).toBe(true);
    expect(r.value.knots[1].j).toEqual([3, 0]);
    expect(Object.is(r.value.knots[1].j![1], -0)).toBe(false);
    expect("j" in r.value.knots[0]).toBe(false); // absent stays absent (= [0, 0])
    expect(parseState(JSON.parse(JSON.stringify(serializeState(r.value))))).toEqual(r);
  });

  test("issue 28's fields are checked strictly, each refusal naming its field", () => {
    const withBasis = (b: Record<string, unknown>) => ({ ...base(), basis: { ...base().basis, ...b } });
    expect(errorOf(withBasis({ derivative: 3 }))).toBe("basis.derivative: expected 0 (H), 1 (H′) or 2 (H″), got 3");
    expect(errorOf(withBasis({ derivative: "2" }))).toMatch(/^basis\.derivative: expected 0 \(H\)/);
    expect(errorOf(withBasis({ derivative: 1.5 }))).toMatch(/^basis\.derivative/);
    expect(errorOf(withBasis({ septic: "yes" }))).toMatch(/^basis\.septic: expected true or false/);
    expect(errorOf({ ...base(), arrows: 1 })).toMatch(/^arrows: expected true or false, got 1/);
    const jerk = (j: unknown) => {
      const s = base();
      s.knots[2].j = j;
      return s;
    };
    expect(errorOf(jerk([1]))).toMatch(/^knots\[2\]\.j: expected \[x, y\]/);
    expect(errorOf(jerk([1, Number.NaN]))).toMatch(/^knots\[2\]\.j\[1\]: expected a finite number/);
    expect(errorOf(jerk([1e300, 0]))).toMatch(/^knots\[2\]\.j\[0\]: too large/);
    expect(errorOf(jerk(null))).toMatch(/^knots\[2\]\.j/);
  });

  test("t is clamped into the knots' range", () => {
    const lo = parseState({ ...base(), t: -5 });
    const hi = parseState({ ...base(), t: 1e300 });
    expect(lo.ok && lo.value.t).toBe(0);
    expect(hi.ok && hi.value.t).toBe(1.5);
  });

  test("-0 is normalised to 0 and unknown fields are dropped", () => {
    const input = base();
    input.knots[0].p = [-0, -0];
    input.extra = { deep: [1, 2, 3] };
    input.knots[1].note = "x";
    const r = parseState(input);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(Object.is(r.value.knots[0].p[0], -0)).toBe(false);
    expect("extra" in r.value).toBe(false);
    expect("note" in r.value.knots[1]).toBe(false);
  });

  test("a segment state keeps its chain; a piecewise state drops one", () => {
    const chain = base().knots;
    const seg = { ...base(), mode: "segment", knots: [{ t: 0, p: [0, 0], v: [1, 0], a: [0, 0] }, { t: 1, p: [1, 0], v: [1, 0], a: [0, 0] }], chain };
    const r = parseState(seg);
    expect(r.ok && r.value.chain).toEqual(chain);
    const p = parseState({ ...base(), chain });
    expect(p.ok && p.value.chain).toBeNull();
  });

  test("the result shares nothing with the input", () => {
    const input = base();
    const r = parseState(input);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    input.knots[0].p[0] = 99;
    input.basis.quintic[0] = false;
    input.view.xmin = -50;
    expect(r.value.knots[0].p[0]).toBe(0);
    expect(r.value.basis.quintic[0]).toBe(true);
    expect(r.value.view.xmin).toBe(-1);
  });
});

describe("parseState rejects, naming the field", () => {
  const cases: [string, (s: Record<string, any>) => unknown, string][] = [
    ["not an object", () => 42, "state: expected an object, got 42"],
    ["an array", () => [], "state: expected an object"],
    ["null", () => null, "state: expected an object, got null"],
    ["missing version", (s) => ({ ...s, version: undefined }), "version: missing"],
    ["version 2", (s) => ({ ...s, version: 2 }), "version: unsupported version 2"],
    ["version as a string", (s) => ({ ...s, version: "1" }), 'version: unsupported version "1"'],
    ["bad mode", (s) => ({ ...s, mode: "spline" }), 'mode: expected "segment" or "piecewise", got "spline"'],
    ["knots not an array", (s) => ({ ...s, knots: {} }), "knots: expected an array of knots, got an object"],
    ["one knot", (s) => ({ ...s, knots: s.knots.slice(0, 1) }), "knots: needs at least 2 knots, got 1"],
    ["segment with three knots", (s) => ({ ...s, mode: "segment" }), "knots: segment mode needs exactly 2 knots, got 3"],
    ["segment knot at t = 2", (s) => ({ ...s, mode: "segment", knots: [s.knots[0], { ...s.knots[1], t: 2 }] }), "knots[1].t: segment mode needs t = 1, got 2"],
    ["knot not an object", (s) => { s.knots[1] = 7; return s; }, "knots[1]: expected a knot {t, p, v, a}, got 7"],
    ["string coordinate", (s) => { s.knots[1].v[0] = "abc"; return s; }, 'knots[1].v[0]: expected a finite number, got "abc"'],
    ["NaN", (s) => { s.knots[0].p[1] = NaN; return s; }, "knots[0].p[1]: expected a finite number, got NaN"],
    ["Infinity", (s) => { s.knots[2].a[0] = Infinity; return s; }, "knots[2].a[0]: expected a finite number, got Infinity"],
    ["-Infinity time", (s) => { s.knots[0].t = -Infinity; return s; }, "knots[0].t: expected a finite number, got -Infinity"],
    ["too large", (s) => { s.knots[0].p[0] = 1e308; return s; }, "knots[0].p[0]: too large (magnitude at most 1e+9), got 1e+308"],
    ["missing t (piecewise)", (s) => { delete s.knots[1].t; return s; }, "knots[1].t: expected a finite number, got nothing"],
    ["Vec2 of three", (s) => { s.knots[0].v = [1, 2, 3]; return s; }, "knots[0].v: expected [x, y] (two numbers), got an array of 3 items"],
    ["Vec2 missing", (s) => { delete s.knots[0].a; return s; }, "knots[0].a: expected [x, y] (two numbers), got nothing"],
    ["unsorted t", (s) => { s.knots[2].t = 0.5; return s; }, "knots[2].t: must be greater than knots[1].t (1), got 0.5"],
    ["duplicate t", (s) => { s.knots[2].t = 1; return s; }, "knots[2].t: must be greater than knots[1].t (1), got 1"],
    ["too many knots", (s) => ({ ...s, knots: Array.from({ length: 1001 }, (_, i) => ({ t: i, p: [0, 0], v: [0, 0], a: [0, 0] })) }), "knots: at most 1000 knots, got 1001"],
    ["basis not an object", (s) => ({ ...s, basis: true }), "basis: expected an object"],
    ["basis.quintic of five", (s) => { s.basis.quintic = [true, true, true, true, true]; return s; }, "basis.quintic: expected six booleans (H0..H5), got an array of 5 items"],
    ["basis.quintic with a number", (s) => { s.basis.quintic[3] = 1; return s; }, "basis.quintic[3]: expected true or false, got 1"],
    ["basis.cubic a string", (s) => { s.basis.cubic = "yes"; return s; }, 'basis.cubic: expected true or false, got "yes"'],
    ["view missing a field", (s) => { delete s.view.ymax; return s; }, "view.ymax: expected a finite number, got nothing"],
    ["view reversed", (s) => { s.view.xmax = -2; return s; }, "view.xmax: must be greater than xmin (-1), got -2"],
    ["view flat", (s) => { s.view.ymax = -2; return s; }, "view.ymax: must be greater than ymin (-2), got -2"],
    ["view not an object", (s) => ({ ...s, view: [0, 1, 0, 1] }), "view: expected an object {xmin, xmax, ymin, ymax}"],
    ["t a string", (s) => ({ ...s, t: "0.5" }), 't: expected a finite number, got "0.5"'],
    ["t NaN", (s) => ({ ...s, t: NaN }), "t: expected a finite number, got NaN"],
    ["motion a number", (s) => ({ ...s, motion: 0 }), "motion: expected true or false, got 0"],
    ["chain invalid", (s) => ({ ...s, chain: [s.knots[0]] }), "chain: needs at least 2 knots, got 1"],
    ["chain unsorted", (s) => ({ ...s, chain: [s.knots[1], s.knots[0]] }), "chain[1].t: must be greater than chain[0].t (1), got 0"],
  ];
  test.each(cases)("%s", (_name, mutate, message) => {
    expect(errorOf(mutate(base()))).toContain(message);
  });

  test("throwing getters give an error, not an exception", () => {
    const evil = { version: 1, mode: "segment", get knots(): unknown { throw new Error("boom"); } };
    expect(errorOf(evil)).toContain("boom");
  });

  test("a revoked proxy gives an error, not an exception", () => {
    const { proxy, revoke } = Proxy.revocable({}, {});
    revoke();
    expect(errorOf(proxy)).toMatch(/^state: could not be read/);
  });

  test("a huge sparse array is refused by its length, quickly", () => {
    const knots: unknown[] = [];
    knots.length = 2 ** 31;
    const t0 = performance.now();
    expect(errorOf({ ...base(), knots })).toContain("at most 1000 knots");
    expect(performance.now() - t0).toBeLessThan(2000); // reading 2³¹ entries would take minutes
  });
});

describe("parseState never throws", () => {
  const check = (input: unknown): void => {
    const r = parseState(input);
    expect(typeof r.ok).toBe("boolean");
    if (r.ok) expectValidState(r.value);
    else expect(r.error.length).toBeGreaterThan(0);
  };

  test("on arbitrary values", () => {
    fc.assert(fc.property(fc.anything({ withNullPrototype: true, withObjectString: true, withSparseArray: true }), check), runs(500));
    fc.assert(fc.property(fc.jsonValue(), check), runs(500));
  });

  test("accepts every generated valid state unchanged", () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const r = parseState(JSON.parse(JSON.stringify(s)));
        expect(r).toEqual({ ok: true, value: s });
      }),
    );
  });

  const poison = fc.constantFrom<unknown>(NaN, Infinity, -Infinity, 1e308, -1e308, -0, 1e10, "1", null, undefined, [], {}, [1], [1, 2, 3], true);

  /** Replaces the value at a random path inside `s` by `v`. */
  function mutateAt(s: any, path: number[], v: unknown): unknown {
    let node = s;
    for (let depth = 0; depth < path.length; depth++) {
      if (typeof node !== "object" || node === null) return s;
      const keys = Object.keys(node);
      if (keys.length === 0) return s;
      const key = keys[path[depth] % keys.length];
      if (depth === path.length - 1 || typeof node[key] !== "object" || node[key] === null) {
        node[key] = v;
        return s;
      }
      node = node[key];
    }
    return s;
  }

  test("on valid states with one value poisoned", () => {
    fc.assert(
      fc.property(stateArb, fc.array(fc.nat(), { minLength: 1, maxLength: 5 }), poison, (s, path, v) => {
        check(mutateAt(JSON.parse(JSON.stringify(s)), path, v));
      }),
      runs(500),
    );
  });

  test("on valid states with knots shuffled, duplicated or given unknown versions", () => {
    fc.assert(
      fc.property(stateArb, fc.nat(), fc.integer({ min: -3, max: 5 }), (s, seed, version) => {
        const j = JSON.parse(JSON.stringify(s));
        j.knots = [...j.knots, j.knots[seed % j.knots.length]].reverse();
        check(j);
        check({ ...JSON.parse(JSON.stringify(s)), version });
        if (version !== 1) expect(parseState({ ...s, version }).ok).toBe(false);
      }),
    );
  });

  test("on deep nesting and huge arrays", () => {
    let deep: unknown = [0, 0];
    for (let i = 0; i < 100_000; i++) deep = [deep];
    check({ ...base(), knots: [{ t: 0, p: deep, v: [0, 0], a: [0, 0] }, base().knots[1]] });
    check({ ...base(), extra: deep, basis: { quintic: deep } });
    check({ ...base(), knots: new Array(100_000).fill(base().knots[0]) });
    check({ ...base(), basis: { quintic: new Array(1e6).fill(true) } });
  });

  test("on JSON of truncated hashes", () => {
    const json = decodeURIComponent(encodeHash(defaultState()));
    fc.assert(
      fc.property(fc.nat({ max: json.length }), (n) => {
        let value: unknown;
        try {
          value = JSON.parse(json.slice(0, n));
        } catch {
          return;
        }
        check(value);
      }),
    );
  });
});

describe("serializeState", () => {
  test("is a deep, plain copy equal to the state", () => {
    const s = deepFreeze(defaultState());
    const c = serializeState(s);
    expect(c).toEqual(s);
    expect(JSON.parse(JSON.stringify(c))).toEqual(s);
    expect(c.knots).not.toBe(s.knots);
    expect(c.knots[0].p).not.toBe(s.knots[0].p);
    expect(c.basis.quintic).not.toBe(s.basis.quintic);
    expect(c.view).not.toBe(s.view);
    c.knots[0].p = [9, 9];
    expect(s.knots[0].p).toEqual([0, 0]);
  });

  test("drops extra fields and copies the chain", () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const c = serializeState({ ...s, extra: 1 } as typeof s);
        expect(c).toEqual(s);
        if (s.chain !== null) expect(c.chain).not.toBe(s.chain);
      }),
    );
  });
});
