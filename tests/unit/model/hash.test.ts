import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { defaultState } from "../../../src/model/defaults";
import { decodeHash, encodeHash } from "../../../src/model/hash";
import { PROPERTY_TIMEOUT, stateArb } from "./helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

describe("encodeHash / decodeHash", () => {
  test("round-trips the default state exactly, with or without '#'", () => {
    const s = defaultState();
    const h = encodeHash(s);
    expect(h.startsWith("#")).toBe(false);
    expect(decodeHash(h)).toEqual({ ok: true, value: s });
    expect(decodeHash(`#${h}`)).toEqual({ ok: true, value: s });
  });

  test("round-trips every valid state exactly (full precision)", () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        expect(decodeHash(encodeHash(s))).toEqual({ ok: true, value: s });
      }),
    );
  });

  test("keeps awkward doubles bit for bit", () => {
    const s = defaultState();
    s.knots[0].p = [0.1 + 0.2, 5e-324];
    s.knots[1].v = [1 / 3, -123456789.98765433];
    const r = decodeHash(encodeHash(s));
    expect(r.ok && r.value.knots[0].p).toEqual([0.1 + 0.2, 5e-324]);
    expect(r.ok && r.value.knots[1].v).toEqual([1 / 3, -123456789.98765433]);
  });

  test("encodes only URL-safe characters", () => {
    expect(encodeHash(defaultState())).toMatch(/^[A-Za-z0-9%\-_.!~*'()]*$/);
  });

  test("reads unencoded hand-written JSON", () => {
    const r = decodeHash('#{"version":1,"mode":"segment","knots":[{"p":[0,0],"v":[1,0],"a":[0,0]},{"p":[1,0],"v":[1,0],"a":[0,0]}]}');
    expect(r.ok).toBe(true);
  });

  test.each([
    ["", "hash: empty"],
    ["#", "hash: empty"],
    ["   ", "hash: empty"],
    ["%E0%A4%A", "hash: bad percent-encoding"],
    ["%zz", "hash: bad percent-encoding"],
    ["%7B%22version", "hash: not valid JSON"],
    ["hello", "hash: not valid JSON"],
    [encodeURIComponent('{"version":2}'), "version: unsupported version 2"],
    [encodeURIComponent("[1,2]"), "state: expected an object"],
  ])("%j → %s", (hash, message) => {
    const r = decodeHash(hash);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.error).toContain(message);
  });

  test("never throws on truncated or arbitrary text", () => {
    const h = encodeHash(defaultState());
    fc.assert(
      fc.property(fc.nat({ max: h.length }), (n) => {
        const r = decodeHash(h.slice(0, n));
        expect(typeof r.ok).toBe("boolean");
        if (n < h.length) expect(r.ok).toBe(false);
      }),
    );
    fc.assert(fc.property(fc.string({ unit: "binary" }), (s) => typeof decodeHash(s).ok === "boolean"));
  });

  test("deeply nested JSON gives an error, not a stack overflow", () => {
    const r = decodeHash("[".repeat(1_000_000));
    expect(r.ok).toBe(false);
    const r2 = decodeHash(encodeURIComponent(`${"[".repeat(200_000)}${"]".repeat(200_000)}`));
    expect(r2.ok).toBe(false);
  });
});
