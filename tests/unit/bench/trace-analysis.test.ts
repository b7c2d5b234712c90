import { describe, expect, it } from "vitest";
// @ts-expect-error -- plain .mjs bench modules without typings
import { mainThreadPhases } from "../../bench/trace-phases.mjs";
// @ts-expect-error -- plain .mjs bench modules without typings
import { landmarkTimes, profileSamples, selfTimes } from "../../bench/trace-profile.mjs";

// The start-up profile's arithmetic (tests/bench/profile-startup.mjs) on hand-made traces whose
// answers are worked out by hand: self times of nested events, samples' stacks and durations.

const X = (name: string, ts: number, dur: number, tid = 1) => ({ name, ph: "X", pid: 7, tid, ts, dur });

describe("mainThreadPhases", () => {
  it("counts each event's self time once, under its own kind or its nearest ancestor's", () => {
    // RunTask 0–1000 µs ⊃ FunctionCall 100–700 ⊃ {Layout 200–300, GC-less child "Foo" 400–500}; Paint 800–900.
    const events = [X("RunTask", 0, 1000), X("FunctionCall", 100, 600), X("Layout", 200, 100), X("Foo", 400, 100), X("Paint", 800, 100), X("Layout", 5000, 100), X("Layout", 300, 50, 2)];
    const out = mainThreadPhases(events, 7, 1, 0, 2000);
    expect(out.layout).toBeCloseTo(0.1, 12); // the forced layout inside script; the one at 5 ms and the other thread's are outside
    expect(out["script (JS; split below)"]).toBeCloseTo(0.5, 12); // 600 − 100 (layout) µs own, + 100 µs of "Foo", which inherits script
    expect(out["paint, layerize, commit"]).toBeCloseTo(0.1, 12);
    expect(out["other (task overhead, IPC)"]).toBeCloseTo(0.3, 12); // RunTask's own: 1000 − 600 − 100
    expect(out.busy).toBeCloseTo(1, 12);
  });
});

/** A ProfileChunk-style trace: nodes root → top level (0:0) → f → g, samples [g, f, g, idle] 1 ms apart from t = 10 ms. */
function profileTrace() {
  const fr = (id: number, functionName: string, parent?: number, lineNumber = 0, columnNumber = 0) => ({ id, parent, callFrame: { functionName, url: "http://x/a.js", lineNumber, columnNumber } });
  const nodes = [fr(1, "(root)"), fr(2, "", 1), fr(3, "f", 2, 0, 10), fr(4, "g", 3, 0, 20), fr(5, "(idle)", 1)];
  return [
    { name: "Profile", ph: "P", pid: 7, tid: 1, id: "0x1", args: { data: { startTime: 10_000 } } },
    { name: "ProfileChunk", ph: "P", pid: 7, tid: 9, id: "0x1", args: { data: { cpuProfile: { nodes, samples: [4, 3, 4, 5, 5] }, timeDeltas: [0, 1000, 1000, 1000, 1000] } } },
  ];
}

describe("profileSamples, selfTimes, landmarkTimes", () => {
  const samples = profileSamples(profileTrace(), 7, 1, 0, 1e9);
  const mapFrame = (f: { columnNumber: number }) => (f.columnNumber === 10 ? { file: "src/f.ts", line: 5, name: "fOriginal" } : null);

  it("gives each sample its root-first stack and the time to the next sample", () => {
    expect(samples.map((s: { stack: { functionName: string }[] }) => s.stack.at(-1)?.functionName)).toEqual(["g", "f", "g", "(idle)"]);
    expect(samples.map((s: { ms: number }) => s.ms)).toEqual([1, 1, 1, 1]);
  });

  it("adds self time by leaf function and inclusive time by file", () => {
    const st = selfTimes(samples, mapFrame);
    expect(st.functions).toEqual([{ name: "g", where: "a.js:1", ms: 2 }, { name: "fOriginal (f)", where: "src/f.ts:5", ms: 1 }]);
    expect(st.pseudo).toEqual({ "(idle)": 1 });
    expect(st.inclusive).toEqual([{ file: "a.js", ms: 3 }, { file: "src/f.ts", ms: 3 }]);
  });

  it("gives a JS sample to the innermost landmark on its stack, else to the module top level", () => {
    const t = landmarkTimes(samples, mapFrame, [{ label: "f's landmark", file: "src/f.ts", line: 6 }]);
    expect(t["f's landmark"]).toBe(3);
    const withG = (f: { columnNumber: number }) => (f.columnNumber === 20 ? { file: "src/g.ts", line: 9, name: "g" } : mapFrame(f));
    const nested = landmarkTimes(samples, withG, [{ label: "f", file: "src/f.ts", line: 5 }, { label: "g", file: "src/g.ts", line: 9 }]);
    expect([nested.f, nested.g]).toEqual([1, 2]); // g's two samples are inside f: they go to g, the innermost
    expect(t["module top level (outside those)"]).toBe(0);
    const none = landmarkTimes(samples, mapFrame, [{ label: "elsewhere", file: "src/other.ts", line: 6 }]);
    expect(none["module top level (outside those)"]).toBe(3);
  });
});
