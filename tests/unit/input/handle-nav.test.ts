import { describe, expect, it } from "vitest";
import { handleNavIndex } from "../../../src/input/index";

describe("handleNavIndex: the focus between handles", () => {
  it("Page Down / Page Up step through the Tab order and stop at the ends; Home / End jump", () => {
    expect(handleNavIndex(6, 0, "PageDown")).toBe(1);
    expect(handleNavIndex(6, 5, "PageDown")).toBe(5);
    expect(handleNavIndex(6, 3, "PageUp")).toBe(2);
    expect(handleNavIndex(6, 0, "PageUp")).toBe(0);
    expect(handleNavIndex(6, 3, "Home")).toBe(0);
    expect(handleNavIndex(6, 3, "End")).toBe(5);
  });

  it("arrows (which move the handle) and other keys are not navigation; no handles, nothing", () => {
    for (const key of ["ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight", "Tab", "Delete", "a"]) expect(handleNavIndex(6, 2, key)).toBeNull();
    expect(handleNavIndex(0, 0, "PageDown")).toBeNull();
  });
});
