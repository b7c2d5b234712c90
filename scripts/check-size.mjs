#!/usr/bin/env node
/**
 * Size budget of the embeddable element: gzips dist/quintic-hermite-applet.js (zlib level 9),
 * prints raw and gzipped sizes beside the budget (98.6 KB = 98.6 × 1024 bytes; the aim is 60 KB: the core's
 * range checks (issue 17) took the element from 58.6 to 61.9 KB, the course-page and exercises work
 * (issues 14 and 15) to 69.3 KB; dead code and merged repeats (issue 18) brought it back to 68.0 KB,
 * and the budget came down from 70 KB with it; print and figures (issue 25: the print redraw, the
 * Export dialog's PNG/SVG figure and TikZ writer, +4.4 KB) and a student's numbers (issue 26: the
 * exact rationals in the element for fractions typed and exercise 1's exact data, ~1.5 KB; fields
 * whose messages follow the state, exercise 5's comparison and readout strip, the t marker's drag
 * and the double-click hint, +4.1 KB in all) and the hosts' element (issue 25: a property per
 * attribute, the classic-script wrapper and the SSR guard, +0.4 KB) raised it by what they needed,
 * the budget with them; the accessibility work (issue 27: the curve described in words, 2.8 KB; the audio trace, 1.6 KB;
 * the Description and sound section, 1.4 KB; shortcuts and their list, 1.3 KB; their styles,
 * 0.4 KB; the t slider's speech and jumps, click-to-place, zoom buttons, forced colours, handle
 * keys, two-click obstacles, 0.9 KB) took it from 77.1 to 86.1 KB;
 * saved work that is never lost (issue 29: revisions and the stale rule, the kept-work note with
 * Reset to the original, challenge progress, the attribute fingerprint, +2.9 KB) to 88.9 KB; the explaining views (issue 28: Hermite
 * segments of any odd degree and the septic overlay, H/H′/H″ and the end-condition table, the exact
 * power form, the cursor's derivatives and a knot's limits, exercise 5's landscape, +10.3 KB) to
 * 99.2 KB, and the budget to 99.5 KB; instant start-up (issue 30: what a closed part shows built when it
 * first opens, the side column's contents waiting beside the stage for an idle moment, the first
 * frame's stage before its plots, tables and preferences computed at first use, +0.42 KB) to 99.7 KB,
 * and the budget to 99.8 KB; class members #private everywhere, which the minifier shortens (−1.8 KB),
 * and the drag work after it (issues 28 and 30: +0.3 KB) to 98.3 KB, and the budget down to 98.5 KB;
 * exercise 5's map kept up mid-drag (issue 28: idle slices that time out, the live drawing, the
 * coarse maps' fixed rule, +0.15 KB) to 98.5 KB, and the budget to 98.6 KB;
 * getting under 60 is open work)
 * and the goal (40 KB),
 * and exits 1 when the gzipped size is over the budget. `npm test` runs it right after the build,
 * so the element can't grow past the budget; the goal is printed, never enforced.
 * Usage: node scripts/check-size.mjs [file] — the file defaults to dist/quintic-hermite-applet.js.
 */
import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { gzipSync } from "node:zlib";

/** The budget in bytes, gzipped: over it, `npm run size` (and so `npm test`) fails. */
export const BUDGET = 98.6 * 1024;

/** The goal in bytes, gzipped: printed beside the budget, not enforced. */
export const GOAL = 40 * 1024;

/** Raw and gzip -9 sizes of `file` in bytes. */
export function measure(file) {
  const raw = readFileSync(file);
  return { raw: raw.length, gzip: gzipSync(raw, { level: 9 }).length };
}

const isMain = process.argv[1] && resolve(process.argv[1]) === resolve(import.meta.filename);
if (isMain) {
  const file = resolve(process.argv[2] ?? "dist/quintic-hermite-applet.js");
  let size;
  try {
    size = measure(file);
  } catch (e) {
    console.error(`check-size: cannot read ${file} (${e.message}); run the build first`);
    process.exit(1);
  }
  const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
  const over = size.gzip > BUDGET;
  console.log(`${file}: ${kb(size.raw)} raw, ${kb(size.gzip)} gzipped (budget ${kb(BUDGET)}, goal ${kb(GOAL)}) — ${over ? "over budget" : "within budget"}`);
  process.exit(over ? 1 : 0);
}
