import { readFileSync, existsSync } from "node:fs";
import { describe, expect, it } from "vitest";

/**
 * docs/accessibility.md, the conformance report: every WCAG 2.2 A and AA criterion has a row,
 * and every "Supports" row names at least one test that exists (`file`: "words of its title").
 */
const report = readFileSync("docs/accessibility.md", "utf8");
const rows = report.split("\n").filter((l) => /^\| \d\.\d\.\d+ /.test(l));

/** WCAG 2.2's A and AA success criteria (4.1.1 kept as obsolete). */
const CRITERIA = [
  "1.1.1", "1.2.1", "1.2.2", "1.2.3", "1.2.4", "1.2.5", "1.3.1", "1.3.2", "1.3.3", "1.3.4", "1.3.5", "1.4.1", "1.4.2", "1.4.3", "1.4.4", "1.4.5",
  "1.4.10", "1.4.11", "1.4.12", "1.4.13", "2.1.1", "2.1.2", "2.1.4", "2.2.1", "2.2.2", "2.3.1", "2.4.1", "2.4.2", "2.4.3", "2.4.4", "2.4.5", "2.4.6",
  "2.4.7", "2.4.11", "2.5.1", "2.5.2", "2.5.3", "2.5.4", "2.5.7", "2.5.8", "3.1.1", "3.1.2", "3.2.1", "3.2.2", "3.2.3", "3.2.4", "3.2.6", "3.3.1",
  "3.3.2", "3.3.3", "3.3.4", "3.3.7", "3.3.8", "4.1.1", "4.1.2", "4.1.3",
];

describe("the accessibility conformance report", () => {
  it("has one row per WCAG 2.2 A and AA criterion, in order", () => {
    expect(rows.map((r) => r.split(" ")[1])).toEqual(CRITERIA);
  });

  it("names, on every Supports row, tests that exist", () => {
    for (const row of rows) {
      const cells = row.split(" | ");
      const conformance = cells[2];
      const refs = [...cells[4].matchAll(/`(tests\/[^`]+)`: "([^"]+)"/g)];
      if (conformance !== "Supports") {
        expect(conformance, row).toMatch(/^(Partially supports|Not applicable|Does not support)$/);
        continue;
      }
      expect(refs.length, `${cells[0]}: no test named`).toBeGreaterThan(0);
      for (const [, file, words] of refs) {
        expect(existsSync(file), `${cells[0]}: ${file}`).toBe(true);
        const text = readFileSync(file, "utf8");
        // the words are part of a test's title (a string passed to test(…) or it(…))
        const titles = [...text.matchAll(/\b(?:test|it)\(\s*([`"'])((?:(?!\1).)*)\1/g)].map((m) => m[2]);
        expect(titles.some((t) => t.includes(words)), `${cells[0]}: no test titled "…${words}…" in ${file}`).toBe(true);
      }
    }
  });
});
