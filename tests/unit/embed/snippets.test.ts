import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { knotsFromHandles } from "../../../src/core/index";
import { elementAttributes, elementSnippet, isPlainCurve } from "../../../src/embed/snippets";
import { parseHandlesAttr, parseKnotsAttr, parseStateAttr } from "../../../src/model/attributes";
import { addObstacle } from "../../../src/model/commands";
import { defaultState } from "../../../src/model/defaults";
import { serializeState } from "../../../src/model/parse-state";
import { PROPERTY_TIMEOUT, stateArb } from "../model/helpers";

vi.setConfig({ testTimeout: PROPERTY_TIMEOUT });

/** The attribute values a page's parser would hand the element (HTML entities undone). */
function attrsOf(snippet: string): Map<string, string> {
  const tag = /<quintic-hermite-applet([^>]*)>/.exec(snippet)![1];
  const out = new Map<string, string>();
  for (const m of tag.matchAll(/ ([a-z]+)(?:=("([^"]*)"|'([^']*)'))?/g)) {
    const raw = m[3] ?? m[4] ?? "";
    out.set(m[1], raw.replace(/&quot;/g, '"').replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&amp;/g, "&"));
  }
  return out;
}

describe("element snippet", () => {
  test("a plain segment keeps the short attributes", () => {
    const names = elementAttributes(defaultState()).map(([n]) => n);
    expect(names).toEqual(["handles"]);
  });

  test("obstacles, limits or an interval give the whole state, which reads back exactly", () => {
    const s0 = defaultState();
    const r = addObstacle(s0, { xmin: 1, xmax: 2, ymin: 0.5, ymax: 1.5 });
    expect(r.ok).toBe(true);
    for (const s of [r.ok ? r.value : s0, { ...s0, limits: { speed: 3, acceleration: null } }, { ...s0, interval: [2, 4] as [number, number] }, { ...s0, basis: { ...s0.basis, scaled: true } }]) {
      expect(isPlainCurve(serializeState(s))).toBe(false);
      const attrs = attrsOf(elementSnippet(s));
      expect([...attrs.keys()]).toEqual(["state"]);
      const back = parseStateAttr(attrs.get("state")!);
      expect(back).toEqual({ ok: true, value: serializeState(s) });
    }
  });

  test("handle sums past ±MAX_COORD (p + v = 1.5e9, each valid) still give a snippet that loads", () => {
    const s = defaultState();
    const big = { ...s, knots: [{ ...s.knots[0], p: [9e8, 0] as [number, number], v: [6e8, 0] as [number, number] }, s.knots[1]] };
    const attrs = attrsOf(elementSnippet(big));
    expect(attrs.has("handles")).toBe(false);
    expect(parseStateAttr(attrs.get("state")!)).toEqual({ ok: true, value: serializeState(big) });
  });

  test("property: every state's snippet reads back — exactly as a state, or to 1e-9 as the short form", () => {
    fc.assert(
      fc.property(stateArb, (state) => {
        const s = serializeState(state);
        const attrs = attrsOf(elementSnippet(state));
        if (attrs.has("state")) {
          expect(parseStateAttr(attrs.get("state")!)).toEqual({ ok: true, value: s });
          return;
        }
        const knots = attrs.has("handles")
          ? (() => { const q = parseHandlesAttr(attrs.get("handles")!); expect(q.ok).toBe(true); return q.ok ? knotsFromHandles(q.value) : []; })()
          : (() => { const k = parseKnotsAttr(attrs.get("knots")!); expect(k.ok).toBe(true); return k.ok ? k.value : []; })();
        expect(knots).toHaveLength(s.knots.length);
        knots.forEach((k, i) => {
          for (const f of ["p", "v", "a"] as const) for (const j of [0, 1]) expect(Math.abs(k[f][j] - s.knots[i][f][j])).toBeLessThanOrEqual(1e-9);
        });
      }),
    );
  });

  test("a bad state attribute names itself", () => {
    expect(parseStateAttr("{not json")).toEqual({ ok: false, error: expect.stringMatching(/^state: not valid JSON/) });
    expect(parseStateAttr('{"version":1,"mode":"segment","knots":[]}')).toEqual({ ok: false, error: expect.stringContaining("knots") });
  });
});
