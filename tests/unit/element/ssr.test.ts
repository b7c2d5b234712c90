/**
 * Server-side rendering: a static-site build imports the element's module in Node, where there
 * is no DOM. The import must not throw (the class extends a stand-in there) and registers
 * nothing. The built file is checked the same way from an installed package (tests/e2e/package.spec.ts).
 */
import { expect, test } from "vitest";

test("importing the element in Node (no DOM) throws nothing and registers nothing", async () => {
  expect(typeof HTMLElement).toBe("undefined");
  expect(typeof customElements).toBe("undefined");
  const { defineQuinticHermiteApplet, QuinticHermiteApplet } = await import("../../../src/element/register");
  expect(typeof QuinticHermiteApplet).toBe("function");
  expect(() => defineQuinticHermiteApplet()).not.toThrow();
  expect(QuinticHermiteApplet.observedAttributes).toContain("handles");
});
