/**
 * custom-elements.json can't drift: it is what the generator makes of the shipped typings, and
 * its attributes, properties, methods and CSS custom properties are the running element's
 * (the class imported in Node, as server-side rendering does: no DOM, so nothing registers).
 */
import { readFileSync } from "node:fs";
import { describe, expect, test } from "vitest";
import { OBSERVED_ATTRIBUTES } from "../../../src/element/attribute-config";
import { AppletProperties } from "../../../src/element/applet-properties";
import { QuinticHermiteApplet } from "../../../src/element/applet-element";
// @ts-expect-error -- a plain .mjs script without typings
import { MANIFEST, manifestText } from "../../../scripts/custom-elements-manifest.mjs";

const read = (path: string): string => readFileSync(new URL(`../../../${path}`, import.meta.url), "utf8");
const committed = JSON.parse(readFileSync(MANIFEST as string, "utf8"));
const element = committed.modules[0].declarations[0];
const names = (list: { name: string }[]): string[] => list.map((x) => x.name).sort();

describe("custom-elements.json", () => {
  test("is what the generator makes of the typings (npm run manifest rewrites it)", () => {
    expect(readFileSync(MANIFEST as string, "utf8")).toBe((manifestText as () => string)());
  });

  test("its attributes are the ones the element observes", () => {
    expect(names(element.attributes)).toEqual([...OBSERVED_ATTRIBUTES].sort());
    expect(QuinticHermiteApplet.observedAttributes).toBe(OBSERVED_ATTRIBUTES);
  });

  test("its fields are the element's properties: one accessor per attribute, same name", () => {
    const fields = element.members.filter((m: { kind: string }) => m.kind === "field");
    expect(names(fields)).toEqual([...OBSERVED_ATTRIBUTES].sort());
    for (const f of fields) {
      const d = Object.getOwnPropertyDescriptor(AppletProperties.prototype, f.name);
      expect(typeof d?.get, f.name).toBe("function");
      expect(typeof d?.set, f.name).toBe("function");
      expect(f.attribute).toBe(f.name);
    }
    expect(Object.getPrototypeOf(QuinticHermiteApplet.prototype)).toBe(AppletProperties.prototype);
  });

  test("its methods are the class's public methods (internals are #private, so none else shows)", () => {
    const callbacks = ["constructor", "connectedCallback", "disconnectedCallback", "attributeChangedCallback"];
    const internal = ["drawStats"]; // @internal, for the project's own tests
    const own = Object.getOwnPropertyNames(QuinticHermiteApplet.prototype).filter((n) => !callbacks.includes(n) && !internal.includes(n));
    const methods = element.members.filter((m: { kind: string }) => m.kind === "method");
    expect(names(methods)).toEqual(own.sort());
  });

  test("its events are the commits that fire one", () => {
    expect(names(element.events)).toEqual(["change", "input"]);
    expect(read("src/model/commit.ts")).toContain('export type CommitKind = "input" | "change" | "silent";');
  });

  test("its CSS custom properties are the ones the styles read and the theme does not set", () => {
    const css = read("src/element/styles.css") + read("src/element/exercises/exercises.css");
    const used = new Set([...css.matchAll(/var\((--qh-[\w-]+)/g)].map((m) => m[1]));
    const themed = new Set([...read("src/element/theme.ts").matchAll(/"(--qh-[\w-]+)":/g)].map((m) => m[1]));
    expect(names(element.cssProperties)).toEqual([...used].filter((n) => !themed.has(n)).sort());
  });
});
