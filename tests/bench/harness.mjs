/**
 * Tiny timing harness for the benchmarks: interleaved repeated trials, median ratios, tables.
 * Machines here are shared and noisy, so every figure is a ratio measured side by side.
 */

/** Median of a list of numbers (NaN for an empty list). */
export function median(xs) {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/** Milliseconds taken by one call of `fn` (high-resolution clock). */
export function timeOnce(fn) {
  const t0 = process.hrtime.bigint();
  fn();
  return Number(process.hrtime.bigint() - t0) / 1e6;
}

/**
 * Runs every case of `cases` ({name: fn}) once per trial, in a rotated order each trial so no
 * case always goes first, after `warmup` untimed rounds. Returns {name: [ms per trial]}.
 */
export function interleave(cases, trials, warmup = 2) {
  const names = Object.keys(cases);
  const times = Object.fromEntries(names.map((n) => [n, []]));
  for (let w = 0; w < warmup; w++) for (const n of names) cases[n]();
  for (let r = 0; r < trials; r++) {
    for (let k = 0; k < names.length; k++) {
      const n = names[(k + r) % names.length];
      times[n].push(timeOnce(cases[n]));
    }
  }
  return times;
}

/** Per-trial ratios a[i] / b[i] of two equally long time lists, and their median. */
export function medianRatio(a, b) {
  return median(a.map((x, i) => x / b[i]));
}

/** Prints rows (arrays of cells) as an aligned text table with a header row. */
export function printTable(title, header, rows) {
  const all = [header, ...rows].map((r) => r.map(String));
  const widths = header.map((_, c) => Math.max(...all.map((r) => (r[c] ?? "").length)));
  const line = (r) => r.map((cell, c) => (c === 0 ? cell.padEnd(widths[c]) : cell.padStart(widths[c]))).join("  ");
  console.log(`\n${title}`);
  console.log(line(all[0]));
  console.log(widths.map((w) => "-".repeat(w)).join("  "));
  for (const r of all.slice(1)) console.log(line(r));
}

/** "met" / "MISSED" for a target check (benchmarks print; they never fail on speed). */
export function verdict(ok) {
  return ok ? "met" : "MISSED";
}

/** A number with `digits` significant-looking decimals for tables. */
export function fmt(x, digits = 2) {
  return Number.isFinite(x) ? x.toFixed(digits) : String(x);
}

/** `x`'s share above `floor` as a ratio to `peer`'s above it: (x − floor) / (peer − floor). */
export function aboveFloorRatio(x, peer, floor) {
  return (x - floor) / (peer - floor);
}

/**
 * One case's figures from its runs: the median of each `medians` key, the worst (largest) of
 * each `worsts` key (counts of trouble), and whether any run lacked long-animation-frame timing.
 */
export function summarizeRuns(rs, medians, worsts) {
  const out = { loafUnsupported: rs.some((x) => x.loafUnsupported) };
  for (const k of medians) out[k] = median(rs.map((x) => x[k]));
  for (const k of worsts) out[k] = Math.max(...rs.map((x) => x[k]));
  return out;
}
