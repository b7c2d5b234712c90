import fc from "fast-check";
import { describe, expect, test, vi } from "vitest";
import { knotsFromHandles } from "../../../src/core/index";
import { readEmbedParams } from "../../../src/embed/embed-params";
import { elementAttributes, elementSnippet, embedUrl, IFRAME_HEIGHT, iframeSnippet, isPlainCurve } from "../../../src/embed/snippets";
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

describe("iframe snippet", () => {
  const page = "https://example.edu/applet/index.html";

  test("carries the README's id, the embed URL with the state, full width and the height it is given (rounded up)", () => {
    const s = defaultState();
    const snippet = iframeSnippet(page, s, { height: 955.2 });
    expect(snippet).toMatch(/^<iframe id="qh-frame" src="https:\/\/example\.edu\/applet\/index\.html\?embed#[^"]+" title="Quintic Hermite applet" width="100%" height="956" loading="lazy"><\/iframe>$/);
    expect(iframeSnippet(page, s)).toContain(`height="${IFRAME_HEIGHT}"`);
    expect(iframeSnippet(page, s, { height: Number.NaN })).toContain(`height="${IFRAME_HEIGHT}"`);
  });

  test("controls other than full go into the URL, which the page reads back as the same attribute", () => {
    const s = defaultState();
    expect(embedUrl(page, s)).toMatch(/\?embed#/);
    for (const controls of ["minimal", "none"] as const) {
      const url = new URL(embedUrl(page, s, controls));
      expect(url.search).toBe(`?embed&controls=${controls}`);
      expect(readEmbedParams(url.search)).toEqual({ attributes: [["controls", controls]], errors: [] });
      expect(iframeSnippet(page, s, { controls })).toContain(`?embed&amp;controls=${controls}#`);
    }
  });
});

describe("readEmbedParams: the iframe URL's controls and basis", () => {
  test("good values become the attributes of those names, as the element reads them", () => {
    expect(readEmbedParams("?embed&controls=minimal&basis=0,5")).toEqual({ attributes: [["controls", "minimal"], ["basis", "0,5"]], errors: [] });
    expect(readEmbedParams("?basis=H1%20H4")).toEqual({ attributes: [["basis", "H1 H4"]], errors: [] });
    expect(readEmbedParams("?embed")).toEqual({ attributes: [], errors: [] });
  });

  test("a bad value is left out with a message naming the parameter and what it expected; the other one still applies", () => {
    const r = readEmbedParams("?embed&controls=tiny&basis=0,5");
    expect(r.attributes).toEqual([["basis", "0,5"]]);
    expect(r.errors).toEqual(['Link parameter controls: expected "full", "minimal", "none", got "tiny"; ignored, the default kept.']);
    expect(readEmbedParams("?basis=7").errors[0]).toMatch(/^Link parameter basis: expected "all", "none" or indices 0–5 like "0 1 5", got "7"; ignored, the default kept\.$/);
    expect(readEmbedParams("?basis=").errors[0]).toMatch(/^Link parameter basis: /);
    expect(readEmbedParams("?controls=full&controls=none")).toEqual({ attributes: [], errors: ["Link parameter controls: given 2 times; ignored, the default kept."] });
  });
});
